#include "manobra/planning/binding.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "manobra/mission/trace.h"
#include "manobra/mission/value.h"
#include "manobra/support/files.h"
#include "manobra/world/query.h"

namespace manobra::planning {
namespace {

tl::expected<std::vector<double>, std::string> numbers(const std::string& text) {
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, comma - pos);
    double v = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() ||
        !std::isfinite(v)) {
      return tl::unexpected("\"" + item + "\" is not a number");
    }
    out.push_back(v);
    pos = comma + 1;
  }
  return out;
}

std::optional<double> variable(const mission::MissionModel& m, std::string_view name) {
  const auto i = m.find_variable(name);
  if (!i) return std::nullopt;
  return mission::to_double(m.variables[*i].initial);
}

}  // namespace

tl::expected<YawPose, std::string> parse_pose(const std::string& text) {
  auto v = numbers(text);
  if (!v) return tl::unexpected("bad pose \"" + text + "\": " + v.error());
  if (v->size() != 3 && v->size() != 4) {
    return tl::unexpected("bad pose \"" + text + "\": give x,y,z or x,y,z,yaw");
  }
  YawPose p{{(*v)[0], (*v)[1], (*v)[2]}, 0.0};
  // Degrees reduced to [-180, 180] first (exactly): 1e308° is a heading, not an infinite angle.
  if (v->size() == 4) p.yaw = std::remainder((*v)[3], 360.0) * std::numbers::pi / 180.0;
  return p;
}

tl::expected<std::map<std::string, Eigen::Vector3d>, std::string> parse_points(
    std::string_view text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return tl::unexpected(name + ": " + e.what());
  }
  if (!j.is_object() || !j.contains("points") || !j["points"].is_object())
    return tl::unexpected(name + ": expected {\"points\": {\"name\": [x, y, z], ...}}");
  std::map<std::string, Eigen::Vector3d> points;
  for (const auto& [point, xyz] : j["points"].items()) {
    bool ok = xyz.is_array() && xyz.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i)
      ok = xyz[i].is_number() && std::isfinite(xyz[i].get<double>());
    if (!ok) {
      return tl::unexpected(name + ": point \"" + point +
                            "\" must be [x, y, z] with three finite numbers");
    }
    points[point] = {xyz[0].get<double>(), xyz[1].get<double>(), xyz[2].get<double>()};
  }
  return points;
}

tl::expected<std::map<std::string, Eigen::Vector3d>, std::string> read_points(
    const std::filesystem::path& map, const std::optional<std::filesystem::path>& points) {
  std::filesystem::path sidecar = map;
  sidecar.replace_extension(".points.json");
  if (points) {
    sidecar = *points;
  } else if (std::error_code ec; !std::filesystem::exists(sidecar, ec)) {
    return std::map<std::string, Eigen::Vector3d>{};
  }
  auto text = support::read_file(sidecar);
  if (!text) return tl::unexpected(support::format_file_error(text.error()));
  return parse_points(*text, sidecar.string());
}

tl::expected<WorldEvent, std::string> parse_event(const std::string& text) {
  std::istringstream in(text);
  std::string word;
  WorldEvent e;
  bool have_t = false, have_box = false;
  while (in >> word) {
    if (word.rfind("t=", 0) == 0) {
      auto t = numbers(word.substr(2));
      if (!t || t->size() != 1 || (*t)[0] < 0 || (*t)[0] > 1e9) {
        return tl::unexpected("bad event \"" + text + "\": t= needs seconds from 0 to 1e9");
      }
      e.t = static_cast<mission::Micros>(std::llround((*t)[0] * 1e6));
      have_t = true;
    } else if (word.rfind("box=", 0) == 0) {
      auto b = numbers(word.substr(4));
      if (!b || b->size() != 6 || (*b)[3] <= 0 || (*b)[4] <= 0 || (*b)[5] <= 0) {
        return tl::unexpected("bad event \"" + text +
                              "\": box= needs x,y,z,sx,sy,sz with positive sizes");
      }
      e.obstacle = world::Obstacle::box({(*b)[0], (*b)[1], (*b)[2]}, {(*b)[3], (*b)[4], (*b)[5]});
      have_box = true;
    } else if (word == "remove") {
      e.remove = true;
    } else {
      return tl::unexpected("bad event \"" + text + "\": unknown word \"" + word + "\"");
    }
  }
  if (!have_t || !have_box) {
    return tl::unexpected("bad event \"" + text + "\": give t=SECONDS and box=x,y,z,sx,sy,sz");
  }
  return e;
}

Binding::~Binding() = default;

