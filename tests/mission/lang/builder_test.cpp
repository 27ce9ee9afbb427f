// Every construct of the language and what it builds.
#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

TEST(Build, OneManeuverFormsTheImplicitSequence) {
  const auto m =
      ok("<MMAN=\"only\">\n<MAC=\"wait\" DURATION=\"2\"></MAC>\n"
         "<TTRANS=\"done\" JPM=\"END\">\n</MMAN>");
  ASSERT_EQ(m.sequences.size(), 1u);
  EXPECT_EQ(m.sequences[0].name, "main");
  EXPECT_EQ(m.sequences[0].init, 0u);
  ASSERT_EQ(m.maneuvers.size(), 1u);
  EXPECT_EQ(m.maneuvers[0].path, "only");
  EXPECT_EQ(m.maneuvers[0].sequence, 0u);
  EXPECT_EQ(m.maneuvers[0].parent_action, kNone);
  EXPECT_EQ(m.location(m.maneuvers[0].where), (Location{"m.mis", 1, 1}));
  ASSERT_EQ(m.actions.size(), 1u);
  EXPECT_EQ(m.actions[0].name, "wait");
  EXPECT_TRUE(m.factory_of(m.actions[0]));
  ASSERT_EQ(m.action_kinds.size(), 1u);
  EXPECT_EQ(m.action_kinds[m.actions[0].kind].name, "wait");
  const auto params = m.params_of(m.actions[0]);
  ASSERT_EQ(params.size(), 1u);
  EXPECT_EQ(params[0].name, "DURATION");
  EXPECT_EQ(params[0].literal, "2");
  EXPECT_EQ(params[0].type, ParamType::Number);
  EXPECT_EQ(m.location(params[0].where), (Location{"m.mis", 2, 13}));
  ASSERT_EQ(m.transitions.size(), 1u);
  EXPECT_EQ(m.transitions[0].jump.kind, Jump::Kind::End);
  EXPECT_FALSE(m.transitions[0].period);
  EXPECT_EQ(m.transitions[0].exec, ExecMode::Never);
  EXPECT_EQ(m.source, "m.mis");
}

