// The located tree over yaml-cpp: the one place that parser is seen.
#include "manobra/support/tree.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <map>

namespace manobra::support {

namespace {

const Node& undefined_node() {
  static const Node undefined;
  return undefined;
}

Mark mark_of(const YAML::Mark& m) {
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

struct Converter {
  const std::string& file;
  LocatedErrors errors;
  std::size_t nodes = 0;
  bool too_many = false;

  Node convert(const YAML::Node& n) {
    if (too_many) return {};
    if (++nodes > kMaxTreeNodes) {
      too_many = true;
      errors.push_back({file, mark_of(n.Mark()).line, mark_of(n.Mark()).column,
                        fmt::format("the document expands to more than {} nodes (through "
                                    "aliases?); it is refused",
                                    kMaxTreeNodes)});
      return {};
    }
    const Mark mark = mark_of(n.Mark());
    switch (n.Type()) {
      case YAML::NodeType::Scalar:
        return Node::scalar_node(n.Scalar(), mark);
      case YAML::NodeType::Sequence: {
        std::vector<Node> items;
        items.reserve(n.size());
        for (const auto& item : n) items.push_back(convert(item));
        return Node::sequence_node(std::move(items), mark);
      }
      case YAML::NodeType::Map: {
        std::vector<Entry> entries;
        entries.reserve(n.size());
        std::map<std::string, Mark> seen;
        for (const auto& kv : n) {
          Entry e{convert(kv.first), convert(kv.second)};
          if (e.key.is_scalar()) {
            const auto [it, fresh] = seen.emplace(e.key.scalar(), e.key.mark());
            if (!fresh) {
              errors.push_back({file, e.key.mark().line, e.key.mark().column,
                                fmt::format("duplicate key \"{}\" (first at line {})",
                                            e.key.scalar(), it->second.line)});
              continue;
            }
          }
          entries.push_back(std::move(e));
        }
        return Node::map_node(std::move(entries), mark);
      }
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        return Node::null_node(mark);
    }
    return Node::null_node(mark);
  }
};

}  // namespace

std::size_t Node::size() const {
  if (kind_ == Kind::Sequence) return items_.size();
  if (kind_ == Kind::Map) return entries_.size();
  return 0;
}

const Node& Node::operator[](std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key.is_scalar() && e.key.scalar() == key) return e.value;
  return undefined_node();
}

const Node& Node::operator[](std::size_t i) const {
  return i < items_.size() ? items_[i] : undefined_node();
}

Node Node::scalar_node(std::string text, Mark mark) {
  Node n;
  n.kind_ = Kind::Scalar;
  n.scalar_ = std::move(text);
  n.mark_ = mark;
  return n;
}

Node Node::null_node(Mark mark) {
  Node n;
  n.kind_ = Kind::Null;
  n.mark_ = mark;
  return n;
}

Node Node::sequence_node(std::vector<Node> items, Mark mark) {
  Node n;
  n.kind_ = Kind::Sequence;
  n.items_ = std::move(items);
  n.mark_ = mark;
  return n;
}

Node Node::map_node(std::vector<Entry> entries, Mark mark) {
  Node n;
  n.kind_ = Kind::Map;
  n.entries_ = std::move(entries);
  n.mark_ = mark;
  return n;
}

tl::expected<Node, LocatedErrors> parse_tree(std::string_view text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    const Mark m = mark_of(e.mark);
    return tl::unexpected(LocatedErrors{{file, m.line, m.column, e.msg}});
  }
  Converter c{file, {}};
  Node out = c.convert(root);
  if (!c.errors.empty()) return tl::unexpected(std::move(c.errors));
  return out;
}

}  // namespace manobra::support
