#include "signal_cleanup.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace tiltsim::cli {
namespace {

// The catchable signals whose default action ends the process (signal(7)); the real-time signals
// are added at run time (SIGRTMIN depends on the C library).
constexpr int kFixedSignals[] = {
    SIGINT,    SIGTERM, SIGHUP,  SIGQUIT, SIGPIPE, SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF,
    SIGIO,     SIGPWR,  SIGXCPU, SIGABRT, SIGSEGV, SIGBUS,  SIGFPE,  SIGILL,  SIGSYS,    SIGTRAP,
#ifdef SIGSTKFLT
    SIGSTKFLT,
#endif
};
constexpr int kMaxSignals = 96;
constexpr int kMaxSignalNumber = 128;  // above _NSIG (65 on Linux)
constexpr std::size_t kPathBytes = 4096;

// Only async-signal-safe state: fixed buffers written before they are marked ready.
char g_temp_paths[SignalCleanup::kMaxTemporaries][kPathBytes];
volatile std::sig_atomic_t g_ready[SignalCleanup::kMaxTemporaries];
int g_signals[kMaxSignals];
int g_signal_count = 0;
struct sigaction g_previous[kMaxSignalNumber];  // indexed by signal number

bool is_fault(int signal_number) {
  return signal_number == SIGSEGV || signal_number == SIGBUS || signal_number == SIGFPE ||
         signal_number == SIGILL || signal_number == SIGTRAP || signal_number == SIGSYS;
}

// Removes the temporaries, then lets the signal end the process: a fault the kernel raised
// (si_code > 0) gets its previous disposition back (the default action, or a handler installed
// before, such as a sanitizer's, which then reports it) and happens again when the handler returns,
// with its own details; any other signal (a fault sent by kill(2) too) gets the default action and
// is raised again, delivered when the handler returns.
extern "C" void remove_temps_and_reraise(int signal_number, siginfo_t* info, void* /*context*/) {
  for (int i = 0; i < SignalCleanup::kMaxTemporaries; ++i) {
    if (g_ready[i] != 0) ::unlink(g_temp_paths[i]);
  }
  if (is_fault(signal_number) && info != nullptr && info->si_code > 0) {
    ::sigaction(signal_number, &g_previous[signal_number], nullptr);
    return;
  }
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(signal_number, &default_action, nullptr);
  ::raise(signal_number);
}

void collect_signals() {
  g_signal_count = 0;
  for (const int s : kFixedSignals) g_signals[g_signal_count++] = s;
  for (int s = SIGRTMIN; s <= SIGRTMAX && s < kMaxSignalNumber && g_signal_count < kMaxSignals;
       ++s) {
    g_signals[g_signal_count++] = s;
  }
}

}  // namespace

void ignore_file_size_signal() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, nullptr);
}

void SignalCleanup::arm(const std::string& temp_path) {
  for (int i = 0; i < kMaxTemporaries && !temp_path.empty() && temp_path.size() < kPathBytes; ++i) {
    if (g_ready[i] != 0) continue;
    std::memcpy(g_temp_paths[i], temp_path.c_str(), temp_path.size() + 1);
    g_ready[i] = 1;
    break;
  }
  if (armed_) return;
  collect_signals();
  struct sigaction action {};
  action.sa_sigaction = remove_temps_and_reraise;
  action.sa_flags = SA_SIGINFO;
  sigfillset(&action.sa_mask);  // one cleanup at a time: every other signal waits
  for (int i = 0; i < g_signal_count; ++i) {
    const int s = g_signals[i];
    ::sigaction(s, nullptr, &g_previous[s]);
    // A signal the caller ignores stays ignored (nohup ignores SIGHUP; a shell without job
    // control ignores SIGINT in background jobs).
    const bool ignored =
        (g_previous[s].sa_flags & SA_SIGINFO) == 0 && g_previous[s].sa_handler == SIG_IGN;
    if (!ignored) ::sigaction(s, &action, nullptr);
  }
  armed_ = true;
}

void SignalCleanup::release(const std::string& temp_path) {
  for (int i = 0; i < kMaxTemporaries; ++i) {
    if (g_ready[i] != 0 && temp_path == g_temp_paths[i]) g_ready[i] = 0;
  }
}

SignalCleanup::~SignalCleanup() {
  if (!armed_) return;
  for (int i = 0; i < g_signal_count; ++i) {
    ::sigaction(g_signals[i], &g_previous[g_signals[i]], nullptr);
  }
  for (int i = 0; i < kMaxTemporaries; ++i) g_ready[i] = 0;
}

}  // namespace tiltsim::cli
