// Helpers for the language tests: load inline mission text against the built-in registry.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "manobra/mission/loader.h"

namespace manobra::mission::test {

inline const Registry& builtins() {
  static const Registry r = [] {
    Registry reg;
    EXPECT_EQ(register_builtins(reg), RegisterStatus::Ok);
    return reg;
  }();
  return r;
}

inline LoadResult load(std::string_view text, const Registry& reg = builtins()) {
  return load_mission_text(text, reg, "m.mis");
}

inline std::string all_lines(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format_diagnostic(d) + "\n";
  return s;
}

/// The mission loads without any diagnostic.
inline MissionModel ok(std::string_view text, const Registry& reg = builtins()) {
  auto r = load(text, reg);
  EXPECT_EQ(r.status, LoadStatus::Ok) << all_lines(r);
  EXPECT_TRUE(r.diagnostics.empty()) << all_lines(r);
  return r.mission ? std::move(*r.mission) : MissionModel{};
}

/// Exactly one diagnostic, with this code, place and a message containing `part`.
inline void one(std::string_view text, Code code, std::uint32_t line, std::uint32_t col,
                std::string_view part, const Registry& reg = builtins()) {
  const auto r = load(text, reg);
  EXPECT_EQ(r.status, LoadStatus::Failed);
  EXPECT_FALSE(r.mission.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  const auto& d = r.diagnostics[0];
  EXPECT_EQ(code_tag(d.code), code_tag(code)) << all_lines(r);
  EXPECT_EQ(d.where.line, line) << all_lines(r);
  EXPECT_EQ(d.where.column, col) << all_lines(r);
  EXPECT_NE(d.message.find(part), std::string::npos) << all_lines(r);
}

}  // namespace manobra::mission::test

namespace manobra::mission::test {

class NoopAction final : public Action {
 public:
  void start(Context&) override {}
  ActionStatus step(Context&) override { return ActionStatus::Succeeded; }
  void halt(Context&) override {}
};

class FalseCondition final : public Condition {
 public:
  bool test(Context&) override { return false; }
};

/// The built-ins plus entries with every kind of parameter, aliases and execute functions.
inline const Registry& extended() {
  static const Registry r = [] {
    Registry reg;
    EXPECT_EQ(register_builtins(reg), RegisterStatus::Ok);
    ActionEntry s;
    s.name = "straight";
    s.aliases = {"recta"};
    ParamSpec length{"LENGTH", ParamType::Number, "m", std::nullopt, true,
                     0.0,      std::nullopt,      {},  "",           ""};
    ParamSpec speed{"SPEED", ParamType::Number, "m/s", "1", false, 0.0, 5.0, {}, "", ""};
    ParamSpec mode{"MODE",       ParamType::Choice, "", "slow", false, std::nullopt,
                   std::nullopt, {"fast", "slow"},  "", ""};
    ParamSpec count{"COUNT", ParamType::Integer, "", std::nullopt, false, 1.0, 10.0, {}, "", ""};
    ParamSpec flag{"FLAG",       ParamType::Bool, "", std::nullopt, false,
                   std::nullopt, std::nullopt,    {}, "",           ""};
    ParamSpec label{"LABEL",      ParamType::Text, "", std::nullopt, false,
                    std::nullopt, std::nullopt,    {}, "",           ""};
    s.params = {length, speed, mode, count, flag, label};
    s.factory = [] { return std::make_unique<NoopAction>(); };
    EXPECT_EQ(reg.add_action(s), RegisterStatus::Ok);
    ActionEntry t;
    t.name = "tunnel";
    t.aliases = {"túnel"};
    t.factory = [] { return std::make_unique<NoopAction>(); };
    EXPECT_EQ(reg.add_action(t), RegisterStatus::Ok);
    TransitionEntry low;
    low.name = "low_light";
    low.factory = [] { return std::make_unique<FalseCondition>(); };
    low.execute = [](Context&) {};
    EXPECT_EQ(reg.add_transition(low), RegisterStatus::Ok);
    TransitionEntry lights;
    lights.name = "dark";
    lights.default_exec = ExecMode::WhenTrue;
    lights.factory = [] { return std::make_unique<FalseCondition>(); };
    lights.execute = [](Context&) {};
    EXPECT_EQ(reg.add_transition(lights), RegisterStatus::Ok);
    return reg;
  }();
  return r;
}

}  // namespace manobra::mission::test
