#include "manobra/support/tree.h"

#include <gtest/gtest.h>

namespace manobra::support {
namespace {

TEST(Tree, KeepsKindsTextsAndPlaces) {
  const auto t = parse_tree("a: 1\nlist:\n  - x\n  - {k: v}\nempty:\n", "f.yaml");
  ASSERT_TRUE(t);
  const Node& root = *t;
  ASSERT_TRUE(root.is_map());
  EXPECT_EQ(root.size(), 3u);
  EXPECT_EQ(root["a"].scalar(), "1");
  EXPECT_EQ(root["a"].mark().line, 1);
  EXPECT_EQ(root["a"].mark().column, 4);
  const Node& list = root["list"];
  ASSERT_TRUE(list.is_sequence());
  EXPECT_EQ(list[0].scalar(), "x");
  EXPECT_EQ(list[0].mark().line, 3);
  EXPECT_EQ(list[1]["k"].scalar(), "v");
  EXPECT_TRUE(root["empty"].is_null());
  EXPECT_TRUE(root["empty"].defined());
  EXPECT_EQ(root.entries()[1].key.scalar(), "list");
}

TEST(Tree, MissingKeysAndIndicesAreUndefinedWithoutAPlace) {
  const auto t = parse_tree("a: [1]\n", "f.yaml");
  ASSERT_TRUE(t);
  EXPECT_FALSE((*t)["b"]);
  EXPECT_EQ((*t)["b"].mark().line, 0);
  EXPECT_FALSE((*t)["a"][5]);
  EXPECT_FALSE((*t)["a"]["x"]);
  EXPECT_EQ((*t)["b"]["c"].kind(), Node::Kind::Undefined);
}

TEST(Tree, EmptyDocumentIsNull) {
  const auto t = parse_tree("", "f.yaml");
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->is_null());
}

TEST(Tree, JsonReadsAsYaml) {
  const auto t = parse_tree(R"({"a": [1, 2.5], "b": {"c": "d"}})", "f.json");
  ASSERT_TRUE(t);
  EXPECT_EQ((*t)["a"][1].scalar(), "2.5");
  EXPECT_EQ((*t)["b"]["c"].scalar(), "d");
}

TEST(Tree, SyntaxErrorIsLocated) {
  const auto t = parse_tree("a: 1\nb: [2, 3\n", "f.yaml");
  ASSERT_FALSE(t);
  ASSERT_EQ(t.error().size(), 1u);
  EXPECT_EQ(t.error()[0].file, "f.yaml");
  EXPECT_GT(t.error()[0].line, 1);
}

TEST(Tree, EveryDuplicateKeyIsAnErrorAtItsPlace) {
  const auto t = parse_tree("a: 1\nb: 2\na: 3\nm:\n  x: 1\n  x: 2\n", "f.yaml");
  ASSERT_FALSE(t);
  ASSERT_EQ(t.error().size(), 2u);
  EXPECT_EQ(format_error(t.error()[0]), "f.yaml:3:1: duplicate key \"a\" (first at line 1)");
  EXPECT_EQ(format_error(t.error()[1]), "f.yaml:6:3: duplicate key \"x\" (first at line 5)");
}

TEST(Tree, AliasBombIsRefusedNotExpanded) {
  // Nine levels of ten aliases each: 10^9 nodes if expanded.
  std::string doc = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    doc += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) doc += (k ? ", *a" : "*a") + std::to_string(i - 1);
    doc += "]\n";
  }
  const auto t = parse_tree(doc, "bomb.yaml");
  ASSERT_FALSE(t);
  EXPECT_NE(t.error()[0].message.find("more than 1000000 nodes"), std::string::npos);
}

}  // namespace
}  // namespace manobra::support
