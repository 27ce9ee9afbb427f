// Prepared worlds: what World::create builds from a map (the distance field, its block minima,
// the surface masks, the bounds and the map's voxel classes) kept in a file and read back by
// mmap, read-only, so that every process on one map shares its pages and none pays the build.
//
// A prepared file is keyed by the map's content hash (support::hash64 of its bytes), the
// builder's version and the parameters that shape it (the unknown-space policy and the field's
// range, which follows from the vehicle's bounding radius); its name holds the key. It is
// checked before use (magic, format and builder versions, key, sizes, and a hash of its whole
// payload): a stale, truncated or corrupt file is rebuilt, never trusted. Writers take a lock
// beside it and write through a temporary renamed into place, so concurrent first uses build
// it once and a reader never sees half a file.
//
// Thread-safety: each call is independent; the World it gives is as World::create's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/world/map.h"
#include "manobra/world/world.h"

namespace manobra::world {

/// Raised whenever what a prepared file holds, or how it is built, changes.
constexpr std::uint32_t kPreparedBuilderVersion = 1;

/// Where prepared worlds are kept.
struct CacheOptions {
  bool enabled = true;        ///< false (`--no-cache`): build in memory, read and write nothing
  std::filesystem::path dir;  ///< empty: default_cache_dir()
};

/// $XDG_CACHE_HOME/manobra, else $HOME/.cache/manobra; empty when neither is set.
std::filesystem::path default_cache_dir();

/// What open_world() did.
struct OpenReport {
  enum class Source {
    Built,     ///< built in memory (no cache, or the cache could not be used)
    Prepared,  ///< read from a valid prepared file
    Written,   ///< built and written to the cache (there was none, or it was not valid)
  };
  Source source = Source::Built;
  std::filesystem::path file;         ///< the prepared file read or written; empty if none
  std::string rebuilt_because;        ///< why a file that was there was not used
  std::vector<std::string> warnings;  ///< the cache could not be used (the run goes on)
  double seconds = 0.0;               ///< the whole open, wall time
};

/// A map and the world over it.
struct OpenedWorld {
  std::shared_ptr<const Map> map;  ///< reads its tree from the file only when first needed
  World world;
  OpenReport report;
};

/// The prepared file's path for `map_bytes` and `vehicle` in `dir`.
std::filesystem::path prepared_path(const std::filesystem::path& dir, std::string_view map_bytes,
                                    const Vehicle& vehicle, const WorldOptions& options = {});

/// Loads `map_file` and builds its world for `vehicle`, through the cache when it is enabled: a
/// valid prepared file is mapped (the map's octree is then read from `map_file` only when FCL
/// or a tree query first needs it); otherwise the world is built and, with a cache, written.
/// Errors are the map's and the build's (the file named first); a cache that cannot be used is
/// a warning in the report.
tl::expected<OpenedWorld, std::string> open_world(const std::filesystem::path& map_file,
                                                  const Vehicle& vehicle,
                                                  const CacheOptions& cache = {},
                                                  WorldOptions options = {});

}  // namespace manobra::world
