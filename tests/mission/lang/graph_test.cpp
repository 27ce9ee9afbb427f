// The mission graph in DOT and Mermaid.
#include "manobra/mission/graph.h"

#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

constexpr std::string_view kMission =
    "<MSEQ=\"route\"><MMAN=\"go\"><MAC=\"sub\"><MMAN=\"leg\"><TTRANS=\"always\" JPM=\"END\">"
    "</MMAN></MAC><TTRANS=\"done\" JPM=\"back\" TIME=\"0.5\"><TTRANS=\"low_light\" EXEC=\"1\" "
    "TIME=\"2\"></MMAN><MMAN=\"back\"><TTRANS=\"failed\" JPM=\"ABORT\"></MMAN></MSEQ>"
    "<MSEQ=\"arm\"><MMAN=\"pick\"><MAC=\"wait\" DURATION=\"1\"></MAC>"
    "<TTRANS=\"done\" JPM=\"END\"></MMAN></MSEQ>";

TEST(Graph, DotIsExact) {
  const auto m = ok(kMission, extended());
  EXPECT_EQ(mission_graph(m, GraphFormat::Dot),
            R"(digraph mission {
  rankdir=TB;
  compound=true;
  newrank=true;
  node [shape=box, style=rounded, fontname="Helvetica"];
  edge [fontname="Helvetica", fontsize=10];
  subgraph cluster_s0 {
    label="sequence route";
    style=dashed;
    s0_start [label="", shape=point, width=0.15];
    subgraph cluster_c0 {
      label="go";
      style=solid;
      m0 [label="go\nsub\n[low_light, every 2 s, EXEC 1]"];
      subgraph cluster_a0 {
        label="sub";
        style=dotted;
        a0_start [label="", shape=point, width=0.15];
        m1 [label="leg"];
        a0_end [label="END", shape=doublecircle, fontsize=9];
      }
    }
    m2 [label="back"];
  }
  subgraph cluster_s1 {
    label="sequence arm";
    style=dashed;
    s1_start [label="", shape=point, width=0.15];
    m3 [label="pick\nwait DURATION=\"1\""];
    s1_end [label="END", shape=doublecircle, fontsize=9];
  }
  abort [label="ABORT", shape=octagon, color=red, fontcolor=red];
  s0_start -> m0 [label=""];
  a0_start -> m1 [label=""];
  m1 -> a0_end [label="always"];
  m0 -> m2 [label="done\nevery 0.5 s"];
  m2 -> abort [label="failed", color=red];
  s1_start -> m3 [label=""];
  m3 -> s1_end [label="done"];
}
)");
}

TEST(Graph, MermaidHasTheSameShape) {
  const auto m = ok(kMission, extended());
  const auto g = mission_graph(m, GraphFormat::Mermaid);
  EXPECT_TRUE(g.starts_with("flowchart TB\n"));
  for (const char* part :
       {"subgraph s0[\"sequence route\"]", "subgraph c0[\"go\"]", "subgraph a0[\"sub\"]",
        "m0[\"go<br/>sub<br/>[low_light, every 2 s, EXEC 1]\"]", "s0_start((start))",
        "m0 -->|\"done, every 0.5 s\"| m2", "m2 -->|\"failed\"| abort", "abort{{\"ABORT\"}}",
        "s1_end([END])", "s0_start --> m0"})
    EXPECT_NE(g.find(part), std::string::npos) << part << "\n" << g;
}

TEST(Graph, EscapesQuotesAndIsDeterministic) {
  const std::string text = "<MMAN=“say \"hi\" \\ x”><TTRANS=\"always\" JPM=\"END\"></MMAN>";
  const auto m = ok(text);
  ASSERT_EQ(m.maneuvers[0].name, "say \"hi\" \\ x");
  const auto dot = mission_graph(m, GraphFormat::Dot);
  EXPECT_NE(dot.find(R"(m0 [label="say \"hi\" \\ x"];)"), std::string::npos) << dot;
  EXPECT_EQ(dot, mission_graph(ok(text), GraphFormat::Dot));
  EXPECT_NE(mission_graph(m, GraphFormat::Mermaid).find(R"(m0["say #quot;hi#quot; \ x"])"),
            std::string::npos);
}

TEST(Graph, AManeuverThatIsNeverEnteredIsDrawnDashedAndSaysSo) {
  const auto m =
      ok("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"
         "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n");
  const auto dot = mission_graph(m, GraphFormat::Dot);
  EXPECT_NE(dot.find(R"(m0 [label="a"];)"), std::string::npos) << dot;
  EXPECT_NE(dot.find(R"x(m1 [label="b\n(never entered)", style="rounded,dashed", color=gray50, )x"
                     R"(fontcolor=gray40];)"),
            std::string::npos)
      << dot;
  const auto mermaid = mission_graph(m, GraphFormat::Mermaid);
  EXPECT_NE(mermaid.find(R"x(m1["b<br/>(never entered)"]:::never)x"), std::string::npos) << mermaid;
  EXPECT_NE(mermaid.find("classDef never"), std::string::npos);
  EXPECT_EQ(mission_graph(ok("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>"),
                          GraphFormat::Mermaid)
                .find("classDef"),
            std::string::npos);
}

TEST(Graph, ParametersShowAsKeyQuotedValue) {
  const auto m =
      ok("<VAR>{N=\"x\" TYPE=\"int\" VAL=\"0\"}</VAR><MMAN=\"a\">"
         "<TTRANS=\"var\" VAR=\"x\" OP=\"<=\" VALUE=\"-2.5\" JPM=\"END\"></MMAN>");
  EXPECT_NE(
      mission_graph(m, GraphFormat::Dot).find(R"(label="var VAR=\"x\" OP=\"<=\" VALUE=\"-2.5\"")"),
      std::string::npos)
      << mission_graph(m, GraphFormat::Dot);
}

TEST(Graph, SecondsText) {
  EXPECT_EQ(seconds_text(1'500'000), "1.5");
  EXPECT_EQ(seconds_text(2'000'000), "2");
  EXPECT_EQ(seconds_text(1), "0.000001");
}

}  // namespace
}  // namespace manobra::mission::test
