// waypoints: fly through a list of points in order, one planned leg per point.
//   <MAC="waypoints" POINTS="2,2,1.5; 8,2,1.5; 8,5,2" SPEED="2" PLANNER="RRTConnect">
//   <MAC="waypoints" POINTS="aisle_1_south; aisle_1_north; 12,4,2">  (named points of the map's
//   sidecar file and x,y,z triples, mixed freely)
// Items are separated by ';'. Each leg is planned on the engine's worker pool from where the last
// one ended (as goto does) and traced with its own `waypoint` note ("leg 2 of 3"), `plan` and
// `arrived` events. POINTS is checked when the action starts: an item that
// is neither three numbers nor a known named point fails the action with a message naming it.
#include <cctype>
#include <charconv>
#include <string_view>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

bool is_name(std::string_view s) {
  if (s.empty() || (std::isalpha(static_cast<unsigned char>(s.front())) == 0 && s.front() != '_'))
    return false;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_' && c != '-') return false;
  }
  return true;
}

std::optional<double> number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

tl::expected<std::vector<Eigen::Vector3d>, std::string> parse_waypoints(
    std::string_view text, const std::map<std::string, Eigen::Vector3d>& named) {
  std::vector<Eigen::Vector3d> out;
  int index = 0;
  while (true) {
    const std::size_t semi = text.find(';');
    const std::string_view raw = text.substr(0, semi);
    const std::string_view item = trim(raw);
    ++index;
    const std::string where =
        "POINTS item " + std::to_string(index) + " \"" + std::string(item) + "\"";
    if (item.empty()) {
      // A trailing ';' is tolerated; an empty item between two is not.
      if (semi != std::string_view::npos || index == 1)
        return tl::unexpected(where + ": empty item (write x,y,z or a named point)");
      break;
    }
    if (item.find(',') == std::string_view::npos) {
      if (!is_name(item)) return tl::unexpected(where + ": not x,y,z nor a point name");
      const auto p = named.find(std::string(item));
      if (p == named.end()) return tl::unexpected(where + ": unknown named point");
      out.push_back(p->second);
    } else {
      Eigen::Vector3d p;
      std::string_view rest = item;
      for (int i = 0; i < 3; ++i) {
        const std::size_t comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos))
          return tl::unexpected(where + ": expected three numbers x,y,z");
        auto v = number(rest.substr(0, comma));
        if (!v) {
          return tl::unexpected(where + ": \"" + std::string(trim(rest.substr(0, comma))) +
                                "\" is not a number");
        }
        p[i] = *v;
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
      }
      out.push_back(p);
    }
    if (semi == std::string_view::npos) break;
    text.remove_prefix(semi + 1);
  }
  return out;
}

namespace {

/// One leg: goto a fixed point, keeping the current heading.
class Leg final : public FlyAction {
 public:
  explicit Leg(Eigen::Vector3d target) : target_(std::move(target)) {}

 private:
  tl::expected<LegSpec, std::string> make_leg(mission::Context&, Flight& flight) override {
    return LegSpec{request_to(flight, YawPose{target_, flight.pose().yaw}), std::nullopt};
  }
  Eigen::Vector3d target_;
};

class WaypointsAction final : public mission::Action {
 public:
  void start(mission::Context& ctx) override {
    points_.clear();
    next_ = 0;
    leg_.reset();
    failed_ = false;
    Flight* flight = ctx.service<Flight>();
    if (flight == nullptr) {
      ctx.note("error", "no world is bound to this run (run it with --map)");
      failed_ = true;
      return;
    }
    auto points = parse_waypoints(ctx.param_text("POINTS").value_or(""), flight->points());
    if (!points) {
      ctx.note("plan_failed", points.error());
      flight->set_plan_failed(true);
      failed_ = true;
      return;
    }
    points_ = std::move(*points);
    start_leg(ctx);
  }

  mission::ActionStatus step(mission::Context& ctx) override {
    if (failed_ || !leg_) return mission::ActionStatus::Failed;
    const mission::ActionStatus s = leg_->step(ctx);
    if (s != mission::ActionStatus::Succeeded) return s;
    if (next_ == points_.size()) return mission::ActionStatus::Succeeded;
    start_leg(ctx);
    return mission::ActionStatus::Running;
  }

  void halt(mission::Context& ctx) override {
    if (leg_) leg_->halt(ctx);
  }

 private:
  void start_leg(mission::Context& ctx) {
    ++next_;
    ctx.note("waypoint", "leg " + std::to_string(next_) + " of " + std::to_string(points_.size()));
    leg_ = std::make_unique<Leg>(points_[next_ - 1]);
    leg_->start(ctx);
  }

  std::vector<Eigen::Vector3d> points_;
  std::size_t next_ = 0;
  std::unique_ptr<Leg> leg_;
  bool failed_ = false;
};

}  // namespace

MANOBRA_PLANNING_ACTION(waypoints) {
  mission::ActionEntry e;
  e.name = "waypoints";
  e.description = "fly through POINTS (x,y,z or named points, ';'-separated) in order";
  e.params = fly_params();
  e.params.push_back(
      param::text("POINTS", std::nullopt, "x,y,z; x,y,z; … or named points").required());
  e.factory = [] { return std::make_unique<WaypointsAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
