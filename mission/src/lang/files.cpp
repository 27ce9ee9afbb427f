// The files of a load: reading them (confined to the mission root), walking each as the parser
// reads it, LFILE where it stands, and the load from its top file to its result.
#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "builder.h"

namespace manobra::mission::lang {
namespace {

std::string dir_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

/// Joins and normalises a root-relative path; nullopt when ".." leaves the root.
std::optional<std::string> normalise(const std::string& dir, std::string_view rel) {
  std::vector<std::string_view> parts;
  const std::string joined = dir.empty() ? std::string(rel) : dir + "/" + std::string(rel);
  std::string_view rest = joined;
  while (!rest.empty()) {
    const auto slash = rest.find('/');
    const auto part = rest.substr(0, slash);
    rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (parts.empty()) return std::nullopt;
      parts.pop_back();
      continue;
    }
    parts.push_back(part);
  }
  std::string out;
  for (const auto& p : parts) {
    if (!out.empty()) out += '/';
    out += p;
  }
  return out;
}

struct TagCounts {
  std::size_t maneuvers = 0, actions = 0, transitions = 0, entries = 0, values = 0;
};

/// Upper bounds of what a file holds, from its opening tags (values: a guess, room for four
/// parameters a node; more only make the array grow).
TagCounts count_tags(std::string_view text) {
  TagCounts n;
  for (auto at = text.find('{'); at != std::string_view::npos; at = text.find('{', at + 1))
    ++n.entries;
  for (auto at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    const char c1 = at + 2 < text.size() ? text[at + 1] : '\0';
    if (c1 == 'M' && text[at + 2] == 'M')
      ++n.maneuvers;
    else if (c1 == 'M' && text[at + 2] == 'A')
      ++n.actions;
    else if (c1 == 'T')
      ++n.transitions;
  }
  n.values = 4 * (n.actions + n.transitions);
  return n;
}

}  // namespace

void Builder::take_parse_diagnostics() {
  FileState& fs = *walking_.back();
  for (; fs.taken < fs.parse.size(); ++fs.taken) {
    Diagnostic& d = fs.parse[fs.taken];
    if (!fs.quiet) report_at(fs.origin, d.code, std::move(d.where), std::move(d.message));
  }
}

Builder::Loaded* Builder::read_file(const std::string& path, const std::string& name,
                                    const Location* included_at) {
  if (auto it = parsed_.find(path); it != parsed_.end()) return it->second.get();
  const Location where = included_at ? *included_at : Location{name, 1, 1};
  const std::size_t room =
      limits_.max_total_bytes - std::min(total_bytes_, limits_.max_total_bytes);
  const std::size_t max = std::min(limits_.max_file_bytes, room);
  ReadResult r = files_.read(path, max);
  const std::string shown = included_at ? fmt::format("LFILE \"{}\"", path) : name;
  switch (r.status) {
    case ReadStatus::Ok:
      break;
    case ReadStatus::NotFound:
      report(Code::LF, where, fmt::format("cannot read {}: no such file", shown));
      return nullptr;
    case ReadStatus::Unreadable:
      report(Code::LF, where, fmt::format("cannot read {}: {}", shown, r.detail));
      return nullptr;
    case ReadStatus::Escapes:
      report(Code::LF, where,
             fmt::format("cannot read {}: it resolves outside the mission root", shown));
      return nullptr;
    case ReadStatus::TooLarge:
      report(
          Code::CM, where,
          max < limits_.max_file_bytes
              ? fmt::format("cannot read {}: the mission's files together exceed {} bytes", shown,
                            limits_.max_total_bytes)
              : fmt::format("cannot read {}: larger than {} bytes", shown, limits_.max_file_bytes));
      return nullptr;
  }
  const std::string_view bytes = r.lent ? *r.lent : std::string_view(r.text);
  if (bytes.size() > max) {  // a source that ignored max_bytes
    report(Code::CM, where, fmt::format("cannot read {}: larger than {} bytes", shown, max));
    return nullptr;
  }
  total_bytes_ += bytes.size();
  auto loaded = std::make_unique<Loaded>();
  // The walk's views point into the bytes: kept (or lent) until the end of the load.
  loaded->text = std::move(r.text);
  loaded->view = r.lent ? *r.lent : std::string_view(loaded->text);
  loaded->name = name;
  loaded->index = static_cast<Index>(model_.files.size());
  model_.files.push_back(name);
  return parsed_.emplace(path, std::move(loaded)).first->second.get();
}

