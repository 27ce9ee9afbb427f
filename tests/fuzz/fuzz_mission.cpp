// Fuzz target: the mission loader with includes, through an in-memory file source.
// The input is split into files: the text before the first separator line is "mission.mis";
// every line "#### NAME" starts the file NAME (root-relative, as an LFILE names it). The loader
// resolves against the built-ins and planning's actions and transitions, then every loaded
// mission is drawn as a graph (dot and mermaid), which walks the whole model.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/mission/graph.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/registry.h"
#include "manobra/planning/register.h"

namespace {

const manobra::mission::Registry& registry() {
  static const manobra::mission::Registry r = [] {
    manobra::mission::Registry reg;
    (void)manobra::mission::register_builtins(reg);
    (void)manobra::planning::register_planning(reg);
    return reg;
  }();
  return r;
}

constexpr std::string_view kSeparator = "#### ";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::mission;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  MemorySource files;
  std::string name = "mission.mis";
  std::size_t start = 0;
  while (true) {
    std::size_t sep = input.find(kSeparator, start);
    while (sep != std::string_view::npos && sep != 0 && input[sep - 1] != '\n')
      sep = input.find(kSeparator, sep + 1);
    const std::size_t end = sep == std::string_view::npos ? input.size() : sep;
    files.add(name, std::string(input.substr(start, end - start)));
    if (sep == std::string_view::npos) break;
    const std::size_t name_begin = sep + kSeparator.size();
    const std::size_t eol = std::min(input.find('\n', name_begin), input.size());
    name = std::string(input.substr(name_begin, eol - name_begin));
    start = std::min(eol + 1, input.size());
  }
  LoadOptions options;
  // Small enough that no input of a few kilobytes (and its includes) is slow, as in a real load.
  options.limits.max_total_bytes = 8u << 20;
  options.limits.max_elements = 200'000;
  const LoadResult r = load_mission(files, "mission.mis", registry(), options);
  if (r.status == LoadStatus::Ok) {
    FUZZ_CHECK(r.mission && r.diagnostics.empty());
    FUZZ_CHECK(!mission_graph(*r.mission, GraphFormat::Dot).empty());
    FUZZ_CHECK(!mission_graph(*r.mission, GraphFormat::Mermaid).empty());
  } else {
    FUZZ_CHECK(!r.mission && !r.diagnostics.empty());  // a failed load always says why
    FUZZ_CHECK(r.diagnostics.size() <= options.limits.max_diagnostics + 8);
    for (const auto& d : r.diagnostics) {
      FUZZ_CHECK(!d.message.empty() && d.message.find('\n') == std::string::npos);
      FUZZ_CHECK(d.message.size() <= 1024);  // long quoted texts are cut
      FUZZ_CHECK(!format_diagnostic(d).empty());
    }
  }
  return 0;
}
