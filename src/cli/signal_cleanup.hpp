// Removes a run's temporary output files when the process is interrupted, then lets the signal
// terminate the process as it would have (exit status 128 + signal), so an interrupted run leaves
// neither a file under the real name nor a stray temporary. Every catchable signal whose default
// action terminates the process is handled: SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1,
// SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF, SIGIO, SIGPWR, SIGXCPU, SIGSTKFLT, the real-time signals,
// and the program-error ones (SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGSYS, SIGTRAP: their
// core dump is kept; a fault goes on to the handler installed before, if any: a sanitizer still
// reports it). SIGKILL cannot be
// caught: after it only the temporary ".tiltsim-PID-*" remains (output_file.hpp). A signal that is
// ignored when the run starts (nohup) stays ignored.
#pragma once

#include <string>

namespace tiltsim::cli {

// Ignores SIGXFSZ for the whole process (main calls it first): a file growing beyond `ulimit -f`
// then fails its write with EFBIG, reported like any write error ("PATH: write failed: File too
// large", exit 1, the temporary removed) instead of the signal killing the process silently.
void ignore_file_size_signal();

class SignalCleanup {
 public:
  SignalCleanup() = default;
  ~SignalCleanup();  // restores the previous handlers
  // Installs the handlers (the first time) and adds `temp_path` to the files removed on a signal;
  // an empty path (a direct write) adds nothing. At most kMaxTemporaries
  // paths of < 4096 bytes.
  void arm(const std::string& temp_path);
  // Forgets `temp_path` (renamed into place or removed: nothing to clean up any more).
  void release(const std::string& temp_path);
  SignalCleanup(const SignalCleanup&) = delete;
  SignalCleanup& operator=(const SignalCleanup&) = delete;

  static constexpr int kMaxTemporaries = 4;

 private:
  bool armed_ = false;
};

}  // namespace tiltsim::cli