TEST(Build, VariablesOfEveryKind) {
  const auto m =
      ok("<VAR>\n{N=”x” TYPE=”int” VAL=”-3”}\n{N=”y” TYPE=”unsigned int” VAL=”2”}\n"
         "{N=\"temperatura\" TYPE=\"long double\" VAL=\"-1.5e10\"}\n</VAR>\n"
         "<VAR>{N=\"x\" TYPE=\"int\" VAL=\"-3\"}</VAR>\n"
         "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  ASSERT_EQ(m.variables.size(), 3u);
  EXPECT_EQ(m.variables[0].type, VarType::Int);
  EXPECT_EQ(std::get<std::int64_t>(m.variables[0].initial), -3);
  EXPECT_EQ(m.variables[1].type, VarType::UnsignedInt);
  EXPECT_EQ(m.variables[2].name, "temperatura");
  EXPECT_EQ(std::get<long double>(m.variables[2].initial), -1.5e10L);
  EXPECT_EQ(m.find_variable("y"), 1u);
  EXPECT_FALSE(m.find_variable("z"));
}

TEST(Build, TwoParallelActionsInOneManeuver) {
  const auto m =
      ok("<MMAN=\"clean\"><MAC=\"wait\" DURATION=\"5\"></MAC>"
         "<MAC=\"wait\" DURATION=\"1\"></MAC>"
         "<TTRANS=\"done\" ACTION=\"wait\" JPM=\"END\"></MMAN>");
  const auto actions = m.actions_of(m.maneuvers[0]);
  EXPECT_EQ(std::vector<Index>(actions.begin(), actions.end()), (std::vector<Index>{0, 1}));
  EXPECT_EQ(m.action_kinds.size(), 1u);  // one kind for both waits
  EXPECT_EQ(m.actions[0].kind, m.actions[1].kind);
  EXPECT_EQ(m.actions[1].maneuver, 0u);
}

TEST(Build, SubManeuversNumberedFromZeroWithInit) {
  const auto m =
      ok("<MMAN=\"survey\">\n<MAC=\"sub\" INIT=\"1\">\n"
         "<MMAN=\"leg0\"><TTRANS=\"always\" JPM=\"leg1\"></MMAN>\n"
         "<MMAN=\"leg1\"><MAC=\"sub\"><MMAN=\"deep\"><TTRANS=\"always\" JPM=\"END\"></MMAN></MAC>"
         "<TTRANS=\"done\" JPM=\"END\"></MMAN>\n"
         "</MAC>\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>");
  ASSERT_EQ(m.maneuvers.size(), 4u);
  const auto subs = m.sub_maneuvers_of(m.actions[0]);
  ASSERT_EQ(subs.size(), 2u);
  EXPECT_EQ(m.actions[0].init, 1u);
  EXPECT_EQ(m.maneuvers[subs[0]].path, "survey/leg0");
  EXPECT_EQ(m.maneuvers[subs[1]].path, "survey/leg1");
  EXPECT_EQ(m.maneuvers[subs[1]].depth, 1u);
  EXPECT_EQ(m.maneuvers[subs[1]].parent_action, 0u);
  const Maneuver& deep = m.maneuvers[3];
  EXPECT_EQ(deep.path, "survey/leg1/deep");
  EXPECT_EQ(deep.depth, 2u);
  EXPECT_EQ(deep.sequence, 0u);
  EXPECT_EQ(m.actions[1].init, 0u);  // INIT defaults to 0
  // The top-level sequence lists top-level maneuvers only.
  EXPECT_EQ(m.sequences[0].maneuvers, (std::vector<Index>{0}));
}

TEST(Build, JumpsResolveInnermostFirstThenOutward) {
  const auto m =
      ok("<MMAN=\"a\"><MAC=\"sub\">\n"
         "  <MMAN=\"b\"><TTRANS=\"always\" JPM=\"a\"></MMAN>\n"  // sibling a (inner), not top a
         "  <MMAN=\"a\"><TTRANS=\"always\" JPM=\"c\"></MMAN>\n"  // outward: top-level c
         "</MAC><TTRANS=\"done\" JPM=\"c\"></MMAN>\n"
         "<MMAN=\"c\"><TTRANS=\"always\" JPM=\"ABORT\"><TTRANS=\"failed\" JPM=\"c\"></MMAN>");
  const Index inner_a = m.sub_maneuvers_of(m.actions[0])[1];
  EXPECT_EQ(m.maneuvers[inner_a].path, "a/a");
  EXPECT_EQ(m.transitions[0].jump.kind, Jump::Kind::Maneuver);
  EXPECT_EQ(m.transitions[0].jump.maneuver, inner_a);
  EXPECT_EQ(m.maneuvers[m.transitions[1].jump.maneuver].path, "c");
  EXPECT_EQ(m.transitions[3].jump.kind, Jump::Kind::Abort);
  EXPECT_EQ(m.transitions[4].jump.maneuver, m.transitions[4].maneuver);  // to itself
}

TEST(Build, TimeExecAndExecOnlyTransitions) {
  const auto m =
      ok("<MMAN=\"a\">"
         "<TTRANS=\"low_light\" EXEC=\"1\" TIME=\"0.25\">"
         "<TTRANS=\"low_light\" EXEC=\"2\" JPM=\"END\" TIME=\"3\">"
         "<TTRANS=\"dark\">"
         "<TTRANS=\"dark\" EXEC=\"0\" JPM=\"a\" TIME=\"0.000001\">"
         "<TTRANS=\"always\" JPM=\"END\" TIME=\"1000000000\">"
         "</MMAN>",
         extended());
  ASSERT_EQ(m.transitions.size(), 5u);
  EXPECT_EQ(m.transitions[0].exec, ExecMode::WhenTrue);
  EXPECT_EQ(m.transitions[0].jump.kind, Jump::Kind::None);
  EXPECT_EQ(m.transitions[0].period, 250'000);
  EXPECT_TRUE(m.execute_of(m.transitions[0]));
  EXPECT_EQ(m.transitions[0].kind, m.transitions[1].kind);  // one kind per registry entry
  EXPECT_EQ(m.transition_kinds.size(), 3u);
  EXPECT_EQ(m.transitions[1].exec, ExecMode::WhenFalse);
  EXPECT_EQ(m.transitions[1].period, 3'000'000);
  EXPECT_EQ(m.transitions[2].exec, ExecMode::WhenTrue);  // the registered default
  EXPECT_EQ(m.transitions[3].exec, ExecMode::Never);     // EXEC overrides it
  EXPECT_EQ(m.transitions[3].period, 1);
  EXPECT_EQ(m.transitions[4].period, 1'000'000'000LL * 1'000'000);
  const auto list = m.transitions_of(m.maneuvers[0]);
  EXPECT_EQ(std::vector<Index>(list.begin(), list.end()), (std::vector<Index>{0, 1, 2, 3, 4}));
}

TEST(Build, ParallelSequences) {
  const auto m =
      ok("<MSEQ=\"route\"><MMAN=\"go\"><TTRANS=\"always\" JPM=\"back\"></MMAN>"
         "<MMAN=\"back\"><TTRANS=\"always\" JPM=\"go\"></MMAN></MSEQ>\n"
         "<MSEQ=\"arm\" INIT=\"place\"><MMAN=\"pick\"><TTRANS=\"always\" JPM=\"place\"></MMAN>"
         "<MMAN=\"place\"><TTRANS=\"always\" JPM=\"pick\"></MMAN></MSEQ>");
  ASSERT_EQ(m.sequences.size(), 2u);
  EXPECT_EQ(m.sequences[0].name, "route");
  EXPECT_EQ(m.sequences[0].init, 0u);
  EXPECT_EQ(m.sequences[1].name, "arm");
  EXPECT_EQ(m.sequences[1].maneuvers, (std::vector<Index>{2, 3}));
  EXPECT_EQ(m.sequences[1].init, 3u);
  EXPECT_EQ(m.maneuvers[3].sequence, 1u);
}

TEST(Build, ImplicitSequenceBesideExplicitOnes) {
  const auto m =
      ok("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>"
         "<MSEQ=\"s\"><MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN></MSEQ>"
         "<MMAN=\"c\"><TTRANS=\"always\" JPM=\"a\"></MMAN>");
  ASSERT_EQ(m.sequences.size(), 2u);
  EXPECT_EQ(m.sequences[0].name, "main");
  EXPECT_EQ(m.sequences[0].maneuvers, (std::vector<Index>{0, 2}));
  EXPECT_EQ(m.sequences[1].maneuvers, (std::vector<Index>{1}));
}

TEST(Build, SameNameInDifferentScopes) {
  // Sub-maneuver lists are scopes of their own.
  ok("<MMAN=\"a\"><MAC=\"sub\"><MMAN=\"x\"><TTRANS=\"always\" JPM=\"END\"></MMAN></MAC>"
     "<MAC=\"sub\"><MMAN=\"x\"><TTRANS=\"always\" JPM=\"END\"></MMAN></MAC></MMAN>"
     "<MMAN=\"x\"><TTRANS=\"always\" JPM=\"a\"></MMAN>");
}

TEST(Build, Utf8NamesAndAliases) {
  const auto m =
      ok("<MMAN=\"manobra_ç\"><MAC=\"túnel\"></MAC><MAC=\"recta\" LENGTH=\"3\"></MAC>"
         "<TTRANS=\"always\" JPM=\"manobra_ç\"></MMAN>",
         extended());
  EXPECT_EQ(m.actions[0].name, "tunnel");
  EXPECT_EQ(m.actions[0].written_as, "túnel");
  EXPECT_EQ(m.actions[1].name, "straight");
  EXPECT_EQ(m.actions[1].written_as, "recta");
}

TEST(Build, DiagnosticLineFormat) {
  Diagnostic d;
  d.code = Code::TJPM;
  d.where = Location{"a.mis", 3, 7};
  d.message = "JPM \"x\": no such maneuver";
  EXPECT_EQ(format_diagnostic(d), "<TJPM> a.mis:3:7: JPM \"x\": no such maneuver");
  d.included_from = {{"b.mis", 2, 1}, {"top.mis", 9, 3}};
  EXPECT_EQ(format_diagnostic(d),
            "<TJPM> a.mis:3:7: JPM \"x\": no such maneuver (included from b.mis:2:1, "
            "top.mis:9:3)");
  // A file name that is not UTF-8: the byte as \xHH, the line stays text.
  d.where.file = "b\xe9.mis";
  d.included_from = {{"top\xff.mis", 9, 3}};
  EXPECT_EQ(format_diagnostic(d),
            "<TJPM> b\\xE9.mis:3:7: JPM \"x\": no such maneuver (included from top\\xFF.mis:9:3)");
  EXPECT_EQ(code_tag(Code::LF), "<LF>");
  EXPECT_EQ(code_tag(Code::CM), "<CM>");
  EXPECT_EQ(code_tag(Code::R), "<R>");
  EXPECT_EQ(code_tag(Code::AV), "<AV>");
}

TEST(Build, SameInputSameModel) {
  const std::string text =
      "<VAR>{N=\"n\" TYPE=\"int\" VAL=\"1\"}</VAR><MMAN=\"a\"><MAC=\"set\" VAR=\"n\" VAL=\"2\">"
      "</MAC><TTRANS=\"var\" VAR=\"n\" OP=\"==\" VALUE=\"2\" JPM=\"END\"></MMAN>";
  const auto a = ok(text);
  const auto b = ok(text);
  ASSERT_EQ(a.transitions.size(), b.transitions.size());
  const auto pa = a.params_of(a.transitions[0]);
  const auto pb = b.params_of(b.transitions[0]);
  ASSERT_EQ(pa.size(), 3u);
  ASSERT_EQ(pb.size(), 3u);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].name, pb[i].name);
    EXPECT_EQ(pa[i].where, pb[i].where);
  }
}

TEST(Build, ACopyOfTheModelOutlivesTheOriginal) {
  std::optional<MissionModel> original =
      ok("<MMAN=\"first\"><MAC=\"sub\"><MMAN=\"inner\"><MAC=\"wait\" DURATION=\"1.5\"></MAC>"
         "<TTRANS=\"done\" JPM=\"END\"></MMAN></MAC><TTRANS=\"done\" JPM=\"END\"></MMAN>");
  const MissionModel copy = *original;
  original.reset();
  ASSERT_EQ(copy.maneuvers.size(), 2u);
  EXPECT_EQ(copy.maneuvers[1].path, "first/inner");
  EXPECT_EQ(copy.params_of(copy.actions[1])[0].literal, "1.5");
  EXPECT_EQ(copy.actions[1].written_as, "wait");
  EXPECT_TRUE(copy.factory_of(copy.actions[1]));
}

}  // namespace
}  // namespace manobra::mission::test
