// JUnit XML (the schema Jenkins, GitLab and GitHub reporters read).
#include <fmt/format.h>

#include <map>

#include "manobra/batch/report.h"
#include "manobra/support/text.h"

namespace manobra::batch {

using support::xml_escape;

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string suite_name(const Results& r) {
  std::string stem = r.spec;
  if (const auto slash = stem.find_last_of('/'); slash != std::string::npos)
    stem = stem.substr(slash + 1);
  if (const auto dot = stem.find_last_of('.'); dot != std::string::npos && dot > 0)
    stem = stem.substr(0, dot);
  return stem.empty() ? std::string("batch") : stem;
}

}  // namespace

std::string to_junit(const Results& r) {
  std::map<std::size_t, std::vector<const JobResult*>> by_case;
  for (const auto& j : r.jobs) by_case[j.job.case_index].push_back(&j);
  const Totals t = totals(r.jobs);
  double wall = 0;
  for (const auto& j : r.jobs) wall += j.wall_time;
  const std::string spec = suite_name(r);
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format(
      "<testsuites name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
      "skipped=\"0\" time=\"{:.3f}\">\n",
      xml_escape(spec), t.jobs, t.failed, t.jobs - t.passed - t.failed, wall);
  for (const auto& [index, jobs] : by_case) {
    std::vector<JobResult> copy;
    double suite_wall = 0;
    for (const auto* j : jobs) {
      copy.push_back(*j);
      suite_wall += j->wall_time;
    }
    const Totals s = totals(copy);
    const std::string name = r.cases.at(index);
    x += fmt::format(
        "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
        "skipped=\"0\" time=\"{:.3f}\">\n",
        xml_escape(spec + "." + name), s.jobs, s.failed, s.jobs - s.passed - s.failed, suite_wall);
    for (const auto* j : jobs) {
      x += fmt::format("    <testcase classname=\"{}\" name=\"seed={}\" time=\"{:.3f}\"",
                       xml_escape(spec + "." + name), j->job.seed, j->wall_time);
      if (j->verdict == Verdict::Passed) {
        x += "/>\n";
        continue;
      }
      x += ">\n";
      const std::string message =
          j->failures.empty() ? std::string(verdict_name(j->verdict)) : j->failures.front();
      const char* tag = j->verdict == Verdict::Failed ? "failure" : "error";
      x += fmt::format("      <{} message=\"{}\" type=\"{}\">{}</{}>\n", tag, xml_escape(message),
                       verdict_name(j->verdict), xml_escape(joined(j->failures)), tag);
      std::string out = j->trace_file.empty() ? "" : "trace: " + j->trace_file + "\n";
      out += "last trace lines:\n" + joined(j->trace_tail);
      if (!j->output_tail.empty()) out += "last output lines:\n" + joined(j->output_tail);
      x += fmt::format("      <system-out>{}</system-out>\n", xml_escape(out));
      x += "    </testcase>\n";
    }
    x += "  </testsuite>\n";
  }
  x += "</testsuites>\n";
  return x;
}

}  // namespace manobra::batch
