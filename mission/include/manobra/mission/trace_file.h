// The trace file of a run: the one output written as the run goes rather than renamed into place
// at its end (docs/engine.md, "The trace file").
//
// Each event is appended as one JSON line with write(2) the moment it happens, so a run that
// crashes or is killed keeps its trace up to its last event. A write that fails (a full disk, a
// file-size limit, an I/O error) is never ignored: the file is cut back to its last whole line
// (a trace never ends mid-line), nothing more is written, and `on_failure` is told once, with a
// message naming the file and the system's reason, so the run can end as failed.
//
// Thread-safety: as every EventSink (trace.h): one event at a time.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "manobra/mission/trace.h"

namespace manobra::mission {

class TraceFile final : public EventSink {
 public:
  /// Creates or empties `path`; error() says why when it cannot (then !is_open()).
  explicit TraceFile(const std::filesystem::path& path);
  ~TraceFile() override;
  TraceFile(const TraceFile&) = delete;
  TraceFile& operator=(const TraceFile&) = delete;

  bool is_open() const { return fd_ >= 0; }
  /// Told once, on the first write that fails, with error().
  void on_failure(std::function<void(const std::string&)> told) { told_ = std::move(told); }
  /// A write failed (or the file could not be opened): nothing after it was written.
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

  void on_event(const Event& e) override;

 private:
  std::string path_;
  int fd_ = -1;
  long long whole_ = 0;  ///< bytes of whole lines written
  std::string error_;
  std::function<void(const std::string&)> told_;
};

}  // namespace manobra::mission
