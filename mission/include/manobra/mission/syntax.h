// The parser contract: one mission file read into plain elements with their places, before any
// name is resolved against a registry. Files are parsed alone, so a file holding only an action or
// only transitions (an LFILE fragment) parses too; where its elements may stand is the loader's
// business. The parser never recurses: any nesting depth is read with bounded stack.
// Names, keys and values are views into the text given to parse(): keep it alive (and unmoved)
// as long as the File is used.
//
// Thread-safety: parse() is reentrant; it touches only its arguments.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/diagnostics.h"

namespace manobra::mission::syntax {

/// What a tag (or a `{…}` entry) is.
enum class Kind : std::uint8_t {
  Var,         ///< <VAR> … </VAR>
  VarEntry,    ///< {N="x" TYPE="int" VAL="-3"}, only inside <VAR>
  Maneuver,    ///< <MMAN="name"> … </MMAN>
  Action,      ///< <MAC="name" …> … </MAC>
  Transition,  ///< <TTRANS="name" …>, no closing tag
  Include,     ///< <LFILE="path">, no closing tag
  Sequence,    ///< <MSEQ="name"> … </MSEQ>
};

/// "VAR", "MMAN", "MAC", "TTRANS", "LFILE", "MSEQ"; "{…}" for an entry.
std::string_view kind_tag(Kind kind);

/// Line and column (UTF-8 code points), both from 1, in the element's file.
struct Pos {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  friend bool operator==(const Pos&, const Pos&) = default;
};

struct Attribute {
  std::string_view key;    ///< into the parsed text
  std::string_view value;  ///< between the quotes, as written; into the parsed text
  Pos key_at;
  Pos value_at;  ///< the first character after the opening quote
};

constexpr std::uint32_t kNoElement = 0xFFFFFFFFu;

/// Elements link to their children and siblings by index: no allocation per element.
struct Element {
  Kind kind = Kind::Maneuver;
  bool misplaced = false;  ///< already reported as standing where it cannot; skip it
  bool truncated = false;  ///< children were left out: a limit was reached (and reported)
  Pos where;               ///< the `<` or `{`
  std::string_view name;   ///< the head's value: MMAN="name"; empty for VAR and entries
  Pos name_at;
  std::uint32_t first_attribute = 0;  ///< attributes after the head: File::attributes
  std::uint32_t attribute_count = 0;  ///< in file order, no duplicate keys
  std::uint32_t first_child = kNoElement;
  std::uint32_t next_sibling = kNoElement;
};

/// Indices of a chain of siblings, in file order.
class Siblings {
 public:
  class iterator {
   public:
    iterator(const std::vector<Element>* e, std::uint32_t i) : e_(e), i_(i) {}
    std::uint32_t operator*() const { return i_; }
    iterator& operator++() {
      i_ = (*e_)[i_].next_sibling;
      return *this;
    }
    bool operator!=(const iterator& o) const { return i_ != o.i_; }

   private:
    const std::vector<Element>* e_;
    std::uint32_t i_;
  };
  Siblings(const std::vector<Element>& e, std::uint32_t first) : e_(&e), first_(first) {}
  iterator begin() const { return {e_, first_}; }
  iterator end() const { return {e_, kNoElement}; }

 private:
  const std::vector<Element>* e_;
  std::uint32_t first_;
};

struct File {
  std::string name;  ///< as diagnostics name it
  std::vector<Element> elements;
  std::vector<Attribute> attributes;
  std::uint32_t first_root = kNoElement;  ///< top-level elements, linked as siblings

  Siblings roots() const { return {elements, first_root}; }
  Siblings children(const Element& e) const { return {elements, e.first_child}; }
  std::span<const Attribute> attributes_of(const Element& e) const {
    return {attributes.data() + e.first_attribute, e.attribute_count};
  }
};

struct ParseLimits {
  std::uint32_t max_depth = 128;         ///< nesting of elements within this file
  std::uint32_t max_attributes = 256;    ///< per element
  std::size_t max_elements = 4'000'000;  ///< in this file
  std::size_t max_diagnostics = 1000;    ///< reading stops once `out` holds this many
};

/// Reads `text` (which the File's views point into) as the file `name`, appending <LF> (and <CM>
/// for limits) diagnostics to `out`. Elements that are malformed are left out; everything else is
/// kept, so one pass finds all.
File parse(std::string_view text, std::string name, const ParseLimits& limits, Diagnostics& out);

}  // namespace manobra::mission::syntax
