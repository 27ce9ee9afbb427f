// The API over loopback: every route's answer and every refusal (token, Host, Origin, limits,
// malformed and unknown input, paths outside the roots, unknown runs, abort twice, --max-runs).
#include <sys/stat.h>

#include "service_test_util.h"

namespace manobra::service::test {
namespace {

class Api : public ::testing::Test {
 protected:
  TempDir dir_{"service_api"};
};

const std::string kLong = one_action("wait", " DURATION=\"60\"");

TEST_F(Api, HealthNeedsNoTokenAndTheTokenFileIsPrivate) {
  Served s(dir_.path());
  ASSERT_GT(s.port(), 0) << s.output();
  const Http h = s.call("GET", "/api/v1/health", "", {}, false);
  EXPECT_EQ(h.status, 200);
  EXPECT_EQ(h.body_json()["status"], "ok");
  EXPECT_EQ(h.headers.count("access-control-allow-origin"), 0u);
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "token").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(s.token().size(), 64u);
  EXPECT_NE(s.output().find("#token=" + s.token()), std::string::npos) << s.output();
}

TEST_F(Api, NoTokenIs401) {
  Served s(dir_.path());
  const Http h = s.call("GET", "/api/v1/runs", "", {}, false);
  EXPECT_EQ(h.status, 401);
  EXPECT_EQ(h.body_json()["error"], "unauthorized");
  EXPECT_EQ(h.headers.at("www-authenticate"), "Bearer");
}

TEST_F(Api, BadTokenIs401) {
  Served s(dir_.path());
  EXPECT_EQ(s.call("GET", "/api/v1/runs", "", {"Authorization: Bearer 0123"}, false).status, 401);
  std::string wrong = s.token();
  wrong.back() = wrong.back() == 'a' ? 'b' : 'a';
  EXPECT_EQ(s.call("GET", "/api/v1/runs", "", {"Authorization: Bearer " + wrong}, false).status,
            401);
  // ?token= is for the event streams only
  EXPECT_EQ(s.call("GET", "/api/v1/runs?token=" + s.token(), "", {}, false).status, 401);
}

TEST_F(Api, ForeignHostIs403) {
  Served s(dir_.path());
  const std::string auth = "Authorization: Bearer " + s.token();
  for (const std::string& host : std::vector<std::string>{
           "evil.example:" + std::to_string(s.port()), "127.0.0.1", "127.0.0.1:1", ""}) {
    const Http h = s.raw(request_text("GET", "/api/v1/runs", host, {auth}, ""));
    EXPECT_EQ(h.status, 403) << host;
  }
  EXPECT_EQ(s.raw(request_text("GET", "/api/v1/runs", "localhost:" + std::to_string(s.port()),
                               {auth}, ""))
                .status,
            200);
}

TEST_F(Api, ForeignOriginIs403) {
  Served s(dir_.path());
  EXPECT_EQ(s.call("GET", "/api/v1/runs", "", {"Origin: http://evil.example"}).status, 403);
  EXPECT_EQ(s.call("GET", "/api/v1/runs", "", {"Origin: null"}).status, 403);
  const Http same = s.call("GET", "/api/v1/runs", "", {"Origin: http://" + s.host()});
  EXPECT_EQ(same.status, 200);
  EXPECT_EQ(same.headers.count("access-control-allow-origin"), 0u);
}

TEST_F(Api, BodyOverTheLimitIs413EvenChunked) {
  Served s(dir_.path());
  const std::string big(2u << 20, 'x');
  EXPECT_EQ(s.call("POST", "/api/v1/check", big).status, 413);
  // chunked: the limit holds for the chunks' sum
  std::string chunked = "POST /api/v1/check HTTP/1.1\r\nHost: " + s.host() +
                        "\r\nAuthorization: Bearer " + s.token() +
                        "\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n";
  for (int i = 0; i < 40; ++i) chunked += "10000\r\n" + std::string(0x10000, 'x') + "\r\n";
  chunked += "0\r\n\r\n";
  EXPECT_EQ(s.raw(chunked).status, 413);
}

TEST_F(Api, HeaderFloodsAndEncodedBodiesAreRefused) {
  Served s(dir_.path());
  EXPECT_EQ(s.call("GET", "/api/v1/runs", "", {"X-Pad: " + std::string(16384, 'x')}).status, 431);
  const Http gz = s.call("POST", "/api/v1/check", "\x1f\x8b", {"Content-Encoding: gzip"});
  EXPECT_EQ(gz.status, 415);
  EXPECT_EQ(s.raw("GARBAGE\r\n\r\n").status, 400);
}

TEST_F(Api, MalformedJsonIs400WithThePlace) {
  Served s(dir_.path());
  const Http h = s.call("POST", "/api/v1/check", "{\n  \"mission\": \"a.mis\",\n  oops\n}");
  EXPECT_EQ(h.status, 400);
  EXPECT_EQ(h.body_json()["error"], "malformed JSON");
  EXPECT_NE(h.body_json()["detail"].get<std::string>().find("line 3, column 3"), std::string::npos)
      << h.body;
}

TEST_F(Api, UnknownFieldIs400NamingIt) {
  Served s(dir_.path());
  const Http h = s.call("POST", "/api/v1/runs", R"({"mission":"includes.mis","sede":3})");
  EXPECT_EQ(h.status, 400);
  EXPECT_NE(h.body_json()["detail"].get<std::string>().find("\"sede\""), std::string::npos)
      << h.body;
}

TEST_F(Api, PathsOutsideTheRootsAre403) {
  const fs::path root = dir_ / "root";
  write_file(root / "a.mis", one_action("wait", " DURATION=\"1\""));
  write_file(dir_ / "secret.mis", one_action("wait", " DURATION=\"1\""));
  fs::create_symlink(dir_ / "secret.mis", root / "link.mis");
  Served s(dir_.path(), {}, root.string());
  for (const std::string& m :
       std::vector<std::string>{"../secret.mis", "%2e%2e/secret.mis", "link.mis",
                                (dir_ / "secret.mis").string(), std::string("a.mis\0x", 7)}) {
    const Http h = s.call("POST", "/api/v1/check", json{{"mission", m}}.dump());
    // A literal %2e%2e is a name inside the root: not found, never decoded into "..".
    EXPECT_EQ(h.status, m.rfind("%2e", 0) == 0 ? 404 : 403) << m << ": " << h.body;
  }
  EXPECT_EQ(
      s.call("POST", "/api/v1/check", R"({"mission":"a.mis","map":"../maps/cave.bt"})").status,
      403);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/%2e%2e%2fsecret.mis").status, 403);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/..").status, 403);
  EXPECT_EQ(s.call("GET", "/api/v1/maps/a%00b").status, 400);
  EXPECT_EQ(s.call("POST", "/api/v1/check", R"({"mission":"a.mis"})").status, 200);
}

