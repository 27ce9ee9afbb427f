#include "manobra/support/text.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>

#include "manobra/support/json.h"

namespace manobra::support {
namespace {

TEST(Text, Fnv1aMatchesTheReferenceVectors) {
  // The FNV-1a 64 test vectors of the algorithm's authors.
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(hex64(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
  EXPECT_EQ(hex64(1), "0000000000000001");
}

// hash64 keys prepared maps by content: every byte and the length count, and its values are
// fixed (a prepared file written on one machine keeps its name on another).
TEST(Text, Hash64SeesEveryByteAndIsStable) {
  std::mt19937_64 rng(5);
  std::string bytes(1000, '\0');
  for (auto& c : bytes) c = static_cast<char>(rng());
  std::set<std::uint64_t> seen;
  for (std::size_t n = 0; n <= 100; ++n) seen.insert(hash64(std::string_view(bytes).substr(0, n)));
  EXPECT_EQ(seen.size(), 101u);
  const std::uint64_t whole = hash64(bytes);
  for (std::size_t i = 0; i < bytes.size(); i += 7) {
    for (int bit = 0; bit < 8; bit += 3) {
      std::string flipped = bytes;
      flipped[i] = static_cast<char>(flipped[i] ^ (1 << bit));
      ASSERT_NE(hash64(flipped), whole) << i << " " << bit;
    }
  }
  EXPECT_EQ(hash64(std::string(64, '\0')), hash64(std::string(64, '\0')));
  EXPECT_NE(hash64(std::string(64, '\0')), hash64(std::string(65, '\0')));
  EXPECT_EQ(hex64(hash64("")), "9090306c6e91ed59");
  EXPECT_EQ(hex64(hash64("manobra prepared map")), "f5fd134482fb6eb3");
}

TEST(Text, Joins) {
  EXPECT_EQ(join({}, ", "), "");
  EXPECT_EQ(join({"a"}, ", "), "a");
  EXPECT_EQ(join({"a", "b", "c"}, ", "), "a, b, c");
}

TEST(Text, XmlEscapeEscapesMarkupAndDropsForbiddenControls) {
  EXPECT_EQ(xml_escape(R"(<a href="x">&'</a>)"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&apos;&lt;/a&gt;");
  EXPECT_EQ(xml_escape("a\x01\x1f"
                       "b\tc\nd\re"),
            "ab\tc\nd\re");
  EXPECT_EQ(xml_escape("túnel"), "túnel");
}

TEST(Text, NonUtf8BytesAreEscapedOneByOne) {
  EXPECT_EQ(escape_non_utf8("túnel ✓ 𝄞"), "túnel ✓ 𝄞");  // 2-, 3- and 4-byte forms kept
  EXPECT_EQ(escape_non_utf8("a\xff"
                            "b"),
            "a\\xFFb");
  EXPECT_EQ(escape_non_utf8("t\xc3"), "t\\xC3");                           // cut inside a character
  EXPECT_EQ(escape_non_utf8("\xc0\x80"), "\\xC0\\x80");                    // overlong NUL
  EXPECT_EQ(escape_non_utf8("\xed\xa0\x80"), "\\xED\\xA0\\x80");           // a surrogate
  EXPECT_EQ(escape_non_utf8("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(escape_non_utf8("\xe2\x9c"), "\\xE2\\x9C");
  EXPECT_TRUE(is_utf8(""));
  EXPECT_FALSE(is_utf8("\x80"));
  EXPECT_EQ(xml_escape("<\xff>"), "&lt;\\xFF&gt;");
}

TEST(Text, Utf8ValidationAgreesWithNlohmannOnRandomBytes) {
  // nlohmann's strict writer validates UTF-8 by RFC 3629 on its own: the two must agree, and the
  // escaped text must always be accepted.
  std::mt19937 rng(7);
  const std::string pieces[] = {"a",    "é",    "✓",    "𝄞",    "\x80", "\xbf", "\xc0", "\xc3",
                                "\xe0", "\xed", "\xf0", "\xf4", "\xf5", "\xff", "\xa0", "\x90"};
  for (int n = 0; n < 20000; ++n) {
    std::string s;
    const int len = static_cast<int>(rng() % 6);
    for (int i = 0; i < len; ++i) s += pieces[rng() % std::size(pieces)];
    bool accepted = true;
    try {
      (void)nlohmann::json(s).dump();
    } catch (const nlohmann::json::type_error&) {
      accepted = false;
    }
    ASSERT_EQ(is_utf8(s), accepted)
        << nlohmann::json(s).dump(-1, ' ', true, nlohmann::json::error_handler_t::replace);
    EXPECT_NO_THROW((void)nlohmann::json(escape_non_utf8(s)).dump());
  }
}

TEST(Text, DumpJsonEscapesStringsAndKeys) {
  const nlohmann::json j = {{"file\xff", "a\xfe"}, {"list", {"ok", "\xc3"}}};
  const std::string text = dump_json(j, -1);
  EXPECT_EQ(text, R"({"file\\xFF":"a\\xFE","list":["ok","\\xC3"]})");
  EXPECT_EQ(nlohmann::json::parse(text)["list"][1], "\\xC3");
}

}  // namespace
}  // namespace manobra::support