void Builder::walk_file(Loaded& l, const Ctx& ctx) {
  FileState fs;
  fs.origin = origin();
  fs.quiet = l.walked;
  if (!l.walked) {
    l.limits.max_depth = limits_.max_depth;
    l.limits.max_attributes = limits_.max_attributes;
    l.limits.max_elements = limits_.max_elements - std::min(total_elements_, limits_.max_elements);
    l.limits.max_diagnostics =
        capped_ ? 0 : limits_.max_diagnostics - std::min(diags_.size(), limits_.max_diagnostics);
  }
  const Index outer_file = file_;
  const std::string* outer_name = file_name_;
  file_ = l.index;
  file_name_ = &l.name;
  walking_.push_back(&fs);
  Frame top;
  top.type = Frame::Type::File;
  top.inner = ctx;
  push(top);
  stream(l.view, l.name, l.limits, fs.parse, *this);
  take_parse_diagnostics();
  frames_.pop_back();
  walking_.pop_back();
  file_ = outer_file;
  file_name_ = outer_name;
  l.walked = true;
}

void Builder::include(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  only_head(it, "it takes only the file's path");
  const Location here = at(e.where);
  const std::string_view rel = e.name;
  if (rel.empty()) {
    report(Code::LF, here, "LFILE needs a file's path: <LFILE=\"file.mis\">");
    return;
  }
  if (rel.front() == '/' || rel.find('\\') != std::string::npos) {
    report(Code::LF, here,
           fmt::format("LFILE \"{}\": the path must be relative, '/'-separated, inside the "
                       "mission root",
                       rel));
    return;
  }
  const auto path = normalise(dir_of(open_files_.back()), rel);
  if (!path || path->empty()) {
    report(Code::LF, here, fmt::format("LFILE \"{}\" leaves the mission root", rel));
    return;
  }
  if (std::find(open_files_.begin(), open_files_.end(), *path) != open_files_.end()) {
    std::string cycle;
    for (auto it = std::find(open_files_.begin(), open_files_.end(), *path);
         it != open_files_.end(); ++it)
      cycle += *it + " -> ";
    report(Code::LF, here, fmt::format("LFILE cycle: {}{}", cycle, *path));
    return;
  }
  if (open_files_.size() > limits_.max_include_depth) {
    report(Code::CM, here,
           fmt::format("LFILE nested deeper than {} files", limits_.max_include_depth));
    return;
  }
  Loaded* loaded = read_file(*path, *path, &here);
  if (!loaded) return;
  chain_.push_back(here);
  open_files_.push_back(*path);
  const std::uint32_t outer_chain = chain_id_;
  chain_id_ = static_cast<std::uint32_t>(chains_.size());
  chains_.emplace_back(chain_.rbegin(), chain_.rend());
  walk_file(*loaded, ctx);
  chain_id_ = outer_chain;
  open_files_.pop_back();
  chain_.pop_back();
}

LoadResult Builder::run(std::string_view top, std::string display_name) {
  const std::string path(top);
  model_.source = display_name;
  texts_ = std::make_shared<TextStore>();
  open_files_.push_back(path);
  if (Loaded* loaded = read_file(path, display_name, nullptr)) {
    // Room for the top file's elements up front, counted from its tags: the model's vectors do
    // not grow element by element (included files still may). Room that is never written
    // costs no memory, so the bounds are generous.
    const TagCounts n = count_tags(loaded->view);
    model_.variables.reserve(n.entries);
    model_.maneuvers.reserve(n.maneuvers);
    maneuver_origin_.reserve(n.maneuvers);
    model_.actions.reserve(n.actions);
    model_.transitions.reserve(n.transitions);
    jumps_.reserve(n.transitions);
    model_.params.reserve(n.values);
    model_.lists.reserve(n.maneuvers + n.actions + n.transitions);
    walk_file(*loaded, {});
    resolve();
  }
  return finish();
}

LoadResult Builder::finish() {
  LoadResult r;
  std::vector<std::size_t> order(diags_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return diag_order_[a] < diag_order_[b]; });
  r.diagnostics.reserve(diags_.size());
  for (const auto i : order) r.diagnostics.push_back(std::move(diags_[i]));
  if (r.diagnostics.empty()) {
    r.status = LoadStatus::Ok;
    model_.texts = std::move(texts_);
    r.mission = std::move(model_);
  }
  return r;
}

}  // namespace manobra::mission::lang
