// The builder's walk: elements in file order, LFILE expanded where it stands.
#include "builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace manobra::mission::lang {
namespace {

using syntax::Kind;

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

std::string_view element_phrase(Kind k) {
  switch (k) {
    case Kind::Maneuver:
      return "a maneuver begins only at the top level, in a <MSEQ> or inside an action "
             "<MAC>…</MAC>, not inside a maneuver";
    case Kind::Action:
      return "an action stands only inside a maneuver, after <MMAN=…> and before </MMAN>";
    case Kind::Transition:
      return "a transition stands only inside a maneuver, before its </MMAN>";
    case Kind::Sequence:
      return "<MSEQ> stands only at the top level of a mission, outside any other element";
    default:
      return "this element cannot stand here";
  }
}

}  // namespace

void Builder::report(Code code, Location where, std::string message) {
  report_at(origin(), code, std::move(where), std::move(message));
}

void Builder::report_at(Origin origin, Code code, Location where, std::string message) {
  if (capped_) return;
  if (diags_.size() >= limits_.max_diagnostics) {
    capped_ = true;
    message = fmt::format("more than {} errors: further errors are not reported",
                          limits_.max_diagnostics);
    code = Code::CM;
  }
  diags_.push_back({code, std::move(where), std::move(message), chains_[origin.chain]});
  diag_order_.push_back(origin.ordinal);
}

void Builder::adopt_parse_diagnostics(std::size_t from, const Location* included_at) {
  for (std::size_t i = from; i < diags_.size(); ++i) {
    auto& chain = diags_[i].included_from;
    if (included_at) chain.push_back(*included_at);
    chain.insert(chain.end(), chain_.rbegin(), chain_.rend());
    diag_order_.push_back(ordinal_);
  }
  if (diags_.size() >= limits_.max_diagnostics) capped_ = true;
}

const syntax::File* Builder::read_file(const std::string& path, const std::string& name,
                                       const Location* included_at) {
  if (auto it = parsed_.find(path); it != parsed_.end()) return &it->second->file;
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
  if (r.text.size() > max) {  // a source that ignored max_bytes
    report(Code::CM, where, fmt::format("cannot read {}: larger than {} bytes", shown, max));
    return nullptr;
  }
  total_bytes_ += r.text.size();
  syntax::ParseLimits pl;
  pl.max_depth = limits_.max_depth;
  pl.max_attributes = limits_.max_attributes;
  pl.max_elements = limits_.max_elements - std::min(total_elements_, limits_.max_elements);
  pl.max_diagnostics = capped_ ? 0 : limits_.max_diagnostics;
  const std::size_t before = diags_.size();
  auto loaded = std::make_unique<Loaded>();
  loaded->text = std::move(r.text);  // the parsed file's views point into it: kept until the end
  loaded->file = syntax::parse(loaded->text, name, pl, diags_);
  adopt_parse_diagnostics(before, included_at);
  total_elements_ += loaded->file.elements.size();
  return &parsed_.emplace(path, std::move(loaded)).first->second->file;
}

void Builder::walk(const syntax::File& f, syntax::Siblings items, const Ctx& ctx) {
  for (const auto i : items) element(f, f.elements[i], ctx);
}

bool Builder::placed(const syntax::File& f, const syntax::Element& e, const Ctx& ctx) {
  bool ok = true;
  switch (e.kind) {
    case Kind::Maneuver:
      ok = ctx.where != Where::Maneuver;
      break;
    case Kind::Action:
    case Kind::Transition:
      ok = ctx.where == Where::Maneuver;
      break;
    case Kind::Sequence:
      ok = ctx.where == Where::Top;
      break;
    default:
      break;
  }
  if (!ok) report(Code::LF, at(f, e.where), std::string(element_phrase(e.kind)));
  return ok;
}

void Builder::element(const syntax::File& f, const syntax::Element& e, const Ctx& ctx) {
  if (e.misplaced) return;
  ++ordinal_;
  if (!placed(f, e, ctx)) return;
  switch (e.kind) {
    case Kind::Var:
      if (maneuver_created_)
        report(Code::AV, at(f, e.where),
               "variables cannot be declared once maneuvers are created: <VAR> blocks stand "
               "before the first <MMAN>");
      else if (ctx.where != Where::Top)
        report(Code::LF, at(f, e.where),
               "<VAR> stands only at the top level of a mission, before the first maneuver");
      else
        var_block(f, e);
      return;
    case Kind::VarEntry:
      return;  // the parser keeps entries inside <VAR> only
    case Kind::Maneuver:
      maneuver(f, e, ctx);
      return;
    case Kind::Action:
      action(f, e, ctx);
      return;
    case Kind::Transition:
      transition(f, e, ctx);
      return;
    case Kind::Include:
      include(f, e, ctx);
      return;
    case Kind::Sequence:
      sequence(f, e);
      return;
  }
}

