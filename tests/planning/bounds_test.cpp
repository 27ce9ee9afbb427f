// The physical bounds of planning's parameters (mission/limits.h): every length, radius, angle,
// climb, speed and time in a schema has both, and a literal beyond one is a load-time <AV>.
#include <gtest/gtest.h>

#include "manobra/mission/limits.h"
#include "manobra/mission/loader.h"
#include "manobra/planning/register.h"

namespace manobra::planning {
namespace {

const mission::Registry& registry() {
  static const mission::Registry r = [] {
    mission::Registry reg;
    EXPECT_EQ(mission::register_builtins(reg), mission::RegisterStatus::Ok);
    EXPECT_EQ(register_planning(reg), mission::RegisterStatus::Ok);
    return reg;
  }();
  return r;
}

void expect_bounded(const std::string& owner, const std::vector<mission::ParamSpec>& params) {
  for (const auto& p : params) {
    if (p.type != mission::ParamType::Number && p.type != mission::ParamType::Integer) continue;
    if (p.unit.empty()) continue;  // a plain number (a weight, a fraction, a value to compare)
    EXPECT_TRUE(p.min.has_value()) << owner << " " << p.name << " (" << p.unit << ") has no min";
    EXPECT_TRUE(p.max.has_value()) << owner << " " << p.name << " (" << p.unit << ") has no max";
  }
}

TEST(Bounds, EveryParameterWithAUnitHasAMinimumAndAMaximum) {
  for (const auto& e : registry().actions()) expect_bounded("action " + e.name, e.params);
  for (const auto& e : registry().transitions()) expect_bounded("transition " + e.name, e.params);
}

/// The one diagnostic of a mission whose only maneuver holds `element`.
std::string refusal(const std::string& element) {
  const auto r = mission::load_mission_text(
      "<MMAN=\"a\">\n" + element + "\n<TTRANS=\"always\" JPM=\"END\">\n</MMAN>\n", registry(),
      "m.mis");
  EXPECT_EQ(r.status, mission::LoadStatus::Failed) << element;
  if (r.diagnostics.size() != 1) {
    ADD_FAILURE() << element << ": " << r.diagnostics.size() << " diagnostics";
    return {};
  }
  return mission::format_diagnostic(r.diagnostics[0]);
}

TEST(Bounds, ValuesBeyondAPhysicalBoundAreRefusedWhenLoading) {
  // LENGTH="1e155" overflowed the segment's length to infinity: the check spun forever; a curve
  // of 3600 degrees on a radius of 10^6 m built 6.3e8 points.
  EXPECT_NE(
      refusal(R"(<MAC="straight" LENGTH="1e155"></MAC>)")
          .find("<AV> m.mis:2:25: parameter LENGTH of action \"straight\": \"1e155\" is above "
                "10000"),
      std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="straight" LENGTH="1" CLIMB="-1e155"></MAC>)")
                .find("\"-1e155\" is below -10000"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="curve" ANGLE="3600" RADIUS="1000000"></MAC>)")
                .find("\"1000000\" is above 10000"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="curve" ANGLE="3601"></MAC>)").find("is above 3600"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="goto" X="1" SPEED="1e5"></MAC>)").find("is above 1000"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="goto" X="1e300"></MAC>)").find("is above 1000000"), std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="goto" X="1" YAW="-1e9"></MAC>)").find("is below -3600"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="hover" DURATION="9223372036855"></MAC>)").find("is above 1000000000"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<MAC="tunnel" LENGTH="20000"></MAC>)").find("is above 10000"),
            std::string::npos);
  EXPECT_NE(
      refusal(R"(<TTRANS="obstacle_ahead" DISTANCE="1e10" JPM="END">)").find("is above 10000"),
      std::string::npos);
  EXPECT_NE(refusal(R"(<TTRANS="near" X="0" RADIUS="1e10" JPM="END">)").find("is above 10000"),
            std::string::npos);
}

TEST(Bounds, TheBoundsThemselvesAreAccepted) {
  const auto r = mission::load_mission_text(
      R"(<MMAN="a">
<MAC="straight" LENGTH="10000" CLIMB="-10000" MAX_DEVIATION="0.01" SPEED="0.01"></MAC>
<MAC="curve" ANGLE="-3600" RADIUS="10000" SPEED="1000"></MAC>
<MAC="goto" X="-1000000" Y="1000000" YAW="3600" TIME_LIMIT="0.01"></MAC>
<MAC="hover" DURATION="1000000000"></MAC>
<TTRANS="near" X="0" RADIUS="10000" JPM="END">
</MMAN>
)",
      registry(), "m.mis");
  EXPECT_EQ(r.status, mission::LoadStatus::Ok);
  for (const auto& d : r.diagnostics) ADD_FAILURE() << mission::format_diagnostic(d);
}

}  // namespace
}  // namespace manobra::planning