tl::expected<std::unique_ptr<Binding>, std::string> Binding::create(
    const BindingOptions& options, const mission::MissionModel& mission) {
  auto loaded = world::kind_or_file(options.vehicle);
  if (!loaded) return tl::unexpected(support::format_error(loaded.error().front()));
  const world::Vehicle vehicle = *loaded;
  auto points = read_points(options.map, options.points);
  if (!points) return tl::unexpected(points.error());
  std::vector<WorldEvent> events;
  for (const auto& text : options.events) {
    auto e = parse_event(text);
    if (!e) return tl::unexpected(e.error());
    events.push_back(*e);
  }
  if (options.scenario) {
    auto more = load_scenario(*options.scenario);
    if (!more) {
      std::string all;
      for (const auto& e : more.error())
        all += (all.empty() ? "" : "\n") + support::format_error(e);
      return tl::unexpected(all);
    }
    events.insert(events.end(), more->begin(), more->end());
  }
  YawPose start;
  if (options.start) {
    auto p = parse_pose(*options.start);
    if (!p) return tl::unexpected("--start: " + p.error());
    start = *p;
  } else if (auto x = variable(mission, "start_x")) {
    start.position = {*x, variable(mission, "start_y").value_or(0.0),
                      variable(mission, "start_z").value_or(0.0)};
    start.yaw = variable(mission, "start_yaw").value_or(0.0) * std::numbers::pi / 180.0;
  } else if (auto home = points->find("home"); home != points->end()) {
    start.position = home->second;
  } else {
    const auto sidecar = options.points.value_or(
        std::filesystem::path(options.map).replace_extension(".points.json"));
    return tl::unexpected(
        "no start pose: give --start x,y,z[,yaw], declare start_x/start_y/start_z, or add a "
        "\"home\" point to " +
        sidecar.string());
  }
  world::WorldOptions world_options;
  world_options.stop = options.stop;
  auto opened = world::open_world(options.map, vehicle, options.cache, world_options);
  if (!opened) return tl::unexpected(opened.error());
  if (options.stop.stop_requested()) return tl::unexpected(std::string(world::kStopped));
  std::unique_ptr<Binding> b(new Binding());
  b->map_ = std::move(opened->map);
  b->world_ = std::make_unique<world::World>(std::move(opened->world));
  b->open_report_ = std::move(opened->report);
  if (options.check_start) {
    world::ProbeOptions probe_options;
    probe_options.yaw = start.yaw;
    const world::Probe at =
        world::probe(*b->map_, b->world_->checker(), start.position, probe_options);
    if (at.state != world::PlaceState::Fits) {
      return tl::unexpected("the start pose " + world::format_point(start.position) + " is " +
                            world::describe_state(at) + " for this vehicle; " +
                            world::describe_fix(at));
    }
  }
  b->initial_ = b->world_->checker();
  b->events_ = events;
  b->flight_ = std::make_unique<Flight>(*b->world_, start, std::move(*points), std::move(events));
  b->flight_->set_stop(options.stop);
  b->flight_->set_wall_bounded(options.realtime);
  return b;
}

void Binding::provide(mission::Services& services) {
  services.provide(*flight_);
}

tl::expected<void, std::string> Binding::write_flown(const std::filesystem::path& csv,
                                                     const std::filesystem::path& ply) const {
  const auto& flown = flight_->flown();
  std::string c = "t,x,y,z,yaw,maneuver\n";
  char buf[160];
  for (const auto& s : flown) {
    std::snprintf(buf, sizeof buf, "%s,%.4f,%.4f,%.4f,%.4f,", mission::format_seconds(s.t).c_str(),
                  s.pose.position.x(), s.pose.position.y(), s.pose.position.z(), s.pose.yaw);
    c += buf + s.maneuver + '\n';
  }
  std::string p = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(flown.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement edge " +
                  std::to_string(flown.empty() ? 0 : flown.size() - 1) +
                  "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (const auto& s : flown) {
    std::snprintf(buf, sizeof buf, "%.4f %.4f %.4f\n", s.pose.position.x(), s.pose.position.y(),
                  s.pose.position.z());
    p += buf;
  }
  for (std::size_t i = 1; i < flown.size(); ++i)
    p += std::to_string(i - 1) + ' ' + std::to_string(i) + '\n';
  for (const auto& [path, bytes] : {std::pair{&csv, &c}, std::pair{&ply, &p}}) {
    if (auto w = support::write_file_atomic(*path, *bytes); !w)
      return tl::unexpected(support::format_file_error(w.error()));
  }
  return {};
}

}  // namespace manobra::planning
