// The trace file: appended line by line, a failed write cut back to the last whole line and told.
#include "manobra/mission/trace_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace manobra::mission {

TraceFile::TraceFile(const std::filesystem::path& path) : path_(path.string()) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) error_ = "cannot write " + path_ + ": " + std::strerror(errno);
}

TraceFile::~TraceFile() {
  if (fd_ >= 0) ::close(fd_);
}

void TraceFile::on_event(const Event& e) {
  if (fd_ < 0 || failed()) return;
  std::string line = to_json_line(e);
  line.push_back('\n');
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    const int why = n < 0 ? errno : EIO;
    // Shrinking is allowed under any size limit: the trace keeps its whole lines only.
    const bool cut = ::ftruncate(fd_, static_cast<off_t>(whole_)) == 0;
    error_ = "cannot write the trace " + path_ + ": " + std::strerror(why) + "; it ends " +
             (cut ? "after its last whole event" : "cut inside an event") + ", before " + e.event +
             " at t=" + format_seconds(e.t);
    if (told_) told_(error_);
    return;
  }
  whole_ += static_cast<long long>(line.size());
}

}  // namespace manobra::mission
