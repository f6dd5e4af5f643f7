#include "batch_workers.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>

namespace tiltsim::cli {
namespace {

// The signals the parent forwards to its workers (those a terminal, a shell or a scheduler sends
// to stop a job).
constexpr int kForwarded[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kForwardedCount = sizeof kForwarded / sizeof kForwarded[0];
constexpr int kMaxWorkers = 4096;  // the range of -j (batch_command.cpp)

// Only async-signal-safe state for the handler: the live workers' pids (0: a free slot, a worker
// already reaped) and the signal received.
pid_t g_workers[kMaxWorkers];
volatile sig_atomic_t g_stop_signal = 0;
struct sigaction g_previous[kForwardedCount];

extern "C" void forward_to_workers(int signal_number) {
  const int saved_errno = errno;
  g_stop_signal = signal_number;
  for (const pid_t pid : g_workers) {
    if (pid > 0) ::kill(pid, signal_number);
  }
  errno = saved_errno;
}

sigset_t forwarded_set() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : kForwarded) sigaddset(&set, s);
  return set;
}

// Installs the forwarding handler for each forwarded signal that is not ignored (a signal ignored
// when the batch starts, as SIGHUP under nohup, stays ignored in the batch and its workers).
void install_forwarding() {
  struct sigaction action {};
  action.sa_handler = forward_to_workers;
  action.sa_mask = forwarded_set();
  action.sa_flags = SA_RESTART;
  for (int i = 0; i < kForwardedCount; ++i) {
    ::sigaction(kForwarded[i], nullptr, &g_previous[i]);
    if (g_previous[i].sa_handler != SIG_IGN) ::sigaction(kForwarded[i], &action, nullptr);
  }
}

void restore_handlers() {
  for (int i = 0; i < kForwardedCount; ++i) ::sigaction(kForwarded[i], &g_previous[i], nullptr);
}

// In a worker, right after fork (signals still blocked): the handlers it had before the batch
// installed its own, death with the parent, and no start at all if the parent is already gone.
void become_worker(pid_t parent) {
  restore_handlers();
#ifdef __linux__
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
#endif
  // The parent may have died between fork() and prctl(): then this process was already re-parented
  // and no SIGTERM will come.
  if (::getppid() != parent) ::_exit(exit_status(ExitCode::kInternalError));
  const sigset_t set = forwarded_set();
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
}

// The jobs' shared state: the next unstarted job, the job each worker runs (-1: none), and each
// job's exit code; an anonymous shared mapping (the workers are forked, not exec'd, and the
// program has no threads).
struct Shared {
  std::atomic<long> next{0};
};
static_assert(std::atomic<long>::is_always_lock_free, "a lock-free counter works across processes");

}  // namespace

std::string signal_name(int signal_number) {
  if (const char* abbrev = ::sigabbrev_np(signal_number)) return std::string("SIG") + abbrev;
  return fmt::format("signal {}", signal_number);
}

[[noreturn]] void end_by_signal(int signal_number) {
  std::fflush(nullptr);
  ::signal(signal_number, SIG_DFL);
  const sigset_t set = forwarded_set();
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signal_number);
  ::_exit(128 + signal_number);  // not reached: the default action of a forwarded signal ends
}