void Builder::var_block(const syntax::File& f, const syntax::Element& e) {
  for (const auto i : f.children(e)) {
    ++ordinal_;
    variable(f, f.elements[i]);
  }
}

void Builder::variable(const syntax::File& f, const syntax::Element& e) {
  const syntax::Attribute* n = nullptr;
  const syntax::Attribute* type = nullptr;
  const syntax::Attribute* val = nullptr;
  for (const auto& a : f.attributes_of(e)) {
    if (a.key == "N")
      n = &a;
    else if (a.key == "TYPE")
      type = &a;
    else if (a.key == "VAL")
      val = &a;
    else
      report(Code::LF, at(f, a.key_at),
             fmt::format("unknown attribute {} of a variable: it takes N, TYPE and VAL", a.key));
  }
  if (!n || !type || !val) {
    std::string missing;
    for (auto [attr, key] : {std::pair{n, "N"}, {type, "TYPE"}, {val, "VAL"}})
      if (!attr) missing += missing.empty() ? key : std::string(", ") + key;
    report(Code::LF, at(f, e.where),
           fmt::format("variable without {}: {{N=\"x\" TYPE=\"int\" "
                       "VAL=\"0\"}}",
                       missing));
    return;
  }
  const std::string_view name = n->value;
  if (name.empty() || name[0] == '$' || name.find_first_of(" \t") != std::string_view::npos) {
    report(Code::LF, at(f, n->value_at),
           fmt::format("invalid variable name \"{}\": not empty, no blanks, no leading $", name));
    return;
  }
  const auto vt = parse_var_type(type->value);
  if (!vt) {
    report(Code::AV, at(f, type->value_at),
           fmt::format("unknown TYPE \"{}\" of variable {} (types as in the table: int, unsigned "
                       "int, long int, float, double, …)",
                       type->value, name));
    return;
  }
  const ParsedValue pv = parse_value(*vt, val->value);
  if (!pv.value) {
    report(Code::AV, at(f, val->value_at),
           pv.error == ValueError::OutOfRange
               ? fmt::format("VAL \"{}\" of variable {} is out of the range of {}", val->value,
                             name, type->value)
               : fmt::format("VAL \"{}\" of variable {} is not a {} value", val->value, name,
                             is_integral(*vt) ? "whole-number" : "decimal"));
    return;
  }
  if (auto it = variable_index_.find(name); it != variable_index_.end()) {
    const Variable& old = model_.variables[it->second];
    if (old.type != *vt || old.initial != *pv.value)
      report(Code::AV, at(f, n->value_at),
             fmt::format("variable {} redeclared as {} {} (declared {} {} at {}:{}:{})", name,
                         type->value, val->value, var_type_name(old.type),
                         scalar_to_string(old.initial), old.where.file, old.where.line,
                         old.where.column));
    return;
  }
  variable_index_.emplace(name, static_cast<Index>(model_.variables.size()));
  model_.variables.push_back({std::string(name), *vt, *pv.value, at(f, e.where)});
}

void Builder::only_head(const syntax::File& f, const syntax::Element& e, std::string_view what) {
  for (const auto& a : f.attributes_of(e))
    report(Code::LF, at(f, a.key_at),
           fmt::format("unknown attribute {} of <{}>: {}", a.key, syntax::kind_tag(e.kind), what));
}

