// The fixed time grid of a run: t_k = k dt for k = 0..N, from an integer step count (never
// accumulated). When dt is exactly 1/n for an integer n (dt = 0.001 is 1/1000), t_k is computed as
// k / n, which is correctly rounded, so the CSV shows t = 0.003 rather than 0.0030000000000000001.
#pragma once

namespace tiltsim {

class TimeGrid {
 public:
  TimeGrid(double dt, long steps);
  // N for a duration that must be a whole number of steps (relative tolerance 1e-9); -1 if not.
  static long steps_for(double dt, double duration);

  double dt() const { return dt_; }
  long steps() const { return steps_; }
  double time(long k) const {
    return rate_ > 0 ? static_cast<double>(k) / rate_ : static_cast<double>(k) * dt_;
  }

 private:
  double dt_;
  long steps_;
  double rate_ = 0.0;  // n when dt == 1.0 / n exactly, else 0
};

}  // namespace tiltsim
