// The checks every request passes, and the routes.
#include "api.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <chrono>

#include "manobra/mission/clock.h"
#include "manobra/support/files.h"
#include "manobra/support/json.h"
#include "paths.h"

namespace manobra::service::detail {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::string_view kStates[] = {"queued",        "running",    "paused",  "completed",
                                        "failed",        "aborted",    "timeout", "crashed",
                                        "out_of_memory", "interrupted"};

constexpr const char* kNotePage = R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>manobra serve</title></head>
<body><h1>manobra serve</h1>
<p>The service is running. Its API is under <code>/api/v1/</code> (docs/service.md):
<code>GET /api/v1/runs</code>, <code>POST /api/v1/runs</code>,
<code>GET /api/v1/runs/{id}/events</code> (Server-Sent Events), with
<code>Authorization: Bearer TOKEN</code>.</p></body></html>
)";

/// Equal without a timing that tells how many leading bytes matched.
bool same_secret(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

std::optional<std::int64_t> to_int(std::string_view s) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}

/// The decoded query parameters (a malformed escape: nullopt).
std::optional<std::map<std::string, std::string>> query_of(const Request& r) {
  std::map<std::string, std::string> q;
  const auto at = r.target.find('?');
  if (at == std::string::npos) return q;
  std::string_view rest = std::string_view(r.target).substr(at + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const auto part = rest.substr(0, amp);
    const auto eq = part.find('=');
    const auto key = url_decode(part.substr(0, eq), true);
    const auto value = url_decode(eq == std::string_view::npos ? "" : part.substr(eq + 1), true);
    if (!key || !value) return std::nullopt;
    q[*key] = *value;
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
  }
  return q;
}

