// Internal: the mission file lexer. Pulls one tag, closing tag or `{…}` entry at a time.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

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
  void bump();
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
