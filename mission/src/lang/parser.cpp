// The parser: tokens to elements, with an explicit stack (no recursion at any depth).
#include <fmt/format.h>

#include <algorithm>

#include "lexer.h"
#include "manobra/mission/syntax.h"

namespace manobra::mission::syntax {
namespace {

using lang::Token;

bool is_container(Kind k) {
  return k == Kind::Var || k == Kind::Maneuver || k == Kind::Action || k == Kind::Sequence;
}

bool needs_name(Kind k) {
  return k != Kind::Var && k != Kind::VarEntry;
}

/// Empty when `child` may stand in `parent`, else why not. Context-free rules only: where an
/// element may stand at the top of a file depends on where the file is included.
std::string misplacement(const Element* parent, Kind child) {
  if (child == Kind::Sequence && parent)
    return "<MSEQ> stands only at the top level of a mission, outside any other element";
  if (!parent) return {};
  const Kind p = parent->kind;
  const auto tag = kind_tag(child);
  switch (p) {
    case Kind::Maneuver:
      if (child == Kind::Maneuver)
        return "a maneuver cannot stand inside a maneuver: sub-maneuvers stand inside an action "
               "<MAC>…</MAC> (or is a </MMAN> missing?)";
      return {};
    case Kind::Action:
      if (child == Kind::Maneuver || child == Kind::Include || child == Kind::Var) return {};
      return fmt::format(
          "<{}> cannot stand inside an action: an action holds only sub-maneuvers "
          "<MMAN>…</MMAN> (or is a </MAC> missing?)",
          tag);
    case Kind::Sequence:
      if (child == Kind::Maneuver || child == Kind::Include || child == Kind::Var) return {};
      return fmt::format(
          "<{}> cannot stand directly in a sequence: it belongs inside a maneuver "
          "<MMAN>…</MMAN>",
          tag);
    default:
      return {};
  }
}

std::string opening(const Element& e) {
  return needs_name(e.kind) ? fmt::format("<{}=\"{}\">", kind_tag(e.kind), e.name)
                            : fmt::format("<{}>", kind_tag(e.kind));
}

class Parser {
 public:
  Parser(File& file, const ParseLimits& limits, Diagnostics& out)
      : f_(file), limits_(limits), out_(out) {}

  void run(lang::Lexer& lexer) {
    Token tok;
    while (true) {
      lexer.next(tok);
      if (tok.type == Token::Type::End) {
        if (lexer.stopped()) {
          if (out_.size() <= limits_.max_diagnostics)
            error(
                Code::CM, tok.where,
                fmt::format("more than {} errors: reading stopped here", limits_.max_diagnostics));
          return;
        }
        break;
      }
      if (skip_ > 0) {
        if (tok.type == Token::Type::Open && is_container(tok.kind)) ++skip_;
        if (tok.type == Token::Type::Close) --skip_;
        continue;
      }
      if (tok.type == Token::Type::Close) {
        close(tok);
        continue;
      }
      if (f_.elements.size() >= limits_.max_elements) {
        error(Code::CM, tok.where,
              fmt::format("more than {} elements in one file", limits_.max_elements));
        return;  // the open elements are not reported: reading stopped here
      }
      open(tok);
    }
    for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
      if (it->broken) continue;  // its tag was reported already
      const Element& e = f_.elements[it->index];
      error(Code::LF, e.where,
            fmt::format("{} is not closed: expected </{}>", opening(e), kind_tag(e.kind)));
    }
  }

 private:
  void error(Code code, Pos at, std::string message) {
    out_.push_back({code, {f_.name, at.line, at.column}, std::move(message), {}});
  }

  Element* top() { return stack_.empty() ? nullptr : &f_.elements[stack_.back().index]; }

