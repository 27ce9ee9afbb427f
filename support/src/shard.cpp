// The shard a process runs, from options or the scheduler's environment.
#include "manobra/support/shard.h"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <tuple>

namespace manobra::support {

EnvLookup process_environment() {
  return [](const std::string& name) {
    const char* v = std::getenv(name.c_str());
    return v ? std::optional<std::string>(v) : std::nullopt;
  };
}

namespace {

tl::expected<std::size_t, std::string> whole(const std::string& name, const std::string& text) {
  std::size_t used = 0;
  std::size_t v = 0;
  try {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument(text);
    v = std::stoul(text, &used);
  } catch (const std::exception&) {
    return tl::unexpected(fmt::format("{}=\"{}\" is not a whole number", name, text));
  }
  return v;
}

}  // namespace

tl::expected<Shard, std::string> resolve_shard(std::optional<std::size_t> index_option,
                                               std::optional<std::size_t> count_option,
                                               const EnvLookup& env) {
  Shard s;
  const auto finish = [](Shard s) -> tl::expected<Shard, std::string> {
    if (s.count == 0) return tl::unexpected(fmt::format("shard count 0 (from {})", s.source));
    if (s.index >= s.count)
      return tl::unexpected(fmt::format("shard index {} is not below the shard count {} (from {})",
                                        s.index, s.count, s.source));
    return s;
  };
  const auto from_env =
      [&](const std::string& index_var, const std::string& count_var,
          const std::string& offset_var) -> std::optional<tl::expected<Shard, std::string>> {
    const auto index = env(index_var);
    if (!index) return std::nullopt;
    Shard s;
    s.source = index_var;
    auto i = whole(index_var, *index);
    if (!i) return tl::unexpected(i.error());
    std::size_t offset = 0;
    if (!offset_var.empty()) {
      if (const auto min = env(offset_var)) {
        auto m = whole(offset_var, *min);
        if (!m) return tl::unexpected(m.error());
        offset = *m;
      }
    }
    if (*i < offset)
      return tl::unexpected(fmt::format("{}={} is below {}={}", index_var, *i, offset_var, offset));
    s.index = *i - offset;
    if (count_option) {
      s.count = *count_option;
    } else if (const auto count = env(count_var)) {
      auto n = whole(count_var, *count);
      if (!n) return tl::unexpected(n.error());
      s.count = *n;
    } else {
      return tl::unexpected(
          fmt::format("{} is set but {} is not (nor --shard-count)", index_var, count_var));
    }
    return s;
  };
  // The schedulers' variables, in order of precedence: index, count, offset of the first index.
  const auto from_any_env = [&]() -> std::optional<tl::expected<Shard, std::string>> {
    for (const auto& [iv, cv, ov] :
         {std::tuple{"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN"},
          std::tuple{"JOB_COMPLETION_INDEX", "MANOBRA_SHARD_COUNT", ""},
          std::tuple{"GTEST_SHARD_INDEX", "GTEST_TOTAL_SHARDS", ""}})
      if (auto r = from_env(iv, cv, ov)) {
        if (!*r) return tl::unexpected(r->error());
        return finish(**r);
      }
    return std::nullopt;
  };
  if (index_option || count_option) {
    if (!index_option || !count_option) {
      // One option alone: the other may come from the environment below.
      if (count_option && !index_option) {
        if (auto r = from_any_env()) return *r;
      }
      return tl::unexpected(std::string("--shard-index and --shard-count go together"));
    }
    s.index = *index_option;
    s.count = *count_option;
    s.source = "options";
    return finish(s);
  }
  if (auto r = from_any_env()) return *r;
  s.source = "none";
  return s;
}

}  // namespace manobra::support
