// What a request names, resolved under the roots; the check child.
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "api.h"
#include "manobra/support/files.h"
#include "manobra/support/process.h"
#include "paths.h"

namespace manobra::service::detail {

namespace fs = std::filesystem;

namespace {

/// A path a request names, as the file under `root` it is.
tl::expected<fs::path, ApiError> file_under(const fs::path& root, const std::string& given,
                                            const char* what) {
  const auto p = confined_file(root, given);
  if (p) return *p;
  if (p.error() == PathRefusal::Escapes)
    return tl::unexpected(ApiError{403, "path outside the root",
                                   fmt::format("{} \"{}\" leaves its root", what, given)});
  return tl::unexpected(ApiError{
      404, "no such file", fmt::format("{} \"{}\" is not a file under its root", what, given)});
}

bool is_kind_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || c == '_')) return false;
  return true;
}

bool is_start_text(const std::string& s) {
  if (s.empty() || s.size() > 128) return false;
  for (const char c : s)
    if (!((c >= '0' && c <= '9') || c == ',' || c == '.' || c == '-' || c == '+' || c == 'e' ||
          c == 'E' || c == ' '))
      return false;
  return true;
}

std::string scratch_name() {
  std::random_device rd;
  return fmt::format("{:016x}", (std::uint64_t{rd()} << 32) ^ rd());
}

}  // namespace

tl::expected<Resolved, ApiError> resolve(const ApiContext& api, const nlohmann::json& body) {
  Resolved r;
  const auto mission = text_field(body, "mission");
  const auto text = body.contains("mission_text") ? text_field(body, "mission_text")
                                                  : tl::expected<std::string, ApiError>();
  if (!mission) return tl::unexpected(mission.error());
  if (!text) return tl::unexpected(text.error());
  const bool has_text = body.contains("mission_text") && !body["mission_text"].is_null();
  if (mission->empty() == !has_text)
    return tl::unexpected(
        ApiError{400, "bad request", "give exactly one of \"mission\" and \"mission_text\""});
  if (has_text) {
    r.plan.mission_text = *text;
    r.mission = "(text)";
  } else {
    const auto file = file_under(api.root, *mission, "the mission");
    if (!file) return tl::unexpected(file.error());
    // Relative to the root, its cwd: the diagnostics and the trace name it as the request did.
    r.plan.mission = "./" + fs::relative(*file, api.root).generic_string();
    r.plan.cwd = api.root;
    r.plan.args = {"--root", api.root.string()};
    r.mission = *mission;
  }
  const auto map = text_field(body, "map");
  const auto vehicle = text_field(body, "vehicle");
  const auto points = text_field(body, "points");
  const auto start = text_field(body, "start");
  for (const auto* f : {&map, &vehicle, &points, &start})
    if (!*f) return tl::unexpected(f->error());
  if (map->empty() && (!vehicle->empty() || !points->empty() || !start->empty()))
    return tl::unexpected(
        ApiError{400, "bad request", "\"vehicle\", \"points\" and \"start\" need a \"map\""});
  if (!map->empty()) {
    const auto file = file_under(api.maps, *map, "the map");
    if (!file) return tl::unexpected(file.error());
    r.plan.args.insert(r.plan.args.end(), {"--map", file->string()});
    r.map = *map;
  }
  if (!vehicle->empty()) {
    if (is_kind_name(*vehicle) && !fs::exists(api.maps / *vehicle)) {
      r.plan.args.push_back("--vehicle=" + *vehicle);
    } else {
      const auto file = file_under(api.maps, *vehicle, "the vehicle");
      if (!file) return tl::unexpected(file.error());
      r.plan.args.push_back("--vehicle=" + file->string());
    }
  }
  if (!points->empty()) {
    const auto file = file_under(api.maps, *points, "the points file");
    if (!file) return tl::unexpected(file.error());
    r.plan.args.push_back("--points=" + file->string());
  }
  // A run's scenario (obstacles appearing and vanishing) is a file under the root, as its
  // mission is; `check` takes none, so it stays out of the check's arguments.
  if (body.contains("scenario")) {
    const auto scenario = text_field(body, "scenario");
    if (!scenario) return tl::unexpected(scenario.error());
    if (!scenario->empty()) {
      if (map->empty())
        return tl::unexpected(ApiError{400, "bad request", "\"scenario\" needs a \"map\""});
      const auto file = file_under(api.root, *scenario, "the scenario");
      if (!file) return tl::unexpected(file.error());
      r.plan.args.push_back("--scenario=" + file->string());
    }
  }
  if (!start->empty()) {
    if (!is_start_text(*start))
      return tl::unexpected(ApiError{400, "bad field", "\"start\" must be \"x,y,z[,yaw]\""});
    r.plan.args.push_back("--start=" + *start);
  }
  for (const auto& p : api.plugins) r.plan.args.insert(r.plan.args.end(), {"--plugin", p});
  return r;
}

