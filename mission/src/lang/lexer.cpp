// The mission file lexer: tags, closing tags, `{…}` entries, comments, both kinds of quotes.
#include "lexer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <utility>

namespace manobra::mission::lang {
namespace {

constexpr std::string_view kOpenCurly = "\xE2\x80\x9C";   // “
constexpr std::string_view kCloseCurly = "\xE2\x80\x9D";  // ”

bool is_continuation(unsigned char b) {
  return (b & 0xC0) == 0x80;
}
bool is_letter(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}
bool is_key_char(unsigned char c) {
  return is_letter(c) || c == '_' || (c >= '0' && c <= '9');
}
bool is_blank(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return u;
}

struct TagName {
  std::string_view word;
  syntax::Kind kind;
};
constexpr std::array<TagName, 6> kTags{{{"VAR", syntax::Kind::Var},
                                        {"MMAN", syntax::Kind::Maneuver},
                                        {"MAC", syntax::Kind::Action},
                                        {"TTRANS", syntax::Kind::Transition},
                                        {"LFILE", syntax::Kind::Include},
                                        {"MSEQ", syntax::Kind::Sequence}}};

const TagName* find_tag(std::string_view word) {
  for (const auto& t : kTags)
    if (t.word == word) return &t;
  return nullptr;
}

/// Length of the valid UTF-8 sequence at `s` (0 when invalid), and its code point.
std::size_t utf8_length(std::string_view s, std::size_t i, char32_t& cp) {
  const auto b = [&](std::size_t k) {
    return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0;
  };
  const unsigned char b0 = b(0);
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    if (!is_continuation(b(1))) return 0;
    cp = (char32_t(b0 & 0x1F) << 6) | (b(1) & 0x3F);
    return 2;
  }
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned char lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
    if (b(1) < lo || b(1) > hi || !is_continuation(b(2))) return 0;
    cp = (char32_t(b0 & 0x0F) << 12) | (char32_t(b(1) & 0x3F) << 6) | (b(2) & 0x3F);
    return 3;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned char lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
    if (b(1) < lo || b(1) > hi || !is_continuation(b(2)) || !is_continuation(b(3))) return 0;
    cp = (char32_t(b0 & 0x07) << 18) | (char32_t(b(1) & 0x3F) << 12) |
         (char32_t(b(2) & 0x3F) << 6) | (b(3) & 0x3F);
    return 4;
  }
  return 0;
}

std::size_t bom_length(std::string_view text) {
  return text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
}

}  // namespace

void check_characters(std::string_view text, const std::string& file, Diagnostics& out,
                      std::size_t cap) {
  std::uint32_t line = 1, col = 1;
  std::size_t reported = 0;
  const auto report = [&](std::string message) {
    if (reported == cap) return;
    if (++reported == cap) message += " (further invalid characters in this file not reported)";
    out.push_back({Code::LF, {file, line, col}, std::move(message), {}});
  };
  for (std::size_t i = bom_length(text); i < text.size() && reported < cap;) {
    // Most bytes are printable ASCII: skip them in a tight loop.
    while (i < text.size() && text[i] >= 0x20 && text[i] < 0x7F) ++i, ++col;
    if (i == text.size()) break;
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line, col = 1, ++i;
      continue;
    }
    if (c < 0x80) {
      if (c == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))
        report("invalid character: carriage return not followed by a line feed");
      else if (c == 0)
        report("invalid character: NUL");
      else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F)
        report(fmt::format("invalid character: control character U+{:04X}", unsigned(c)));
      if (c != '\r') ++col;
      ++i;
      continue;
    }
    char32_t cp = 0;
    const std::size_t n = utf8_length(text, i, cp);
    if (n == 0) {
      report(fmt::format("invalid character: byte 0x{:02X} is not valid UTF-8", unsigned(c)));
      ++col;
      ++i;
      for (int k = 0; k < 3 && i < text.size() && is_continuation(text[i]); ++k) ++i;
      continue;
    }
    if (cp >= 0x80 && cp <= 0x9F)
      report(fmt::format("invalid character: control character U+{:04X}", unsigned(cp)));
    ++col;
    i += n;
  }
}

