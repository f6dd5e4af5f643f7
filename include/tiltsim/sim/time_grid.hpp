// The fixed time grid of a run: t_k = k dt for k = 0..N, from an integer step count (never
// accumulated). When dt is exactly 1/n for an integer n (dt = 0.001 is 1/1000), t_k is computed as
// k / n, which is correctly rounded, so the CSV shows t = 0.003 rather than 0.0030000000000000001.
// Given the duration, the last time t_N is the duration itself: with dt = 0.0003 and a duration
// of 12, N dt is 11.999999999999998, but the run ends, and its last row is, at t = 12.
#pragma once

namespace tiltsim {

class TimeGrid {
 public:
  TimeGrid(double dt, long steps);
  // The same, with time(steps) == end (the duration steps_for(dt, end) counted).
  TimeGrid(double dt, long steps, double end);
  // N for a duration that must be a whole number of steps (relative tolerance 1e-9); -1 if not,
  // and -1 beyond kMaxSteps.
  static long steps_for(double dt, double duration);
  // The most steps a run may have: 2^53, beyond which k dt and k itself, as doubles, skip
  // integers (two steps would share a time).
  static constexpr double kMaxSteps = 9007199254740992.0;  // 2^53

  double dt() const { return dt_; }
  long steps() const { return steps_; }
  double time(long k) const {
    if (k == steps_ && has_end_) return end_;
    return rate_ > 0 ? static_cast<double>(k) / rate_ : static_cast<double>(k) * dt_;
  }

 private:
  double dt_;
  long steps_;
  double rate_ = 0.0;  // n when dt == 1.0 / n exactly, else 0
  bool has_end_ = false;
  double end_ = 0.0;  // [s] time(steps_) when has_end_
};

}  // namespace tiltsim
