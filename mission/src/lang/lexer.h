// Internal: the mission file lexer. Pulls one tag, closing tag or `{…}` entry at a time.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/diagnostics.h"
#include "manobra/mission/syntax.h"

namespace manobra::mission::lang {

struct Token {
  enum class Type { Open, Close, Entry, End };
  Type type = Type::End;
  syntax::Kind kind = syntax::Kind::Maneuver;  ///< for Open and Close
  syntax::Pos where;
  bool named = false;     ///< the tag carried its head value: <MMAN="…">
  std::string_view name;  ///< into the text
  syntax::Pos name_at;
  std::vector<syntax::Attribute> attributes;
  bool too_many_attributes = false;
  bool broken = false;  ///< malformed and reported; kept so that its closing tag still matches
};

/// Reports invalid characters (control characters, NUL, invalid UTF-8) as <LF>; at most `cap`
/// of them, the last one saying that more were left out.
void check_characters(std::string_view text, const std::string& file, Diagnostics& out,
                      std::size_t cap);

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file, std::uint32_t max_attributes,
        std::size_t max_diagnostics, Diagnostics& out);

  /// Reading stopped because `out` reached max_diagnostics.
  bool stopped() const { return stopped_; }
  syntax::Pos position() const { return here(); }

  /// The next token; malformed tags are reported and skipped. End at the end of the text.
  void next(Token& tok);

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  unsigned char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? static_cast<unsigned char>(text_[pos_ + ahead]) : 0;
  }
  bool looking_at(std::string_view s) const { return text_.substr(pos_).starts_with(s); }
  /// One byte on: lines count '\n', columns count code points (not '\r').
  void bump() {
    const auto c = static_cast<unsigned char>(text_[pos_++]);
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else if ((c & 0xC0) != 0x80 && c != '\r') {
      ++col_;
    }
  }
  void bump(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) bump();
  }
  void skip_blanks();
  syntax::Pos here() const { return {line_, col_}; }
  void error(Code code, syntax::Pos at, std::string message);
  void resync(char end);
  bool skip_comment();
  void skip_text();
  std::string_view read_word();
  bool read_value(std::string_view key, std::string_view& value, syntax::Pos& value_at);
  bool read_attributes(Token& tok, char end);

  std::string_view text_;
  const std::string& file_;
  std::uint32_t max_attributes_;
  std::size_t max_diagnostics_;
  bool stopped_ = false;
  Diagnostics& out_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t col_ = 1;
};

}  // namespace manobra::mission::lang

namespace manobra::mission::lang {

/// Receives one file's elements in document order, as the parser reads them: no tree is built.
/// Every container (VAR, MMAN, MAC, MSEQ) that is opened is closed exactly once, innermost
/// first, even when its closing tag is missing (the parser reports that).
class ElementSink {
 public:
  /// `e` carries no links or attribute indices; `attributes` lives until the call returns.
  virtual void open(const syntax::Element& e, std::span<const syntax::Attribute> attributes) = 0;
  virtual void close() = 0;
  /// The innermost open container lost children to a limit (reported).
  virtual void truncated() = 0;

 protected:
  ~ElementSink() = default;
};

bool is_container(syntax::Kind k);

/// Reads `text` as the file `name` into `sink`, appending <LF> (and <CM> for limits) to `out`.
/// Returns the number of elements given to the sink.
std::size_t stream(std::string_view text, const std::string& name,
                   const syntax::ParseLimits& limits, Diagnostics& out, ElementSink& sink);

}  // namespace manobra::mission::lang
