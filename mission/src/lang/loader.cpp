// Mission sources (disk confined to the root, memory) and the load entry points.
#include "manobra/mission/loader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "builder.h"

namespace manobra::mission {
namespace fs = std::filesystem;

namespace {

bool inside(const fs::path& root, const fs::path& p) {
  const auto rel = p.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

DirectorySource::DirectorySource(fs::path root) {
  std::error_code ec;
  root_ = fs::weakly_canonical(fs::absolute(root, ec), ec);
  if (ec) root_ = std::move(root);
}

ReadResult DirectorySource::read(const std::string& path, std::size_t max_bytes) const {
  ReadResult r;
  std::error_code ec;
  const fs::path full = fs::canonical(root_ / fs::path(path), ec);
  if (ec) {
    r.status =
        ec == std::errc::no_such_file_or_directory ? ReadStatus::NotFound : ReadStatus::Unreadable;
    r.detail = ec.message();
    return r;
  }
  if (!inside(root_, full)) {
    r.status = ReadStatus::Escapes;
    return r;
  }
  if (!fs::is_regular_file(full, ec)) {
    r.status = ReadStatus::Unreadable;
    r.detail = "not a regular file";
    return r;
  }
  const auto size = fs::file_size(full, ec);
  if (ec) {
    r.status = ReadStatus::Unreadable;
    r.detail = ec.message();
    return r;
  }
  if (size > max_bytes) {
    r.status = ReadStatus::TooLarge;
    return r;
  }
  std::ifstream in(full, std::ios::binary);
  if (!in) {
    r.status = ReadStatus::Unreadable;
    r.detail = std::strerror(errno);
    return r;
  }
  r.text.resize(static_cast<std::size_t>(size));
  in.read(r.text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    r.status = ReadStatus::Unreadable;
    r.detail = "short read";
    r.text.clear();
    return r;
  }
  r.status = ReadStatus::Ok;
  return r;
}

ReadResult MemorySource::read(const std::string& path, std::size_t max_bytes) const {
  ReadResult r;
  const auto it = files_.find(path);
  if (it == files_.end()) {
    r.status = ReadStatus::NotFound;
  } else if (it->second.size() > max_bytes) {
    r.status = ReadStatus::TooLarge;
  } else {
    r.status = ReadStatus::Ok;
    r.lent = std::string_view(it->second);
  }
  return r;
}

LoadResult load_mission(const FileSource& files, std::string_view top, const Registry& registry,
                        const LoadOptions& options) {
  lang::Builder builder(files, registry, options.limits);
  return builder.run(top, options.display_name.empty() ? std::string(top) : options.display_name);
}

LoadResult load_mission_file(const fs::path& file, const Registry& registry,
                             const std::optional<fs::path>& root, const LoadOptions& options) {
  LoadOptions opts = options;
  if (opts.display_name.empty()) opts.display_name = file.generic_string();
  const auto fail = [&](std::string message) {
    LoadResult r;
    r.diagnostics.push_back({Code::LF, {opts.display_name, 1, 1}, std::move(message), {}});
    return r;
  };
  std::error_code ec;
  fs::path dir = root ? *root : file.parent_path();
  if (dir.empty()) dir = ".";
  const fs::path root_path = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec || !fs::is_directory(root_path, ec))
    return fail("cannot read the mission root " + dir.generic_string() + ": no such directory");
  const fs::path abs = fs::weakly_canonical(fs::absolute(file, ec), ec);
  if (ec) return fail("cannot read " + opts.display_name + ": " + ec.message());
  if (!inside(root_path, abs))
    return fail("cannot read " + opts.display_name + ": it lies outside the mission root " +
                dir.generic_string());
  DirectorySource source(root_path);
  return load_mission(source, abs.lexically_relative(root_path).generic_string(), registry, opts);
}

LoadResult load_mission_text(std::string_view text, const Registry& registry, std::string name,
                             const LoadOptions& options) {
  MemorySource source;
  source.add(name, std::string(text));
  return load_mission(source, name, registry, options);
}

}  // namespace manobra::mission
