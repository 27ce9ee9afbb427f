// manobra run MISSION: load, refuse on load errors (after writing the .log), run, summarise.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stop_token>

#include "commands.h"
#include "interrupt.h"
#include "manobra/mission/engine.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/trace_file.h"
#include "manobra/planning/binding.h"
#include "manobra/planning/feasibility.h"
#include "manobra/support/files.h"
#include "mission_log.h"
#include "output.h"
#include "plugins.h"
#include "progress.h"
#include "world_options.h"

namespace manobra::cli {

namespace {

namespace fs = std::filesystem;
using namespace manobra::mission;

/// The world's options (--map, --vehicle, --start, --points) are WorldArgs', shared with check.
struct RunArgs : WorldArgs {
  std::string mission;
  bool realtime = false;
  double speed = 1;                   ///< the real-time factor
  const CLI::Option* speed_option{};  ///< tells whether --speed was given
  double until = 3600;
  double step = 0.01;
  std::uint64_t seed = 0;
  double call_limit = -1;  ///< seconds; < 0: not given (the engine's default)
  std::string trace;
  std::string log;
  std::string root;
  std::vector<std::string> plugins;
  bool quiet = false;
  bool verbose = false;
  std::string scenario;
  std::vector<std::string> pictures;  ///< .png or .svg each; default beside the trace (PNG)
};

/// 0 completed, 1 load errors or failed, 2 usage, 3 aborted, 4 timeout, 5 completed with
/// failures: only a mission that reached END with no failed action exits 0.
int exit_code(RunOutcome r) {
  switch (r) {
    case RunOutcome::Completed:
      return 0;
    case RunOutcome::Failed:
      return 1;
    case RunOutcome::Aborted:
      return 3;
    case RunOutcome::Timeout:
      return 4;
    case RunOutcome::CompletedWithFailures:
      return 5;
  }
  return 1;
}

/// Writes the mission's .log (its load diagnostics and the graph's warnings, empty when clean);
/// false when it cannot and the mission has errors (without errors a .log that cannot be written
/// is only a warning).
bool write_load_log(const fs::path& log_path, const LoadResult& loaded) {
  return write_mission_log(log_path, mission_log(loaded).lines,
                           loaded.status != LoadStatus::Ok || !loaded.mission);
}

fs::path log_path_of(const RunArgs& a) {
  return a.log.empty() ? fs::path(a.mission).replace_extension(".log") : fs::path(a.log);
}

/// Where the flown path (CSV, PLY) goes: beside the trace, else beside the mission.
std::pair<fs::path, fs::path> flown_paths(const RunArgs& a) {
  const fs::path base = a.trace.empty() ? fs::path(a.mission) : fs::path(a.trace);
  return {fs::path(base).replace_extension(".flown.csv"),
          fs::path(base).replace_extension(".flown.ply")};
}

/// The run's pictures: each --picture, else beside the trace; none when neither (or without
/// --map).
std::vector<fs::path> picture_paths(const RunArgs& a) {
  if (a.world.map.empty()) return {};
  if (!a.pictures.empty()) return {a.pictures.begin(), a.pictures.end()};
  if (!a.trace.empty()) return {fs::path(a.trace).replace_extension(".png")};
  return {};
}

/// No output of the run is one of its inputs, nor shares its file with another output.
bool outputs_apart(const RunArgs& a) {
  std::vector<NamedPath> inputs = {{"the mission", a.mission}};
  if (!a.world.map.empty()) inputs.push_back({"the map", a.world.map});
  if (std::error_code ec; fs::is_regular_file(a.world.vehicle, ec))
    inputs.push_back({"the vehicle file", a.world.vehicle});
  if (!a.scenario.empty()) inputs.push_back({"the scenario", a.scenario});
  if (!a.points.empty()) inputs.push_back({"the points file", a.points});
  for (const auto& p : a.plugins) inputs.push_back({"the plugin", p});
  std::vector<NamedPath> outputs = {{"the .log", log_path_of(a)}};
  if (!a.trace.empty()) outputs.push_back({"the trace", a.trace});
  if (!a.world.map.empty()) {
    const auto [csv, ply] = flown_paths(a);
    outputs.push_back({"the flown path (CSV)", csv});
    outputs.push_back({"the flown path (PLY)", ply});
  }
  for (const fs::path& picture : picture_paths(a)) outputs.push_back({"the picture", picture});
  return cli::outputs_apart(inputs, outputs);
}

/// The options that need --map, and the picture's kind: 0 when they fit, else the exit code.
int check_world_options(const RunArgs& a) {
  if (!a.points.empty() && a.world.map.empty()) {
    std::cerr << "manobra: --points needs --map (they are places on the map)\n";
    return 2;
  }
  if (!a.scenario.empty() && a.world.map.empty()) {
    std::cerr << "manobra: --scenario needs --map (its obstacles are added to the map)\n";
    return 2;
  }
  for (const auto& picture : a.pictures) {
    const std::string ext = fs::path(picture).extension().string();
    if (a.world.map.empty()) {
      std::cerr << "manobra: --picture needs --map (it draws the mission over the map)\n";
      return 2;
    }
    if (ext != ".png" && ext != ".svg") {
      std::cerr << "manobra: --picture " << picture << ": give a .png or .svg file\n";
      return 2;
    }
  }
  return 0;
}

/// The engine's options from the command line; nullopt (after a message) when --step is too fine.
std::optional<RunOptions> run_options(const RunArgs& a) {
  const auto step = static_cast<Micros>(std::llround(a.step * 1e6));
  if (step < 1) {
    std::cerr << "manobra: --step must be at least 0.000001 s\n";
    return std::nullopt;
  }
  RunOptions options;
  options.step = step;
  if (a.until > 0) options.until = static_cast<Micros>(std::llround(a.until * 1e6));
  options.seed = a.seed;
  if (a.call_limit >= 0) options.call_limit = static_cast<Micros>(std::llround(a.call_limit * 1e6));
  return options;
}

/// Binds the mission to its world when --map is given (nullptr without one); the error says why.
tl::expected<std::unique_ptr<planning::Binding>, std::string> bind_world(
    const RunArgs& a, const MissionModel& mission, std::stop_token stop) {
  if (a.world.map.empty()) return std::unique_ptr<planning::Binding>();
  planning::BindingOptions world = a.binding();
  world.stop = std::move(stop);
  world.realtime = a.realtime;
  if (!a.scenario.empty()) world.scenario = fs::path(a.scenario);
  return planning::Binding::create(world, mission);
}

using SteadyTime = std::chrono::steady_clock::time_point;

double seconds_since(SteadyTime from) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
}

/// Where the process's wall time went before the mission's first step.
struct LoadTimes {
  SteadyTime process_start = std::chrono::steady_clock::now();
  double mission = 0;  ///< reading and building the mission, seconds
  double world = 0;    ///< loading the map and preparing it (0 without --map), seconds
};

void print_summary(const RunArgs& a, const RunResult& result, const LoadTimes& load) {
  std::cout << fmt::format(
      "result: {}\nmission time: {} s\nload time: {:.3f} s (mission {:.3f} s, world {:.3f} s)\n"
      "wall time: {:.3f} s of mission run, {:.3f} s since start\n",
      outcome_name(result.outcome), format_seconds(result.mission_time), load.mission + load.world,
      load.mission, load.world, static_cast<double>(result.wall_time) / 1e6,
      seconds_since(load.process_start));
  std::cout << fmt::format("maneuvers visited ({}):", result.visited.size());
  for (const auto& m : result.visited) std::cout << ' ' << m;
  if (result.failed_actions > 0)
    std::cout << fmt::format("\nfailed actions ({}): {}", result.failed_actions,
                             failures_text(result));
  std::cout << fmt::format("\nerrors: {}\n", result.errors);
  if (!a.trace.empty()) std::cout << "trace: " << a.trace << '\n';
}

/// The flown path beside the trace (or the mission) and the picture; false when one failed.
bool write_world_outputs(const RunArgs& a, const planning::Binding& binding,
                         const RunResult& result) {
  const auto [csv, ply] = flown_paths(a);
  if (auto w = binding.write_flown(csv, ply); !w) {
    std::cerr << "manobra: " << w.error() << '\n';
    return false;
  }
  std::cout << "flown path: " << csv.string() << ", " << ply.string() << '\n';
  const std::vector<fs::path> pictures = picture_paths(a);
  if (pictures.empty()) return true;
  const std::string title =
      fmt::format("{} over {}  ({}, {} s)", fs::path(a.mission).filename().string(),
                  fs::path(a.world.map).filename().string(), outcome_name(result.outcome),
                  format_seconds(result.mission_time));
  const auto drawn = binding.picture(title);
  for (const fs::path& picture : pictures) {
    if (auto w = planning::write_picture(drawn, picture); !w) {
      std::cerr << "manobra: " << w.error() << '\n';
      return false;
    }
    std::cout << "picture: " << picture.string() << '\n';
  }
  return true;
}

/// A call that never returns would keep the process alive, and destroying what it may still be
/// using could crash it: leave at once, every output written and flushed.
void leave_if_calls_stuck(const MissionRun& run, int code) {
  const auto stuck = run.calls_still_running();
  if (stuck == 0) return;
  std::cout.flush();
  std::cerr << fmt::format(
      "manobra: {} call(s) into actions or transitions never returned (see the trace's "
      "call_overrun events); exiting without waiting for them\n",
      stuck);
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

/// The live timeline on standard output; once that cannot be written (its reader went away, as
/// `manobra run … | head` does), the run ends as aborted, its trace closed by mission_end.
class WatchedTimeline final : public EventSink {
 public:
  WatchedTimeline(std::ostream& out, bool verbose, MissionRun& run)
      : out_(out), timeline_(out, verbose), run_(run) {}
  void on_event(const Event& e) override {
    if (closed_) return;
    timeline_.on_event(e);
    if (out_) return;
    closed_ = true;
    run_.request_end(RunOutcome::Aborted, "standard output closed");
  }

 private:
  std::ostream& out_;
  TimelineSink timeline_;
  MissionRun& run_;
  bool closed_ = false;
};

/// Runs the loaded mission over its world (nullptr: none), writes its outputs; the exit code.
int fly(const RunArgs& a, const MissionModel& mission, planning::Binding* binding,
        RunOptions options, const LoadTimes& load) {
  Services services;
  if (binding) {
    binding->provide(services);
    options.services = &services;
  }
  std::unique_ptr<TraceFile> trace;
  if (!a.trace.empty()) {
    // Appended as the run goes, not renamed into place; still never through a link or a FIFO.
    if (const auto ok = support::check_output_path(a.trace); !ok) {
      std::cerr << "manobra: " << support::format_file_error(ok.error()) << '\n';
      return 1;
    }
    trace = std::make_unique<TraceFile>(a.trace);
    if (!trace->is_open()) {
      std::cerr << "manobra: " << trace->error() << '\n';
      return 1;
    }
  }
  MissionRun run(mission, options);
  if (trace) {
    trace->on_failure([&run](const std::string& why) { run.request_end(RunOutcome::Failed, why); });
    run.add_sink(*trace);
  }
  WatchedTimeline timeline(std::cout, a.verbose, run);
  if (!a.quiet) run.add_sink(timeline);
  RunResult result = run.run();
  if (trace && trace->failed()) {  // even when the failed write was the last event's
    std::cerr << "manobra: " << trace->error() << '\n';
    result.outcome = RunOutcome::Failed;
  }
  print_summary(a, result, load);
  if (binding && !write_world_outputs(a, *binding, result)) return 1;
  leave_if_calls_stuck(run, exit_code(result.outcome));
  return exit_code(result.outcome);
}

/// The feasibility check (without planning) before the first step: its findings join the .log;
/// false (after the errors on stderr) when the mission cannot start.
bool feasible(const RunArgs& a, const LoadResult& loaded, const planning::Binding* world,
              const fs::path& log_path) {
  const planning::Feasibility f = planning::check_feasibility(*loaded.mission, world);
  if (f.ok() && f.warnings.empty()) return true;
  const std::string lines = mission_log(loaded).lines + feasibility_lines(f);
  if (!write_mission_log(log_path, lines, !f.ok()) && !f.ok()) return false;
  if (f.ok()) return true;
  for (const auto& d : f.errors) std::cerr << format_diagnostic(d) << '\n';
  std::cerr << fmt::format("manobra: {} has {} error(s) (see {}); not running\n", a.mission,
                           f.errors.size(), log_path.string());
  return false;
}

/// --speed needs --realtime and a speed the clock takes: 0 when so, else 2 (after a message).
int check_speed(const RunArgs& a) {
  if (a.speed_option == nullptr || a.speed_option->count() == 0) return 0;
  if (!a.realtime) {
    std::cerr << "manobra: --speed needs --realtime (a simulated run goes as fast as it can)\n";
    return 2;
  }
  if (!RealTimeClock::speed_in_bounds(a.speed)) {
    std::cerr << fmt::format("manobra: --speed {} is out of bounds: give {} to {}\n", a.speed,
                             RealTimeClock::kMinSpeed, RealTimeClock::kMaxSpeed);
    return 2;
  }
  return 0;
}

int run_mission(const RunArgs& a) {
  // From here on a stop request (SIGINT, SIGTERM, SIGHUP) is taken by a watcher thread: one
  // that comes while the mission or its world loads still ends the run with mission_end. A
  // closed standard output is an error on the write, not a signal that kills the run.
  std::signal(SIGPIPE, SIG_IGN);
  if (const int bad = check_speed(a); bad != 0) return bad;
  LoadTimes load;
  std::stop_source stop;
  // SIGUSR1 pauses a real-time run's clock and SIGUSR2 resumes it; a simulated run ignores both.
  RealTimeClock realtime(a.speed);
  StopOnSignal on_signal([&stop] { stop.request_stop(); },
                         [&](bool pause) {
                           if (!a.realtime) return;
                           if (pause)
                             realtime.pause();
                           else
                             realtime.resume();
                         });
  if (!outputs_apart(a)) return 2;
  Registry registry;
  if (!make_registry(a.plugins, registry, std::cerr)) return 1;
  const fs::path file = a.mission;
  std::optional<fs::path> root;
  if (!a.root.empty()) root = fs::path(a.root);
  SteadyTime mark = std::chrono::steady_clock::now();
  const auto loaded = load_mission_file(file, registry, root);
  load.mission = seconds_since(mark);
  const fs::path log_path = log_path_of(a);
  if (!write_load_log(log_path, loaded)) return 1;
  if (loaded.status != LoadStatus::Ok || !loaded.mission) {
    for (const auto& d : loaded.diagnostics) std::cerr << format_diagnostic(d) << '\n';
    std::cerr << fmt::format("manobra: {} has {} error(s) (see {}); not running\n", a.mission,
                             loaded.diagnostics.size(), log_path.string());
    return 1;
  }
  auto options = run_options(a);
  if (!options) return 2;
  options->stop = stop.get_token();
  if (a.realtime) options->clock = &realtime;
  if (const int bad = check_world_options(a); bad != 0) return bad;
  mark = std::chrono::steady_clock::now();
  auto binding = [&] {
    const LoadNotice notice(fmt::format("loading the world of {}", a.world.map.string()));
    return bind_world(a, *loaded.mission, stop.get_token());
  }();
  load.world = seconds_since(mark);
  if (!binding && !stop.stop_requested()) {
    std::cerr << "manobra: " << binding.error() << '\n';
    return 2;
  }
  // Stopped while the world was loading: the run starts and ends at once, as aborted.
  planning::Binding* world = binding ? binding->get() : nullptr;
  if (world != nullptr) print_cache_warnings(world->open_report(), std::cerr);
  if (!stop.stop_requested() && !feasible(a, loaded, world, log_path)) return 1;
  return fly(a, *loaded.mission, world, *options, load);
}

}  // namespace

Runner setup_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* sub = &app;
  sub->add_option("MISSION", args->mission, "mission file")->required()->check(CLI::ExistingFile);
  sub->add_flag("--realtime", args->realtime, "run in wall time instead of simulated time");
  // Checked in check_speed, for a message that says what to give.
  args->speed_option =
      sub->add_option("--speed", args->speed,
                      "with --realtime: mission seconds per wall second, 0.01 to 1000 (default 1)")
          ->type_name("FACTOR");
  // Bounded as the mission's own times are: beyond 1e9 s the microseconds would overflow.
  sub->add_option("--until", args->until, "time limit in seconds of mission time (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--step", args->step, "engine step in seconds")
      ->capture_default_str()
      ->check(CLI::Range(0.000001, 60.0));
  sub->add_option("--seed", args->seed, "seed handed to actions (deterministic runs)")
      ->capture_default_str();
  sub->add_option("--call-limit", args->call_limit,
                  "wall seconds a call into an action or transition may take before it is "
                  "abandoned and reported (0: none; default: 1 with --realtime, none otherwise, "
                  "or the mission's CALL_LIMIT variable)")
      ->type_name("SECONDS")
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--trace", args->trace, "write the trace (JSON Lines) to PATH")
      ->type_name("PATH");
  sub->add_option("--log", args->log, "load errors go here (default: beside the mission)")
      ->type_name("PATH");
  sub->add_option("--root", args->root, "mission root for LFILE (default: the file's directory)")
      ->type_name("DIR");
  sub->add_flag("--quiet,-q", args->quiet, "no live timeline");
  sub->add_flag("--verbose,-v", args->verbose, "every event on the live timeline");
  add_plugin_option(sub, args->plugins);
  add_world_options(*sub, *args);
  sub->add_option("--event", args->world.events,
                  "obstacle event \"t=12 box=x,y,z,sx,sy,sz\" (repeatable; with --map)");
  sub->add_option(
         "--scenario", args->scenario,
         "scenario file (YAML): obstacles appearing/vanishing at mission times (with --map)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  sub->add_option("--picture", args->pictures,
                  "write the run's picture (top-down and side views) to PATH.png or PATH.svg "
                  "(with --map; repeatable; default: beside the trace as .png)")
      ->type_name("PATH");
  return [args] { return run_mission(*args); };
}

}  // namespace manobra::cli
