// The files of a load: reading them (confined to the mission root, within the byte limits) and
// LFILE's checks and include chains.
#include "include_expander.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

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

Opened refused(Code code, const Location& where, std::string message) {
  return {nullptr, {code, where, std::move(message)}};
}

}  // namespace

Opened IncludeExpander::read(const std::string& path, const std::string& name,
                             const Location* included_at) {
  if (auto it = parsed_.find(path); it != parsed_.end()) return {it->second.get(), {}};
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
      return refused(Code::LF, where, fmt::format("cannot read {}: no such file", shown));
    case ReadStatus::Unreadable:
      return refused(Code::LF, where, fmt::format("cannot read {}: {}", shown, r.detail));
    case ReadStatus::Escapes:
      return refused(Code::LF, where,
                     fmt::format("cannot read {}: it resolves outside the mission root", shown));
    case ReadStatus::TooLarge:
      return refused(
          Code::CM, where,
          max < limits_.max_file_bytes
              ? fmt::format("cannot read {}: the mission's files together exceed {} bytes", shown,
                            limits_.max_total_bytes)
              : fmt::format("cannot read {}: larger than {} bytes", shown, limits_.max_file_bytes));
  }
  const std::string_view bytes = r.lent ? *r.lent : std::string_view(r.text);
  if (bytes.size() > max)  // a source that ignored max_bytes
    return refused(Code::CM, where,
                   fmt::format("cannot read {}: larger than {} bytes", shown, max));
  total_bytes_ += bytes.size();
  auto loaded = std::make_unique<SourceFile>();
  // The walk's views point into the bytes: kept (or lent) until the end of the load.
  loaded->text = std::move(r.text);
  loaded->view = r.lent ? *r.lent : std::string_view(loaded->text);
  loaded->name = name;
  loaded->index = static_cast<Index>(file_names_.size());
  file_names_.push_back(name);
  return {parsed_.emplace(path, std::move(loaded)).first->second.get(), {}};
}

Opened IncludeExpander::open_top(const std::string& path, const std::string& name) {
  open_files_.push_back(path);
  Opened opened = read(path, name, nullptr);
  open_indices_.push_back(opened.file ? opened.file->index : 0);
  return opened;
}

Opened IncludeExpander::enter(std::string_view rel, const Location& here) {
  if (rel.empty())
    return refused(Code::LF, here, "LFILE needs a file's path: <LFILE=\"file.mis\">");
  if (rel.front() == '/' || rel.find('\\') != std::string::npos) {
    return refused(Code::LF, here,
                   fmt::format("LFILE \"{}\": the path must be relative, '/'-separated, inside the "
                               "mission root",
                               rel));
  }
  const auto path = normalise(dir_of(open_files_.back()), rel);
  if (!path || path->empty())
    return refused(Code::LF, here, fmt::format("LFILE \"{}\" leaves the mission root", rel));
  if (std::find(open_files_.begin(), open_files_.end(), *path) != open_files_.end()) {
    std::string cycle;
    for (auto it = std::find(open_files_.begin(), open_files_.end(), *path);
         it != open_files_.end(); ++it)
      cycle += *it + " -> ";
    return refused(Code::LF, here, fmt::format("LFILE cycle: {}{}", cycle, *path));
  }
  if (open_files_.size() > limits_.max_include_depth) {
    return refused(Code::CM, here,
                   fmt::format("LFILE nested deeper than {} files", limits_.max_include_depth));
  }
  Opened opened = read(*path, *path, &here);
  if (!opened.file) return opened;
  inclusions_.push_back({chain_id_, open_indices_.back(), here.line, here.column});
  chain_id_ = static_cast<std::uint32_t>(inclusions_.size() - 1);
  open_files_.push_back(*path);
  open_indices_.push_back(opened.file->index);
  return opened;
}

void IncludeExpander::leave() {
  chain_id_ = inclusions_[chain_id_].parent;
  open_files_.pop_back();
  open_indices_.pop_back();
}

std::vector<Location> IncludeExpander::chain(std::uint32_t id) const {
  std::vector<Location> out;
  for (; id != 0; id = inclusions_[id].parent) {
    const Inclusion& at = inclusions_[id];
    out.push_back({file_names_[at.file], at.line, at.column});
  }
  return out;
}

}  // namespace manobra::mission::lang
