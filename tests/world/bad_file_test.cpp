// Every kind of bad map file gives an error naming the file; none crashes or hangs.
#include <gtest/gtest.h>
#include <manobra/world/map.h>
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <random>

#include "temp_dir.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

std::string valid_binary() {
  return test::room_map(0.2).to_bytes(MapFormat::Binary);
}

std::size_t data_start(const std::string& bytes) {
  return bytes.find("data\n") + 5;
}

std::string error(const std::string& bytes, const std::string& name = "bad.bt") {
  auto map = Map::from_bytes(bytes, name);
  if (map) return "";
  EXPECT_EQ(map.error().file, name);
  return map.error().text();
}

TEST(BadFile, MissingFile) {
  auto map = Map::load("/nonexistent/dir/none.bt");
  ASSERT_FALSE(map);
  EXPECT_EQ(map.error().text(), "/nonexistent/dir/none.bt: cannot open: No such file or directory");
}

TEST(BadFile, FifoAndDeviceAreRefusedAtOnce) {
  // Neither is waited on nor read without end.
  const manobra::test::TempDir dir("bad_file");
  const auto fifo = dir / "fifo.bt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto a = Map::load(fifo);
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().message, "is not a regular file");
  auto b = Map::load("/dev/zero");
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().message, "is not a regular file");
}

TEST(BadFile, AFileOverTheBoundIsRefusedBeforeItIsRead) {
  // A sparse file one byte over the bound: refused by its size, nothing allocated for it.
  const manobra::test::TempDir dir("bad_file");
  const auto big = dir.write("big.bt", "# Octomap OcTree binary file\n");
  std::filesystem::resize_file(big, Map::kMaxFileBytes + 1);
  auto map = Map::load(big);
  ASSERT_FALSE(map);
  EXPECT_EQ(map.error().message, "is 1073741825 bytes, more than the 1073741824 bytes allowed");
}

TEST(BadFile, Directory) {
  auto map = Map::load(test::source_dir());
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().message.find("directory"), std::string::npos);
}

TEST(BadFile, Empty) {
  EXPECT_EQ(error(""), "bad.bt: empty file, expected an OctoMap header");
}

TEST(BadFile, WrongHeader) {
  EXPECT_NE(error("# Some other format\nid OcTree\n").find("line 1: not an OctoMap file"),
            std::string::npos);
  EXPECT_NE(error("\x89PNG\r\n\x1a\n").find("not an OctoMap file"), std::string::npos);
}

TEST(BadFile, NotAnOcTree) {
  std::string bytes = valid_binary();
  bytes.replace(bytes.find("id OcTree"), 9, "id ColorOcTree");
  EXPECT_EQ(error(bytes), "bad.bt: holds a ColorOcTree tree, not an OcTree");
}

TEST(BadFile, HeaderWithoutData) {
  EXPECT_NE(error("# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.1\n")
                .find("header ends before \"data\""),
            std::string::npos);
}

TEST(BadFile, MissingHeaderFields) {
  EXPECT_NE(error("# Octomap OcTree binary file\nsize 1\nres 0.1\ndata\n").find("no \"id\""),
            std::string::npos);
  EXPECT_NE(error("# Octomap OcTree binary file\nid OcTree\nres 0.1\ndata\n").find("no \"size\""),
            std::string::npos);
  EXPECT_NE(error("# Octomap OcTree binary file\nid OcTree\nsize 1\ndata\n").find("no \"res\""),
            std::string::npos);
  EXPECT_NE(error("# Octomap OcTree binary file\nid OcTree\ncolour red\ndata\n")
                .find("unknown header field"),
            std::string::npos);
}

TEST(BadFile, BadResolutionAndSize) {
  for (const char* res : {"-0.1", "nan", "0", "1e9", "abc", "0.1x"})
    EXPECT_NE(error(std::string("# Octomap OcTree binary file\nid OcTree\nsize 1\nres ") + res +
                    "\ndata\n")
                  .find("bad resolution"),
              std::string::npos)
        << res;
  for (const char* size : {"-5", "abc", "99999999999999999999999"})
    EXPECT_NE(error(std::string("# Octomap OcTree binary file\nid OcTree\nsize ") + size +
                    "\nres 0.1\ndata\n")
                  .find("bad node count"),
              std::string::npos)
        << size;
}

TEST(BadFile, Truncated) {
  const std::string bytes = valid_binary();
  const std::string cut =
      bytes.substr(0, data_start(bytes) + (bytes.size() - data_start(bytes)) / 2);
  EXPECT_NE(error(cut).find("truncated"), std::string::npos) << error(cut);
}

