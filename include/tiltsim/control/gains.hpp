// Gains of the paper's PD controller, named after the paper's symbols. Loaded from a gains YAML
// file (configs/gains.yaml). Attitude gains map an angle error to a rotor-speed deviation.
#pragma once

namespace tiltsim {

struct Gains {
  // Eq. (23), position PD per world axis: r_ddot_des = r_ddot_T + kd (r_dot_T - r_dot) + kp (r_T -
  // r)
  double kp_x = 0.0;  // [1/s^2] k_{p,1}
  double kd_x = 0.0;  // [1/s]   k_{d,1}
  double kp_y = 0.0;  // [1/s^2] k_{p,2}
  double kd_y = 0.0;  // [1/s]   k_{d,2}
  double kp_z = 0.0;  // [1/s^2] k_{p,3}
  double kd_z = 0.0;  // [1/s]   k_{d,3}
  // Eq. (20), attitude PD producing rotor-speed deviations
  double kp_phi = 0.0;    // [(rad/s)/rad]     k_{p,phi}
  double kd_phi = 0.0;    // [(rad/s)/(rad/s)] k_{d,phi}
  double kp_theta = 0.0;  // [(rad/s)/rad]     k_{p,theta}
  double kd_theta = 0.0;  // [(rad/s)/(rad/s)] k_{d,theta}
  double kp_psi = 0.0;    // [(rad/s)/rad]     k_{p,psi}
  double kd_psi = 0.0;    // [(rad/s)/(rad/s)] k_{d,psi}
  // Eq. (22), tilt deviation PD
  double kp_phi_h = 0.0;    // [rad/rad]     k_{p,phi_h}
  double kd_phi_h = 0.0;    // [rad/(rad/s)] k_{d,phi_h}
  double kp_theta_h = 0.0;  // [rad/rad]     k_{p,theta_h}
  double kd_theta_h = 0.0;  // [rad/(rad/s)] k_{d,theta_h}
  // Bound on the attitude correction of Eq. (24)-(25) (|phi~|, |theta~|), keeping the commanded
  // attitude inside the range where the linearisation holds. Not in the paper.
  double max_attitude_correction = 0.0;  // [rad]
};

}  // namespace tiltsim
