// The spec file: top level, located errors and scalar readers.
#include "manobra/batch/spec.h"

#include <fmt/format.h>

#include <set>

#include "manobra/support/files.h"
#include "manobra/support/text.h"
#include "spec_detail.h"

namespace manobra::batch {

namespace fs = std::filesystem;

SpecResult parse_spec(std::string_view text, const std::string& file, const fs::path& base_dir) {
  support::Reader r(file, fs::absolute(base_dir).lexically_normal());
  auto tree = support::parse_tree(text, file);
  if (!tree) return tl::unexpected(tree.error());
  const support::Node& root = *tree;
  if (!root.is_map()) {
    r.error(root, "a spec is a map with a \"cases\" list (and optional \"defaults\")");
    return tl::unexpected(r.take_errors());
  }
  r.check_keys(root, {"name", "defaults", "cases"}, "the spec");
  Case defaults;
  if (root["defaults"]) {
    if (!root["defaults"].is_map())
      r.error(root["defaults"], "\"defaults\" must be a map of case settings");
    else
      defaults = detail::parse_case(r, root["defaults"], defaults, true);
  }
  Spec spec;
  spec.file = file;
  spec.hash = support::fnv1a(text);
  const support::Node& cases = root["cases"];
  if (!cases) {
    r.error(root, "the spec has no \"cases\" list");
  } else if (!cases.is_sequence() || cases.size() == 0) {
    r.error(cases, "\"cases\" must be a non-empty list of cases");
  } else {
    std::set<std::string> names;
    std::uint64_t jobs = 0;
    for (const auto& node : cases.items()) {
      if (!node.is_map()) {
        r.error(node, "a case must be a map (with at least \"mission\")");
        continue;
      }
      const std::size_t before = r.errors().size();
      Case c = detail::parse_case(r, node, defaults, false);
      if (r.errors().size() != before) continue;
      if (!names.insert(c.name).second) {
        r.error(node["name"] ? node["name"] : node,
                fmt::format("case name \"{}\" is used twice", c.name));
        continue;
      }
      // Counted as each case is read (a case copies the defaults' seeds), so that a spec of
      // too many jobs is refused before it could fill the memory.
      jobs += c.seeds.size();
      if (jobs > support::kMaxJobs) {
        r.error(node, fmt::format("the spec makes more than {} jobs (cases times seeds) by this "
                                  "case; split it into several specs",
                                  support::kMaxJobs));
        break;
      }
      spec.cases.push_back(std::move(c));
    }
  }
  if (!r.ok()) return tl::unexpected(r.take_errors());
  return spec;
}

SpecResult load_spec(const fs::path& file) {
  auto text = support::read_file(file);
  if (!text)
    return tl::unexpected(support::LocatedErrors{{file.string(), 0, 0, text.error().message}});
  return parse_spec(*text, file.string(), file.parent_path().empty() ? "." : file.parent_path());
}

}  // namespace manobra::batch
