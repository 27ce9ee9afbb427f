// Binding::picture: the run's planned and flown paths, events and points as plain picture data.
#include <algorithm>

#include "manobra/mission/trace.h"
#include "manobra/planning/binding.h"

namespace manobra::planning {
namespace {

/// Consecutive flown samples of one maneuver per path, joined end to start, thinned to 5 cm.
std::vector<PicturePath> flown_paths(const std::vector<FlownSample>& flown) {
  std::vector<PicturePath> out;
  for (std::size_t i = 0; i < flown.size(); ++i) {
    const FlownSample& f = flown[i];
    const Eigen::Vector3d& p = f.pose.position;
    if (out.empty() || (!f.maneuver.empty() && f.maneuver != out.back().maneuver)) {
      if (!out.empty() && out.back().maneuver.empty()) {
        out.back().maneuver = f.maneuver;  // the start sample joins the first maneuver
      } else {
        PicturePath next{f.maneuver, {}};
        if (!out.empty()) next.points.push_back(out.back().points.back());
        out.push_back(std::move(next));
      }
    }
    auto& pts = out.back().points;
    if (pts.empty() || (pts.back() - p).norm() >= 0.05 || i + 1 == flown.size()) {
      if (pts.empty() || (pts.back() - p).norm() > 1e-9) pts.push_back(p);
    }
  }
  std::erase_if(out, [](const PicturePath& p) { return p.points.empty(); });
  return out;
}

/// "t=12 s: no path within the budget", cut to a label's length (the full reason is traced).
std::string failed_label(const Flight::FailedGoal& g) {
  constexpr std::size_t kMax = 48;
  std::string why = g.why.size() > kMax ? g.why.substr(0, kMax) + "…" : g.why;
  return "t=" + mission::format_seconds(g.t) + " s: " + why;
}

}  // namespace

PictureInput Binding::picture(std::string title) const {
  PictureInput in;
  in.title = std::move(title);
  in.map = initial_;
  in.start = flight_->start();
  const auto& flown = flight_->flown();
  in.flown = flown_paths(flown);
  for (const Flight::PlannedLeg& leg : flight_->planned()) {
    PicturePath p{leg.maneuver, {}};
    for (const YawPose& q : leg.path) p.points.push_back(q.position);
    in.planned.push_back(std::move(p));
  }
  for (const auto& [name, at] : flight_->points()) in.points.push_back({at, name});
  for (const Flight::FailedGoal& g : flight_->failed_goals())
    in.failed.push_back({g.goal, failed_label(g)});
  const mission::Micros last = flown.empty() ? 0 : flown.back().t;
  std::vector<WorldEvent> events = events_;
  std::stable_sort(events.begin(), events.end(),
                   [](const WorldEvent& a, const WorldEvent& b) { return a.t < b.t; });
  for (const WorldEvent& e : events) {
    if (e.t > last) break;  // never happened: the run ended before
    const auto sample =
        std::find_if(flown.begin(), flown.end(), [&e](const FlownSample& s) { return s.t >= e.t; });
    const Eigen::Vector3d at =
        sample == flown.end() ? flight_->pose().position : sample->pose.position;
    in.events.push_back(
        {at, "t=" + mission::format_seconds(e.t) + " s" + (e.remove ? " removed" : " added")});
    if (!e.remove) {
      in.obstacles.push_back({e.obstacle, e.t, std::nullopt});
      continue;
    }
    for (auto it = in.obstacles.rbegin(); it != in.obstacles.rend(); ++it) {
      if (!it->removed && it->obstacle.center == e.obstacle.center &&
          it->obstacle.size == e.obstacle.size && it->obstacle.kind == e.obstacle.kind) {
        it->removed = e.t;
        break;
      }
    }
  }
  return in;
}

}  // namespace manobra::planning
