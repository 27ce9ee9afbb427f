// A located document tree: what a YAML (or JSON) file says, with the line and column of every
// node, in manobra's own types so that no reader above this floor sees the parser's.
//
// parse_tree collects every structural error of a file in one pass: a syntax error (the parser
// stops there), duplicate keys in a mapping (the first stays; each later one is an error), and
// aliases that would expand the document beyond kMaxTreeNodes.
//
// Thread-safety: a Node is an immutable value once built; parse_tree keeps no state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/support/located.h"

namespace manobra::support {

/// Bound of a document's nodes after alias expansion (an alias bomb is refused, not expanded).
constexpr std::size_t kMaxTreeNodes = 1'000'000;

struct Mark {
  int line = 0;    ///< 1-based; 0: no place (a node that is not in the document)
  int column = 0;  ///< 1-based
};

struct Entry;

class Node {
 public:
  enum class Kind : std::uint8_t { Undefined, Null, Scalar, Sequence, Map };

  Node() = default;
  Kind kind() const { return kind_; }
  /// False for the node a lookup returns when the key or index is not there.
  bool defined() const { return kind_ != Kind::Undefined; }
  explicit operator bool() const { return defined(); }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_scalar() const { return kind_ == Kind::Scalar; }
  bool is_sequence() const { return kind_ == Kind::Sequence; }
  bool is_map() const { return kind_ == Kind::Map; }

  /// The scalar's text (empty for other kinds).
  const std::string& scalar() const { return scalar_; }
  Mark mark() const { return mark_; }
  /// Items of a sequence, entries of a map, 0 otherwise.
  std::size_t size() const;

  /// The value of the first entry whose key is `key`; an undefined node when there is none.
  const Node& operator[](std::string_view key) const;
  /// The i-th item of a sequence; an undefined node when there is none.
  const Node& operator[](std::size_t i) const;
  const std::vector<Node>& items() const { return items_; }
  const std::vector<Entry>& entries() const { return entries_; }

  /// Builders (used by parse_tree and by tests).
  static Node scalar_node(std::string text, Mark mark);
  static Node null_node(Mark mark);
  static Node sequence_node(std::vector<Node> items, Mark mark);
  static Node map_node(std::vector<Entry> entries, Mark mark);

 private:
  Kind kind_ = Kind::Undefined;
  Mark mark_;
  std::string scalar_;
  std::vector<Node> items_;
  std::vector<Entry> entries_;
};

struct Entry {
  Node key;
  Node value;
};

/// The document of `text`, read as the file `file` (for the errors). An empty document is a
/// Null node.
tl::expected<Node, LocatedErrors> parse_tree(std::string_view text, const std::string& file);

}  // namespace manobra::support
