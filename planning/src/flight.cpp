#include "manobra/planning/flight.h"

#include <algorithm>

#include "manobra/mission/behaviour.h"
#include "manobra/mission/trace.h"

namespace manobra::planning {

Flight::Flight(world::World& world, YawPose start, std::map<std::string, Eigen::Vector3d> points,
               std::vector<WorldEvent> events, EnergyModel energy)
    : world_(world),
      vehicle_(world.checker().vehicle()),
      start_(start),
      pose_(start),
      points_(std::move(points)),
      events_(std::move(events)),
      energy_(energy) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const WorldEvent& a, const WorldEvent& b) { return a.t < b.t; });
  flown_.push_back({0, start_, {}});
}

void Flight::sync(mission::Context& ctx) {
  for (const auto& refused : sync(ctx.now())) ctx.note("error", refused);
  for (const ObstacleChange& c : changes_) {
    const world::Obstacle& o = c.obstacle;
    const bool box = o.kind == world::Obstacle::Kind::Box;
    std::vector<mission::EventField> fields{{"shape", std::string(box ? "box" : "sphere")},
                                            {"x", o.center.x()},
                                            {"y", o.center.y()},
                                            {"z", o.center.z()}};
    if (box) {
      fields.push_back({"size_x", o.size.x()});
      fields.push_back({"size_y", o.size.y()});
      fields.push_back({"size_z", o.size.z()});
    } else {
      fields.push_back({"radius", o.radius});
    }
    fields.push_back({"due", static_cast<double>(c.due) / 1e6});
    ctx.emit("obstacle", c.added ? "added" : "removed", std::move(fields));
  }
  changes_.clear();
}

std::vector<std::string> Flight::sync(mission::Micros now) {
  std::vector<std::string> refused;
  while (next_event_ < events_.size() && events_[next_event_].t <= now) {
    if (stop_.stop_requested()) break;  // the run is ending: the rest would be lost work
    const WorldEvent& e = events_[next_event_];
    const std::string when = mission::format_seconds(e.t);
    if (!e.remove) {
      auto id = world_.add_obstacle(e.obstacle);
      if (id) {
        added_[next_event_] = *id;
        event_log_.push_back("t=" + when + " obstacle added");
        changes_.push_back({e.t, true, e.obstacle});
      } else {
        event_log_.push_back("t=" + when + " obstacle refused: " + id.error());
        refused.push_back("the scenario's obstacle due at " + when +
                          " s was refused: " + id.error());
      }
    } else {
      // Vanish: the latest earlier addition of the same box.
      bool found = false;
      for (std::size_t i = next_event_; i-- > 0 && !found;) {
        const auto it = added_.find(i);
        if (it == added_.end()) continue;
        const world::Obstacle& o = events_[i].obstacle;
        if (o.center == e.obstacle.center && o.size == e.obstacle.size) {
          (void)world_.remove_obstacle(it->second);
          added_.erase(it);
          found = true;
          changes_.push_back({e.t, false, o});
        }
      }
      event_log_.push_back("t=" + when + (found ? " obstacle removed" : " nothing to remove"));
    }
    ++next_event_;
  }
  return refused;
}

WorldSpace Flight::space() const {
  return WorldSpace(world_.checker());
}

MotionLimits Flight::limits() const {
  return MotionLimits{vehicle_.max_speed, std::max(vehicle_.climb_rate, 0.0), 0.0,
                      std::max(vehicle_.dive_rate, 0.0)};
}

void Flight::move_to(const YawPose& pose, mission::Micros now, std::string_view maneuver) {
  const double metres = (pose.position - pose_.position).norm();
  const double seconds = static_cast<double>(now - last_move_) / 1e6;
  battery_ = std::max(0.0, battery_ - metres * energy_.percent_per_metre -
                               std::max(0.0, seconds) * energy_.percent_per_second);
  last_move_ = now;
  pose_ = pose;
  if (flown_.empty() || flown_.back().t != now) {
    flown_.push_back({now, pose, std::string(maneuver)});
  } else {
    flown_.back() = {now, pose, std::string(maneuver)};
  }
}

std::optional<Eigen::Vector3d> Flight::point(std::string_view name) const {
  const auto it = points_.find(std::string(name));
  if (it == points_.end()) return std::nullopt;
  return it->second;
}

bool Flight::dark() const {
  const world::RayHit hit =
      world_.checker().cast_ray(pose_.position, Eigen::Vector3d::UnitZ(), 30.0);
  return hit.hit;
}

std::uint32_t Flight::next_plan_seed(std::uint64_t run_seed) {
  return plan_seed(run_seed, ++plans_);
}

std::uint32_t plan_seed(std::uint64_t run_seed, std::uint64_t plan) {
  // Independent streams per plan, same order same seeds.
  std::uint64_t z = run_seed + 0x9E3779B97F4A7C15ull * plan;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const auto s = static_cast<std::uint32_t>(z);
  return s == 0 ? 1u : s;
}

}  // namespace manobra::planning
