// GET /api/v1/maps/{name}/voxels: a map's occupied leaves for the monitor's 3-D view, as
// little-endian float32 x, y, z, size (16 bytes a box), coarser for big maps so that a browser
// can draw them as one instanced mesh. The maps read are kept, a few at a time.
#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cstring>
#include <list>
#include <mutex>

#include "api.h"
#include "manobra/world/leaves.h"
#include "manobra/world/map.h"
#include "paths.h"

namespace manobra::service::detail {

namespace fs = std::filesystem;

namespace {

/// The most boxes an answer holds, and the default (a browser draws 200 000 instances well).
constexpr std::size_t kMaxBoxes = 200'000;
/// Maps kept loaded for the view.
constexpr std::size_t kKeptMaps = 4;

struct Kept {
  fs::path file;
  fs::file_time_type modified;
  std::uintmax_t bytes = 0;
  std::shared_ptr<const world::Map> map;
};

/// The map at `file`, loaded once and kept while it does not change (the newest kKeptMaps).
tl::expected<std::shared_ptr<const world::Map>, std::string> kept_map(const fs::path& file) {
  static std::mutex mutex;
  static std::list<Kept> kept;
  std::error_code ec;
  const auto modified = fs::last_write_time(file, ec);
  const auto bytes = fs::file_size(file, ec);
  if (ec) return tl::unexpected(ec.message());
  const std::lock_guard lock(mutex);
  for (auto it = kept.begin(); it != kept.end(); ++it)
    if (it->file == file && it->modified == modified && it->bytes == bytes) {
      kept.splice(kept.begin(), kept, it);
      return kept.front().map;
    }
  auto map = world::Map::load(file);
  if (!map) return tl::unexpected(map.error().message);
  kept.push_front({file, modified, bytes, std::make_shared<const world::Map>(std::move(*map))});
  if (kept.size() > kKeptMaps) kept.pop_back();
  return kept.front().map;
}

void put_float(std::string& out, double value) {
  static_assert(std::endian::native == std::endian::little, "the payload is little-endian");
  const auto f = static_cast<float>(value);
  char bytes[sizeof f];
  std::memcpy(bytes, &f, sizeof f);
  out.append(bytes, sizeof f);
}

std::optional<std::size_t> parameter(const std::map<std::string, std::string>& q, const char* key,
                                     std::size_t fallback) {
  const auto it = q.find(key);
  if (it == q.end()) return fallback;
  std::size_t v = 0;
  const auto& s = it->second;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

Reply voxels_reply(const ApiContext& api, const std::string& name,
                   const std::map<std::string, std::string>& q) {
  const auto depth = parameter(q, "depth", 16);
  const auto max = parameter(q, "max", kMaxBoxes);
  if (!depth || !max || *depth < 1 || *depth > 16 || *max < 1 || *max > kMaxBoxes)
    return error_reply(
        {400, "bad query", fmt::format("depth is 1 to 16 and max 1 to {} (integers)", kMaxBoxes)});
  const auto file = confined_file(api.maps, name);
  if (!file && file.error() == PathRefusal::Escapes)
    return error_reply({403, "path outside the root", "the map \"" + name + "\" leaves its root"});
  const auto ext = file ? file->extension() : fs::path();
  if (!file || (ext != ".bt" && ext != ".ot"))
    return error_reply({404, "not found", "no map \"" + name + "\""});
  const auto map = kept_map(*file);
  if (!map) return error_reply({422, "unreadable map", map.error()});
  // The finest depth asked for with at most `max` boxes: each level up merges eight.
  unsigned d = std::min<unsigned>(static_cast<unsigned>(*depth), (*map)->stats().depth);
  auto cubes = world::occupied_cubes(**map, d);
  while (cubes.size() > *max && d > 1) cubes = world::occupied_cubes(**map, --d);
  if (cubes.size() > *max) cubes.resize(*max);
  Reply r;
  r.content_type = "application/octet-stream";
  r.body.reserve(cubes.size() * 16);
  for (const auto& c : cubes) {
    put_float(r.body, c.centre.x());
    put_float(r.body, c.centre.y());
    put_float(r.body, c.centre.z());
    put_float(r.body, c.size);
  }
  r.headers.push_back({"X-Manobra-Depth", std::to_string(d)});
  r.headers.push_back({"X-Manobra-Boxes", std::to_string(cubes.size())});
  r.headers.push_back({"X-Manobra-Resolution", fmt::format("{}", (*map)->resolution())});
  return r;
}

}  // namespace manobra::service::detail
