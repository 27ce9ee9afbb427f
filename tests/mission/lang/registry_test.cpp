// Registries: names and aliases, refusals, lookups by copy, the built-ins' schemas.
#include "manobra/mission/registry.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace manobra::mission {
namespace {

class Noop final : public Action {
 public:
  void start(Context&) override {}
  ActionStatus step(Context&) override { return ActionStatus::Succeeded; }
  void halt(Context&) override {}
};

class True final : public Condition {
 public:
  bool test(Context&) override { return true; }
};

ActionEntry action(std::string name, std::vector<std::string> aliases = {}) {
  ActionEntry e;
  e.name = std::move(name);
  e.aliases = std::move(aliases);
  e.factory = [] { return std::make_unique<Noop>(); };
  return e;
}

ParamSpec spec(std::string name, ParamType type = ParamType::Text) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = type;
  return p;
}

TransitionEntry transition(std::string name) {
  TransitionEntry e;
  e.name = std::move(name);
  e.factory = [] { return std::make_unique<True>(); };
  return e;
}

TEST(Registry, NamesAndAliasesFindTheSameEntry) {
  Registry r;
  ASSERT_EQ(r.add_action(action("straight", {"recta"})), RegisterStatus::Ok);
  ASSERT_EQ(r.add_action(action("tunnel", {"túnel"})), RegisterStatus::Ok);
  EXPECT_EQ(r.find_action("recta")->name, "straight");
  EXPECT_EQ(r.find_action("túnel")->name, "tunnel");
  EXPECT_FALSE(r.find_action("Recta"));
  EXPECT_FALSE(r.find_transition("straight"));
  EXPECT_EQ(r.actions().size(), 2u);
  EXPECT_EQ(r.actions()[0].name, "straight");
}

TEST(Registry, RefusesTakenNamesAndAliases) {
  Registry r;
  ASSERT_EQ(r.add_action(action("straight", {"recta"})), RegisterStatus::Ok);
  EXPECT_EQ(r.add_action(action("straight")), RegisterStatus::DuplicateName);
  EXPECT_EQ(r.add_action(action("recta")), RegisterStatus::DuplicateName);
  EXPECT_EQ(r.add_action(action("line", {"straight"})), RegisterStatus::DuplicateName);
  // Actions and transitions are separate registries.
  EXPECT_EQ(r.add_transition(transition("straight")), RegisterStatus::Ok);
  EXPECT_EQ(r.add_transition(transition("straight")), RegisterStatus::DuplicateName);
}

TEST(Registry, RefusesInvalidEntries) {
  Registry r;
  EXPECT_EQ(r.add_action(action("")), RegisterStatus::InvalidEntry);
  EXPECT_EQ(r.add_action(action("a", {"a"})), RegisterStatus::InvalidEntry);
  EXPECT_EQ(r.add_action(action("a", {""})), RegisterStatus::InvalidEntry);
  ActionEntry no_factory;
  no_factory.name = "x";
  EXPECT_EQ(r.add_action(no_factory), RegisterStatus::InvalidEntry);
  auto dup_param = action("y");
  dup_param.params = {spec("P"), spec("P")};
  EXPECT_EQ(r.add_action(dup_param), RegisterStatus::InvalidEntry);
  auto empty_choice = action("z");
  ParamSpec c = spec("C", ParamType::Choice);
  empty_choice.params = {c};
  EXPECT_EQ(r.add_action(empty_choice), RegisterStatus::InvalidEntry);
  auto bad_range = action("w");
  ParamSpec n = spec("N", ParamType::Number);
  n.min = 2;
  n.max = 1;
  bad_range.params = {n};
  EXPECT_EQ(r.add_action(bad_range), RegisterStatus::InvalidEntry);
  auto exec_without_function = transition("t");
  exec_without_function.default_exec = ExecMode::WhenTrue;
  EXPECT_EQ(r.add_transition(exec_without_function), RegisterStatus::InvalidEntry);
  exec_without_function.execute = [](Context&) {};
  EXPECT_EQ(r.add_transition(exec_without_function), RegisterStatus::Ok);
  EXPECT_TRUE(r.actions().empty());
}

