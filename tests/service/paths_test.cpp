// Confinement of what requests name, and URL decoding (the service's own internals).
#include "paths.h"

#include <gtest/gtest.h>

#include "temp_dir.h"

namespace manobra::service::detail {
namespace {

namespace fs = std::filesystem;

TEST(Paths, UrlDecodeRefusesBadEscapesAndNul) {
  EXPECT_EQ(url_decode("a%2e%2E/b"), "a../b");
  EXPECT_EQ(url_decode("a+b"), "a+b");
  EXPECT_EQ(url_decode("a+b", true), "a b");
  EXPECT_FALSE(url_decode("a%2"));
  EXPECT_FALSE(url_decode("a%zz"));
  EXPECT_FALSE(url_decode("a%00"));
}

TEST(Paths, ConfinedFileStaysUnderTheRoot) {
  manobra::test::TempDir dir("service_paths");
  const fs::path root = fs::canonical(dir.path()) / "root";
  manobra::test::write_file(root / "sub/a.mis", "x");
  manobra::test::write_file(dir / "out.mis", "x");
  fs::create_symlink(dir / "out.mis", root / "out_link.mis");
  fs::create_symlink(root / "sub/a.mis", root / "in_link.mis");
  EXPECT_EQ(*confined_file(root, "sub/a.mis"), root / "sub/a.mis");
  EXPECT_EQ(*confined_file(root, "in_link.mis"), root / "sub/a.mis");
  for (const std::string& bad :
       std::vector<std::string>{"../out.mis", "sub/../../out.mis", "/etc/passwd", "out_link.mis",
                                "", std::string("sub/a.mis\0", 10)})
    EXPECT_EQ(confined_file(root, bad).error(), PathRefusal::Escapes) << bad;
  EXPECT_EQ(confined_file(root, "sub").error(), PathRefusal::NotFound);
  EXPECT_EQ(confined_file(root, "none.mis").error(), PathRefusal::NotFound);
  // a sibling whose name starts with the root's is not inside it
  manobra::test::write_file(dir / "root2/x.mis", "x");
  fs::create_symlink(dir / "root2/x.mis", root / "sib.mis");
  EXPECT_EQ(confined_file(root, "sib.mis").error(), PathRefusal::Escapes);
}

}  // namespace
}  // namespace manobra::service::detail
