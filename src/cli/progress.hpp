// The progress line of a long run: shown on stderr only when stderr is a terminal, and only once
// the run has taken more than kProgressDelay of wall time, so short runs and redirected output
// never see it. Rewritten in place (carriage return), erased before the summary line.
//
// For tests, the wall clock can be replaced by a stepped one: with the environment variable
// TILTSIM_PROGRESS_CLOCK_STEP_S set to a positive number of seconds, every update() advances the
// line's clock by that step instead of reading the steady clock, so when the line first appears
// (and what it says) depends only on the number of updates, not on the machine's speed.
#pragma once

#include <chrono>
#include <string>

namespace tiltsim::cli {

constexpr double kProgressDelay = 1.0;    // [s] wall time before the line first appears
constexpr double kProgressRefresh = 0.2;  // [s] between updates
constexpr const char* kProgressClockStepVariable = "TILTSIM_PROGRESS_CLOCK_STEP_S";

class ProgressLine {
 public:
  // `enabled` false: never shows anything. Otherwise shows iff stderr is a terminal.
  ProgressLine(std::string label, bool enabled);
  ~ProgressLine();  // erases the line if still shown
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(double t, double duration);  // [s] simulated time so far, and the total
  void clear();                            // erases the line if shown

 private:
  double seconds_since_start();  // [s] the steady clock, or the stepped test clock

  std::string label_;
  bool active_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  double clock_step_ = 0.0;    // [s] per update() of the test clock; 0: the steady clock
  double stepped_time_ = 0.0;  // [s] the stepped clock's reading
  double last_update_ = 0.0;   // [s] wall time of the last redraw
};

}  // namespace tiltsim::cli