/// The path's segments, decoded; nullopt for a malformed escape or a NUL.
std::optional<std::vector<std::string>> segments_of(const std::string& path) {
  std::vector<std::string> out;
  std::string_view rest = path;
  if (rest.empty() || rest.front() != '/') return std::nullopt;
  rest.remove_prefix(1);
  for (;;) {
    const auto slash = rest.find('/');
    const auto seg = url_decode(rest.substr(0, slash));
    if (!seg) return std::nullopt;
    out.push_back(*seg);
    if (slash == std::string_view::npos) break;
    rest.remove_prefix(slash + 1);
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();  // a trailing '/'
  return out;
}

json run_json(const RunRow& r) {
  json j = {{"id", r.id},
            {"state", r.state},
            {"mission", r.mission},
            {"map", r.map},
            {"result", r.result},
            {"detail", r.detail},
            {"created", r.created},
            {"started", r.started},
            {"finished", r.finished},
            {"exit_code", r.exit_code}};
  if (r.speed) j["speed"] = *r.speed;
  const auto request = json::parse(r.request, nullptr, false);
  if (!request.is_discarded()) j["request"] = request;
  return j;
}

ApiError not_found(std::string what) {
  return {404, "not found", std::move(what)};
}

std::optional<std::int64_t> run_id(const ApiContext& api, const std::string& text) {
  const auto id = to_int(text);
  if (!id || !api.store->get(*id)) return std::nullopt;
  return id;
}

Reply post_check(ApiContext& api, const Request& req) {
  const auto body =
      parse_object(req.body, {"mission", "mission_text", "map", "vehicle", "points", "start"});
  if (!body) return error_reply(body.error());
  const auto resolved = resolve(api, *body);
  if (!resolved) return error_reply(resolved.error());
  const auto report = run_check(api, *resolved, true);
  if (!report) return error_reply(report.error());
  return json_reply(200, *report);
}

/// The request's "speed" (a real-time run's, 1 unless given; none for a simulated run): 400 when
/// given with another clock or out of the clock's bounds.
tl::expected<std::optional<double>, ApiError> speed_of(const json& body, const std::string& clock) {
  const bool given = body.contains("speed") && !body["speed"].is_null();
  if (given && clock != "realtime")
    return tl::unexpected(ApiError{400, "bad field", "\"speed\" needs \"clock\": \"realtime\""});
  if (clock != "realtime") return std::nullopt;
  const auto speed = number_field(body, "speed", 1.0);
  if (!speed) return tl::unexpected(speed.error());
  if (!mission::RealTimeClock::speed_in_bounds(*speed))
    return tl::unexpected(ApiError{
        400, "bad field",
        fmt::format("\"speed\" must be {} to {} (mission seconds per wall second)",
                    mission::RealTimeClock::kMinSpeed, mission::RealTimeClock::kMaxSpeed)});
  return *speed;
}

Reply post_run(ApiContext& api, const Request& req) {
  const auto body =
      parse_object(req.body, {"mission", "mission_text", "map", "vehicle", "points", "start",
                              "seed", "clock", "until", "speed", "scenario"});
  if (!body) return error_reply(body.error());
  auto resolved = resolve(api, *body);
  if (!resolved) return error_reply(resolved.error());
  const auto clock = text_field(*body, "clock", "simulated");
  const auto until = number_field(*body, "until", 3600);
  if (!clock) return error_reply(clock.error());
  if (!until) return error_reply(until.error());
  if (*clock != "simulated" && *clock != "realtime")
    return error_reply({400, "bad field", "\"clock\" must be \"simulated\" or \"realtime\""});
  if (!(*until >= 0 && *until <= 1e9))
    return error_reply({400, "bad field", "\"until\" must be 0 to 1e9 seconds"});
  const auto speed = speed_of(*body, *clock);
  if (!speed) return error_reply(speed.error());
  std::uint64_t seed = 0;
  if (const auto it = body->find("seed"); it != body->end() && !it->is_null()) {
    if (!it->is_number_unsigned())
      return error_reply({400, "bad field", "\"seed\" must be a non-negative integer"});
    seed = it->get<std::uint64_t>();
  }
  const auto report = run_check(api, *resolved, false);
  if (!report) return error_reply(report.error());
  if (report->value("status", "") != "ok") {
    json j = {{"error", "mission has load errors"},
              {"detail", "the mission cannot be loaded; see diagnostics"},
              {"diagnostics", (*report)["diagnostics"]}};
    return json_reply(422, j);
  }
  auto& args = resolved->plan.args;
  args.insert(args.end(), {"--seed", std::to_string(seed), "--until", fmt::format("{}", *until)});
  if (*clock == "realtime") args.push_back("--realtime");
  if (*speed) args.insert(args.end(), {"--speed", fmt::format("{}", **speed)});
  resolved->plan.speed = *speed;
  resolved->plan.no_pause = pause_refusal(*clock, args);
  const auto id = api.runs->submit(support::dump_json(*body, -1), resolved->mission, resolved->map,
                                   std::move(resolved->plan));
  if (!id) return error_reply(id.error());
  const auto row = api.store->get(*id);
  Reply r = json_reply(201, {{"id", *id}, {"state", row ? row->state : "queued"}});
  r.headers.push_back({"Location", fmt::format("/api/v1/runs/{}", *id)});
  return r;
}

Reply list_runs(ApiContext& api, const std::map<std::string, std::string>& q) {
  const auto get = [&](const char* k) {
    const auto it = q.find(k);
    return it == q.end() ? std::string() : it->second;
  };
  const std::string state = get("state");
  if (!state.empty() &&
      std::find(std::begin(kStates), std::end(kStates), state) == std::end(kStates))
    return error_reply({400, "bad query", "unknown state \"" + state + "\""});
  const auto offset =
      get("offset").empty() ? std::optional<std::int64_t>(0) : to_int(get("offset"));
  const auto limit = get("limit").empty() ? std::optional<std::int64_t>(50) : to_int(get("limit"));
  if (!offset || !limit || *limit < 1 || *limit > 1000)
    return error_reply({400, "bad query", "offset ≥ 0 and limit 1 to 1000 are integers"});
  json runs = json::array();
  for (const auto& r : api.store->list(state, *offset, *limit)) runs.push_back(run_json(r));
  return json_reply(
      200,
      {{"runs", runs}, {"total", api.store->count(state)}, {"offset", *offset}, {"limit", *limit}});
}

Reply file_reply(const fs::path& file, std::string content_type) {
  const auto text = support::read_file(file);
  if (!text) return error_reply(not_found("the run has no such file (yet)"));
  Reply r;
  r.content_type = std::move(content_type);
  r.body = *text;
  return r;
}

Reply maps_list(const ApiContext& api) {
  json maps = json::array();
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(api.maps, ec)) {
    const auto ext = e.path().extension();
    if ((ext == ".bt" || ext == ".ot") && e.is_regular_file(ec)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    json m = {{"name", f.filename().string()}, {"bytes", fs::file_size(f, ec)}};
    const fs::path points = fs::path(f).replace_extension(".points.json");
    if (fs::is_regular_file(points, ec)) m["points"] = points.filename().string();
    maps.push_back(m);
  }
  return json_reply(200, {{"maps", maps}});
}

Reply map_info(const ApiContext& api, const std::string& name) {
  const auto file = confined_file(api.maps, name);
  if (!file && file.error() == PathRefusal::Escapes)
    return error_reply({403, "path outside the root", "the map \"" + name + "\" leaves its root"});
  if (!file) return error_reply(not_found("no map \"" + name + "\""));
  std::error_code ec;
  json m = {{"name", name}, {"bytes", fs::file_size(*file, ec)}};
  const fs::path points = fs::path(*file).replace_extension(".points.json");
  if (const auto text = support::read_file(points)) {
    const auto j = json::parse(*text, nullptr, false);
    if (j.is_object() && j.contains("points") && j["points"].is_object()) m["points"] = j["points"];
  }
  return json_reply(200, m);
}

Reply metrics(ApiContext& api) {
  std::string text = "# HELP manobra_runs Runs in the store by state.\n# TYPE manobra_runs gauge\n";
  const auto counts = api.store->counts_by_state();
  for (const auto state : kStates) {
    const auto it = counts.find(std::string(state));
    text += fmt::format("manobra_runs{{state=\"{}\"}} {}\n", state,
                        it == counts.end() ? 0 : it->second);
  }
  text += fmt::format(
      "# HELP manobra_runs_active Runs queued or running now.\n# TYPE manobra_runs_active "
      "gauge\nmanobra_runs_active {}\n",
      api.runs->active_count());
  text += fmt::format(
      "# HELP manobra_http_requests_total Requests answered.\n# TYPE manobra_http_requests_total "
      "counter\nmanobra_http_requests_total {}\n",
      api.requests.load());
  text += fmt::format(
      "# HELP manobra_http_request_seconds_total Time spent answering them.\n# TYPE "
      "manobra_http_request_seconds_total counter\nmanobra_http_request_seconds_total {:.6f}\n",
      static_cast<double>(api.request_micros.load()) / 1e6);
  text += api.metrics.text();
  Reply r;
  r.content_type = "text/plain; version=0.0.4";
  r.body = std::move(text);
  return r;
}

/// "A,B" (or "A:5,B:7") as ids and, where given, positions; nullopt when malformed.
std::optional<std::vector<std::pair<std::int64_t, std::uint64_t>>> id_list(std::string_view text) {
  std::vector<std::pair<std::int64_t, std::uint64_t>> out;
  while (!text.empty()) {
    const auto comma = text.find(',');
    const auto item = text.substr(0, comma);
    const auto colon = item.find(':');
    const auto id = to_int(item.substr(0, colon));
    const auto pos = colon == std::string_view::npos ? std::optional<std::int64_t>(0)
                                                     : to_int(item.substr(colon + 1));
    if (!id || !pos) return std::nullopt;
    out.push_back({*id, static_cast<std::uint64_t>(*pos)});
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  return out;
}

Reply multiplexed(ApiContext& api, const Request& req,
                  const std::map<std::string, std::string>& q) {
  const auto it = q.find("runs");
  const auto ids = id_list(it == q.end() ? "" : it->second);
  if (!ids || ids->empty() || ids->size() > 32)
    return error_reply({400, "bad query", "runs=ID,ID… names 1 to 32 runs"});
  const auto last = id_list(req.header("last-event-id"));
  if (!last) return error_reply({400, "bad header", "Last-Event-ID must be an event's id"});
  std::map<std::int64_t, std::uint64_t> from(last->begin(), last->end());
  std::vector<std::int64_t> runs;
  for (const auto& [id, pos] : *ids) {
    if (!api.store->get(id)) return error_reply(not_found("no run " + std::to_string(id)));
    if (std::find(runs.begin(), runs.end(), id) == runs.end()) runs.push_back(id);
  }
  return multiplexed_reply(api, std::move(runs), std::move(from));
}

/// The Host header names the listen address or localhost, with its port.
bool host_ok(const ApiContext& api, const std::string& host) {
  const std::string port = ":" + std::to_string(api.port);
  return host == api.host + port || host == "localhost" + port;
}

bool origin_ok(const ApiContext& api, const Request& req) {
  const auto it = req.headers.find("origin");
  if (it == req.headers.end()) return true;
  const std::string port = ":" + std::to_string(api.port);
  return it->second == "http://" + api.host + port || it->second == "http://localhost" + port;
}

Reply route(ApiContext& api, const Request& req, const std::vector<std::string>& s,
            const std::map<std::string, std::string>& q) {
  const bool get = req.method == "GET", post = req.method == "POST";
  const auto method_not_allowed = [] {
    return error_reply({405, "method not allowed", "this route does not take that method"});
  };
  if (s.size() == 1 && s[0].empty()) {
    if (!get) return method_not_allowed();
    Reply r;
    r.content_type = "text/html; charset=utf-8";
    r.body = kNotePage;
    return r;
  }
  if (s.size() == 1 && s[0] == "metrics") return get ? metrics(api) : method_not_allowed();
  if (s.size() < 3 || s[0] != "api" || s[1] != "v1")
    return error_reply(not_found("no route " + req.path));
  const std::string& what = s[2];
  if (what == "events" && s.size() == 3)
    return get ? multiplexed(api, req, q) : method_not_allowed();
  if (what == "check" && s.size() == 3) return post ? post_check(api, req) : method_not_allowed();
  if (what == "maps" && s.size() == 3) return get ? maps_list(api) : method_not_allowed();
  if (what == "maps" && s.size() == 4) return get ? map_info(api, s[3]) : method_not_allowed();
  if (what == "maps" && s.size() == 5 && s[4] == "voxels")
    return get ? voxels_reply(api, s[3], q) : method_not_allowed();
  if (what != "runs") return error_reply(not_found("no route " + req.path));
  if (s.size() == 3) {
    if (post) return post_run(api, req);
    return get ? list_runs(api, q) : method_not_allowed();
  }
  const auto id = run_id(api, s[3]);
  if (!id) return error_reply(not_found("no run " + s[3]));
  if (s.size() == 4) {
    if (!get) return method_not_allowed();
    const auto row = api.store->get(*id);
    // Read before the trace: a run stored as ended has exited, its trace whole.
    const bool active = row->state == "queued" || row->state == "running" || row->state == "paused";
    json j = run_json(*row);
    const bool clock_runs = row->state == "running" && j.contains("request") &&
                            j["request"].value("clock", "") == "realtime";
    j["live"] = api.live->state(*id, api.runs->trace_path(*id), active,
                                clock_runs ? row->speed.value_or(1) : 0);
    return json_reply(200, j);
  }
  if (s.size() != 5) return error_reply(not_found("no route " + req.path));
  const std::string& sub = s[4];
  if (sub == "abort") {
    if (!post) return method_not_allowed();
    switch (api.runs->abort(*id)) {
      case AbortOutcome::Requested:
        return json_reply(202, {{"id", *id}, {"state", "aborting"}});
      case AbortOutcome::Ended:
        return error_reply({409, "run ended", "the run has already ended"});
      case AbortOutcome::NotFound:
        break;
    }
    return error_reply(not_found("no run " + s[3]));
  }
  if (sub == "pause" || sub == "resume")
    return post ? pause_reply(api, *id, sub == "pause") : method_not_allowed();
  if (!get) return method_not_allowed();
  if (sub == "events") {
    std::uint64_t last = 0;
    std::string given = req.header("last-event-id");
    if (given.empty() && q.count("last_event_id")) given = q.at("last_event_id");
    if (!given.empty()) {
      const auto n = to_int(given);
      if (!n) return error_reply({400, "bad header", "Last-Event-ID must be an event's id"});
      last = static_cast<std::uint64_t>(*n);
    }
    return events_reply(api, *id, last);
  }
  const fs::path trace = api.runs->trace_path(*id);
  if (sub == "trace") return file_reply(trace, "application/x-ndjson");
  if (sub == "flown.csv")
    return file_reply(fs::path(trace).replace_extension(".flown.csv"), "text/csv");
  if (sub == "graph.dot" || sub == "graph.svg") {
    const auto file = run_graph(api, *api.store->get(*id), sub.substr(6));
    if (!file) return error_reply(file.error());
    return file_reply(*file, sub == "graph.dot" ? "text/vnd.graphviz" : "image/svg+xml");
  }
  if (sub == "picture.png")
    return file_reply(fs::path(trace).replace_extension(".png"), "image/png");
  if (sub == "picture.svg")
    return file_reply(fs::path(trace).replace_extension(".svg"), "image/svg+xml");
  return error_reply(not_found("no route " + req.path));
}

}  // namespace

Reply checked(ApiContext& api, const Request& req);

Reply json_reply(int status, const json& body) {
  Reply r;
  r.status = status;
  r.body = support::dump_json(body, -1) + "\n";
  return r;
}

Reply error_reply(const ApiError& e) {
  Reply r = json_reply(e.status, {{"error", e.error}, {"detail", e.detail}});
  if (e.status == 401) r.headers.push_back({"WWW-Authenticate", "Bearer"});
  return r;
}

Reply handle(ApiContext& api, const Request& req) {
  const auto from = std::chrono::steady_clock::now();
  Reply reply = checked(api, req);
  const auto spent = std::chrono::steady_clock::now() - from;
  api.metrics.observe(route_class(req.method, req.path), spent);
  api.request_micros.fetch_add(static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(spent).count()));
  api.requests.fetch_add(1);
  return reply;
}

