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
constexpr std::size_t kPathBytes = 4096;

// Only async-signal-safe state: fixed buffers written before they are marked ready.
char g_temp_paths[SignalCleanup::kMaxTemporaries][kPathBytes];
volatile std::sig_atomic_t g_ready[SignalCleanup::kMaxTemporaries];
int g_signals[kMaxSignals];
int g_signal_count = 0;
struct sigaction g_previous[kMaxSignals];

extern "C" void remove_temps_and_reraise(int signal_number) {
  for (int i = 0; i < SignalCleanup::kMaxTemporaries; ++i) {
    if (g_ready[i] != 0) ::unlink(g_temp_paths[i]);
  }
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(signal_number, &default_action, nullptr);
  ::raise(signal_number);  // delivered when the handler returns: the default action, termination
}

void collect_signals() {
  g_signal_count = 0;
  for (const int s : kFixedSignals) g_signals[g_signal_count++] = s;
  for (int s = SIGRTMIN; s <= SIGRTMAX && g_signal_count < kMaxSignals; ++s) {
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
  action.sa_handler = remove_temps_and_reraise;
  sigfillset(&action.sa_mask);  // one cleanup at a time: every other signal waits
  for (int i = 0; i < g_signal_count; ++i) {
    ::sigaction(g_signals[i], nullptr, &g_previous[i]);
    // A signal the caller ignores stays ignored (nohup ignores SIGHUP; a shell without job
    // control ignores SIGINT in background jobs).
    if (g_previous[i].sa_handler != SIG_IGN) ::sigaction(g_signals[i], &action, nullptr);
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
  for (int i = 0; i < g_signal_count; ++i) ::sigaction(g_signals[i], &g_previous[i], nullptr);
  for (int i = 0; i < kMaxTemporaries; ++i) g_ready[i] = 0;
}

}  // namespace tiltsim::cli
