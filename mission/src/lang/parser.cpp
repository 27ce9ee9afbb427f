// The parser: tokens to elements, with an explicit stack (no recursion at any depth). It hands
// elements to a sink as it reads them; syntax::parse() is the sink that keeps them as a tree.
#include <fmt/format.h>

#include <algorithm>

#include "lexer.h"
#include "manobra/mission/syntax.h"

namespace manobra::mission::lang {

bool is_container(syntax::Kind k) {
  using syntax::Kind;
  return k == Kind::Var || k == Kind::Maneuver || k == Kind::Action || k == Kind::Sequence;
}

}  // namespace manobra::mission::lang

namespace manobra::mission::syntax {
namespace {

using lang::is_container;
using lang::Token;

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
  Parser(const std::string& name, const ParseLimits& limits, Diagnostics& out,
         lang::ElementSink& sink)
      : name_(name), limits_(limits), out_(out), sink_(sink) {}

  std::size_t count() const { return count_; }

  void run(lang::Lexer& lexer) {
    read(lexer);
    // Whatever stopped the reading, every open element is closed for the sink.
    while (!stack_.empty()) {
      stack_.pop_back();
      sink_.close();
    }
  }

 private:
  void read(lang::Lexer& lexer) {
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
      if (count_ >= limits_.max_elements) {
        error(Code::CM, tok.where,
              fmt::format("more than {} elements in one file", limits_.max_elements));
        return;  // the open elements are not reported: reading stopped here
      }
      open(tok);
    }
    for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
      if (it->broken) continue;  // its tag was reported already
      const Element& e = it->e;
      error(Code::LF, e.where,
            fmt::format("{} is not closed: expected </{}>", opening(e), kind_tag(e.kind)));
    }
  }

  void error(Code code, Pos at, std::string message) {
    out_.push_back({code, {name_, at.line, at.column}, std::move(message), {}});
  }

  Element* top() { return stack_.empty() ? nullptr : &stack_.back().e; }

  void open(Token& tok) {
    if (top() && top()->kind == Kind::Var && tok.type == Token::Type::Open) {
      error(Code::LF, tok.where,
            fmt::format("missing </VAR> before <{}>: a <VAR> block holds only {{N=… TYPE=… "
                        "VAL=…}} entries",
                        kind_tag(tok.kind)));
      stack_.pop_back();
      sink_.close();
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
      if (top()) sink_.truncated();
      return;
    }
    Element e;
    e.kind = kind;
    e.where = tok.where;
    e.name = tok.name;
    e.name_at = tok.name_at;
    e.attribute_count = static_cast<std::uint32_t>(tok.attributes.size());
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
    ++count_;
    sink_.open(e, tok.attributes);
    if (is_container(kind)) stack_.push_back({e, tok.broken});
  }

  void close(const Token& tok) {
    std::size_t k = stack_.size();
    while (k > 0 && stack_[k - 1].e.kind != tok.kind) --k;
    if (k == 0) {
      error(Code::LF, tok.where,
            fmt::format("</{}> closes nothing: no <{}> is open here", kind_tag(tok.kind),
                        kind_tag(tok.kind)));
      return;
    }
    while (stack_.size() > k) {
      const Element& e = stack_.back().e;
      if (!stack_.back().broken)
        error(Code::LF, e.where,
              fmt::format("{} is not closed: expected </{}> before </{}> at {}:{}", opening(e),
                          kind_tag(e.kind), kind_tag(tok.kind), tok.where.line, tok.where.column));
      stack_.pop_back();
      sink_.close();
    }
    stack_.pop_back();
    sink_.close();
  }

  const std::string& name_;
  const ParseLimits& limits_;
  Diagnostics& out_;
  lang::ElementSink& sink_;
  struct Open {
    Element e;
    bool broken;  ///< its tag was malformed (and reported): no "not closed" for it
  };
  std::vector<Open> stack_;
  std::uint32_t skip_ = 0;
  std::size_t count_ = 0;
};

/// Keeps the elements as a tree: children and siblings linked by index.
class TreeSink final : public lang::ElementSink {
 public:
  explicit TreeSink(File& f) : f_(f) {}

  void open(const Element& e, std::span<const Attribute> attributes) override {
    Element x = e;
    x.first_attribute = static_cast<std::uint32_t>(f_.attributes.size());
    x.attribute_count = static_cast<std::uint32_t>(attributes.size());
    f_.attributes.insert(f_.attributes.end(), attributes.begin(), attributes.end());
    const auto index = static_cast<std::uint32_t>(f_.elements.size());
    // Link as the last child of the open element (or the last root).
    std::uint32_t& last = stack_.empty() ? last_root_ : stack_.back().last_child;
    if (last != kNoElement)
      f_.elements[last].next_sibling = index;
    else if (!stack_.empty())
      f_.elements[stack_.back().index].first_child = index;
    else
      f_.first_root = index;
    last = index;
    f_.elements.push_back(x);
    if (is_container(x.kind)) stack_.push_back({index, kNoElement});
  }
  void close() override { stack_.pop_back(); }
  void truncated() override { f_.elements[stack_.back().index].truncated = true; }

 private:
  File& f_;
  struct Open {
    std::uint32_t index;
    std::uint32_t last_child;
  };
  std::uint32_t last_root_ = kNoElement;
  std::vector<Open> stack_;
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
  // The arrays grow with the elements read: a count of '<' would count comments too.
  TreeSink sink(file);
  lang::stream(text, file.name, limits, out, sink);
  return file;
}

}  // namespace manobra::mission::syntax

namespace manobra::mission::lang {

std::size_t stream(std::string_view text, const std::string& name,
                   const syntax::ParseLimits& limits, Diagnostics& out, ElementSink& sink) {
  check_characters(text, name, out, 20);
  Lexer lexer(text, name, limits.max_attributes, limits.max_diagnostics, out);
  syntax::Parser parser(name, limits, out, sink);
  parser.run(lexer);
  return parser.count();
}

}  // namespace manobra::mission::lang