WorkerResult run_on_workers(const std::string& jobs_path, const std::vector<long>& lines,
                            int workers, const std::function<ExitCode(std::size_t)>& run_job) {
  const std::size_t n = lines.size();
  WorkerResult result;
  result.codes.assign(n, ExitCode::kInternalError);
  // Here, one job after another: one worker, or no shared memory or no fork to be had. A signal
  // then ends this process as it ends `tiltsim run` (signal_cleanup.hpp).
  auto run_here = [&](ExitCode* out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = run_job(i);
  };
  workers = std::min(workers, kMaxWorkers);
  if (workers <= 1) {
    run_here(result.codes.data());
    return result;
  }
  const std::size_t slots = static_cast<std::size_t>(workers);
  const std::size_t bytes =
      sizeof(Shared) + slots * sizeof(std::atomic<long>) + n * sizeof(ExitCode);
  void* memory = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) {
    run_here(result.codes.data());
    return result;
  }
  char* base = static_cast<char*>(memory);
  Shared* shared = new (base) Shared;
  std::atomic<long>* running = reinterpret_cast<std::atomic<long>*>(base + sizeof(Shared));
  for (std::size_t w = 0; w < slots; ++w) new (&running[w]) std::atomic<long>(-1);
  ExitCode* codes =
      reinterpret_cast<ExitCode*>(base + sizeof(Shared) + slots * sizeof(std::atomic<long>));
  std::fill(codes, codes + n, ExitCode::kInternalError);

  std::fflush(nullptr);  // nothing buffered is copied into the workers
  const pid_t parent = ::getpid();
  g_stop_signal = 0;
  std::fill(std::begin(g_workers), std::end(g_workers), pid_t{0});
  install_forwarding();
  const sigset_t set = forwarded_set();
  int started = 0;
  for (int w = 0; w < workers && g_stop_signal == 0; ++w) {
    // Blocked across fork: a signal now is forwarded once this worker's pid is in g_workers.
    sigset_t before;
    ::sigprocmask(SIG_BLOCK, &set, &before);
    const pid_t pid = ::fork();
    if (pid == 0) {
      become_worker(parent);
      for (long i; (i = shared->next.fetch_add(1)) < static_cast<long>(n);) {
        running[w].store(i);
        codes[i] = run_job(static_cast<std::size_t>(i));
        running[w].store(-1);
      }
      std::fflush(nullptr);
      ::_exit(exit_status(ExitCode::kOk));
    }
    if (pid > 0) {
      g_workers[w] = pid;
      ++started;
    }
    ::sigprocmask(SIG_SETMASK, &before, nullptr);
    if (pid < 0) break;  // fewer workers than asked; those started take every job
  }
  if (started == 0 && g_stop_signal == 0) {
    restore_handlers();
    run_here(codes);
  }
  // Reap the workers. waitid(WNOWAIT) first names a dead one without reaping it, so that its slot
  // is cleared (signals blocked) before its pid can be reused: the handler never signals a
  // stranger.
  for (int left = started; left > 0;) {
    siginfo_t info{};
    if (::waitid(P_ALL, 0, &info, WEXITED | WNOWAIT) < 0) {
      if (errno == EINTR) continue;
      break;  // ECHILD: none left
    }
    sigset_t before;
    ::sigprocmask(SIG_BLOCK, &set, &before);
    int slot = -1;
    for (int w = 0; w < workers; ++w) {
      if (g_workers[w] == info.si_pid) slot = w;
    }
    if (slot >= 0) g_workers[slot] = 0;
    int status = 0;
    while (::waitpid(info.si_pid, &status, 0) < 0 && errno == EINTR) {
    }
    ::sigprocmask(SIG_SETMASK, &before, nullptr);
    if (slot < 0) continue;  // not a worker (none is expected)
    --left;
    if (!WIFSIGNALED(status)) continue;
    const long job = running[slot].load();
    const std::string what =
        job >= 0 ? fmt::format("{}:{}", jobs_path, lines[static_cast<std::size_t>(job)])
                 : fmt::format("{}: a worker between jobs", jobs_path);
    std::fprintf(stderr, "tiltsim: batch: %s: killed by %s (worker %ld)%s\n", what.c_str(),
                 signal_name(WTERMSIG(status)).c_str(), static_cast<long>(info.si_pid),
                 job >= 0 ? "; the job did not finish (exit 3)" : "");
  }
  restore_handlers();
  result.stop_signal = g_stop_signal;
  std::copy(codes, codes + n, result.codes.begin());
  ::munmap(memory, bytes);
  return result;
}

}  // namespace tiltsim::cli