  void open(Token& tok) {
    if (top() && top()->kind == Kind::Var && tok.type == Token::Type::Open) {
      error(Code::LF, tok.where,
            fmt::format("missing </VAR> before <{}>: a <VAR> block holds only {{N=… TYPE=… "
                        "VAL=…}} entries",
                        kind_tag(tok.kind)));
      stack_.pop_back();
    }
    const Kind kind = tok.type == Token::Type::Entry ? Kind::VarEntry : tok.kind;
    if (kind == Kind::VarEntry && (!top() || top()->kind != Kind::Var)) {
      error(Code::LF, tok.where, "a {N=… TYPE=… VAL=…} entry stands only inside <VAR> … </VAR>");
      return;
    }
    if (is_container(kind) && stack_.size() >= limits_.max_depth) {
      error(Code::CM, tok.where,
            fmt::format("elements nested deeper than {} levels", limits_.max_depth));
      skip_ = 1;
      if (top()) top()->truncated = true;
      return;
    }
    Element e;
    e.kind = kind;
    e.where = tok.where;
    e.name = tok.name;
    e.name_at = tok.name_at;
    e.first_attribute = static_cast<std::uint32_t>(f_.attributes.size());
    e.attribute_count = static_cast<std::uint32_t>(tok.attributes.size());
    f_.attributes.insert(f_.attributes.end(), tok.attributes.begin(), tok.attributes.end());
    if (tok.broken || (top() && top()->misplaced)) {
      e.misplaced = true;  // reported already: by the lexer, or as its parent
    } else if (const auto why = misplacement(top(), kind); !why.empty()) {
      error(Code::LF, tok.where, why);
      e.misplaced = true;
    } else if (needs_name(kind) && !tok.named) {
      error(Code::LF, tok.where,
            fmt::format("<{}> needs its value: <{}=\"…\">", kind_tag(kind), kind_tag(kind)));
      e.misplaced = true;
    } else if (kind == Kind::Var && (tok.named || e.attribute_count > 0)) {
      error(Code::LF, tok.where, "<VAR> takes no attributes: variables are {N=… TYPE=… VAL=…}");
    }
    const auto index = static_cast<std::uint32_t>(f_.elements.size());
    // Link as the last child of the open element (or the last root).
    std::uint32_t& last = stack_.empty() ? last_root_ : stack_.back().last_child;
    if (last != kNoElement)
      f_.elements[last].next_sibling = index;
    else if (Element* parent = top())
      parent->first_child = index;
    else
      f_.first_root = index;
    last = index;
    f_.elements.push_back(std::move(e));
    if (is_container(kind)) stack_.push_back({index, tok.broken, kNoElement});
  }

  void close(const Token& tok) {
    std::size_t k = stack_.size();
    while (k > 0 && f_.elements[stack_[k - 1].index].kind != tok.kind) --k;
    if (k == 0) {
      error(Code::LF, tok.where,
            fmt::format("</{}> closes nothing: no <{}> is open here", kind_tag(tok.kind),
                        kind_tag(tok.kind)));
      return;
    }
    while (stack_.size() > k) {
      const Element& e = f_.elements[stack_.back().index];
      if (stack_.back().broken) {
        stack_.pop_back();
        continue;
      }
      error(Code::LF, e.where,
            fmt::format("{} is not closed: expected </{}> before </{}> at {}:{}", opening(e),
                        kind_tag(e.kind), kind_tag(tok.kind), tok.where.line, tok.where.column));
      stack_.pop_back();
    }
    stack_.pop_back();
  }

  File& f_;
  const ParseLimits& limits_;
  Diagnostics& out_;
  struct Open {
    std::uint32_t index;
    bool broken;  ///< its tag was malformed (and reported): no "not closed" for it
    std::uint32_t last_child;
  };
  std::uint32_t last_root_ = kNoElement;
  std::vector<Open> stack_;
  std::uint32_t skip_ = 0;
};

}  // namespace

std::string_view kind_tag(Kind kind) {
  switch (kind) {
    case Kind::Var:
      return "VAR";
    case Kind::VarEntry:
      return "{…}";
    case Kind::Maneuver:
      return "MMAN";
    case Kind::Action:
      return "MAC";
    case Kind::Transition:
      return "TTRANS";
    case Kind::Include:
      return "LFILE";
    case Kind::Sequence:
      return "MSEQ";
  }
  return "?";
}

File parse(std::string_view text, std::string name, const ParseLimits& limits, Diagnostics& out) {
  File file;
  file.name = std::move(name);
  // Every element starts with '<' or '{': reserve once instead of growing.
  const auto marks = static_cast<std::size_t>(std::count(text.begin(), text.end(), '<') +
                                              std::count(text.begin(), text.end(), '{'));
  file.elements.reserve(std::min(marks, limits.max_elements));
  file.attributes.reserve(std::min(marks, limits.max_elements) * 2);
  lang::check_characters(text, file.name, out, 20);
  lang::Lexer lexer(text, file.name, limits.max_attributes, limits.max_diagnostics, out);
  Parser parser(file, limits, out);
  parser.run(lexer);
  return file;
}

}  // namespace manobra::mission::syntax