TEST(BadFile, EveryPrefixIsAnErrorNotACrash) {
  for (const MapFormat format : {MapFormat::Binary, MapFormat::Full}) {
    const std::string bytes = test::room_map(0.4).to_bytes(format);
    ASSERT_TRUE(Map::from_bytes(bytes, "whole"));
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      auto map = Map::from_bytes(bytes.substr(0, n), "cut");
      EXPECT_FALSE(map) << n;
    }
  }
}

TEST(BadFile, RandomCorruptionNeverCrashes) {
  const std::string bytes = valid_binary();
  std::mt19937_64 rng(7);
  int errors = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string b = bytes;
    const std::size_t start = data_start(b);
    for (int k = 0; k < 3; ++k) b[start + rng() % (b.size() - start)] = static_cast<char>(rng());
    if (!Map::from_bytes(b, "x")) ++errors;
  }
  EXPECT_GT(errors, 0);
}

TEST(BadFile, TooDeep) {
  // 17 levels of "child 0 has children", then a record with one occupied leaf.
  std::string data;
  for (int i = 0; i < 17; ++i) data += std::string("\x03\x00", 2);
  data += std::string("\x02\x00", 2);
  const std::string bytes =
      "# Octomap OcTree binary file\nid OcTree\nsize 19\nres 0.1\ndata\n" + data;
  EXPECT_EQ(error(bytes), "bad.bt: tree deeper than OctoMap's 16 levels");
  // 16 levels is fine.
  std::string ok;
  for (int i = 0; i < 15; ++i) ok += std::string("\x03\x00", 2);
  ok += std::string("\x02\x00", 2);
  EXPECT_EQ(error("# Octomap OcTree binary file\nid OcTree\nsize 17\nres 0.1\ndata\n" + ok), "");
}

TEST(BadFile, LeafBelowTheDeepestLevel) {
  // 16 levels of inner nodes, then a node at depth 16 whose child 0 is an occupied leaf: the leaf
  // would be at depth 17. Once accepted (only inner children were checked), it made a tree that
  // OctoMap wrote back but could not read again. Found by fuzzing (tests/fuzz).
  std::string data;
  for (int i = 0; i < 16; ++i) data += std::string("\x03\x00", 2);
  data += std::string("\x01\x00", 2);
  EXPECT_EQ(error("# Octomap OcTree binary file\nid OcTree\nsize 18\nres 0.1\ndata\n" + data),
            "bad.bt: tree deeper than OctoMap's 16 levels");
}

TEST(BadFile, HugeCount) {
  std::string bytes = valid_binary();
  const std::size_t at = bytes.find("size ");
  bytes.replace(at, bytes.find('\n', at) - at, "size 1000000000000000");
  EXPECT_NE(error(bytes).find("header claims 1000000000000000 nodes but"), std::string::npos)
      << error(bytes);
}

TEST(BadFile, CountDisagreesWithData) {
  std::string bytes = valid_binary();
  const std::size_t at = bytes.find("size ");
  const std::size_t end = bytes.find('\n', at);
  const long n = std::stol(bytes.substr(at + 5, end - at - 5));
  std::string fewer = bytes;
  fewer.replace(at, end - at, "size " + std::to_string(n - 1));
  EXPECT_NE(error(fewer).find("more nodes than the header's"), std::string::npos) << error(fewer);
  std::string more = bytes;
  more.replace(at, end - at, "size " + std::to_string(n + 1));
  EXPECT_NE(error(more).find("header says"), std::string::npos) << error(more);
}

TEST(BadFile, FullFormatNonFiniteValue) {
  std::string bytes = test::room_map(0.4).to_bytes(MapFormat::Full);
  const float nan = std::nanf("");
  std::memcpy(bytes.data() + data_start(bytes), &nan, sizeof nan);
  EXPECT_NE(error(bytes, "bad.ot").find("non-finite value"), std::string::npos);
}

TEST(BadFile, LoadNamesTheFileOnDisk) {
  const manobra::test::TempDir dir("bad_file");
  const auto path = dir.write(
      "bad_map.bt", "# Octomap OcTree binary file\nid OcTree\nsize 5\nres 0.1\ndata\n\x03");
  auto map = Map::load(path);
  ASSERT_FALSE(map);
  EXPECT_EQ(map.error().file, path.string());
  EXPECT_NE(map.error().message.find("truncated"), std::string::npos);
}

}  // namespace
}  // namespace manobra::world