Lexer::Lexer(std::string_view text, const std::string& file, std::uint32_t max_attributes,
             std::size_t max_diagnostics, Diagnostics& out)
    : text_(text),
      file_(file),
      max_attributes_(max_attributes),
      max_diagnostics_(max_diagnostics),
      out_(out) {
  pos_ = bom_length(text);
}

void Lexer::skip_blanks() {
  // Control characters were reported by check_characters; they separate like blanks.
  while (!at_end() && (is_blank(peek()) || peek() < 0x20 || peek() == 0x7F)) bump();
}

void Lexer::error(Code code, syntax::Pos at, std::string message) {
  out_.push_back({code, {file_, at.line, at.column}, std::move(message), {}});
}

void Lexer::resync(char end) {
  while (!at_end()) {
    const auto c = peek();
    if (c == static_cast<unsigned char>(end)) {
      bump();
      return;
    }
    if (c == '<' || c == '{') return;
    bump();
  }
}

bool Lexer::skip_comment() {
  const auto start = here();
  const auto close = text_.find("-->", pos_ + 4);
  if (close == std::string_view::npos) {
    error(Code::LF, start, "unterminated comment: <!-- has no closing -->");
    while (!at_end()) bump();
    return false;
  }
  bump(close + 3 - pos_);
  return true;
}

void Lexer::skip_text() {
  // Reported once, at its first valid character (invalid bytes were reported already).
  bool reported = false;
  while (!at_end() && peek() != '<' && peek() != '{') {
    char32_t cp = 0;
    const bool valid = peek() < 0x80 ? (peek() >= 0x20 && peek() != 0x7F)
                                     : utf8_length(text_, pos_, cp) > 0 && cp > 0x9F;
    if (valid && !is_blank(peek()) && !reported) {
      error(Code::LF, here(), "unexpected text outside a tag: only tags and comments stand here");
      reported = true;
    }
    bump();
  }
}

std::string_view Lexer::read_word() {
  const std::size_t start = pos_;
  if (!at_end() && (is_letter(peek()) || peek() == '_')) {
    // ASCII letters, digits and '_': one column each, never a line end.
    while (pos_ < text_.size() && is_key_char(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    col_ += static_cast<std::uint32_t>(pos_ - start);
  }
  return text_.substr(start, pos_ - start);
}

bool Lexer::read_value(std::string_view key, std::string_view& value, syntax::Pos& value_at) {
  std::string_view close;
  if (peek() == '"')
    close = "\"";
  else if (looking_at(kOpenCurly) || looking_at(kCloseCurly))
    close = kCloseCurly;
  if (close.empty()) {
    error(Code::LF, here(), fmt::format("the value of {} must be quoted: {}=\"…\"", key, key));
    resync('>');
    return false;
  }
  const auto quote_at = here();
  bump(close == "\"" ? 1 : 3);
  const auto saved = std::make_tuple(pos_, line_, col_);
  value_at = here();
  const std::size_t start = pos_;
  const auto stop = static_cast<unsigned char>(close[0]);
  while (true) {
    // Bytes that can neither end the line nor begin the closing quote, in a tight loop.
    std::uint32_t cols = 0;
    for (; pos_ < text_.size(); ++pos_) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == stop || c == '\n' || c == '\r') break;
      cols += !is_continuation(c);
    }
    col_ += cols;
    if (at_end() || peek() == '\n' || (peek() == '\r' && peek(1) == '\n')) {
      error(Code::LF, quote_at,
            fmt::format("unterminated string: the value of {} has no closing quote on its line",
                        key));
      std::tie(pos_, line_, col_) = saved;
      resync('>');
      return false;
    }
    if (close.size() == 1 ? peek() == '"' : looking_at(close)) break;
    bump();  // a lone '\r', or a byte like the quote's first that does not begin it
  }
  value = text_.substr(start, pos_ - start);
  bump(close.size());
  return true;
}