TEST_F(Api, CheckGivesTheDiagnosticsOfCheckJson) {
  Served s(dir_.path());
  Http h = s.call("POST", "/api/v1/check", json{{"mission_text", one_action("wiat")}}.dump());
  ASSERT_EQ(h.status, 200) << h.body;
  json j = h.body_json();
  EXPECT_EQ(j["status"], "errors");
  ASSERT_EQ(j["diagnostics"].size(), 1u) << j;
  EXPECT_EQ(j["diagnostics"][0]["line"], 2);
  h = s.call("POST", "/api/v1/check", R"({"mission":"includes.mis"})");
  ASSERT_EQ(h.status, 200) << h.body;
  EXPECT_EQ(h.body_json()["status"], "ok");
  EXPECT_EQ(h.body_json()["file"], "./includes.mis");
}

TEST_F(Api, LoadErrorsAre422WithDiagnostics) {
  Served s(dir_.path());
  const Http h = s.call("POST", "/api/v1/runs", json{{"mission_text", one_action("wiat")}}.dump());
  EXPECT_EQ(h.status, 422) << h.body;
  EXPECT_EQ(h.body_json()["diagnostics"].size(), 1u);
  EXPECT_EQ(s.call("GET", "/api/v1/runs").body_json()["total"], 0);
}

