// Prepared worlds (prepared.h): the file's layout, its checks, and the cache around it.
//
// Layout (native byte order, recorded and checked): a fixed Header, then 64-byte aligned
// sections: the distinct field blocks (512 bytes each), each block's index into them (u32), the
// block minima (8 bytes a block), the surface masks (8 words a block) and the map's voxel
// classes (2 bits a cell of the grid). The header's `check` is hash64 of the header (with
// `check` zero) and of everything after it.
#include "manobra/world/prepared.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <unordered_map>

#include "detail/map_impl.h"
#include "detail/snapshot.h"
#include "manobra/support/files.h"
#include "manobra/support/text.h"

namespace manobra::world {
namespace {

using detail::Base;
using detail::Block;
using detail::Grid;

constexpr char kMagic[8] = {'M', 'N', 'B', 'W', 'O', 'R', 'L', 'D'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kByteOrder = 0x01020304;

struct Header {
  char magic[8];
  std::uint32_t format, builder, byte_order, policy;
  std::uint64_t map_hash, map_size, params;
  std::int32_t clamp_units, pad0;
  std::int32_t n[3], nb[3], key0[3], pad1;
  double res, origin[3], inner_min[3], inner_max[3], bounds_min[3], bounds_max[3];
  std::uint64_t unique_blocks, blocks, tree_bytes;
  double build_seconds;
  std::uint64_t file_size, check;
};
static_assert(std::is_trivially_copyable_v<Header>);

std::uint64_t align(std::uint64_t v) {
  return (v + 63) & ~std::uint64_t{63};
}

struct Sections {
  std::uint64_t blocks, index, low, surface, classes, end;
};
Sections sections(std::uint64_t unique, std::uint64_t blocks, std::uint64_t cells) {
  Sections s{};
  s.blocks = align(sizeof(Header));
  s.index = align(s.blocks + unique * sizeof(Block));
  s.low = align(s.index + blocks * 4);
  s.surface = align(s.low + blocks * 8);
  s.classes = align(s.surface + blocks * detail::kBlockSide * 8);
  s.end = s.classes + (cells + 3) / 4;
  return s;
}

std::uint64_t check_of(const char* data, std::uint64_t size) {
  Header h;
  std::memcpy(&h, data, sizeof h);
  h.check = 0;
  const std::uint64_t head = support::hash64({reinterpret_cast<const char*>(&h), sizeof h});
  return head * 0x9e3779b185ebca87ull ^
         support::hash64({data + sizeof h, static_cast<std::size_t>(size - sizeof h)});
}

#ifndef MANOBRA_BUILDER_SOURCES
#define MANOBRA_BUILDER_SOURCES ""
#endif

std::uint64_t params_of(const Vehicle& vehicle, const WorldOptions& options) {
  // The builder's sources (world/src/CMakeLists.txt) are part of the key: a build whose builder
  // differs in any way writes and reads its own files.
  return support::hash64(
      fmt::format("builder {} {} policy {} radius {:a} range {:a}", kPreparedBuilderVersion,
                  MANOBRA_BUILDER_SOURCES, static_cast<int>(vehicle.unknown),
                  vehicle.collision_shape().bounding_radius(), options.max_distance));
}

/// A read-only mapping of a whole file.
struct Mapping {
  const char* data = nullptr;
  std::size_t size = 0;
  ~Mapping() {
    if (data != nullptr) munmap(const_cast<char*>(data), size);
  }
};

/// The file mapped (at least `min_size` bytes), or why it cannot be: "" when there is no such
/// file.
tl::expected<std::shared_ptr<const Mapping>, std::string> map_whole(
    const std::filesystem::path& path, std::size_t min_size = sizeof(Header)) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return tl::unexpected(errno == ENOENT ? std::string() : std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return tl::unexpected(std::string("not a regular file"));
  }
  auto m = std::make_shared<Mapping>();
  m->size = static_cast<std::size_t>(st.st_size);
  if (m->size < min_size || m->size == 0) {
    ::close(fd);
    return tl::unexpected(fmt::format("truncated ({} bytes)", m->size));
  }
  if (m->size > Map::kMaxFileBytes) {
    ::close(fd);
    return tl::unexpected(
        fmt::format("{} bytes, more than the {} allowed", m->size, Map::kMaxFileBytes));
  }
  void* addr = mmap(nullptr, m->size, PROT_READ, MAP_SHARED, fd, 0);
  ::close(fd);
  if (addr == MAP_FAILED) return tl::unexpected(std::string(std::strerror(errno)));
  m->data = static_cast<const char*>(addr);
  return m;
}

/// Why the mapped file is not the prepared world asked for; "" when it is.
std::string validate(const Mapping& m, std::uint64_t map_hash, std::uint64_t map_size,
                     std::uint64_t params) {
  Header h;
  std::memcpy(&h, m.data, sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return "not a prepared world (magic)";
  if (h.byte_order != kByteOrder) return "written on a machine of another byte order";
  if (h.format != kFormatVersion) return fmt::format("format version {}", h.format);
  if (h.builder != kPreparedBuilderVersion) return fmt::format("builder version {}", h.builder);
  if (h.map_hash != map_hash || h.map_size != map_size) return "prepared from another map";
  if (h.params != params) return "prepared with other parameters";
  if (h.file_size != m.size) return fmt::format("{} bytes, not {}", m.size, h.file_size);
  std::int64_t cells = 1, blocks = 1;
  for (int a = 0; a < 3; ++a) {
    if (h.n[a] < 3 || h.nb[a] != (h.n[a] + detail::kBlockSide - 1) / detail::kBlockSide)
      return "bad grid";
    cells *= h.n[a];
    blocks *= h.nb[a];
  }
  if (cells > (std::int64_t{1} << 32) || static_cast<std::uint64_t>(blocks) != h.blocks ||
      h.unique_blocks > h.blocks || h.clamp_units < 16 || h.clamp_units > 255 || h.policy > 1 ||
      !(h.res > 0.0))
    return "bad sizes";
  if (sections(h.unique_blocks, h.blocks, static_cast<std::uint64_t>(cells)).end != h.file_size)
    return "bad sizes";
  if (check_of(m.data, m.size) != h.check) return "corrupt (its check does not match)";
  const char* index = m.data + sections(h.unique_blocks, h.blocks, 0).index;
  for (std::uint64_t i = 0; i < h.blocks; ++i) {
    std::uint32_t u = 0;
    std::memcpy(&u, index + 4 * i, 4);
    if (u >= h.unique_blocks) return "bad block index";
  }
  return "";
}

std::vector<std::uint8_t> voxel_classes(const Map& map, const Grid& g) {
  const octomap::OcTree& t = detail::map_impl(map).get();
  std::vector<std::uint8_t> out(static_cast<std::size_t>((g.cells() + 3) / 4), 0);
  detail::for_leaf_cells(t, g, 0, [&](int x, int y, int z, bool occupied) {
    const auto i =
        static_cast<std::size_t>(x + std::int64_t{g.n.x()} * (y + std::int64_t{g.n.y()} * z));
    out[i >> 2] |= static_cast<std::uint8_t>((occupied ? 2 : 1) << ((i & 3) * 2));
  });
  return out;
}

std::string serialize(const Base& base, const Map& map, std::uint64_t map_hash,
                      std::uint64_t map_size, std::uint64_t params) {
  const Grid& g = base.grid;
  const detail::Field& f = *base.field;
  std::unordered_map<const Block*, std::uint32_t> ids;
  std::vector<const Block*> distinct;
  std::vector<std::uint32_t> index(f.blocks.size());
  for (std::size_t i = 0; i < f.blocks.size(); ++i) {
    const auto [it, added] =
        ids.emplace(f.blocks[i].get(), static_cast<std::uint32_t>(distinct.size()));
    if (added) distinct.push_back(f.blocks[i].get());
    index[i] = it->second;
  }
  const auto cells = static_cast<std::uint64_t>(g.cells());
  const Sections s = sections(distinct.size(), f.blocks.size(), cells);
  std::string out(s.end, '\0');
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.format = kFormatVersion;
  h.builder = kPreparedBuilderVersion;
  h.byte_order = kByteOrder;
  h.policy = base.policy == UnknownSpace::Free ? 1 : 0;
  h.map_hash = map_hash;
  h.map_size = map_size;
  h.params = params;
  h.clamp_units = base.clamp_units;
  const Aabb bounds = map.bounds();
  for (int a = 0; a < 3; ++a) {
    h.n[a] = g.n[a];
    h.nb[a] = g.nb[a];
    h.key0[a] = g.key0[static_cast<std::size_t>(a)];
    h.origin[a] = g.origin[a];
    h.inner_min[a] = g.inner.min[a];
    h.inner_max[a] = g.inner.max[a];
    h.bounds_min[a] = bounds.min[a];
    h.bounds_max[a] = bounds.max[a];
  }
  h.res = g.res;
  h.unique_blocks = distinct.size();
  h.blocks = f.blocks.size();
  h.tree_bytes = base.stats.tree_bytes;
  h.build_seconds = base.stats.build_seconds;
  h.file_size = s.end;
  for (std::size_t i = 0; i < distinct.size(); ++i)
    std::memcpy(out.data() + s.blocks + i * sizeof(Block), distinct[i]->data(), sizeof(Block));
  std::memcpy(out.data() + s.index, index.data(), index.size() * 4);
  std::memcpy(out.data() + s.low, f.low.data(), f.low.size());
  std::memcpy(out.data() + s.surface, base.surface, f.blocks.size() * detail::kBlockSide * 8);
  const auto classes = voxel_classes(map, g);
  std::memcpy(out.data() + s.classes, classes.data(), classes.size());
  std::memcpy(out.data(), &h, sizeof h);
  h.check = check_of(out.data(), out.size());
  std::memcpy(out.data(), &h, sizeof h);
  return out;
}

/// The deferred map and the world over a valid mapping.
OpenedWorld from_mapping(std::shared_ptr<const Mapping> m, const std::filesystem::path& map_file,
                         const Vehicle& vehicle) {
  Header h;
  std::memcpy(&h, m->data, sizeof h);
  auto base = std::make_shared<Base>();
  Grid& g = base->grid;
  for (int a = 0; a < 3; ++a) {
    g.n[a] = h.n[a];
    g.nb[a] = h.nb[a];
    g.key0[static_cast<std::size_t>(a)] = h.key0[a];
    g.origin[a] = h.origin[a];
    g.inner.min[a] = h.inner_min[a];
    g.inner.max[a] = h.inner_max[a];
  }
  g.res = h.res;
  g.inv = 1.0 / g.res;
  base->policy = h.policy == 1 ? UnknownSpace::Free : UnknownSpace::Occupied;
  base->clamp_units = h.clamp_units;
  const Sections s = sections(h.unique_blocks, h.blocks, static_cast<std::uint64_t>(g.cells()));
  auto field = std::make_shared<detail::Field>();
  field->blocks.resize(h.blocks);
  field->data.resize(h.blocks);
  field->low.assign(m->data + s.low, m->data + s.low + h.blocks * 8);
  for (std::size_t i = 0; i < h.blocks; ++i) {
    std::uint32_t u = 0;
    std::memcpy(&u, m->data + s.index + 4 * i, 4);
    const auto* block = reinterpret_cast<const Block*>(m->data + s.blocks + u * sizeof(Block));
    field->blocks[i] = std::shared_ptr<const Block>(m, block);
    field->data[i] = block->data();
  }
  base->field = std::move(field);
  base->surface = reinterpret_cast<const std::uint64_t*>(m->data + s.surface);
  base->mapped = m;
  base->uniform = detail::uniform_blocks();

  auto impl = std::make_unique<Map::Impl>();
  auto d = std::make_unique<Map::Impl::Deferred>();
  d->resolution = h.res;
  for (int a = 0; a < 3; ++a) {
    d->bounds.min[a] = h.bounds_min[a];
    d->bounds.max[a] = h.bounds_max[a];
    d->key0[static_cast<std::size_t>(a)] = h.key0[a];
    d->n[static_cast<std::size_t>(a)] = h.n[a];
  }
  d->classes = reinterpret_cast<const std::uint8_t*>(m->data + s.classes);
  d->owner = m;
  d->read = [map_file, hash = h.map_hash,
             size = h.map_size]() -> tl::expected<std::unique_ptr<octomap::OcTree>, MapError> {
    auto bytes = support::read_file(map_file, Map::kMaxFileBytes);
    if (!bytes) return tl::unexpected(MapError{map_file.string(), bytes.error().message});
    if (bytes->size() != size || support::hash64(*bytes) != hash)
      return tl::unexpected(MapError{map_file.string(), "changed since it was prepared"});
    return detail::read_oc_tree(*bytes, map_file.string());
  };
  impl->deferred = std::move(d);
  auto map = std::make_shared<const Map>(detail::MapAccess::make(std::move(impl)));

  const Grid grid = g;
  const UnknownSpace policy = base->policy;
  base->tree = std::make_shared<const detail::EffectiveTree>(
      [map, policy, grid] { return detail::effective_tree(*map, policy, &grid); });
  FieldStats& st = base->stats;
  st.cells = g.n;
  st.blocks = h.blocks;
  st.unique_blocks = h.unique_blocks;
  st.field_bytes = h.unique_blocks * sizeof(Block) + h.blocks * (sizeof(void*) * 3 + 8) +
                   h.blocks * detail::kBlockSide * 8;
  st.tree_bytes = h.tree_bytes;
  st.max_distance = h.clamp_units * g.res / detail::kUnitsPerCell;
  st.build_seconds = h.build_seconds;
  World world = detail::world_from_base(std::move(base), vehicle);
  return OpenedWorld{std::move(map), std::move(world), {}};
}

/// An exclusive lock on `path`, released when the descriptor is closed.
struct Lock {
  int fd = -1;
  ~Lock() {
    if (fd >= 0) ::close(fd);
  }
};

std::filesystem::path path_for(const std::filesystem::path& dir, std::uint64_t map_hash,
                               std::uint64_t params) {
  return dir / fmt::format("{:016x}-{:016x}.world", map_hash, params);
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::filesystem::path default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/')
    return std::filesystem::path(xdg) / "manobra";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".cache" / "manobra";
  return {};
}

std::filesystem::path prepared_path(const std::filesystem::path& dir, std::string_view map_bytes,
                                    const Vehicle& vehicle, const WorldOptions& options) {
  return path_for(dir, support::hash64(map_bytes), params_of(vehicle, options));
}

tl::expected<OpenedWorld, std::string> open_world(const std::filesystem::path& map_file,
                                                  const Vehicle& vehicle, const CacheOptions& cache,
                                                  WorldOptions options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string name = map_file.string();
  if (std::error_code ec; std::filesystem::is_directory(map_file, ec))
    return tl::unexpected(name + ": is a directory, not a map file");
  // The map is only hashed here (mapped, so its pages are the page cache's); it is read and
  // parsed only when the world must be built.
  auto mapped = map_whole(map_file, 0);
  if (!mapped) {
    // Map::load's own words for what cannot be read (missing, not a regular file, too large).
    auto bytes = support::read_file(map_file, Map::kMaxFileBytes);
    if (!bytes) return tl::unexpected(name + ": " + bytes.error().message);
    if (!bytes->empty()) return tl::unexpected(name + ": " + mapped.error());
    auto empty = Map::from_bytes(*bytes, name);
    return tl::unexpected(empty ? name + ": empty" : empty.error().text());
  }
  const std::string_view bytes_view((*mapped)->data, (*mapped)->size);
  const std::uint64_t map_hash = support::hash64(bytes_view);
  const std::uint64_t map_size = bytes_view.size();
  const std::uint64_t params = params_of(vehicle, options);
  OpenReport report;

  const auto try_prepared = [&](const std::filesystem::path& path) -> std::optional<OpenedWorld> {
    auto m = map_whole(path);
    if (!m) {
      if (!m.error().empty()) report.rebuilt_because = m.error();
      return std::nullopt;
    }
    if (auto why = validate(**m, map_hash, map_size, params); !why.empty()) {
      report.rebuilt_because = why;
      return std::nullopt;
    }
    OpenedWorld w = from_mapping(std::move(*m), map_file, vehicle);
    report.source = OpenReport::Source::Prepared;
    report.file = path;
    report.rebuilt_because.clear();
    w.report = report;
    w.report.seconds = since(t0);
    return w;
  };
  const auto build = [&](const std::filesystem::path& path,
                         bool write) -> tl::expected<OpenedWorld, std::string> {
    auto map = Map::from_bytes(bytes_view, name);
    if (!map) return tl::unexpected(map.error().text());
    auto shared = std::make_shared<const Map>(std::move(*map));
    auto base = detail::build_base(shared, vehicle, options);
    if (!base) return tl::unexpected(name + ": " + base.error());
    if (write) {
      const std::string out = serialize(**base, *shared, map_hash, map_size, params);
      if (auto w = support::write_file_atomic(path, out); !w) {
        report.warnings.push_back(
            fmt::format("cannot write the prepared world {}: {}; going on "
                        "without it",
                        path.string(), w.error().message));
      } else {
        report.source = OpenReport::Source::Written;
        report.file = path;
      }
    }
    World world = detail::world_from_base(std::move(*base), vehicle);
    OpenedWorld w{std::move(shared), std::move(world), report};
    w.report.seconds = since(t0);
    return w;
  };

  if (!cache.enabled) return build({}, false);
  const std::filesystem::path dir = cache.dir.empty() ? default_cache_dir() : cache.dir;
  if (dir.empty()) {
    report.warnings.push_back(
        "no cache directory (neither XDG_CACHE_HOME nor HOME is set; give --cache DIR): the "
        "world is built in memory");
    return build({}, false);
  }
  const std::filesystem::path path = path_for(dir, map_hash, params);
  if (auto w = try_prepared(path)) return std::move(*w);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  Lock lock;
  if (!ec) {
    const std::filesystem::path lock_path = path.string() + ".lock";
    lock.fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (lock.fd < 0 || flock(lock.fd, LOCK_EX) != 0)
      ec = std::error_code(errno, std::generic_category());
  }
  if (ec) {
    report.warnings.push_back(
        fmt::format("cannot use the cache directory {}: {}; going on "
                    "without a cache",
                    dir.string(), ec.message()));
    return build({}, false);
  }
  // Another process may have written it while this one waited for the lock.
  if (auto w = try_prepared(path)) return std::move(*w);
  return build(path, true);
}

}  // namespace manobra::world
