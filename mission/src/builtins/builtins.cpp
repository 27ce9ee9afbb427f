// mission/'s built-in actions and transitions: schema and behaviour.
//   <MAC="wait" DURATION="2"></MAC>          <MAC="set" VAR="x" VAL="3"></MAC>
//   <MAC="sub" INIT="1"> <MMAN="a">…</MMAN> <MMAN="b">…</MMAN> </MAC>
//   <TTRANS="done" JPM="next">   <TTRANS="failed" JPM="ABORT">   <TTRANS="ended" JPM="next">
//   <TTRANS="elapsed" SECONDS="5" JPM="next">
//   <TTRANS="var" VAR="x" OP=">=" VALUE="3" JPM="next">
#include <cmath>
#include <memory>
#include <string>

#include "manobra/mission/limits.h"
#include "manobra/mission/registry.h"

namespace manobra::mission {
namespace {

/// The schemas bound every duration by limits::kMaxSeconds (a `$var` is checked against them
/// when its action starts); a value beyond still never wraps: it saturates.
Micros seconds_to_micros(double s) {
  return limits::to_micros(s);
}

class SubAction final : public Action {
 public:
  void start(Context&) override {}
  ActionStatus step(Context& ctx) override {
    return ctx.sub_maneuvers_ended() ? ActionStatus::Succeeded : ActionStatus::Running;
  }
  void halt(Context&) override {}
};

class WaitAction final : public Action {
 public:
  void start(Context& ctx) override {
    started_ = ctx.now();
    duration_ = seconds_to_micros(ctx.param_number("DURATION").value_or(0.0));
  }
  ActionStatus step(Context& ctx) override {
    return ctx.now() - started_ >= duration_ ? ActionStatus::Succeeded : ActionStatus::Running;
  }
  void halt(Context&) override {}

 private:
  Micros started_ = 0;
  Micros duration_ = 0;
};

/// Reads a value text as an integer when it is one, else as a real.
std::optional<Scalar> scalar_from_text(const std::string& text) {
  if (auto i = parse_value(VarType::LongDouble, text); !i.value) return std::nullopt;
  if (auto i = parse_value(VarType::UnsignedLongInt, text); i.value) return i.value;
  if (auto i = parse_value(VarType::SignedLongInt, text); i.value) return i.value;
  return parse_value(VarType::LongDouble, text).value;
}

class SetAction final : public Action {
 public:
  void start(Context& ctx) override {
    const auto var = ctx.param_text("VAR").value_or("");
    const auto text = ctx.param_text("VAL").value_or("");
    const auto value = scalar_from_text(text);
    if (!value) {
      ctx.note("error", "set: VAL \"" + text + "\" is not a number");
      status_ = ActionStatus::Failed;
      return;
    }
    switch (ctx.set_variable(var, *value)) {
      case SetStatus::Ok:
        status_ = ActionStatus::Succeeded;
        break;
      case SetStatus::UnknownVariable:
        ctx.note("error", "set: unknown variable \"" + var + "\"");
        status_ = ActionStatus::Failed;
        break;
      case SetStatus::OutOfRange:
        // The engine reports the refused write as <AV>; the action fails, the run goes on.
        status_ = ActionStatus::Failed;
        break;
    }
  }
  ActionStatus step(Context&) override { return status_; }
  void halt(Context&) override {}

 private:
  ActionStatus status_ = ActionStatus::Failed;
};

template <class F>
class LambdaCondition final : public Condition {
 public:
  explicit LambdaCondition(F f) : f_(std::move(f)) {}
  bool test(Context& ctx) override { return f_(ctx); }