TEST_F(Api, RunCompletesAndIsListedWithItsTrace) {
  Served s(dir_.path());
  const Http h = s.call("POST", "/api/v1/runs", R"({"mission":"industrial_robot.mis","seed":3})");
  ASSERT_EQ(h.status, 201) << h.body;
  const auto id = h.body_json()["id"].get<std::int64_t>();
  EXPECT_EQ(h.headers.at("location"), "/api/v1/runs/" + std::to_string(id));
  EXPECT_EQ(s.wait_ended(id), "completed");
  const json run = s.run(id);
  EXPECT_EQ(run["result"], "completed");
  EXPECT_EQ(run["request"]["seed"], 3);
  EXPECT_NE(run["started"], "");
  EXPECT_NE(run["finished"], "");
  EXPECT_TRUE(run["live"]["active_maneuvers"].empty()) << run;
  const Http trace = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace");
  EXPECT_EQ(trace.status, 200);
  EXPECT_NE(trace.body.find("\"event\":\"mission_end\",\"result\":\"completed\""),
            std::string::npos);
  const json list = s.call("GET", "/api/v1/runs?state=completed&limit=10").body_json();
  EXPECT_EQ(list["total"], 1);
  EXPECT_EQ(list["runs"][0]["id"], id);
  EXPECT_EQ(s.call("GET", "/api/v1/runs?state=failed").body_json()["total"], 0);
  EXPECT_EQ(s.call("GET", "/api/v1/runs?state=bogus").status, 400);
}

TEST_F(Api, TheRunsGraphAsDotAndSvg) {
  Served s(dir_.path());
  const auto id = s.submit({{"mission", "industrial_robot.mis"}});
  ASSERT_EQ(s.wait_ended(id), "completed");
  const std::string base = "/api/v1/runs/" + std::to_string(id);
  const Http dot = s.call("GET", base + "/graph.dot");
  ASSERT_EQ(dot.status, 200) << dot.body;
  EXPECT_EQ(dot.body.rfind("digraph", 0), 0u) << dot.body;
  EXPECT_NE(dot.body.find("leg_1"), std::string::npos);
  const Http svg = s.call("GET", base + "/graph.svg");
  ASSERT_EQ(svg.status, 200) << svg.body;
  EXPECT_EQ(svg.headers.at("content-type"), "image/svg+xml");
  EXPECT_NE(svg.body.find("<svg"), std::string::npos);
}

TEST_F(Api, UnknownRunIs404) {
  Served s(dir_.path());
  EXPECT_EQ(s.call("GET", "/api/v1/runs/12345").status, 404);
  EXPECT_EQ(s.call("GET", "/api/v1/runs/abc/events").status, 404);
  EXPECT_EQ(s.call("POST", "/api/v1/runs/7/abort").status, 404);
  EXPECT_EQ(s.call("GET", "/api/v1/nothing").status, 404);
}

