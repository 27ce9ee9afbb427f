// The API's routes over the HTTP server (docs/service.md, "The API"): the checks every request
// passes first (Host, Origin, token), then one handler per route.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "body.h"
#include "http.h"
#include "live.h"
#include "metrics.h"
#include "runs.h"
#include "store.h"

namespace manobra::service::detail {

struct ApiContext {
  std::string host;
  std::uint16_t port = 0;
  std::string token;
  std::filesystem::path root, maps, store_dir;  ///< canonical
  std::filesystem::path web;                    ///< canonical; empty: no page
  std::vector<std::string> plugins;
  std::string executable;
  double heartbeat = 15;
  std::uint64_t memory_mib = 0;
  Store* store = nullptr;
  Runs* runs = nullptr;
  LiveRuns* live = nullptr;
  const std::atomic<bool>* stop = nullptr;
  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> request_micros{0};  ///< spent answering them (streams: to the header)
  Metrics metrics;                               ///< latency per route class, events streamed
};

/// Every request: the checks, then its route.
Reply handle(ApiContext& api, const Request& request);

// Pieces of the routes, in their own files.

Reply json_reply(int status, const nlohmann::json& body);
Reply error_reply(const ApiError& e);

/// What a check or run request names, resolved: the child's mission argument, cwd and world
/// options. 403 for a path outside its root, 404 for a file that is not there, 400 otherwise.
struct Resolved {
  ChildPlan plan;
  std::string mission;  ///< as named, for the store ("(text)" for mission_text)
  std::string map;
};
tl::expected<Resolved, ApiError> resolve(const ApiContext& api, const nlohmann::json& body);

/// `manobra check --json` on what `r` names (with its world when `with_world`): the one file's
/// report (status, diagnostics, warnings).
tl::expected<nlohmann::json, ApiError> run_check(const ApiContext& api, const Resolved& r,
                                                 bool with_world);

/// A child (`manobra check`, `manobra graph`) run to its end, at most 60 s: its wait status and
/// what it printed.
struct ChildOutput {
  int status = 0;
  std::string output;
};
tl::expected<ChildOutput, ApiError> run_child(const ApiContext& api,
                                              const std::vector<std::string>& args,
                                              const std::filesystem::path& cwd,
                                              const std::filesystem::path& output,
                                              const std::string& what);

/// The run's mission graph as `manobra graph --format FORMAT` (dot or svg) draws it, made once
/// into the run's directory.
tl::expected<std::filesystem::path, ApiError> run_graph(const ApiContext& api, const RunRow& run,
                                                        const std::string& format);

/// GET /api/v1/runs/{id}/events: the trace as Server-Sent Events from after `last_id`.
Reply events_reply(ApiContext& api, std::int64_t id, std::uint64_t last_id);

/// GET /api/v1/events?runs=A,B: the traces of several runs on one stream (a browser keeps at
/// most six connections per origin). Each event's id is every run's position ("A:5,B:7"), its
/// data `{"run":A,"seq":5,"line":TRACE LINE}`; `last` the positions to resume after.
Reply multiplexed_reply(ApiContext& api, std::vector<std::int64_t> ids,
                        std::map<std::int64_t, std::uint64_t> last);

/// Why a run of `clock` with the child arguments `args` cannot pause, or empty when it can:
/// only real-time runs pause, and only with a vehicle that can hold its pose (pause.cpp).
std::string pause_refusal(const std::string& clock, const std::vector<std::string>& args);

/// POST /api/v1/runs/{id}/pause (`pause`) or /resume.
Reply pause_reply(ApiContext& api, std::int64_t id, bool pause);

/// GET / and GET /web/…: the monitor's files under `api.web`, without the token (they hold no
/// secret); nullopt for every other request, which goes on to the token check.
std::optional<Reply> static_reply(const ApiContext& api, const Request& req,
                                  const std::vector<std::string>& segments);

/// GET /api/v1/maps/{name}/voxels[?depth=D][&max=N]: the map's occupied leaves as little-endian
/// float32 x, y, z, size, at depth D or coarser so that there are at most N of them.
Reply voxels_reply(const ApiContext& api, const std::string& name,
                   const std::map<std::string, std::string>& query);

}  // namespace manobra::service::detail
