#include "manobra/support/located.h"

#include <gtest/gtest.h>

namespace manobra::support {
namespace {

TEST(Located, FormatsWithAndWithoutAPlace) {
  EXPECT_EQ(format_error({"a.yaml", 3, 7, "bad"}), "a.yaml:3:7: bad");
  EXPECT_EQ(format_error({"a.yaml", 0, 0, "cannot open"}), "a.yaml: cannot open");
  EXPECT_EQ(format_errors({{"a", 1, 2, "x"}, {"b", 0, 0, "y"}}), "a:1:2: x\nb: y\n");
  EXPECT_EQ(format_errors({}), "");
}

}  // namespace
}  // namespace manobra::support