TEST(Registry, LookupIsACopy) {
  Registry r;
  ASSERT_EQ(r.add_action(action("a")), RegisterStatus::Ok);
  auto copy = r.find_action("a");
  copy->name = "changed";
  EXPECT_EQ(r.find_action("a")->name, "a");
}

TEST(Registry, BuiltinsHaveTheirExactNamesAndSchemas) {
  Registry r;
  ASSERT_EQ(register_builtins(r), RegisterStatus::Ok);
  std::vector<std::string> actions, transitions;
  for (const auto& a : r.actions()) actions.push_back(a.name);
  for (const auto& t : r.transitions()) transitions.push_back(t.name);
  EXPECT_EQ(actions, (std::vector<std::string>{"sub", "wait", "set"}));
  EXPECT_EQ(transitions,
            (std::vector<std::string>{"done", "failed", "ended", "always", "elapsed", "var"}));
  EXPECT_TRUE(r.find_action("sub")->holds_sub_maneuvers);
  EXPECT_FALSE(r.find_action("wait")->holds_sub_maneuvers);
  const auto wait = r.find_action("wait");
  ASSERT_EQ(wait->params.size(), 1u);
  EXPECT_EQ(wait->params[0].name, "DURATION");
  EXPECT_EQ(wait->params[0].unit, "s");
  EXPECT_TRUE(wait->params[0].required);
  const auto var = r.find_transition("var");
  ASSERT_EQ(var->params.size(), 3u);
  EXPECT_EQ(var->params[1].choices, (std::vector<std::string>{"==", "!=", "<", "<=", ">", ">="}));
  EXPECT_FALSE(r.find_transition("done")->params[0].required);
  EXPECT_EQ(param_type_name(ParamType::VarName), "variable");
}

TEST(Registry, ParamBuildersFillTheSpecAndKeepDefaultsAsText) {
  const ParamSpec d = param::number("DURATION", "s", std::nullopt, "how long", 0.0).required();
  EXPECT_EQ(d.name, "DURATION");
  EXPECT_EQ(d.type, ParamType::Number);
  EXPECT_EQ(d.unit, "s");
  EXPECT_EQ(d.description, "how long");
  EXPECT_TRUE(d.required);
  EXPECT_FALSE(d.default_value.has_value());
  EXPECT_EQ(d.min, 0.0);
  EXPECT_FALSE(d.max.has_value());
  EXPECT_EQ(ParamSpec(param::number("R", "m", 2, "")).default_value, "2");
  EXPECT_EQ(ParamSpec(param::number("F", "", 0.5, "")).default_value, "0.5");
  EXPECT_EQ(ParamSpec(param::number("T", "s", 1, "").with_default("1.000000")).default_value,
            "1.000000");
  EXPECT_EQ(ParamSpec(param::integer("N", "", -3, "", -10, 10)).default_value, "-3");
  EXPECT_EQ(ParamSpec(param::boolean("B", false, "")).default_value, "0");
  EXPECT_EQ(ParamSpec(param::boolean("B", true, "")).default_value, "1");
  EXPECT_EQ(ParamSpec(param::var_name("VAR", "")).type, ParamType::VarName);
  const ParamSpec c = param::choice("OP", {"<", ">"}, ">", "comparison");
  EXPECT_EQ(c.type, ParamType::Choice);
  EXPECT_EQ(c.choices, (std::vector<std::string>{"<", ">"}));
  EXPECT_EQ(c.default_value, ">");
  EXPECT_FALSE(c.required);
  const auto text = param::text("TARGET", std::nullopt, "a named point");
  EXPECT_FALSE(text.spec().required);  // required() returns a copy
  EXPECT_TRUE(ParamSpec(text.required()).required);
  const ParamSpec ranged = param::number("X", "", std::nullopt, "").with_range(1, 2);
  EXPECT_EQ(ranged.min, 1.0);
  EXPECT_EQ(ranged.max, 2.0);
}

}  // namespace
}  // namespace manobra::mission
