// The process exit codes of tiltsim, and the one place that turns what a command throws into one.
#pragma once

#include <functional>

namespace tiltsim::cli {

enum class ExitCode : int {
  kOk = 0,  // the command did what was asked: the run finished, the files agree, the trim exists
  // The command ran and its answer is no: a run that diverged (or whose output could not be
  // written while running), files that differ (diff), an attitude with no trim (trim).
  kFailure = 1,
  // Bad input or usage: a file, a value or an argument that cannot be used, an output that cannot
  // be opened. Located message "tiltsim: error: FILE:LINE:COL: key.path: problem"; nothing written.
  kBadInput = 2,
  // A bug: an exception nothing expected ("tiltsim: internal error: what"), or a batch job whose
  // worker died before finishing it.
  kInternalError = 3,
};

constexpr int exit_status(ExitCode code) { return static_cast<int>(code); }

// Runs `command` and returns its exit code, or reports on stderr what it threw: InputError and
// OutputError as "tiltsim: error: <what>" with kBadInput, any other std::exception as
// "tiltsim: internal error: <what>" with kInternalError. main() runs every command through it, and
// run_command() each batch job.
ExitCode report_errors(const std::function<ExitCode()>& command);

}  // namespace tiltsim::cli
