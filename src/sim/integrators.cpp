#include "tiltsim/sim/integrators.hpp"

namespace tiltsim {

State integrate(const State& x, const StateDot& dx, double h) {
  State y;
  y.p_WB = x.p_WB + h * dx.p_dot;
  y.v_WB = x.v_WB + h * dx.v_dot;
  y.q_WB.coeffs() = x.q_WB.coeffs() + h * dx.q_dot;
  y.q_WB.normalize();
  y.w_WB_B = x.w_WB_B + h * dx.w_dot;
  y.actuators.rotor_speeds = x.actuators.rotor_speeds + h * dx.rotor_speeds_dot;
  y.actuators.tilts = x.actuators.tilts + h * dx.tilts_dot;
  return y;
}

StateDot rk4_combine(const StateDot& k1, const StateDot& k2, const StateDot& k3,
                     const StateDot& k4) {
  constexpr double kSixth = 1.0 / 6.0;
  StateDot d;
  d.p_dot = kSixth * (k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot);
  d.v_dot = kSixth * (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot);
  d.q_dot = kSixth * (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot);
  d.w_dot = kSixth * (k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot);
  d.rotor_speeds_dot = kSixth * (k1.rotor_speeds_dot + 2.0 * k2.rotor_speeds_dot +
                                 2.0 * k3.rotor_speeds_dot + k4.rotor_speeds_dot);
  d.tilts_dot = kSixth * (k1.tilts_dot + 2.0 * k2.tilts_dot + 2.0 * k3.tilts_dot + k4.tilts_dot);
  return d;
}

}  // namespace tiltsim
