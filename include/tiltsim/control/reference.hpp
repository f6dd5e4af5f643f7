// Reference trajectories of a closed-loop scenario: a position reference through waypoints
// (minimum-jerk, rest to rest, between consecutive waypoints; held before the first and after the
// last) and a hover-attitude reference (linear between entries, held outside them).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tiltsim/core/frames.hpp"

namespace tiltsim {

struct Waypoint {
  double t = 0.0;                     // [s]
  Eigen::Vector3d position{0, 0, 0};  // [m] in W
};

struct AttitudeKey {
  double t = 0.0;        // [s]
  EulerAngles attitude;  // [rad] hover-attitude reference (phi_h^des, theta_h^des, psi_T)
};

// The reference at one instant: r_T and its derivatives (Eq. (23)), the hover attitude and its
// Euler-angle rates.
struct ReferenceSample {
  Eigen::Vector3d p{0, 0, 0};  // [m]      r_T
  Eigen::Vector3d v{0, 0, 0};  // [m/s]    r_dot_T
  Eigen::Vector3d a{0, 0, 0};  // [m/s^2]  r_ddot_T
  EulerAngles attitude;        // [rad]
  EulerAngles attitude_rate;   // [rad/s]  time derivative of each Euler angle
};

// Both schedules; times strictly increasing (the loader checks it).
class Reference {
 public:
  Reference() = default;
  Reference(std::vector<Waypoint> waypoints, std::vector<AttitudeKey> attitude);

  ReferenceSample at(double t) const;

  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  const std::vector<AttitudeKey>& attitude() const { return attitude_; }

 private:
  std::vector<Waypoint> waypoints_;
  std::vector<AttitudeKey> attitude_;
};

}  // namespace tiltsim
