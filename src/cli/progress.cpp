#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tiltsim::cli {
namespace {

// [s] the test clock's step from TILTSIM_PROGRESS_CLOCK_STEP_S; 0 (the real clock) when unset or
// not a positive finite number.
double clock_step_from_environment() {
  const char* text = std::getenv(kProgressClockStepVariable);
  if (text == nullptr || *text == '\0') return 0.0;
  char* end = nullptr;
  const double step = std::strtod(text, &end);
  return *end == '\0' && std::isfinite(step) && step > 0.0 ? step : 0.0;
}

}  // namespace

ProgressLine::ProgressLine(std::string label, bool enabled)
    : label_(std::move(label)),
      active_(enabled && ::isatty(::fileno(stderr)) == 1),
      start_(std::chrono::steady_clock::now()),
      clock_step_(clock_step_from_environment()) {}

ProgressLine::~ProgressLine() { clear(); }

void ProgressLine::update(double t, double duration) {
  if (!active_) return;
  const double elapsed = seconds_since_start();
  if (elapsed < kProgressDelay || (shown_ && elapsed - last_update_ < kProgressRefresh)) return;
  last_update_ = elapsed;
  const double fraction = duration > 0.0 ? t / duration : 0.0;
  std::string line = fmt::format("{}: t = {:.1f} of {:g} s ({:.0f} %), {:.1f} s elapsed", label_, t,
                                 duration, 100.0 * fraction, elapsed);
  if (fraction > 0.0)
    line += fmt::format(", about {:.0f} s left", elapsed * (1.0 / fraction - 1.0));
  std::fprintf(stderr, "\r%s\033[K", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

double ProgressLine::seconds_since_start() {
  if (clock_step_ > 0.0) return stepped_time_ += clock_step_;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::clear() {
  if (!shown_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

}  // namespace tiltsim::cli
