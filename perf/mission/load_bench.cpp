// Load + validate of generated missions with 1k, 10k and 100k maneuvers (not a test).
// Each maneuver holds an action and two transitions; every tenth also holds an action with two
// sub-maneuvers. peak_rss_MiB is the process's peak resident set (getrusage): run one size per
// process (--benchmark_filter='Load/100000$') to read it for that size alone. It includes the
// generated text and the MemorySource's copy of it (2 x file_MiB), which the load itself lends.
// page_faults is the process's minor page faults per load (getrusage, over the timed loop).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <string>

#include "manobra/mission/loader.h"

namespace {

using namespace manobra::mission;

std::string generate(int maneuvers) {
  std::string s =
      "<VAR>\n{N=\"x\" TYPE=\"long int\" VAL=\"0\"}\n{N=\"y\" TYPE=\"float\" VAL=\"2.5\"}\n"
      "</VAR>\n";
  s.reserve(static_cast<std::size_t>(maneuvers) * 220);
  for (int i = 0; i < maneuvers; ++i) {
    // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict) on `"m" + std::to_string(i)`.
    std::string next = "END";
    if (i + 1 < maneuvers) next.assign("m").append(std::to_string(i + 1));
    s.append("<MMAN=\"m").append(std::to_string(i));
    s += "\">\n  <MAC=\"wait\" DURATION=\"1.5\"></MAC>\n";
    if (i % 10 == 0)
      s += "  <MAC=\"sub\" INIT=\"1\">\n"
           "    <MMAN=\"a\"><MAC=\"set\" VAR=\"x\" VAL=\"1\"></MAC><TTRANS=\"done\" JPM=\"b\">"
           "</MMAN>\n"
           "    <MMAN=\"b\"><TTRANS=\"elapsed\" SECONDS=\"$y\" JPM=\"END\"></MMAN>\n  </MAC>\n";
    s.append("  <TTRANS=\"done\" JPM=\"").append(next);
    s += "\" TIME=\"0.5\">\n  <TTRANS=\"var\" VAR=\"x\" OP=\">=\" VALUE=\"$y\" "
         "JPM=\"ABORT\">\n</MMAN>\n";
  }
  return s;
}

rusage usage() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u;
}

double peak_rss_mib() {
  return static_cast<double>(usage().ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The benchmark is named after the function (docs/language.md filters on "Load/100000").
void Load(benchmark::State& state) {  // NOLINT(readability-identifier-naming)
  Registry registry;
  if (register_builtins(registry) != RegisterStatus::Ok) state.SkipWithError("built-ins");
  MemorySource source;
  const std::string text = generate(static_cast<int>(state.range(0)));
  source.add("generated.mis", text);
  std::size_t maneuvers = 0;
  const long faults_before = usage().ru_minflt;
  for (auto _ : state) {
    const LoadResult r = load_mission(source, "generated.mis", registry);
    if (r.status != LoadStatus::Ok) {
      state.SkipWithError("generated mission did not load");
      return;
    }
    maneuvers = r.mission->maneuvers.size();
    benchmark::DoNotOptimize(r.mission->transitions.data());
  }
  const long faults = usage().ru_minflt - faults_before;
  state.counters["page_faults"] =
      static_cast<double>(faults) / static_cast<double>(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.counters["maneuvers"] = static_cast<double>(maneuvers);
  state.counters["file_MiB"] = static_cast<double>(text.size()) / (1024.0 * 1024.0);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

BENCHMARK(Load)->Arg(1'000)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
