// Guarded reading of OctoMap .bt/.ot files. OctoMap's own readers recurse without checking the
// stream, so a truncated or hostile file can make them crash or loop. Here the header is parsed
// and the whole node stream is walked without recursion first (depth <= 16, node count bounded by
// the bytes present and equal to the header's); only a stream that passed is handed to OctoMap.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "detail/map_impl.h"

namespace manobra::world::detail {
namespace {

constexpr std::string_view kBinaryHeader = "# Octomap OcTree binary file";
constexpr std::string_view kFullHeader = "# Octomap OcTree file";
constexpr unsigned kMaxDepth = 16;

struct Header {
  bool binary = true;
  std::string id;
  unsigned long long size = 0;
  double resolution = 0.0;
  std::size_t data_offset = 0;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

tl::unexpected<MapError> fail(const std::string& name, std::string message) {
  return tl::unexpected(MapError{name, std::move(message)});
}

tl::expected<Header, MapError> parse_header(std::string_view bytes, const std::string& name) {
  Header h;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_id = false, have_size = false, have_res = false;
  const auto next_line = [&](std::string_view& line) {
    if (pos >= bytes.size()) return false;
    const std::size_t end = bytes.find('\n', pos);
    const std::size_t stop = end == std::string_view::npos ? bytes.size() : end;
    line = bytes.substr(pos, stop - pos);
    pos = end == std::string_view::npos ? bytes.size() : end + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  if (!next_line(line)) return fail(name, "empty file, expected an OctoMap header");
  line = trim(line);
  if (line.substr(0, kBinaryHeader.size()) == kBinaryHeader) {
    h.binary = true;
  } else if (line.substr(0, kFullHeader.size()) == kFullHeader) {
    h.binary = false;
  } else {
    return fail(name, fmt::format("line 1: not an OctoMap file (expected \"{}\" or \"{}\")",
                                  kBinaryHeader, kFullHeader));
  }
  while (true) {
    if (!next_line(line))
      return fail(name, fmt::format("line {}: header ends before \"data\"", line_no));
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::size_t space = line.find_first_of(" \t");
    const std::string_view key = line.substr(0, space);
    const std::string_view value =
        space == std::string_view::npos ? std::string_view{} : trim(line.substr(space));
    if (key == "data") break;
    if (key == "id") {
      h.id = std::string(value);
      have_id = true;
    } else if (key == "size") {
      const std::string v(value);
      char* end = nullptr;
      errno = 0;
      h.size = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || errno != 0 || v.front() == '-')
        return fail(name, fmt::format("line {}: bad node count \"{}\"", line_no, v));
      have_size = true;
    } else if (key == "res") {
      const std::string v(value);
      char* end = nullptr;
      h.resolution = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(h.resolution) || h.resolution < 1e-4 ||
          h.resolution > 100.0)
        return fail(name, fmt::format("line {}: bad resolution \"{}\" (expected 0.0001 to 100 m)",
                                      line_no, v));
      have_res = true;
    } else {
      return fail(name, fmt::format("line {}: unknown header field \"{}\"", line_no, key));
    }
    if (line_no > 1000) return fail(name, "header has no \"data\" line in its first 1000 lines");
  }
  if (!have_id) return fail(name, fmt::format("line {}: header has no \"id\"", line_no));
  if (h.id != "OcTree")
    return fail(name,
                fmt::format("holds a {} tree, not an OcTree", h.id.empty() ? "nameless" : h.id));
  if (!have_size) return fail(name, fmt::format("line {}: header has no \"size\"", line_no));
  if (!have_res) return fail(name, fmt::format("line {}: header has no \"res\"", line_no));
  h.data_offset = pos;
  return h;
}

// Walks the stream depth first exactly as OctoMap will read it; returns the bytes it used.
tl::expected<std::size_t, MapError> walk(std::string_view data, const Header& h,
                                         const std::string& name) {
  const std::size_t record_bytes = h.binary ? 2 : 5;
  // Each record describes at most 8 children: bound the count before anything else.
  const unsigned long long max_nodes = h.binary ? 1 + 4ULL * data.size() : data.size() / 5;
  if (h.size > max_nodes)
    return fail(
        name,
        fmt::format(
            "truncated or corrupt: header claims {} nodes but {} bytes of data hold at most {}",
            h.size, data.size(), max_nodes));
  std::size_t pos = 0;
  unsigned long long nodes = 1;
  std::array<std::uint8_t, kMaxDepth + 1> pending{};  // children still to read, per level
  unsigned level = 0;                                 // depth of the node being read
  const auto read_record = [&](unsigned depth) -> tl::expected<std::uint8_t, MapError> {
    if (pos + record_bytes > data.size())
      return fail(name, fmt::format("truncated: data ends inside node {} at byte {} of the tree",
                                    nodes, pos));
    std::uint8_t inner = 0;     // children that are records of their own
    std::uint8_t children = 0;  // every child, leaves included
    if (h.binary) {
      const auto b0 = static_cast<std::uint8_t>(data[pos]);
      const auto b1 = static_cast<std::uint8_t>(data[pos + 1]);
      for (unsigned i = 0; i < 8; ++i) {
        const std::uint8_t b = i < 4 ? b0 : b1;
        const unsigned bits = (b >> (2 * (i % 4))) & 3U;
        if (bits != 0) {
          ++nodes;
          children |= static_cast<std::uint8_t>(1U << i);
        }
        if (bits == 3) inner |= static_cast<std::uint8_t>(1U << i);
      }
    } else {
      float value = 0.0F;
      std::memcpy(&value, data.data() + pos, sizeof value);
      if (!std::isfinite(value))
        return fail(name, fmt::format("node {} has a non-finite value", nodes));
      inner = children = static_cast<std::uint8_t>(data[pos + 4]);
      for (unsigned i = 0; i < 8; ++i)
        if (inner & (1U << i)) ++nodes;
    }
    // A .bt leaf child of a node at the deepest level would lie one level below it.
    if (children != 0 && depth >= kMaxDepth)
      return fail(name, fmt::format("tree deeper than OctoMap's {} levels", kMaxDepth));
    if (nodes > h.size)
      return fail(name, fmt::format("data holds more nodes than the header's {}", h.size));
    pos += record_bytes;
    return inner;
  };
  auto root = read_record(0);
  if (!root) return tl::unexpected(root.error());
  pending[0] = *root;
  while (true) {
    if (pending[level] == 0) {
      if (level == 0) break;
      --level;
      continue;
    }
    const unsigned i = static_cast<unsigned>(__builtin_ctz(pending[level]));
    pending[level] = static_cast<std::uint8_t>(pending[level] & ~(1U << i));
    auto child = read_record(level + 1);
    if (!child) return tl::unexpected(child.error());
    ++level;
    pending[level] = *child;
  }
  if (nodes != h.size)
    return fail(name, fmt::format("header says {} nodes, data holds {}", h.size, nodes));
  return pos;
}

}  // namespace

tl::expected<std::unique_ptr<octomap::OcTree>, MapError> read_oc_tree(std::string_view bytes,
                                                                      const std::string& name) {
  auto header = parse_header(bytes, name);
  if (!header) return tl::unexpected(header.error());
  auto tree = std::make_unique<octomap::OcTree>(header->resolution);
  if (header->size == 0) return tree;
  const std::string_view data = bytes.substr(header->data_offset);
  auto used = walk(data, *header, name);
  if (!used) return tl::unexpected(used.error());
  std::istringstream in(std::string(data.substr(0, *used)), std::ios::binary);
  if (header->binary)
    tree->readBinaryData(in);
  else
    tree->readData(in);
  if (!in) return fail(name, "OctoMap could not read the validated tree");
  return tree;
}

bool leaf_key_bounds(const octomap::OcTree& tree, octomap::OcTreeKey& lo, octomap::OcTreeKey& hi) {
  bool any = false;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    const unsigned span = 1U << (depth - it.getDepth());
    for (int a = 0; a < 3; ++a) {
      const unsigned first = k[a];
      const unsigned last = first + span - 1;
      if (!any || first < lo[a]) lo[a] = static_cast<octomap::key_type>(first);
      if (!any || last > hi[a]) hi[a] = static_cast<octomap::key_type>(last);
    }
    any = true;
  }
  return any;
}

}  // namespace manobra::world::detail