TEST_F(Api, AbortEndsTheRunWithMissionEndAndTwiceIs409) {
  Served s(dir_.path());
  const auto id = s.submit({{"mission_text", kLong}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  ASSERT_TRUE(wait_until([&] { return s.run(id)["live"]["events"].get<int>() >= 3; }, 30))
      << s.run(id);
  EXPECT_EQ(s.run(id)["live"]["active_maneuvers"]["main"][0], "a") << s.run(id);
  const std::string target = "/api/v1/runs/" + std::to_string(id) + "/abort";
  EXPECT_EQ(s.call("POST", target).status, 202);
  EXPECT_EQ(s.wait_ended(id), "aborted");
  EXPECT_EQ(s.call("POST", target).status, 409);
  const std::string trace = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body;
  EXPECT_TRUE(manobra::test::ends_with_mission_end(trace, "aborted", "stop requested")) << trace;
}

TEST_F(Api, OverMaxRunsIs429) {
  Served s(dir_.path(), {"--max-runs", "2"});
  const json body = {{"mission_text", kLong}, {"clock", "realtime"}};
  const auto a = s.submit(body), b = s.submit(body);
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  const Http h = s.call("POST", "/api/v1/runs", body.dump());
  EXPECT_EQ(h.status, 429) << h.body;
  s.call("POST", "/api/v1/runs/" + std::to_string(a) + "/abort");
  EXPECT_EQ(s.wait_ended(a), "aborted");
  EXPECT_GT(s.submit(body), 0);  // room again
}

TEST_F(Api, MapsMetricsAndThePage) {
  Served s(dir_.path());
  const json maps = s.call("GET", "/api/v1/maps").body_json();
  ASSERT_FALSE(maps["maps"].empty()) << maps;
  EXPECT_EQ(maps["maps"][0]["name"], "cave.bt");
  const json cave = s.call("GET", "/api/v1/maps/cave.bt").body_json();
  EXPECT_TRUE(cave["points"].is_object()) << cave;
  EXPECT_EQ(s.call("GET", "/api/v1/maps/none.bt").status, 404);
  const Http m = s.call("GET", "/metrics");
  EXPECT_EQ(m.status, 200);
  EXPECT_NE(m.body.find("manobra_runs{state=\"completed\"} 0"), std::string::npos) << m.body;
  EXPECT_NE(m.body.find("\nmanobra_http_requests_total "), std::string::npos) << m.body;
  EXPECT_NE(m.body.find("\nmanobra_http_request_seconds_total "), std::string::npos) << m.body;
  EXPECT_EQ(s.call("GET", "/metrics", "", {}, false).status, 401);
  const Http page = s.call("GET", "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.headers.at("content-type").find("text/html"), std::string::npos);
}

TEST_F(Api, SigtermAbortsActiveRunsAndExitsZero) {
  Served s(dir_.path());
  const auto id = s.submit({{"mission_text", kLong}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  ASSERT_TRUE(wait_until([&] { return s.run(id)["state"] == "running"; }, 30));
  const auto e = s.stop(SIGTERM);
  EXPECT_TRUE(e.in_time);
  EXPECT_EQ(e.code, 0);
  const std::string trace = slurp(dir_ / "runs" / std::to_string(id) / "trace.jsonl");
  EXPECT_TRUE(manobra::test::ends_with_mission_end(trace, "aborted", "stop requested")) << trace;
  Served again(dir_.path());
  EXPECT_EQ(again.run(id)["state"], "aborted");
}

TEST_F(Api, ARunWithAMapHasItsPictureAsPngAndSvg) {
  Served s(dir_.path());
  const auto id =
      s.submit({{"mission_text", one_action("hover", " DURATION=\"1\"")}, {"map", "cave.bt"}});
  ASSERT_GT(id, 0) << s.output();
  ASSERT_EQ(s.wait_ended(id), "completed") << s.run(id);
  const std::string base = "/api/v1/runs/" + std::to_string(id) + "/picture.";
  const Http png = s.call("GET", base + "png");
  EXPECT_EQ(png.status, 200);
  EXPECT_EQ(png.headers.at("content-type"), "image/png");
  EXPECT_EQ(png.body.substr(1, 3), "PNG");
  const Http svg = s.call("GET", base + "svg");
  EXPECT_EQ(svg.status, 200) << svg.body;
  EXPECT_EQ(svg.headers.at("content-type"), "image/svg+xml");
  EXPECT_NE(svg.body.find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace manobra::service::test
