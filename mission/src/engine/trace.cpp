// Trace formatting: JSON Lines and the terminal timeline.
#include "manobra/mission/trace.h"

#include <fmt/format.h>

#include <cmath>

#include "manobra/support/text.h"

namespace manobra::mission {

namespace {

void append_json_string(std::string& out, std::string_view raw) {
  // Bytes that are not UTF-8 (a file name, a plugin's message) as \xHH: the line stays JSON.
  std::string escaped;
  if (!support::is_utf8(raw)) escaped = support::escape_non_utf8(raw);
  const std::string_view s = escaped.empty() ? raw : std::string_view(escaped);
  out.push_back('"');
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (u < 0x20 || u == 0x7f)
          out += fmt::format("\\u{:04x}", u);
        else
          out.push_back(c);
    }
  }
  out.push_back('"');
}

void append_key(std::string& out, std::string_view key) {
  out.push_back(',');
  append_json_string(out, key);
  out.push_back(':');
}

void append_field(std::string& out, std::string_view key, const std::string& value) {
  if (value.empty()) return;
  append_key(out, key);
  append_json_string(out, value);
}

void append_number(std::string& out, double v) {
  out += std::isfinite(v) ? fmt::format("{}", v) : "null";
}

void append_points(std::string& out, const EventPoints& points) {
  out.push_back('[');
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += i == 0 ? "[" : ",[";
    for (std::size_t k = 0; k < 3; ++k) {
      if (k > 0) out.push_back(',');
      append_number(out, points[i][k]);
    }
    out.push_back(']');
  }
  out.push_back(']');
}

}  // namespace

std::string format_seconds(Micros t) {
  const bool negative = t < 0;
  const auto magnitude =
      negative ? -static_cast<unsigned long long>(t) : static_cast<unsigned long long>(t);
  const auto whole = magnitude / 1'000'000ULL;
  auto frac = magnitude % 1'000'000ULL;
  std::string out = fmt::format("{}{}", negative ? "-" : "", whole);
  if (frac == 0) return out;
  std::string digits = fmt::format("{:06}", frac);
  while (!digits.empty() && digits.back() == '0') digits.pop_back();
  return out + "." + digits;
}

std::string to_json_line(const Event& e) {
  std::string out = "{\"t\":";
  out += format_seconds(e.t);
  append_key(out, "event");
  append_json_string(out, e.event);
  append_field(out, "sequence", e.sequence);
  append_field(out, "maneuver", e.maneuver);
  append_field(out, "action", e.action);
  append_field(out, "transition", e.transition);
  append_field(out, "target", e.target);
  append_field(out, "status", e.status);
  append_field(out, "var", e.var);
  append_field(out, "value", e.value);
  append_field(out, "result", e.result);
  append_field(out, "message", e.message);
  for (const auto& f : e.fields) {
    append_key(out, f.key);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::string>) {
            append_json_string(out, v);
          } else if constexpr (std::is_same_v<T, bool>) {
            out += v ? "true" : "false";
          } else if constexpr (std::is_same_v<T, double>) {
            append_number(out, v);
          } else if constexpr (std::is_same_v<T, EventPoints>) {
            append_points(out, v);
          } else {
            out += fmt::format("{}", v);
          }
        },
        f.value);
  }
  out.push_back('}');
  return out;
}

void JsonlSink::on_event(const Event& e) {
  // Each line reaches the file as it happens: a run that crashes or is killed keeps its trace
  // up to the last event (batch reports quote it).
  out_ << to_json_line(e) << '\n';
  out_.flush();
}

void TimelineSink::on_event(const Event& e) {
  const auto& k = e.event;
  const std::string t = fmt::format("{:>10}", format_seconds(e.t));
  const std::string seq = e.sequence.empty() ? std::string() : "[" + e.sequence + "] ";
  std::string line;
  if (k == "mission_start") {
    line = fmt::format("{}  start {}", t, e.message);
  } else if (k == "maneuver_enter") {
    line = fmt::format("{}  {}enter {}", t, seq, e.maneuver);
  } else if (k == "transition") {
    line = fmt::format("{}  {}{} --{}--> {}", t, seq, e.maneuver, e.transition, e.target);
  } else if (k == "exec" && !verbose_) {
    std::string what =
        fmt::format("{}{} exec {} (test {})", seq, e.maneuver, e.transition, e.status);
    if (what == last_exec_) {
      if (repeats_++ == 0) first_repeat_t_ = e.t;
      last_repeat_t_ = e.t;
      return;
    }
    flush_repeats();
    last_exec_ = what;
    line = fmt::format("{}  {}", t, what);
    out_ << support::escape_non_utf8(line) << '\n';
    return;
  } else if (k == "exec") {
    line = fmt::format("{}  {}{} exec {} (test {})", t, seq, e.maneuver, e.transition, e.status);
  } else if (k == "error") {
    line = fmt::format("{}  {}error in {}: {}", t, seq, e.maneuver, e.message);
  } else if (k == "call_overrun") {
    line = fmt::format("{}  {}call overrun in {}: {}", t, seq, e.maneuver, e.message);
  } else if (k == "mission_end") {
    line = fmt::format("{}  end: {} ({})", t, e.result, e.message);
  } else if (verbose_) {
    line = fmt::format(
        "{}  {}{} {}{}{}{}{}", t, seq, k, e.maneuver, e.action.empty() ? "" : " " + e.action,
        e.status.empty() ? "" : " " + e.status, e.var.empty() ? "" : " " + e.var + "=" + e.value,
        e.message.empty() ? "" : ": " + e.message);
  } else if (k == "var_set") {
    line = fmt::format("{}  {}{} = {}", t, seq, e.var, e.value);
  } else if (k == "maneuver_exit" || k == "action_start" || k == "action_end" ||
             k == "action_halt") {
    return;
  } else {  // an action's own event (plan, arrived, …)
    line = fmt::format("{}  {}{} {}{}", t, seq, e.maneuver, k,
                       e.message.empty() ? "" : ": " + e.message);
  }
  flush_repeats();
  last_exec_.clear();
  out_ << support::escape_non_utf8(line) << '\n';
  if (k == "mission_end") out_.flush();
}

void TimelineSink::flush_repeats() {
  if (repeats_ == 0) return;
  out_ << support::escape_non_utf8(
      fmt::format("{:>10}  {}, {} more time{} since {}\n", format_seconds(last_repeat_t_),
                  last_exec_, repeats_, repeats_ == 1 ? "" : "s", format_seconds(first_repeat_t_)));
  repeats_ = 0;
}

}  // namespace manobra::mission
