// The reader: lexing and parsing one file into elements with places; every reading error.
#include <gtest/gtest.h>

#include "manobra/mission/syntax.h"

namespace manobra::mission::syntax {
namespace {

struct Parsed {
  File file;
  Diagnostics diags;
};

Parsed read(std::string_view text, ParseLimits limits = {}) {
  Parsed p;
  p.file = parse(text, "f.mis", limits, p.diags);
  return p;
}

std::string lines(const Diagnostics& ds) {
  std::string s;
  for (const auto& d : ds) s += format_diagnostic(d) + "\n";
  return s;
}

std::vector<std::uint32_t> list(Siblings s) {
  std::vector<std::uint32_t> v;
  for (const auto i : s) v.push_back(i);
  return v;
}

void expect_one(std::string_view text, Code code, std::uint32_t line, std::uint32_t col,
                std::string_view part) {
  const auto p = read(text);
  ASSERT_EQ(p.diags.size(), 1u) << lines(p.diags);
  EXPECT_EQ(p.diags[0].code, code) << lines(p.diags);
  EXPECT_EQ(p.diags[0].where.line, line) << lines(p.diags);
  EXPECT_EQ(p.diags[0].where.column, col) << lines(p.diags);
  EXPECT_NE(p.diags[0].message.find(part), std::string::npos) << lines(p.diags);
  EXPECT_EQ(p.diags[0].where.file, "f.mis");
}

TEST(Reader, SeedSyntaxWithTypographicQuotes) {
  const auto p = read(
      "<VAR>\n{N=”x” TYPE=”int” VAL=”-3”}\n{N=“y” TYPE=\"unsigned int\" VAL=”2”}\n</VAR>\n"
      "<MMAN=”nome_m”>\n<MAC=”nome_acção” INIT=”0”>\n</MAC>\n"
      "<TTRANS=”nome_t” JPM=”manobra” TIME=”em segundos”>\n<LFILE=”nome_ficheiro”>\n</MMAN>\n");
  ASSERT_TRUE(p.diags.empty()) << lines(p.diags);
  const auto roots = list(p.file.roots());
  ASSERT_EQ(roots.size(), 2u);
  const Element& var = p.file.elements[roots[0]];
  EXPECT_EQ(var.kind, Kind::Var);
  const auto vars = list(p.file.children(var));
  ASSERT_EQ(vars.size(), 2u);
  const Element& y = p.file.elements[vars[1]];
  EXPECT_EQ(y.kind, Kind::VarEntry);
  const auto ya = p.file.attributes_of(y);
  ASSERT_EQ(ya.size(), 3u);
  EXPECT_EQ(ya[0].value, "y");
  EXPECT_EQ(ya[1].value, "unsigned int");
  const Element& man = p.file.elements[roots[1]];
  EXPECT_EQ(man.kind, Kind::Maneuver);
  EXPECT_EQ(man.name, "nome_m");
  EXPECT_EQ(man.where, (Pos{5, 1}));
  EXPECT_EQ(man.name_at, (Pos{5, 8}));
  const auto kids = list(p.file.children(man));
  ASSERT_EQ(kids.size(), 3u);
  const Element& mac = p.file.elements[kids[0]];
  EXPECT_EQ(mac.name, "nome_acção");
  const auto ma = p.file.attributes_of(mac);
  ASSERT_EQ(ma.size(), 1u);
  EXPECT_EQ(ma[0].key, "INIT");
  // Columns count code points: “nome_acção” is 12 of them, then a blank.
  EXPECT_EQ(ma[0].key_at, (Pos{6, 19}));
  EXPECT_EQ(p.file.elements[kids[1]].kind, Kind::Transition);
  EXPECT_EQ(p.file.elements[kids[2]].kind, Kind::Include);
  EXPECT_EQ(p.file.elements[kids[2]].name, "nome_ficheiro");
}

TEST(Reader, QuotesPairAsWritten) {
  // A straight quote may hold typographic ones and the other way round.
  const auto p = read("<MMAN=\"a”b\"></MMAN><MMAN=“c\"d”></MMAN>");
  ASSERT_TRUE(p.diags.empty()) << lines(p.diags);
  EXPECT_EQ(p.file.elements[0].name, "a”b");
  EXPECT_EQ(p.file.elements[1].name, "c\"d");
}

TEST(Reader, CrlfCommentsBlanksAndBom) {
  const auto p = read(
      "\xEF\xBB\xBF<!-- a comment\r\n over lines -->\r\n\t<MMAN = \"a\" >\r\n  <!-- x -->"
      "<MAC=\"wait\"\r\n DURATION=\"1\"></MAC>\r\n</MMAN >\r\n");
  ASSERT_TRUE(p.diags.empty()) << lines(p.diags);
  const Element& man = p.file.elements[0];
  EXPECT_EQ(man.where, (Pos{3, 2}));
  const Element& mac = p.file.elements[1];
  EXPECT_EQ(mac.where, (Pos{4, 13}));
  EXPECT_EQ(p.file.attributes_of(mac)[0].key_at, (Pos{5, 2}));
  EXPECT_EQ(p.file.attributes_of(mac)[0].value_at, (Pos{5, 12}));
}

TEST(Reader, Utf8NamesAndColumnsInCodePoints) {
  const auto p = read("<MMAN=\"açãoé\"><TTRANS=\"always\" JPM=\"ñ\"></MMAN>");
  ASSERT_TRUE(p.diags.empty()) << lines(p.diags);
  EXPECT_EQ(p.file.elements[1].where, (Pos{1, 15}));
  EXPECT_EQ(p.file.attributes_of(p.file.elements[1])[0].value_at, (Pos{1, 37}));
}

TEST(Reader, FragmentsParseAlone) {
  const auto p = read("<TTRANS=\"always\" JPM=\"a\">\n<TTRANS=\"done\" JPM=\"b\">\n");
  EXPECT_TRUE(p.diags.empty()) << lines(p.diags);
  EXPECT_EQ(list(p.file.roots()).size(), 2u);
}

TEST(ReaderErrors, InvalidCharacters) {
  expect_one(std::string_view("<MMAN=\"a\">\n \0</MMAN>", 20), Code::LF, 2, 2, "NUL");
  expect_one("<MMAN=\"a\">\x01</MMAN>", Code::LF, 1, 11, "U+0001");
  expect_one("<MMAN=\"a\">\x7F</MMAN>", Code::LF, 1, 11, "U+007F");
  expect_one("<MMAN=\"é\">\xC2\x85</MMAN>", Code::LF, 1, 11, "U+0085");
  expect_one("<MMAN=\"a\xFF\"></MMAN>", Code::LF, 1, 9, "0xFF");
  expect_one("<MMAN=\"a\xC3\"></MMAN>", Code::LF, 1, 9, "0xC3");
  expect_one("<MMAN=\"\xE0\x80\x80\"></MMAN>", Code::LF, 1, 8, "0xE0");  // overlong
  expect_one("<MMAN=\"\xED\xA0\x80\"></MMAN>", Code::LF, 1, 8, "0xED");  // surrogate
  expect_one("<MMAN=\"a\">\r</MMAN>", Code::LF, 1, 11, "carriage return");
}

TEST(ReaderErrors, InvalidCharactersAreCappedPerFile) {
  const auto p = read(std::string(100, '\x01'));
  EXPECT_EQ(p.diags.size(), 20u);  // control characters separate like blanks
  EXPECT_NE(p.diags[19].message.find("not reported"), std::string::npos);
}

TEST(ReaderErrors, Tags) {
  expect_one("<MMAN=\"a\"></MMAN>\n<FOO=\"x\">", Code::LF, 2, 1, "unknown tag <FOO>");
  expect_one("<mman=\"a\">", Code::LF, 1, 1, "tags are written in capitals: MMAN");
  expect_one("< MMAN=\"a\">", Code::LF, 1, 1, "'<' must begin a tag");
  expect_one("<MMAN=\"a\"></FOO></MMAN>", Code::LF, 1, 11, "unknown tag </FOO>");
  expect_one("<MMAN=\"a\">\n<TTRANS=\"always\" JPM=\"a\"></TTRANS></MMAN>", Code::LF, 2, 26,
             "TTRANS has no closing tag");
  expect_one("<MMAN=\"a\"></MMAN x>", Code::LF, 1, 11, "expected '>'");
  expect_one("<MMAN=\"a\">\n<MAC=\"wait\" DURATION=\"1\"\n</MMAN>", Code::LF, 2, 1,
             "unterminated tag");
  expect_one("<MMAN=\"a\" <MAC=\"x\"></MAC></MMAN>", Code::LF, 1, 1, "unterminated tag");
  expect_one("<MMAN=a></MMAN>", Code::LF, 1, 7, "must be quoted");
  expect_one("<MMAN=\"a\"><MAC=\"wait\" DURATION></MAC></MMAN>", Code::LF, 1, 23, "needs a value");
  expect_one("<MMAN=\"a\"><MAC=\"wait\" 9=\"1\"></MAC></MMAN>", Code::LF, 1, 23,
             "expected an attribute");
  expect_one("<MMAN=\"a\"><MAC=\"wait\" D=\"1\" D=\"2\"></MAC></MMAN>", Code::LF, 1, 29,
             "attribute D given twice");
  expect_one("<MMAN=\"a\" MMAN=\"b\"></MMAN>", Code::LF, 1, 11, "attribute MMAN given twice");
  expect_one("<MMAN>\n</MMAN>", Code::LF, 1, 1, "<MMAN> needs its value");
  expect_one("<VAR N=\"x\"></VAR>", Code::LF, 1, 1, "<VAR> takes no attributes");
}

TEST(ReaderErrors, StringsAndComments) {
  expect_one("<MMAN=\"a>\n</MMAN>", Code::LF, 1, 7, "unterminated string");
  expect_one("<MMAN=“a>\n</MMAN>", Code::LF, 1, 7, "unterminated string");
  expect_one("<MMAN=\"a\"></MMAN>\n<!-- never closed\n", Code::LF, 2, 1, "unterminated comment");
}

TEST(ReaderErrors, TextOutsideTags) {
  expect_one("<MMAN=\"a\">\n  hello world\n</MMAN>", Code::LF, 2, 3, "unexpected text");
  expect_one("<MMAN=\"a\">></MMAN>", Code::LF, 1, 11, "unexpected text");
}

TEST(ReaderErrors, Nesting) {
  expect_one("<MMAN=\"a\">\n<MAC=\"sub\">\n</MMAN>", Code::LF, 2, 1,
             "<MAC=\"sub\"> is not closed: expected </MAC> before </MMAN> at 3:1");
  expect_one("<MMAN=\"a\"></MMAN>\n</MAC>", Code::LF, 2, 1, "</MAC> closes nothing");
  expect_one("<MMAN=\"a\">\n<MAC=\"sub\"></MAC>", Code::LF, 1, 1,
             "<MMAN=\"a\"> is not closed: expected </MMAN>");
  expect_one("<MMAN=\"a\"><MMAN=\"b\"></MMAN></MMAN>", Code::LF, 1, 11,
             "a maneuver cannot stand inside a maneuver");
  expect_one("<MMAN=\"a\"><MAC=\"sub\"><TTRANS=\"always\" JPM=\"a\"></MAC></MMAN>", Code::LF, 1, 22,
             "cannot stand inside an action");
  expect_one("<MSEQ=\"s\"><MSEQ=\"t\"></MSEQ></MSEQ>", Code::LF, 1, 11,
             "<MSEQ> stands only at the top level");
  expect_one("<MSEQ=\"s\"><MAC=\"wait\"></MAC></MSEQ>", Code::LF, 1, 11,
             "cannot stand directly in a sequence");
  expect_one("{N=\"x\" TYPE=\"int\" VAL=\"1\"}", Code::LF, 1, 1, "entry stands only inside <VAR>");
  expect_one("<VAR>\n{N=\"x\" TYPE=\"int\" VAL=\"1\"}\n<MMAN=\"a\"></MMAN>", Code::LF, 3, 1,
             "missing </VAR> before <MMAN>");
}

TEST(ReaderErrors, ManyErrorsInOnePass) {
  const auto p = read("<FOO>\n<MMAN=a>\n<MMAN=\"x\"></MAC>\n</MMAN>\n<BAR>");
  ASSERT_EQ(p.diags.size(), 4u) << lines(p.diags);
  EXPECT_EQ(p.diags[0].where.line, 1u);
  EXPECT_EQ(p.diags[1].where.line, 2u);
  EXPECT_EQ(p.diags[2].where.line, 3u);
  EXPECT_EQ(p.diags[3].where.line, 5u);
}

TEST(ReaderLimits, DeepNestingIsACleanCmWithoutRecursion) {
  std::string text;
  const int levels = 100000;
  for (int i = 0; i < levels; ++i) text += "<MMAN=\"m\"><MAC=\"sub\">";
  for (int i = 0; i < levels; ++i) text += "</MAC></MMAN>";
  const auto p = read(text);
  ASSERT_EQ(p.diags.size(), 1u) << lines(p.diags);
  EXPECT_EQ(p.diags[0].code, Code::CM);
  EXPECT_EQ(p.diags[0].where, (Location{"f.mis", 1, 1 + 64 * 21}));
  EXPECT_NE(p.diags[0].message.find("deeper than 128"), std::string::npos);
  EXPECT_EQ(p.file.elements.size(), 128u);
}

TEST(ReaderLimits, ElementsAndAttributes) {
  ParseLimits l;
  l.max_elements = 3;
  auto p = read("<MMAN=\"a\"></MMAN><MMAN=\"b\"></MMAN><MMAN=\"c\"></MMAN><MMAN=\"d\"></MMAN>", l);
  ASSERT_EQ(p.diags.size(), 1u) << lines(p.diags);
  EXPECT_EQ(p.diags[0].code, Code::CM);
  EXPECT_EQ(p.diags[0].where.column, 52u);
  l = {};
  l.max_attributes = 2;
  p = read("<MMAN=\"a\"><MAC=\"x\" A=\"1\" B=\"2\" C=\"3\" D=\"4\"></MAC></MMAN>", l);
  ASSERT_EQ(p.diags.size(), 1u) << lines(p.diags);
  EXPECT_EQ(p.diags[0].code, Code::CM);
  EXPECT_EQ(p.diags[0].where.column, 32u);
  EXPECT_EQ(p.file.attributes_of(p.file.elements[1]).size(), 2u);
}

TEST(ReaderLimits, DiagnosticsAreCapped) {
  ParseLimits l;
  l.max_diagnostics = 10;
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "<X>";
  const auto p = read(text, l);
  ASSERT_EQ(p.diags.size(), 11u);
  EXPECT_EQ(p.diags.back().code, Code::CM);
}

}  // namespace
}  // namespace manobra::mission::syntax