tl::expected<ChildOutput, ApiError> run_child(const ApiContext& api,
                                              const std::vector<std::string>& args,
                                              const fs::path& cwd, const fs::path& output,
                                              const std::string& what) {
  const pid_t pid = support::spawn({args, output, api.memory_mib, cwd, false, false});
  if (pid < 0) return tl::unexpected(ApiError{500, what, "cannot start the " + what});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > until || api.stop->load()) {
      ::kill(-pid, SIGKILL);
      support::reap(pid);
      return tl::unexpected(ApiError{503, what, "the " + what + " did not finish in time"});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto text = support::read_file(output);
  return ChildOutput{status, text ? *text : std::string()};
}

tl::expected<nlohmann::json, ApiError> run_check(const ApiContext& api, const Resolved& r,
                                                 bool with_world) {
  const fs::path scratch = api.store_dir / "scratch" / scratch_name();
  std::error_code ec;
  fs::create_directories(scratch, ec);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } cleanup{scratch};
  ChildPlan plan = r.plan;
  if (plan.mission_text) {
    if (!support::write_file_atomic(scratch / "mission.mis", *plan.mission_text))
      return tl::unexpected(ApiError{500, "store", "cannot write the mission's text"});
    plan.cwd = scratch;
    plan.mission = "mission.mis";
    plan.args.insert(plan.args.begin(), {"--root", scratch.string()});
  }
  std::vector<std::string> args{api.executable, "check", plan.mission,
                                "--json",       "--log", (scratch / "check.log").string()};
  for (std::size_t i = 0; i < plan.args.size(); ++i) {
    const std::string& a = plan.args[i];
    if (a.rfind("--scenario=", 0) == 0) continue;  // a run's, not the check's
    const bool world = a == "--map" || a.rfind("--vehicle=", 0) == 0 ||
                       a.rfind("--points=", 0) == 0 || a.rfind("--start=", 0) == 0;
    if (world && !with_world) {
      if (a == "--map") ++i;  // and its value
      continue;
    }
    args.push_back(a);
  }
  const auto done = run_child(api, args, plan.cwd, scratch / "output.txt", "check");
  if (!done) return tl::unexpected(done.error());
  const int status = done->status;
  const std::string& out = done->output;
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // The JSON report starts a line with '['; lines before it are the child's own messages.
  std::size_t at = out.rfind('[', 0) == 0 ? 0 : out.find("\n[");
  if (at != 0 && at != std::string::npos) ++at;
  if ((code == 0 || code == 1) && at != std::string::npos) {
    auto report = nlohmann::json::parse(out.substr(at), nullptr, false);
    if (report.is_array() && report.size() == 1) {
      report[0].erase("log");
      return report[0];
    }
  }
  std::string why = out;
  while (!why.empty() && why.back() == '\n') why.pop_back();
  if (WIFSIGNALED(status)) why = "the check crashed: " + support::signal_name(WTERMSIG(status));
  return tl::unexpected(ApiError{code == 2 ? 400 : 500, "check failed", why});
}

tl::expected<fs::path, ApiError> run_graph(const ApiContext& api, const RunRow& run,
                                           const std::string& format) {
  const fs::path dir = api.runs->trace_path(run.id).parent_path();
  const fs::path out = dir / ("graph." + format);
  if (std::error_code ec; fs::is_regular_file(out, ec)) return out;
  std::vector<std::string> args{api.executable, "graph"};
  fs::path cwd = dir;
  if (run.mission == "(text)") {
    args.insert(args.end(), {"mission.mis", "--root", dir.string()});
  } else {
    const auto file = file_under(api.root, run.mission, "the mission");
    if (!file) return tl::unexpected(file.error());
    cwd = api.root;
    args.insert(args.end(), {"./" + fs::relative(*file, api.root).generic_string(), "--root",
                             api.root.string()});
  }
  args.insert(args.end(), {"--format", format, "-o", out.string()});
  for (const auto& p : api.plugins) args.insert(args.end(), {"--plugin", p});
  const auto done = run_child(api, args, cwd, dir / "graph.out", "graph");
  if (!done) return tl::unexpected(done.error());
  if (!WIFEXITED(done->status) || WEXITSTATUS(done->status) != 0)
    return tl::unexpected(ApiError{500, "graph failed", done->output});
  return out;
}

}  // namespace manobra::service::detail