void Builder::maneuver(const syntax::File& f, const syntax::Element& e, const Ctx& ctx) {
  only_head(f, e, "a maneuver takes only its name");
  if (ctx.depth + 1 > limits_.max_depth) {
    report(Code::CM, at(f, e.where),
           fmt::format("elements nested deeper than {} levels", limits_.max_depth));
    ++depth_cuts_;
    return;
  }
  if (e.name.empty() || e.name.find('/') != std::string_view::npos)
    report(Code::LF, at(f, e.name_at),
           fmt::format("invalid maneuver name \"{}\": not empty and without '/'", e.name));
  else if (e.name == "END" || e.name == "ABORT")
    report(Code::LF, at(f, e.name_at),
           fmt::format("\"{}\" is a reserved jump target, not a maneuver name", e.name));
  maneuver_created_ = true;
  Index seq = ctx.sequence;
  if (ctx.where == Where::Top) {
    if (implicit_sequence_ == kNone) {
      implicit_sequence_ = static_cast<Index>(model_.sequences.size());
      model_.sequences.push_back({"main", {}, kNone, at(f, e.where)});
      sequence_origin_.push_back(origin());
    }
    seq = implicit_sequence_;
  }
  const auto m = static_cast<Index>(model_.maneuvers.size());
  Maneuver man;
  man.name = e.name;
  man.sequence = seq;
  man.where = at(f, e.where);
  if (ctx.where == Where::Action) {
    man.parent_action = ctx.action;
    const Maneuver& owner = model_.maneuvers[model_.actions[ctx.action].maneuver];
    man.depth = owner.depth + 1;
    man.path = owner.path + "/" + std::string(e.name);
    model_.actions[ctx.action].sub_maneuvers.push_back(m);
  } else {
    man.path = e.name;
    model_.sequences[seq].maneuvers.push_back(m);
  }
  model_.maneuvers.push_back(std::move(man));
  maneuver_origin_.push_back(origin());
  walk(f, f.children(e), {Where::Maneuver, seq, m, kNone, ctx.depth + 1});
}

void Builder::sequence(const syntax::File& f, const syntax::Element& e) {
  const auto s = static_cast<Index>(model_.sequences.size());
  model_.sequences.push_back({std::string(e.name), {}, kNone, at(f, e.where)});
  sequence_origin_.push_back(origin());
  if (e.name.empty()) report(Code::LF, at(f, e.name_at), "a sequence needs a name: <MSEQ=\"…\">");
  for (const auto& a : f.attributes_of(e)) {
    if (a.key == "INIT")
      sequence_inits_.push_back({s, a.value, at(f, a.value_at), origin()});
    else
      report(
          Code::LF, at(f, a.key_at),
          fmt::format("unknown attribute {} of <MSEQ>: a sequence takes its name and INIT", a.key));
  }
  walk(f, f.children(e), {Where::Sequence, s, kNone, kNone, 1});
}

void Builder::include(const syntax::File& f, const syntax::Element& e, const Ctx& ctx) {
  only_head(f, e, "it takes only the file's path");
  const Location here = at(f, e.where);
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
  const syntax::File* inc = read_file(*path, *path, &here);
  if (!inc) return;
  chain_.push_back(here);
  open_files_.push_back(*path);
  const std::uint32_t outer_chain = chain_id_;
  chain_id_ = static_cast<std::uint32_t>(chains_.size());
  chains_.emplace_back(chain_.rbegin(), chain_.rend());
  walk(*inc, inc->roots(), ctx);
  chain_id_ = outer_chain;
  open_files_.pop_back();
  chain_.pop_back();
}

LoadResult Builder::run(std::string_view top, std::string display_name) {
  const std::string path(top);
  model_.source = display_name;
  open_files_.push_back(path);
  if (const syntax::File* file = read_file(path, display_name, nullptr)) {
    // Room for the top file's elements up front: the model's vectors do not grow element by
    // element (included files still may).
    std::size_t counts[7] = {};
    for (const auto& e : file->elements) ++counts[static_cast<std::size_t>(e.kind)];
    model_.variables.reserve(counts[static_cast<std::size_t>(syntax::Kind::VarEntry)]);
    model_.maneuvers.reserve(counts[static_cast<std::size_t>(syntax::Kind::Maneuver)]);
    maneuver_origin_.reserve(counts[static_cast<std::size_t>(syntax::Kind::Maneuver)]);
    model_.actions.reserve(counts[static_cast<std::size_t>(syntax::Kind::Action)]);
    model_.transitions.reserve(counts[static_cast<std::size_t>(syntax::Kind::Transition)]);
    jumps_.reserve(counts[static_cast<std::size_t>(syntax::Kind::Transition)]);
    walk(*file, file->roots(), {});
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
    r.mission = std::move(model_);
  }
  return r;
}

}  // namespace manobra::mission::lang