bool Lexer::read_attributes(Token& tok, char end) {
  const std::string_view what = tok.type == Token::Type::Entry ? "{" : "<";
  while (true) {
    skip_blanks();
    if (at_end() || peek() == '<' || peek() == '{') {
      error(Code::LF, tok.where,
            fmt::format("unterminated tag: {}{} is not closed by '{}'", what,
                        tok.type == Token::Type::Entry ? "" : syntax::kind_tag(tok.kind), end));
      return false;
    }
    if (peek() == static_cast<unsigned char>(end)) {
      bump();
      return true;
    }
    const auto key_at = here();
    const auto key = read_word();
    if (key.empty()) {
      error(Code::LF, key_at, fmt::format("malformed tag: expected an attribute or '{}'", end));
      resync(end);
      return false;
    }
    skip_blanks();
    if (peek() != '=') {
      error(Code::LF, key_at, fmt::format("attribute {} needs a value: {}=\"…\"", key, key));
      resync(end);
      return false;
    }
    bump();
    skip_blanks();
    syntax::Attribute attr;
    if (!read_value(key, attr.value, attr.value_at)) return false;
    attr.key = key;
    attr.key_at = key_at;
    const bool dup = (tok.type != Token::Type::Entry && key == syntax::kind_tag(tok.kind)) ||
                     std::any_of(tok.attributes.begin(), tok.attributes.end(),
                                 [&](const syntax::Attribute& a) { return a.key == key; });
    if (dup) {
      error(Code::LF, key_at, fmt::format("attribute {} given twice", key));
    } else if (tok.attributes.size() >= max_attributes_) {
      if (!tok.too_many_attributes)
        error(Code::CM, key_at, fmt::format("more than {} attributes in one tag", max_attributes_));
      tok.too_many_attributes = true;
    } else {
      tok.attributes.push_back(attr);
    }
  }
}

void Lexer::next(Token& tok) {
  while (true) {
    tok.attributes.clear();
    tok.named = false;
    tok.name = {};
    tok.too_many_attributes = false;
    tok.broken = false;
    skip_blanks();
    tok.where = here();
    if (out_.size() >= max_diagnostics_) stopped_ = true;
    if (at_end() || stopped_) {
      tok.type = Token::Type::End;
      return;
    }
    const auto c = peek();
    if (c == '{') {
      tok.type = Token::Type::Entry;
      bump();
      if (read_attributes(tok, '}')) return;
      continue;
    }
    if (c != '<') {
      skip_text();
      continue;
    }
    if (looking_at("<!--")) {
      skip_comment();
      continue;
    }
    const bool closing = peek(1) == '/';
    bump(closing ? 2 : 1);
    const auto word = read_word();
    const TagName* tag = find_tag(word);
    if (!tag) {
      std::string msg = word.empty() ? std::string(
                                           "malformed tag: '<' must begin a tag such as "
                                           "<MMAN=\"name\"> or a comment <!-- … -->")
                                     : fmt::format("unknown tag <{}{}>", closing ? "/" : "", word);
      if (!word.empty() && find_tag(upper(word)))
        msg += fmt::format(" (tags are written in capitals: {})", upper(word));
      error(Code::LF, tok.where, std::move(msg));
      resync('>');
      continue;
    }
    tok.kind = tag->kind;
    if (closing) {
      skip_blanks();
      if (tag->kind == syntax::Kind::Transition || tag->kind == syntax::Kind::Include) {
        error(Code::LF, tok.where,
              fmt::format("</{}> is not a tag: {} has no closing tag", word, word));
        resync('>');
        continue;
      }
      if (peek() == '>') {
        bump();
      } else {
        error(Code::LF, tok.where,
              fmt::format("malformed closing tag: expected '>' after </{}", word));
        resync('>');
      }
      tok.type = Token::Type::Close;
      return;
    }
    tok.type = Token::Type::Open;
    skip_blanks();
    if (peek() == '=') {
      bump();
      skip_blanks();
      tok.name_at = here();
      if (!read_value(word, tok.name, tok.name_at)) {
        tok.broken = true;
        return;
      }
      tok.named = true;
    }
    tok.broken = !read_attributes(tok, '>');
    return;
  }
}

}  // namespace manobra::mission::lang
