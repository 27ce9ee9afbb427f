// Binding a mission run to a world: what `manobra run MISSION --map FILE [--vehicle KIND|FILE]
// [--start x,y,z,yaw] [--event "t=12 box=x,y,z,sx,sy,sz"]… [--scenario FILE]` sets up before the
// run starts.
//
// The start pose comes from --start, else from the mission's variables start_x, start_y,
// start_z, start_yaw (degrees) when declared, else from the map's named point "home". Named
// points are read from the map's sidecar FILE.points.json ({"points": {"name": [x, y, z]}}), or
// from the file --points names (a map kept outside the repository, with its points inside).
//
// Thread-safety: build and use on one thread; the Flight it owns is the run's (engine thread).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/mission/model.h"
#include "manobra/mission/services.h"
#include "manobra/planning/flight.h"
#include "manobra/planning/picture.h"
#include "manobra/support/located.h"
#include "manobra/world/prepared.h"

namespace manobra::planning {

struct BindingOptions {
  std::filesystem::path map;
  std::string vehicle = "multirotor";  ///< a kind (multirotor, auv, fixed_wing, ground) or a file
  std::optional<std::string> start;    ///< "x,y,z" or "x,y,z,yaw" (yaw in degrees)
  std::vector<std::string> events;     ///< "t=12 box=x,y,z,sx,sy,sz" or "t=20 remove box=…"
  std::optional<std::filesystem::path> scenario;  ///< a scenario file, added to `events`
  std::optional<std::filesystem::path> points;    ///< named points instead of the map's sidecar
  /// create() refuses a start pose the vehicle cannot occupy (saying why and where it could
  /// be); false leaves it to the feasibility check (feasibility.h), which reports it as a finding.
  bool check_start = true;
  /// A stop request (a signal): create() gives up between its stages and within the distance
  /// field's build, and the flight applies no more world events once it is requested.
  std::stop_token stop = {};
  /// A real-time run (`--realtime`): TIME_LIMIT bounds each plan's wall time as well as its work.
  bool realtime = false;
  /// Where the map's prepared world is read from or written to (world/prepared.h).
  world::CacheOptions cache = {};
};

/// A scenario file (YAML) lists obstacles appearing, and optionally vanishing, at mission times:
///   obstacles:
///     - box: [x, y, z, size_x, size_y, size_z]
///       appear: 12        # seconds of mission time
///       vanish: 40        # optional, after appear
///     - sphere: [x, y, z, radius]
///       appear: 5
/// Errors name the file, line and column ("file:line:column: message"), every one found.
tl::expected<std::vector<WorldEvent>, support::LocatedErrors> parse_scenario(
    std::string_view text, const std::string& name);
tl::expected<std::vector<WorldEvent>, support::LocatedErrors> load_scenario(
    const std::filesystem::path& file);

/// Named points of a map: the sidecar FILE.points.json, {"points": {"name": [x, y, z], …}} (finite
/// numbers; other keys beside "points" are allowed). The error names `name` and what is wrong.
tl::expected<std::map<std::string, Eigen::Vector3d>, std::string> parse_points(
    std::string_view text, const std::string& name);
/// The named points for `map`: from `points` when given (it must exist), otherwise from the map's
/// sidecar FILE.points.json when there is one (none: no points). Read as every text input is
/// (regular files only, 64 MiB at most); the error names the file.
tl::expected<std::map<std::string, Eigen::Vector3d>, std::string> read_points(
    const std::filesystem::path& map, const std::optional<std::filesystem::path>& points = {});

/// Parses one --event text; the error names what is wrong.
tl::expected<WorldEvent, std::string> parse_event(const std::string& text);
/// Parses "x,y,z" or "x,y,z,yaw" (degrees).
tl::expected<YawPose, std::string> parse_pose(const std::string& text);

class Binding {
 public:
  /// Loads the map, vehicle and sidecar; checks the start pose is free.
  static tl::expected<std::unique_ptr<Binding>, std::string> create(
      const BindingOptions& options, const mission::MissionModel& mission);
  ~Binding();

  /// Makes the Flight available to the run's actions and transitions.
  void provide(mission::Services& services);
  Flight& flight() { return *flight_; }
  const Flight& flight() const { return *flight_; }
  const world::World& world() const { return *world_; }
  /// The map as loaded (before any event).
  const world::Map& map() const { return *map_; }
  /// How the world was opened: from a prepared file, built, written; the cache's warnings.
  const world::OpenReport& open_report() const { return open_report_; }

  /// What the run's picture shows: the map before any event, the planned and flown paths by
  /// maneuver, the events that happened by the last flown sample, the named points.
  PictureInput picture(std::string title) const;

  /// Writes the flown path as CSV (t,x,y,z,yaw,maneuver) and PLY (vertices and edges).
  tl::expected<void, std::string> write_flown(const std::filesystem::path& csv,
                                              const std::filesystem::path& ply) const;

 private:
  Binding() = default;
  std::shared_ptr<const world::Map> map_;
  std::unique_ptr<world::World> world_;
  world::OpenReport open_report_;
  std::optional<world::CollisionChecker> initial_;  ///< the world before any event
  std::vector<WorldEvent> events_;
  std::unique_ptr<Flight> flight_;
};

}  // namespace manobra::planning
