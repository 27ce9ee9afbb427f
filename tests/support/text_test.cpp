#include "manobra/support/text.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace manobra::support
