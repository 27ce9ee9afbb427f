// The trace: a stream of events, consumed by any number of sinks (file, terminal, network …).
//
// Thread-safety contract: a MissionRun calls EventSink::on_event one event at a time, in mission
// order: from its engine thread, or (events a guarded call emits) from the call thread while the
// engine thread waits for it. A sink shared by several runs must synchronise itself.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/behaviour.h"

namespace manobra::mission {

/// One line of the trace. Empty strings are omitted from the JSON line.
struct Event {
  Micros t = 0;            ///< mission time
  std::string event;       ///< mission_start, maneuver_enter, …, or an action's own event name
  std::string sequence;    ///< the sequence's name
  std::string maneuver;    ///< path, e.g. "survey/leg1"
  std::string action;      ///< the action's registry name
  std::string transition;  ///< the transition's registry name
  std::string target;      ///< transition: the maneuver path jumped to, END or ABORT
  std::string status;      ///< action_end: succeeded/failed; exec: true/false (the test's result)
  std::string var;         ///< var_set / <AV> errors: the variable
  std::string value;       ///< var_set: the new value; <AV>: the refused value
  std::string message;     ///< errors and notes
  std::string result;      ///< mission_end: completed, aborted, timeout, failed
  std::vector<EventField> fields;  ///< extra keys, written after the standard ones, in order
};

/// Seconds with up to six decimals, trailing zeros trimmed: 0, 0.5, 1.7, 12.000001. Exact.
std::string format_seconds(Micros t);

/// The event as one JSON object on one line (no newline). Key order is fixed:
/// t, event, sequence, maneuver, action, transition, target, status, var, value, result, message,
/// then `fields` in their order.
std::string to_json_line(const Event& e);

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_event(const Event& e) = 0;
};

/// Writes JSON Lines to a stream, flushed after every event so a crashed run keeps its trace.
class JsonlSink final : public EventSink {
 public:
  explicit JsonlSink(std::ostream& out) : out_(out) {}
  void on_event(const Event& e) override;

 private:
  std::ostream& out_;
};

/// A readable live timeline: maneuver changes, transitions fired, errors, the end.
/// An Execute function that runs again and again with nothing else shown in between is shown
/// once, then as one line "…, N more times since T" before the next line. With `verbose`, every
/// event, each on its own line.
class TimelineSink final : public EventSink {
 public:
  explicit TimelineSink(std::ostream& out, bool verbose = false) : out_(out), verbose_(verbose) {}
  void on_event(const Event& e) override;

 private:
  void flush_repeats();

  std::ostream& out_;
  bool verbose_;
  std::string last_exec_;      ///< the exec line last shown (without its time), empty if none
  std::uint64_t repeats_ = 0;  ///< execs equal to last_exec_ held back since it was shown
  Micros first_repeat_t_ = 0;
  Micros last_repeat_t_ = 0;
};

/// Keeps every event in memory (for tests and services that replay).
class RecordingSink final : public EventSink {
 public:
  void on_event(const Event& e) override { events_.push_back(e); }
  const std::vector<Event>& events() const { return events_; }

 private:
  std::vector<Event> events_;
};

}  // namespace manobra::mission
