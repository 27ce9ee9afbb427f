// The files of a load: walking each as the parser reads it, LFILE where it stands (the
// IncludeExpander reads and checks the files), and the load from its top file to its result.
#include <fmt/format.h>

#include <algorithm>

#include "builder.h"

namespace manobra::mission::lang {
namespace {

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

void Builder::walk_file(SourceFile& l, const Ctx& ctx) {
  FileState fs;
  fs.origin = origin();
  fs.quiet = l.walked;
  if (!l.walked) {
    l.limits.max_depth = limits_.max_depth;
    l.limits.max_attributes = limits_.max_attributes;
    l.limits.max_elements = limits_.max_elements - std::min(total_elements_, limits_.max_elements);
    l.limits.max_diagnostics =
        diagnostics_.capped()
            ? 0
            : limits_.max_diagnostics - std::min(diagnostics_.size(), limits_.max_diagnostics);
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
  only_head(it, "it takes only the file's path");
  const Location here = at(it.e.where);
  const Opened opened = includes_.enter(it.e.name, here);
  if (!opened.file) {
    report(opened.refusal.code, opened.refusal.where, opened.refusal.message);
    return;
  }
  walk_file(*opened.file, ctx);
  includes_.leave();
}

LoadResult Builder::run(std::string_view top, std::string display_name) {
  const std::string path(top);
  model_.source = display_name;
  const Opened top_file = includes_.open_top(path, display_name);
  if (!top_file.file) {
    report(top_file.refusal.code, top_file.refusal.where, top_file.refusal.message);
  } else {
    SourceFile* loaded = top_file.file;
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
  r.diagnostics = diagnostics_.take_in_order();
  if (r.diagnostics.empty()) {
    r.status = LoadStatus::Ok;
    model_.texts = std::move(texts_);
    r.mission = std::move(model_);
  }
  return r;
}

}  // namespace manobra::mission::lang
