// A job is one case run with one seed; its result is what the batch reports.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "manobra/batch/spec.h"

namespace manobra::batch {

enum class Verdict { Passed, Failed, Crashed, TimedOut, OutOfMemory, Error };

/// "passed", "failed", "crashed", "timed_out", "out_of_memory", "error".
std::string_view verdict_name(Verdict v);
std::optional<Verdict> parse_verdict(std::string_view s);

struct Job {
  std::size_t index = 0;  ///< position in the spec's full (unsharded) job list
  std::size_t case_index = 0;
  std::string case_name;
  std::uint64_t seed = 0;
};

/// Every case × seed of the spec, cases in spec order, seeds in listed order.
std::vector<Job> all_jobs(const Spec& spec);

struct JobResult {
  Job job;
  Verdict verdict = Verdict::Error;
  std::string result;                    ///< mission_end result, empty when the trace has none
  double mission_time = -1;              ///< seconds, -1 when unknown
  double wall_time = 0;                  ///< seconds
  int exit_code = -1;                    ///< -1 when killed by a signal
  std::string signal;                    ///< "SIGSEGV" … when killed by a signal
  std::vector<std::string> failures;     ///< why it did not pass, one line each
  std::vector<std::string> trace_tail;   ///< the last trace lines
  std::vector<std::string> output_tail;  ///< the last lines the child printed
  std::string trace_file;  ///< kept trace (relative to the output directory), or empty
  std::string trace_hash;  ///< hex64(fnv1a(trace bytes))
  std::uint64_t trace_bytes = 0;
};

}  // namespace manobra::batch
