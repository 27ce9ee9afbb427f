// The files of a load: walking each as the parser reads it, LFILE where it stands (the
// IncludeExpander reads and checks the files), and the load from its top file to its result.
#include <fmt/format.h>

#include <algorithm>

#include "builder.h"

namespace manobra::mission::lang {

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
    // The model's arrays grow with what is kept: nothing is reserved from the text, whose
    // comments and included files say nothing of what it holds.
    walk_file(*top_file.file, {});
    resolve();
  }
  return finish();
}

LoadResult Builder::finish() {
  LoadResult r;
  r.diagnostics =
      diagnostics_.take_in_order([this](std::uint32_t id) { return includes_.chain(id); });
  if (r.diagnostics.empty()) {
    r.status = LoadStatus::Ok;
    model_.texts = std::move(texts_);
    r.mission = std::move(model_);
  }
  return r;
}

}  // namespace manobra::mission::lang