 private:
  F f_;
};

template <class F>
ConditionFactory condition(F f) {
  return [f] { return std::make_unique<LambdaCondition<F>>(f); };
}

// done, failed and ended look at every action of the maneuver, or at the one named by ACTION.
// done is success only: an action that failed never makes it true, whatever the file order.

bool action_done(Context& ctx) {
  const auto name = ctx.param_text("ACTION");
  if (!name || name->empty()) return ctx.all_actions_finished() && !ctx.any_action_failed();
  const auto st = ctx.action_status(*name);
  return st && *st == ActionStatus::Succeeded;
}

bool action_ended(Context& ctx) {
  const auto name = ctx.param_text("ACTION");
  if (!name || name->empty()) return ctx.all_actions_finished();
  const auto st = ctx.action_status(*name);
  return st && *st != ActionStatus::Running;
}

bool action_failed(Context& ctx) {
  const auto name = ctx.param_text("ACTION");
  if (!name || name->empty()) return ctx.any_action_failed();
  const auto st = ctx.action_status(*name);
  return st && *st == ActionStatus::Failed;
}

bool compare_var(Context& ctx) {
  const auto var = ctx.variable(ctx.param_text("VAR").value_or(""));
  const auto rhs_text = ctx.param_text("VALUE").value_or("");
  const auto rhs = scalar_from_text(rhs_text);
  if (!var || !rhs) return false;
  const std::string op = ctx.param_text("OP").value_or("==");
  const auto cmp = [&](auto a, auto b) {
    if (op == "==") return a == b;
    if (op == "!=") return a != b;
    if (op == "<") return a < b;
    if (op == "<=") return a <= b;
    if (op == ">") return a > b;
    return a >= b;
  };
  if (std::holds_alternative<std::int64_t>(*var) && std::holds_alternative<std::int64_t>(*rhs))
    return cmp(std::get<std::int64_t>(*var), std::get<std::int64_t>(*rhs));
  const auto as_ld = [](const Scalar& s) {
    return std::visit([](auto v) { return static_cast<long double>(v); }, s);
  };
  // In the variable's type: a float holding 0.1f equals VALUE="0.1", as it would in C.
  const auto type = ctx.variable_type(ctx.param_text("VAR").value_or(""));
  const long double b = as_ld(*rhs);
  return cmp(as_ld(*var), type && !is_integral(*type) ? round_to_type(*type, b) : b);
}

ActionEntry sub_entry() {
  ActionEntry e;
  e.name = "sub";
  e.description = "holds sub-maneuvers only; succeeds when its maneuver list reaches END";
  e.holds_sub_maneuvers = true;
  e.factory = [] { return std::make_unique<SubAction>(); };
  return e;
}

ActionEntry wait_entry() {
  ActionEntry e;
  e.name = "wait";
  e.description = "succeeds DURATION seconds after it started";
  e.params = {
      param::number("DURATION", "s", std::nullopt, "how long to wait", 0.0, limits::kMaxSeconds)
          .required()};
  e.factory = [] { return std::make_unique<WaitAction>(); };
  return e;
}

ActionEntry set_entry() {
  ActionEntry e;
  e.name = "set";
  e.description = "writes VAL into the mission variable VAR (refused out of the type's range)";
  e.params = {param::var_name("VAR", "variable to write").required(),
              param::number("VAL", "", std::nullopt, "value (a number or $var)")
                  .required()
                  .fits_variable_of("VAR")};
  e.factory = [] { return std::make_unique<SetAction>(); };
  return e;
}

ParamSpec action_param() {
  return param::text("ACTION", std::nullopt, "one action of this maneuver (default: all)");
}

TransitionEntry done_entry() {
  TransitionEntry e;
  e.name = "done";
  e.description = "every action of the maneuver has succeeded (or the one named by ACTION)";
  e.params = {action_param()};
  e.factory = condition(action_done);
  e.watches_actions_only = true;
  return e;
}

TransitionEntry failed_entry() {
  TransitionEntry e;
  e.name = "failed";
  e.description = "an action of the maneuver has failed (or the one named by ACTION)";
  e.params = {action_param()};
  e.factory = condition(action_failed);
  e.watches_actions_only = true;
  return e;
}

TransitionEntry ended_entry() {
  TransitionEntry e;
  e.name = "ended";
  e.description =
      "every action of the maneuver has ended, succeeded or failed (or the one named by ACTION)";
  e.params = {action_param()};
  e.factory = condition(action_ended);
  e.watches_actions_only = true;
  return e;
}

TransitionEntry always_entry() {
  TransitionEntry e;
  e.name = "always";
  e.description = "always true";
  e.factory = condition([](Context&) { return true; });
  return e;
}

TransitionEntry elapsed_entry() {
  TransitionEntry e;
  e.name = "elapsed";
  e.description = "the time in this maneuver is at least SECONDS";
  e.params = {
      param::number("SECONDS", "s", std::nullopt, "time in the maneuver", 0.0, limits::kMaxSeconds)
          .required()};
  e.factory = condition([](Context& ctx) {
    return ctx.time_in_maneuver() >= seconds_to_micros(ctx.param_number("SECONDS").value_or(0));
  });
  return e;
}

TransitionEntry var_entry() {
  TransitionEntry e;
  e.name = "var";
  e.description = "compares the mission variable VAR with VALUE by OP";
  e.params = {param::var_name("VAR", "variable to compare").required(),
              param::choice("OP", {"==", "!=", "<", "<=", ">", ">="}, std::nullopt, "comparison")
                  .required(),
              param::number("VALUE", "", std::nullopt, "a number or $var").required()};
  e.factory = condition(compare_var);
  return e;
}

}  // namespace

// Adding a built-in is one edit here: its entry function above and its place in these lists
// (the registration order is the order `list-actions` shows).
RegisterStatus register_builtins(Registry& registry) {
  for (auto make : {sub_entry, wait_entry, set_entry}) {
    if (auto s = registry.add_action(make()); s != RegisterStatus::Ok) return s;
  }
  for (auto make :
       {done_entry, failed_entry, ended_entry, always_entry, elapsed_entry, var_entry}) {
    if (auto s = registry.add_transition(make()); s != RegisterStatus::Ok) return s;
  }
  return RegisterStatus::Ok;
}

}  // namespace manobra::mission
