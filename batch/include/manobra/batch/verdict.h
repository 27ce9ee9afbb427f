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

/// What the verdict needs from a trace: bounded, whatever the trace's length.
struct TraceFacts {
  static constexpr std::size_t kMaxErrors = 64;  ///< error messages kept (all are counted)

  bool ended = false;                ///< a mission_end event was seen
  std::string result;                ///< its result
  std::string end_message;           ///< its message (why it ended, which actions failed)
  std::int64_t failed_actions = 0;   ///< its failed_actions (0 when absent)
  double mission_time = -1;          ///< its t
  std::vector<std::string> entered;  ///< maneuver paths entered, first entry order
  std::size_t clearances = 0;        ///< numeric clearance fields seen
  double least_clearance = 0;        ///< the least of them (when clearances > 0)
  std::size_t collisions = 0;        ///< `collision` events
  double first_collision = -1;       ///< t of the first one
  std::vector<std::string> errors;   ///< the first kMaxErrors `error` events' messages
  std::size_t error_count = 0;       ///< every `error` event
  std::string last_error;            ///< the last one's message
  std::size_t events = 0;            ///< lines read, blank ones aside
  /// Per trace condition of the expectations given to the reader: the lines that match it.
  std::vector<std::size_t> condition_hits;
};

/// Trace keys taken as clearances (numbers only): min_clearance, clearance.
bool is_clearance_key(std::string_view key);

/// Reads a trace line by line and keeps only its facts and the hits of the trace conditions
/// of `expect` (a copy of them): memory stays bounded whatever the trace's length. One per
/// trace; not thread-safe.
class TraceReader {
 public:
  explicit TraceReader(const Expectations& expect = {});
  /// One line without its '\n'. The first bad line ("trace line N: …") ends the reading: this
  /// and every later call return that error.
  tl::expected<void, std::string> add_line(std::string_view line);
  /// A line too long to be read whole counts as a bad line.
  tl::expected<void, std::string> add_too_long_line(std::size_t limit_bytes);
  const TraceFacts& facts() const { return facts_; }
  TraceFacts take_facts() { return std::move(facts_); }

 private:
  std::vector<TraceCondition> conditions_;
  TraceFacts facts_;
  std::size_t line_no_ = 0;
  std::string error_;
};

/// Reads a whole trace. Error: "trace line N: …" when a line is not a JSON object.
tl::expected<TraceFacts, std::string> read_trace(std::string_view text,
                                                 const Expectations& expect = {});

/// One message per unmet expectation; empty when every expectation holds. The trace
/// conditions are judged by `facts.condition_hits`: read the trace with the same expectations.
std::vector<std::string> check(const Expectations& expect, const TraceFacts& facts);

}  // namespace manobra::batch