Reply checked(ApiContext& api, const Request& req) {
  if (!host_ok(api, req.header("host")))
    return error_reply({403, "forbidden host", "the Host header must name the listen address"});
  if (!origin_ok(api, req))
    return error_reply({403, "forbidden origin", "requests from other origins are refused"});
  const auto segments = segments_of(req.path);
  const auto query = query_of(req);
  if (!segments || !query)
    return error_reply({400, "malformed target", "a bad percent-escape or a NUL in the URL"});
  const auto& s = *segments;
  if (auto page = static_reply(api, req, s)) return std::move(*page);
  const bool health = s.size() == 3 && s[0] == "api" && s[1] == "v1" && s[2] == "health";
  if (health) {
    if (req.method != "GET") return error_reply({405, "method not allowed", "GET only"});
    return json_reply(200, {{"status", "ok"}, {"version", "0.1.0"}});
  }
  std::string given;
  const std::string auth = req.header("authorization");
  if (auth.rfind("Bearer ", 0) == 0) given = auth.substr(7);
  // EventSource cannot set a header: the event streams also take ?token=.
  const bool stream = (s.size() == 5 && s[4] == "events") || (s.size() == 3 && s[2] == "events");
  if (given.empty() && stream && query->count("token")) given = query->at("token");
  if (given.empty()) return error_reply({401, "unauthorized", "send Authorization: Bearer TOKEN"});
  if (!same_secret(given, api.token))
    return error_reply({401, "unauthorized", "the token is not this service's"});
  return route(api, req, s, *query);
}

}  // namespace manobra::service::detail
