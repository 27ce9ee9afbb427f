#include "manobra/support/files.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

namespace manobra::support {

namespace fs = std::filesystem;

namespace {

FileError os_error(const fs::path& path, std::string_view what, int err) {
  return {path.string(), fmt::format("{}: {}", what, std::strerror(err))};
}

/// A name beside `path` that no other writer picks: ".<name>.tmp-<pid>-<random>".
fs::path temporary_beside(const fs::path& path) {
  thread_local std::mt19937_64 gen{std::random_device{}()};
  const auto name = fmt::format(".{}.tmp-{}-{:08x}", path.filename().string(), ::getpid(),
                                static_cast<std::uint32_t>(gen()));
  return path.parent_path() / name;
}

bool write_all(int fd, std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::string format_file_error(const FileError& e) {
  return fmt::format("{}: {}", e.path, e.message);
}

tl::expected<std::string, FileError> read_file(const fs::path& path, std::uint64_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below as not regular.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return tl::unexpected(os_error(path, "cannot open", errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return tl::unexpected(os_error(path, "cannot read", err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return tl::unexpected(FileError{path.string(), S_ISDIR(st.st_mode)
                                                       ? "is a directory, not a file"
                                                       : "is not a regular file"});
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return tl::unexpected(
        FileError{path.string(), fmt::format("is {} bytes, more than the {} bytes allowed",
                                             static_cast<std::uint64_t>(st.st_size), max_bytes)});
  }
  std::string out;
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  for (;;) {
    if (got == out.size()) {
      // The file may have grown since fstat: read on, within the bound.
      if (out.size() >= max_bytes) {
        char probe = 0;
        const ssize_t n = ::read(fd, &probe, 1);
        if (n > 0) {
          ::close(fd);
          return tl::unexpected(FileError{
              path.string(), fmt::format("is more than the {} bytes allowed", max_bytes)});
        }
        break;
      }
      out.resize(std::min<std::uint64_t>(max_bytes, out.size() + 65536));
    }
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      return tl::unexpected(os_error(path, "cannot read", err));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  out.resize(got);
  return out;
}

tl::expected<void, FileError> check_output_path(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return {};
    return tl::unexpected(os_error(path, "cannot write", errno));
  }
  if (S_ISLNK(st.st_mode)) {
    // The rename would replace the link itself, not write through it: refused, so that an
    // output never silently turns a link into a file.
    return tl::unexpected(FileError{path.string(), "is a symbolic link; give the file itself"});
  }
  if (!S_ISREG(st.st_mode))
    return tl::unexpected(FileError{path.string(), S_ISDIR(st.st_mode)
                                                       ? "is a directory, not a file"
                                                       : "exists and is not a regular file"});
  return {};
}

tl::expected<void, FileError> write_file_atomic(const fs::path& path, std::string_view bytes) {
  auto file = AtomicFile::create(path);
  if (!file) return tl::unexpected(file.error());
  const int fd = ::open(file->temporary().c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) return tl::unexpected(os_error(path, "cannot write", errno));
  if (!write_all(fd, bytes)) {
    const int err = errno;
    ::close(fd);
    return tl::unexpected(os_error(path, "cannot write", err == 0 ? EIO : err));
  }
  if (::close(fd) != 0) return tl::unexpected(os_error(path, "cannot write", errno));
  return file->commit();
}

tl::expected<AtomicFile, FileError> AtomicFile::create(const fs::path& path) {
  if (auto ok = check_output_path(path); !ok) return tl::unexpected(ok.error());
  for (int attempt = 0; attempt < 16; ++attempt) {
    fs::path temp = temporary_beside(path);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return AtomicFile(path, std::move(temp));
    }
    if (errno != EEXIST) return tl::unexpected(os_error(path, "cannot write", errno));
  }
  return tl::unexpected(FileError{path.string(), "cannot create a temporary beside it"});
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)), temporary_(std::move(other.temporary_)) {
  other.temporary_.clear();
}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    target_ = std::move(other.target_);
    temporary_ = std::move(other.temporary_);
    other.temporary_.clear();
  }
  return *this;
}

AtomicFile::~AtomicFile() {
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

tl::expected<void, FileError> AtomicFile::commit() {
  if (temporary_.empty()) return tl::unexpected(FileError{target_.string(), "already committed"});
  if (auto ok = check_output_path(target_); !ok) return tl::unexpected(ok.error());
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return tl::unexpected(os_error(target_, "cannot write", errno));
  const bool synced = ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!synced) return tl::unexpected(os_error(target_, "cannot write", err));
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    return tl::unexpected(os_error(target_, "cannot write", errno));
  temporary_.clear();
  return {};
}

}  // namespace manobra::support
