// JSON results (round trip), JUnit XML (well-formed, escaped, counted) and merging shards.
#include "manobra/batch/report.h"

#include <gtest/gtest.h>

#include <regex>

#include "manobra/support/text.h"

namespace manobra::batch::test {
namespace {

/// A strict little XML well-formedness check: balanced tags, quoted attributes, known
/// entities, no raw '<' or '&' in text, UTF-8 throughout (support's check, itself tested against
/// nlohmann's). Returns the error or "".
std::string xml_error(const std::string& x) {
  if (!support::is_utf8(x)) return "not UTF-8";
  std::vector<std::string> open;
  std::size_t i = 0;
  if (x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0) != 0) return "no declaration";
  i = x.find('\n') + 1;
  const std::regex attr(R"(\s+[A-Za-z_][-A-Za-z0-9_.]*="[^"<]*")");
  const std::regex entity(R"(&(amp|lt|gt|quot|apos);)");
  while (i < x.size()) {
    if (x[i] == '<') {
      const auto end = x.find('>', i);
      if (end == std::string::npos) return "unclosed tag";
      std::string tag = x.substr(i + 1, end - i - 1);
      i = end + 1;
      if (tag.front() == '/') {
        if (open.empty() || open.back() != tag.substr(1)) return "mismatched </" + tag + ">";
        open.pop_back();
        continue;
      }
      const bool self = tag.back() == '/';
      if (self) tag.pop_back();
      const auto sp = tag.find_first_of(" \n");
      const std::string name = tag.substr(0, sp);
      std::string rest = sp == std::string::npos ? "" : tag.substr(sp);
      rest = std::regex_replace(rest, attr, "");
      if (!rest.empty()) return "bad attributes in <" + name + ">: " + rest;
      if (!self) open.push_back(name);
    } else {
      if (x[i] == '&') {
        std::smatch m;
        const std::string tail = x.substr(i, 8);
        if (!std::regex_search(tail, m, entity) || m.position(0) != 0) return "bad entity";
      }
      if (static_cast<unsigned char>(x[i]) < 0x20 && x[i] != '\n' && x[i] != '\t')
        return "control character";
      ++i;
    }
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

JobResult job(std::size_t index, std::size_t case_index, const std::string& name,
              std::uint64_t seed, Verdict v) {
  JobResult r;
  r.job = {index, case_index, name, seed};
  r.verdict = v;
  r.result = "completed";
  r.mission_time = 1.5;
  r.wall_time = 0.25;
  r.exit_code = 0;
  r.trace_hash = "00ff";
  r.trace_bytes = 10;
  if (v != Verdict::Passed) {
    r.failures = {"result <completed> & \"more\"\x01"};
    r.trace_tail = {R"({"t":1,"event":"error","message":"a<b & c"})"};
    r.output_tail = {"terminate called"};
    r.trace_file = name + "/seed-" + std::to_string(seed) + ".jsonl";
  }
  if (v == Verdict::Crashed) r.signal = "SIGSEGV";
  return r;
}

Results sample() {
  Results r;
  r.spec = "specs/demo.yaml";
  r.spec_hash = "0123456789abcdef";
  r.cases = {"a", "b&c"};
  r.total_jobs = 5;
  r.jobs = {job(0, 0, "a", 1, Verdict::Passed), job(1, 0, "a", 2, Verdict::Failed),
            job(2, 1, "b&c", 1, Verdict::Crashed), job(3, 1, "b&c", 2, Verdict::TimedOut),
            job(4, 1, "b&c", 3, Verdict::OutOfMemory)};
  r.wall_time = 1.25;
  return r;
}

/// The results file as JSON (tests look inside it; the library speaks text).
nlohmann::json json_of(const Results& r) {
  return nlohmann::json::parse(to_json(r));
}

std::string from_edited(const nlohmann::json& j) {
  const auto r = results_from_json(j.dump());
  return r ? std::string("(read)") : r.error();
}

TEST(Json, RoundTrips) {
  const Results r = sample();
  const auto back = results_from_json(to_json(r));
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(to_json(*back), to_json(r));
  EXPECT_EQ(to_json(r).back(), '\n');
  const auto j = json_of(r);
  EXPECT_EQ(j["totals"]["passed"], 1);
  EXPECT_EQ(j["totals"]["timed_out"], 1);
  EXPECT_EQ(j["jobs"][2]["signal"], "SIGSEGV");
}

TEST(Json, ErrorsNameTheField) {
  auto j = json_of(sample());
  j["jobs"][1].erase("seed");
  EXPECT_EQ(from_edited(j), "jobs[1].seed is missing");
  j = json_of(sample());
  j["jobs"][0]["verdict"] = "fine";
  EXPECT_EQ(from_edited(j), "jobs[0].verdict is not a verdict");
  j = json_of(sample());
  j["shard"]["count"] = "two";
  EXPECT_EQ(from_edited(j), "shard.count has the wrong type");
  j = json_of(sample());
  j["jobs"][0]["index"] = -1;
  EXPECT_EQ(from_edited(j), "jobs[0].index must be a whole number >= 0");
  j = json_of(sample());
  j["shard"]["index"] = -1;
  EXPECT_EQ(from_edited(j), "shard.index must be a whole number >= 0");
  j = json_of(sample());
  j["jobs"][0]["seed"] = 1.5;
  EXPECT_EQ(from_edited(j), "jobs[0].seed must be a whole number >= 0");
  j = json_of(sample());
  j["jobs"][0]["case"] = "z";
  EXPECT_EQ(from_edited(j), "jobs[0].case \"z\" is not among cases");
  EXPECT_EQ(from_edited(nlohmann::json{{"format", "x"}}),
            "not a manobra batch results file (format)");
  EXPECT_EQ(results_from_json("{\"jobs\": [").error().rfind("not JSON (", 0), 0u);
}

TEST(Json, BytesThatAreNotUtf8AreEscaped) {
  // A child's trace cut inside "túnel" by a kill: the results file stays valid JSON.
  Results r = sample();
  r.jobs[0].trace_tail = {std::string("{\"action\":\"t\xc3")};
  r.jobs[0].failures = {std::string("bad \xff byte")};
  const std::string text = to_json(r);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["jobs"][0]["trace_tail"][0], "{\"action\":\"t\\xC3");
  EXPECT_EQ(j["jobs"][0]["failures"][0], "bad \\xFF byte");
  EXPECT_TRUE(results_from_json(text));
}

TEST(Junit, BytesThatAreNotUtf8AreEscapedAndTheXmlStaysWellFormed) {
  Results r = sample();
  for (auto& j : r.jobs)
    if (!j.failures.empty()) j.failures = {std::string("bad \xff byte in t\xc3")};
  const std::string x = to_junit(r);
  EXPECT_EQ(xml_error(x), "") << x;
  EXPECT_NE(x.find("bad \\xFF byte in t\\xC3"), std::string::npos) << x;
}

TEST(Junit, IsWellFormedEscapedAndCounted) {
  const std::string x = to_junit(sample());
  EXPECT_EQ(xml_error(x), "") << x;
  EXPECT_NE(x.find("<testsuites name=\"demo\" tests=\"5\" failures=\"1\" errors=\"3\" "
                   "skipped=\"0\" time=\"1.250\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<testsuite name=\"demo.a\" tests=\"2\" failures=\"1\" errors=\"0\""),
            std::string::npos);
  EXPECT_NE(x.find("<testsuite name=\"demo.b&amp;c\" tests=\"3\" failures=\"0\" errors=\"3\""),
            std::string::npos);
  EXPECT_NE(x.find("<testcase classname=\"demo.a\" name=\"seed=1\" time=\"0.250\"/>"),
            std::string::npos);
  EXPECT_NE(x.find("<failure message=\"result &lt;completed&gt; &amp; &quot;more&quot;\" "
                   "type=\"failed\">"),
            std::string::npos);
  EXPECT_NE(x.find("type=\"crashed\""), std::string::npos);
  EXPECT_NE(x.find("type=\"timed_out\""), std::string::npos);
  EXPECT_NE(x.find("type=\"out_of_memory\""), std::string::npos);
  EXPECT_NE(x.find("a&lt;b &amp; c"), std::string::npos);
  // Testcases: one per job.
  std::size_t n = 0;
  for (auto p = x.find("<testcase "); p != std::string::npos; p = x.find("<testcase ", p + 1)) ++n;
  EXPECT_EQ(n, 5u);
}

TEST(Junit, TheCheckerCatchesBrokenXml) {
  EXPECT_NE(xml_error("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a><b></a>"), "");
  EXPECT_NE(xml_error("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a x=\"1\">&</a>"), "");
  EXPECT_NE(xml_error("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a x=1></a>"), "");
}

TEST(Summary, OneRowPerCaseAndTotals) {
  const std::string t = summary_table(sample());
  EXPECT_NE(
      t.find("a         2      1      1       0         0    0      0      0.500          1.5"),
      std::string::npos)
      << t;
  EXPECT_NE(t.find("5 job(s): 1 passed, 1 failed, 1 crashed, 1 timed out, 1 out of memory, 0 "
                   "error(s)"),
            std::string::npos);
}

std::vector<Results> split(const Results& r, std::size_t n) {
  std::vector<Results> out(n, r);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].shard = {i, n, "t"};
    out[i].jobs.clear();
    for (const auto& j : r.jobs)
      if (j.job.index % n == i) out[i].jobs.push_back(j);
  }
  return out;
}

TEST(Merge, ShardsBackIntoTheWhole) {
  const Results r = sample();
  auto parts = split(r, 3);
  std::swap(parts[0], parts[2]);
  const auto m = merge(parts);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(json_of(*m)["jobs"], json_of(r)["jobs"]);
  EXPECT_EQ(m->shard.count, 1u);
  EXPECT_DOUBLE_EQ(m->wall_time, 3 * r.wall_time);
}

TEST(Merge, Errors) {
  const Results r = sample();
  EXPECT_EQ(merge({}).error(), "nothing to merge");
  auto parts = split(r, 3);
  EXPECT_EQ(merge({parts[0], parts[1]}).error(), "shard 2 of 3 is missing");
  EXPECT_EQ(merge({parts[0], parts[0], parts[1]}).error(), "shard 0 of 3 is given twice");
  auto other = parts;
  other[1].spec_hash = "ffff";
  EXPECT_EQ(merge(other).error(),
            "result 2 comes from another spec (specs/demo.yaml ffff, not specs/demo.yaml "
            "0123456789abcdef)");
  other = parts;
  other[2].shard.count = 4;
  EXPECT_EQ(merge(other).error(), "result 3 is shard 2 of 4, the first of 3");
  other = parts;
  other[1].jobs.push_back(other[0].jobs[0]);
  EXPECT_EQ(merge(other).error(), "job 0 (a seed 1) is given twice");
  // A job index that is no job of the spec (-1 read as 2^64 - 1) took the place of a real one
  // and the job was lost without a word.
  other = parts;
  other[1].jobs.back().job.index = 99;
  EXPECT_EQ(merge(other).error(), "job 99 (b&c seed 3) is not a job of the spec's 5");
  other = parts;
  other[1].jobs.back().job.index = 0;
  other[0].jobs.erase(other[0].jobs.begin());
  EXPECT_EQ(merge(other).error(), "job 0 (b&c seed 3) is not one of shard 1 of 3");
  other = parts;
  other[1].shard.index = 7;
  EXPECT_EQ(merge(other).error(), "result 2 names shard 7 of 3");
  other = parts;
  other[1].jobs.pop_back();
  EXPECT_EQ(merge(other).error(), "the shards hold 4 of the spec's 5 jobs (an interrupted shard?)");
}

}  // namespace
}  // namespace manobra::batch::test
