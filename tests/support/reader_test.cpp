#include "manobra/support/reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "temp_dir.h"

namespace manobra::support {
namespace {

Node tree(const std::string& text) {
  auto t = parse_tree(text, "s.yaml");
  EXPECT_TRUE(t) << (t ? "" : format_errors(t.error()));
  return t ? *t : Node();
}

std::vector<std::string> messages(const Reader& r) {
  std::vector<std::string> out;
  for (const auto& e : r.errors()) out.push_back(format_error(e));
  return out;
}

TEST(Reader, DecodesNumbersAndBooleansAsYamlDoes) {
  EXPECT_EQ(decode_number("1e3"), 1000.0);
  EXPECT_EQ(decode_number("-0.5"), -0.5);
  EXPECT_TRUE(std::isinf(*decode_number(".inf")));
  EXPECT_FALSE(decode_number("1,5"));
  EXPECT_FALSE(decode_number("abc"));
  EXPECT_EQ(decode_boolean("yes"), true);
  EXPECT_EQ(decode_boolean("False"), false);
  EXPECT_FALSE(decode_boolean("2"));
}

TEST(Reader, CollectsEveryErrorOfAFileInOnePass) {
  const Node n = tree("a: x\nb: -1\nc: maybe\nd: 1.5\ne: ''\nf: [1, 2]\nzz: 1\n");
  Reader r("s.yaml");
  EXPECT_FALSE(r.check_keys(n, {"a", "b", "c", "d", "e", "f"}, "the spec"));
  EXPECT_FALSE(r.number(n["a"], "a"));
  EXPECT_FALSE(r.positive(n["b"], "b"));
  EXPECT_FALSE(r.boolean(n["c"], "c"));
  EXPECT_FALSE(r.unsigned_int(n["d"], "d"));
  EXPECT_FALSE(r.text(n["e"], "e"));
  EXPECT_FALSE(r.numbers(n["f"], 3, "f", "x, y, z"));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(messages(r), (std::vector<std::string>{
                             "s.yaml:7:1: unknown key \"zz\" in the spec (known: a, b, c, d, e, f)",
                             "s.yaml:1:4: a must be a number",
                             "s.yaml:2:4: b must be greater than 0 (got -1)",
                             "s.yaml:3:4: c must be true or false",
                             "s.yaml:4:4: d must be a whole number ≥ 0 (got \"1.5\")",
                             "s.yaml:5:4: e must be a non-empty text",
                             "s.yaml:6:4: f must be a list of 3 numbers [x, y, z]",
                         }));
}

TEST(Reader, ReadsGoodValues) {
  const Node n = tree("a: 2.5\nb: 3\nc: on\nd: 18446744073709551615\nt: [x, y]\nf: [1, 2, 3]\n");
  Reader r("s.yaml");
  EXPECT_EQ(r.number(n["a"], "a"), 2.5);
  EXPECT_EQ(r.positive(n["b"], "b"), 3.0);
  EXPECT_EQ(r.boolean(n["c"], "c"), true);
  EXPECT_EQ(r.unsigned_int(n["d"], "d"), 18446744073709551615ull);
  EXPECT_EQ(r.texts(n["t"], "t"), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(r.texts(n["a"], "a"), (std::vector<std::string>{"2.5"}));
  EXPECT_EQ(r.numbers(n["f"], 3, "f", ""), (std::vector<double>{1, 2, 3}));
  EXPECT_TRUE(r.ok()) << format_errors(r.errors());
}

TEST(Reader, NumbersRefuseWhatIsNotFinite) {
  const Node n = tree("a: .inf\nb: .nan\nc: 1e999\nd: 18446744073709551616\n");
  Reader r("s.yaml");
  EXPECT_FALSE(r.number(n["a"], "a"));
  EXPECT_FALSE(r.number(n["b"], "b"));
  EXPECT_FALSE(r.number(n["c"], "c"));
  EXPECT_FALSE(r.unsigned_int(n["d"], "d"));
  EXPECT_EQ(r.errors().size(), 4u);
}

TEST(Reader, AMissingNodeIsAnErrorWithoutAPlace) {
  const Node n = tree("a: 1\n");
  Reader r("s.yaml");
  EXPECT_FALSE(r.number(n["b"], "b"));
  EXPECT_EQ(messages(r), std::vector<std::string>{"s.yaml: b must be a number"});
}

TEST(Reader, ExistingFilesResolveAgainstTheBase) {
  test::TempDir dir("reader");
  test::write_file(dir.path() / "m.mis", "x");
  const Node n = tree("a: m.mis\nb: nope.mis\n");
  Reader r("s.yaml", dir.path());
  EXPECT_EQ(r.existing_file(n["a"], "mission"), (dir.path() / "m.mis").string());
  EXPECT_FALSE(r.existing_file(n["b"], "mission"));
  ASSERT_EQ(r.errors().size(), 1u);
  EXPECT_NE(r.errors()[0].message.find("mission \"nope.mis\": no such file"), std::string::npos);
}

}  // namespace
}  // namespace manobra::support
