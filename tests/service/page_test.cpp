// The monitor's page served without the token (the API still needs it), confined to its
// directory, and the map voxels its 3-D view draws.
#include <manobra/world/leaves.h>
#include <manobra/world/map.h>

#include <cmath>
#include <cstring>

#include "service_test_util.h"

namespace manobra::service::test {
namespace {

class Page : public ::testing::Test {
 protected:
  TempDir dir_{"service_page"};
  /// A page directory beside a secret the page must never serve.
  fs::path make_web() const {
    const fs::path web = dir_ / "web";
    write_file(web / "index.html", "<!doctype html><title>monitor</title>\n");
    write_file(web / "js/app.js", "export const x = 1;\n");
    write_file(web / "style.css", "body{}\n");
    write_file(web / "notes.txt", "not part of the page\n");
    write_file(web / ".hidden.js", "hidden\n");
    write_file(dir_ / "secret.js", "the secret\n");
    fs::create_symlink(dir_ / "secret.js", web / "link.js");
    return web;
  }
};

TEST_F(Page, ServedWithoutTheTokenWithItsContentType) {
  const fs::path web = make_web();
  Served s(dir_.path(), {"--web", web.string()});
  Http h = s.call("GET", "/", "", {}, false);
  EXPECT_EQ(h.status, 200);
  EXPECT_EQ(h.headers.at("content-type"), "text/html; charset=utf-8");
  EXPECT_EQ(h.body, slurp(web / "index.html"));
  EXPECT_EQ(h.headers.at("x-content-type-options"), "nosniff");
  h = s.call("GET", "/web/js/app.js", "", {}, false);
  EXPECT_EQ(h.status, 200);
  EXPECT_EQ(h.headers.at("content-type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(h.body, "export const x = 1;\n");
  EXPECT_EQ(s.call("GET", "/web/style.css", "", {}, false).headers.at("content-type"),
            "text/css; charset=utf-8");
  EXPECT_EQ(s.call("GET", "/web/none.js", "", {}, false).status, 404);
  EXPECT_EQ(s.call("GET", "/web/notes.txt", "", {}, false).status, 404);  // not a page's kind
  EXPECT_EQ(s.call("GET", "/web/.hidden.js", "", {}, false).status, 404);
  EXPECT_EQ(s.call("GET", "/web/js", "", {}, false).status, 404);  // a directory
  // The page's origin and Host rules are the API's.
  EXPECT_EQ(s.call("GET", "/", "", {"Origin: http://evil.example"}, false).status, 403);
}

TEST_F(Page, EscapesAreRefusedAndNothingOutsideIsRead) {
  const fs::path web = make_web();
  Served s(dir_.path(), {"--web", web.string()});
  for (const std::string target :
       {"/web/../secret.js", "/web/%2e%2e/secret.js", "/web/%2E%2E%2Fsecret.js", "/web/link.js",
        "/web/js/../../secret.js", "/web/%00.js", "/web//etc/passwd"}) {
    const Http h = s.call("GET", target, "", {}, false);
    EXPECT_TRUE(h.status == 403 || h.status == 404 || h.status == 400) << target << " " << h.status;
    EXPECT_EQ(h.body.find("the secret"), std::string::npos) << target;
  }
}

TEST_F(Page, TheApiAndTheStreamsStillNeedTheToken) {
  Served s(dir_.path(), {"--web", make_web().string()});
  EXPECT_EQ(s.call("GET", "/api/v1/runs", "", {}, false).status, 401);
  EXPECT_EQ(s.call("GET", "/api/v1/maps", "", {}, false).status, 401);
  EXPECT_EQ(s.call("GET", "/api/v1/events?runs=1", "", {}, false).status, 401);
  EXPECT_EQ(s.call("POST", "/", "", {}, false).status, 401);  // only GET is the page
}

TEST_F(Page, TheBuildTreeServesTheSourcePageByDefault) {
  Served s(dir_.path());
  const Http h = s.call("GET", "/", "", {}, false);
  EXPECT_EQ(h.status, 200);
  EXPECT_EQ(h.body, slurp(fs::path(MANOBRA_SOURCE_DIR) / "service/web/index.html"));
}

TEST_F(Page, AWebDirectoryThatIsNotOneStopsTheStart) {
  manobra::test::ChildOptions options;
  options.output = dir_ / "out";
  manobra::test::Child child(
      {MANOBRA_EXE, "serve", "--listen", "127.0.0.1:0", "--web", (dir_ / "none").string(),
       "--store", (dir_ / "r.db").string(), "--maps", MANOBRA_SOURCE_DIR "/maps"},
      options);
  const auto e = child.finish(0, 30);
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(slurp(dir_ / "out").find("--web"), std::string::npos);
}

std::vector<float> floats_of(const std::string& bytes) {
  std::vector<float> f(bytes.size() / 4);
  std::memcpy(f.data(), bytes.data(), f.size() * 4);
  return f;
}

class Voxels : public ::testing::Test {
 protected:
  TempDir dir_{"service_voxels"};
  /// A 2 x 2 x 1 m slab and a 0.2 m cube over a floor, at 0.1 m.
  world::Map make_map() const {
    world::Map map(0.1);
    map.set_box({world::Point(0, 0, 0), world::Point(4, 4, 2)}, world::Occupancy::Free);
    map.set_box({world::Point(0, 0, 0), world::Point(2, 2, 1)}, world::Occupancy::Occupied);
    map.set_box({world::Point(3, 3, 1), world::Point(3.2, 3.2, 1.2)}, world::Occupancy::Occupied);
    map.prune();
    fs::create_directories(dir_ / "maps");
    EXPECT_TRUE(map.save(dir_ / "maps/small.bt"));
    return map;
  }
};

TEST_F(Voxels, TheOccupiedLeavesAsFloats) {
  const world::Map map = make_map();
  Served s(dir_.path(), {}, "", (dir_ / "maps").string());
  const Http h = s.call("GET", "/api/v1/maps/small.bt/voxels");
  ASSERT_EQ(h.status, 200) << h.body;
  EXPECT_EQ(h.headers.at("content-type"), "application/octet-stream");
  const auto cubes = world::occupied_cubes(map, 16);
  ASSERT_EQ(cubes.size(), map.stats().occupied_leaves);
  ASSERT_EQ(h.body.size(), cubes.size() * 16);
  EXPECT_EQ(h.headers.at("x-manobra-depth"), "16");
  EXPECT_EQ(h.headers.at("x-manobra-boxes"), std::to_string(cubes.size()));
  const auto f = floats_of(h.body);
  double volume = 0;
  for (std::size_t i = 0; i < cubes.size(); ++i) {
    EXPECT_FLOAT_EQ(f[4 * i + 0], static_cast<float>(cubes[i].centre.x()));
    EXPECT_FLOAT_EQ(f[4 * i + 1], static_cast<float>(cubes[i].centre.y()));
    EXPECT_FLOAT_EQ(f[4 * i + 2], static_cast<float>(cubes[i].centre.z()));
    EXPECT_FLOAT_EQ(f[4 * i + 3], static_cast<float>(cubes[i].size));
    volume += std::pow(f[4 * i + 3], 3);
  }
  EXPECT_NEAR(volume, 2 * 2 * 1 + 0.2 * 0.2 * 0.2, 1e-3);  // the two boxes, whatever the pruning
}

TEST_F(Voxels, ACapMakesTheAnswerCoarserAndSaysSo) {
  const world::Map map = make_map();
  Served s(dir_.path(), {}, "", (dir_ / "maps").string());
  const std::size_t all = world::occupied_cubes(map, 16).size();
  const Http h = s.call("GET", "/api/v1/maps/small.bt/voxels?max=" + std::to_string(all - 1));
  ASSERT_EQ(h.status, 200) << h.body;
  const int depth = std::stoi(h.headers.at("x-manobra-depth"));
  EXPECT_LT(depth, 16);
  EXPECT_EQ(h.body.size(), world::occupied_cubes(map, static_cast<unsigned>(depth)).size() * 16);
  EXPECT_LE(h.body.size() / 16, all - 1);
  const Http coarse = s.call("GET", "/api/v1/maps/small.bt/voxels?depth=12");
  EXPECT_EQ(coarse.headers.at("x-manobra-depth"), "12");
  EXPECT_EQ(coarse.body.size(), world::occupied_cubes(map, 12).size() * 16);
}

TEST_F(Voxels, Refusals) {
  make_map();
  write_file(dir_ / "outside.bt", "x");
  write_file(dir_ / "maps/notes.txt", "x");
  Served s(dir_.path(), {}, "", (dir_ / "maps").string());
  EXPECT_EQ(s.call("GET", "/api/v1/maps/small.bt/voxels", "", {}, false).status, 401);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/%2e%2e%2foutside.bt/voxels").status, 403);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/none.bt/voxels").status, 404);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/notes.txt/voxels").status, 404);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/small.bt/voxels?depth=0").status, 400);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/small.bt/voxels?depth=x").status, 400);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/small.bt/voxels?max=999999999").status, 400);
  EXPECT_EQ(s.call("POST", "/api/v1/maps/small.bt/voxels").status, 405);
}

}  // namespace
}  // namespace manobra::service::test
