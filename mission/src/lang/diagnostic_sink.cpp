// The diagnostics of one load, in the order of the elements they concern.
#include "diagnostic_sink.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace manobra::mission::lang {

void DiagnosticSink::report(Origin origin, Code code, Location where, std::string message) {
  if (capped_) return;
  if (diags_.size() >= max_) {
    capped_ = true;
    message = fmt::format("more than {} errors: further errors are not reported", max_);
    code = Code::CM;
  }
  diags_.push_back({{code, std::move(where), std::move(message), {}}, origin});
}

Diagnostics DiagnosticSink::take_in_order(
    const std::function<std::vector<Location>(std::uint32_t)>& chain) {
  std::vector<std::size_t> order(diags_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return diags_[a].origin.ordinal < diags_[b].origin.ordinal;
  });
  Diagnostics out;
  out.reserve(diags_.size());
  for (const auto i : order) {
    out.push_back(std::move(diags_[i].d));
    out.back().included_from = chain(diags_[i].origin.chain);
  }
  diags_.clear();
  return out;
}

}  // namespace manobra::mission::lang
