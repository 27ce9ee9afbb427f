// Checking a run's trace (JSON Lines, as `manobra run --trace` writes it) against a case's
// expectations. Trace keys are read generically: planning's own events and fields count too.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/batch/spec.h"

namespace manobra::batch {

/// What the verdict needs from a trace.
struct TraceFacts {
  bool ended = false;                ///< a mission_end event was seen
  std::string result;                ///< its result
  std::string end_message;           ///< its message (why it ended, which actions failed)
  std::int64_t failed_actions = 0;   ///< its failed_actions (0 when absent)
  double mission_time = -1;          ///< its t
  std::vector<std::string> entered;  ///< maneuver paths entered, first entry order
  std::vector<double> clearances;    ///< every numeric clearance field, in order
  std::size_t collisions = 0;        ///< `collision` events
  double first_collision = -1;       ///< t of the first one
  std::vector<std::string> errors;   ///< `error` events' messages
  std::vector<std::string> lines;    ///< every line (for conditions)
};

/// Trace keys taken as clearances (numbers only): min_clearance, clearance.
bool is_clearance_key(std::string_view key);

/// Reads a whole trace. Error: "trace line N: …" when a line is not a JSON object.
tl::expected<TraceFacts, std::string> read_trace(std::string_view text);

/// One message per unmet expectation; empty when every expectation holds.
std::vector<std::string> check(const Expectations& expect, const TraceFacts& facts);

}  // namespace manobra::batch
