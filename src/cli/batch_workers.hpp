// The worker processes of `tiltsim batch`: N processes forked once, each taking the next unstarted
// job from a counter they share, so a sweep pays the program's start once per worker.
// Workers die with the batch: each asks the kernel for SIGTERM when its parent dies
// (PR_SET_PDEATHSIG: also after a SIGKILL of the parent, which no handler sees), and the parent
// forwards SIGTERM, SIGINT and SIGHUP to its workers, waits for them, then ends by the same signal.
// A worker killed while running a job has that job named with the signal
// ("JOBS:LINE: killed by SIGKILL"); the job keeps exit code 3 (kInternalError: not finished).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct WorkerResult {
  std::vector<ExitCode> codes;  // per job; kInternalError for a job that did not finish
  int stop_signal = 0;          // the signal that stopped the batch (forwarded), 0: none
};

// Runs job i (0-based; `lines[i]` is its line in `jobs_path`, for messages) by `run_job(i)` on
// `workers` processes (one: here, in this process, one job after another). A signal that stopped
// the batch is returned, not re-raised: the caller reports, then ends by it (end_by_signal).
WorkerResult run_on_workers(const std::string& jobs_path, const std::vector<long>& lines,
                            int workers, const std::function<ExitCode(std::size_t)>& run_job);

// Ends the process by `signal_number` as its default action would (exit status 128 + N).
[[noreturn]] void end_by_signal(int signal_number);

// "SIGKILL" for 9 (the abbreviation without "SIG" from the C library, else "signal N").
std::string signal_name(int signal_number);

}  // namespace tiltsim::cli
