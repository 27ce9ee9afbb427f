// The diagnostics of one load, in the order of the elements they concern.
#include "diagnostic_sink.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace manobra::mission::lang {
namespace {

/// The longest prefix of `s` of at most `n` bytes that does not end inside a UTF-8 sequence.
std::size_t boundary(std::string_view s, std::size_t n) {
  if (n >= s.size()) return s.size();
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return n;
}

}  // namespace

std::string clipped(std::string message) {
  constexpr std::string_view kCut = "…";
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t open = message.find('"', at);
    const std::size_t close = open == std::string::npos ? open : message.find('"', open + 1);
    if (close == std::string::npos) break;
    const std::string_view quoted = std::string_view(message).substr(open + 1, close - open - 1);
    out.append(message, at, open + 1 - at);
    if (quoted.size() > kMaxQuoted) {
      out.append(quoted.substr(0, boundary(quoted, kMaxQuoted - kCut.size())));
      out.append(kCut);
    } else {
      out.append(quoted);
    }
    out += '"';
    at = close + 1;
  }
  out.append(message, at);
  if (out.size() > kMaxMessage) {
    out.resize(boundary(out, kMaxMessage - kCut.size()));
    out.append(kCut);
  }
  return out;
}

void DiagnosticSink::report(Origin origin, Code code, Location where, std::string message) {
  if (capped_) return;
  FileCount& file = files_[where.file];
  if (file.note != SIZE_MAX) {  // over its limit: counted only
    ++notes_[file.note].count;
    return;
  }
  if (size() >= max_) {
    capped_ = true;
    message = fmt::format("more than {} errors: further errors are not reported", max_);
    code = Code::CM;
  } else if (file.kept >= max_file_) {
    file.note = notes_.size();
    notes_.push_back({std::move(where), origin.chain, 1});
    return;
  }
  ++file.kept;
  diags_.push_back({{code, std::move(where), clipped(std::move(message)), {}}, origin});
}

Diagnostics DiagnosticSink::take_in_order(
    const std::function<std::vector<Location>(std::uint32_t)>& chain) {
  std::vector<std::size_t> order(diags_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return diags_[a].origin.ordinal < diags_[b].origin.ordinal;
  });
  Diagnostics out;
  out.reserve(size());
  for (const auto i : order) {
    out.push_back(std::move(diags_[i].d));
    out.back().included_from = chain(diags_[i].origin.chain);
  }
  for (Note& n : notes_) {
    std::string message = fmt::format("{} more error{} in {} not shown (at most {} a file)",
                                      n.count, n.count == 1 ? "" : "s", n.where.file, max_file_);
    out.push_back({Code::CM, std::move(n.where), clipped(std::move(message)), chain(n.chain)});
  }
  diags_.clear();
  notes_.clear();
  return out;
}

}  // namespace manobra::mission::lang
