// Actions and transitions: their elements, INIT and sub-maneuvers, TIME, EXEC and JPM (their
// parameters are the ParamBinder's).
#include <fmt/format.h>

#include "builder.h"
#include "numbers.h"

namespace manobra::mission::lang {

void Builder::action(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  if (ctx.depth + 1 > limits_.max_depth) {
    report(Code::CM, at(e.where),
           fmt::format("elements nested deeper than {} levels", limits_.max_depth));
    ++depth_cuts_;
    skip();
    return;
  }
  const Looked<ActionEntry>& looked = params_.find_action(e.name);
  const ActionEntry* entry = looked.entry.get();
  const Owner owner{"action", e.name};
  if (!entry) {
    std::vector<std::string_view> names;
    for (const auto& a : registry_.actions()) {
      names.push_back(a.name);
      for (const auto& al : a.aliases) names.push_back(al);
    }
    report(Code::R, at(e.name_at),
           fmt::format("unknown action \"{}\"{}", e.name, did_you_mean(e.name, names)));
  }
  const Origin here = origin();
  const auto ai = static_cast<Index>(model_.actions.size());
  {
    ActionNode a;
    a.name = entry ? looked.name_view : looked.written_view;
    a.written_as = looked.written_view;
    a.kind = looked.kind;
    a.maneuver = ctx.maneuver;
    a.where = ref(e.where);
    a.params = params_.bind(site(it), entry ? &looked : nullptr, owner, {"INIT"});
    model_.actions.push_back(a);
  }
  open_actions_.push_back(ai);

  Frame f;
  f.type = Frame::Type::Action;
  f.inner = {Where::Action, ctx.sequence, ctx.maneuver, ai, ctx.depth + 1};
  f.node = ai;
  f.mark = open_subs_.size();
  f.cuts = depth_cuts_;
  f.entry = entry;
  f.name = e.name;
  f.where = e.where;
  f.origin = here;
  for (const auto& a : it.attrs)
    if (a.key == "INIT") f.init = a;
  if (const auto& init = f.init) {
    const auto v = parse_integer(init->value);
    f.init_ok = v && *v >= 0 && init->value[0] != '+' && init->value[0] != '-';
    if (f.init_ok)
      f.init_value = *v;
    else
      report(Code::AV, at(init->value_at),
             fmt::format("INIT \"{}\" of {} is not a non-negative integer (sub-maneuvers count "
                         "from 0)",
                         init->value, owner));
  }
  push(std::move(f));  // its sub-maneuvers follow; action_closed() ends it
}

void Builder::action_closed(Frame& f) {
  const Owner owner{"action", f.name};
  const ActionEntry* entry = f.entry;
  const Origin here = f.origin;
  const auto& init = f.init;
  const std::int64_t init_value = f.init_value;
  model_.actions[f.node].sub_maneuvers = flush(open_subs_, f.mark);
  if (f.truncated || f.cuts != depth_cuts_) return;  // its sub-maneuvers were left out: reported

  ActionNode& a = model_.actions[f.node];
  const std::size_t n = a.sub_maneuvers.size();
  if (entry && !entry->holds_sub_maneuvers && n > 0) {
    report_at(here, Code::LF,
              model_.location(model_.maneuvers[model_.lists[a.sub_maneuvers.first]].where),
              fmt::format("{} holds no sub-maneuvers", owner));
    return;
  }
  const bool wants_init = init || (entry && entry->holds_sub_maneuvers);
  if (f.init_ok && wants_init && static_cast<std::size_t>(init_value) >= n) {
    report_at(here, Code::TJPM, init ? at(init->value_at) : at(f.where),
              n == 0 ? fmt::format("INIT {}: {} holds no sub-maneuver to start", init_value, owner)
                     : fmt::format("INIT {}: {} has {} sub-maneuver{} (0 to {})", init_value, owner,
                                   n, n == 1 ? "" : "s", n - 1));
    return;
  }
  a.init = static_cast<Index>(init_value);
}

void Builder::transition(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  const Looked<TransitionEntry>& looked = params_.find_transition(e.name);
  const TransitionEntry* entry = looked.entry.get();
  const Owner owner{"transition", e.name};
  if (!entry) {
    std::vector<std::string_view> names;
    for (const auto& t : registry_.transitions()) {
      names.push_back(t.name);
      for (const auto& al : t.aliases) names.push_back(al);
    }
    report(Code::R, at(e.name_at),
           fmt::format("unknown transition \"{}\"{}", e.name, did_you_mean(e.name, names)));
  }
  TransitionNode t;
  t.name = entry ? looked.name_view : looked.written_view;
  t.written_as = looked.written_view;
  t.kind = looked.kind;
  if (entry) t.exec = entry->default_exec;
  t.maneuver = ctx.maneuver;
  t.where = ref(e.where);
  t.params = params_.bind(site(it), entry ? &looked : nullptr, owner, {"JPM", "TIME", "EXEC"});
  const syntax::Attribute* jpm = nullptr;
  const syntax::Attribute* exec = nullptr;
  for (const auto& a : it.attrs) {
    if (a.key == "JPM") jpm = &a;
    if (a.key == "EXEC") exec = &a;
    if (a.key != "TIME") continue;
    std::int64_t micros = 0;
    switch (parse_seconds(a.value, micros)) {
      case SecondsError::None:
        t.period = micros;
        break;
      case SecondsError::TooFine:
        report(Code::AV, at(a.value_at),
               fmt::format("TIME \"{}\" has more than 6 decimals: mission time counts "
                           "microseconds",
                           a.value));
        break;
      case SecondsError::TooLarge:
        report(Code::AV, at(a.value_at),
               fmt::format("TIME \"{}\" is too large (at most {} s)", a.value, kMaxSeconds));
        break;
      case SecondsError::Malformed:
      case SecondsError::NotPositive:
        report(Code::AV, at(a.value_at),
               fmt::format("TIME \"{}\" is not a positive number of seconds (e.g. TIME=\"0.5\")",
                           a.value));
        break;
    }
  }
  bool exec_known = entry != nullptr;
  if (exec) {
    exec_known = true;
    if (exec->value == "0" || exec->value == "1" || exec->value == "2") {
      t.exec = static_cast<ExecMode>(exec->value[0] - '0');
      if (t.exec != ExecMode::Never && entry && !entry->execute)
        report(Code::R, at(exec->value_at),
               fmt::format("EXEC {}: {} has no registered execute function", exec->value, owner));
    } else {
      exec_known = false;
      report(Code::AV, at(exec->value_at),
             fmt::format("EXEC \"{}\" is not 0, 1 or 2", exec->value));
    }
  }
  const auto ti = static_cast<Index>(model_.transitions.size());
  // done/failed/ended name one action of their maneuver: known once the maneuver is complete.
  if (entry && (entry->name == "done" || entry->name == "failed" || entry->name == "ended"))
    for (const auto& a : it.attrs)
      if (a.key == "ACTION" && !a.value.empty() && a.value[0] != '$')
        action_refs_.push_back({ti, a.value, ref(a.value_at), origin()});
  if (jpm && (jpm->value == "END" || jpm->value == "ABORT"))  // reserved: nothing to resolve
    t.jump.kind = jpm->value == "END" ? Jump::Kind::End : Jump::Kind::Abort;
  else if (jpm)
    jumps_.push_back({ti, jpm->value, ref(jpm->value_at), origin()});
  else if (exec_known && t.exec == ExecMode::Never)
    report(Code::TJPM, at(e.where),
           fmt::format("{} has no JPM and executes nothing (EXEC 0): give JPM=\"maneuver\", END "
                       "or ABORT",
                       owner));
  model_.transitions.push_back(t);
  open_transitions_.push_back(ti);
}

}  // namespace manobra::mission::lang
