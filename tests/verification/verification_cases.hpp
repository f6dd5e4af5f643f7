// The verification cases of tests/verification: each runs tiltsim on a problem with an
// independent reference and returns the measured figures. Used by the Catch2 tests (which assert
// them) and by verification_report (which prints the table of docs/model.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/sim/integrators.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim::verification {

// ---- free fall: z(T) = z0 - g T^2 / 2; forward Euler's z_N = z(T) + g T dt / 2 exactly ------
struct FreeFall {
  double z_error = 0.0;           // [m] simulated z(T) - exact z(T)
  double euler_prediction = 0.0;  // [m] g T dt / 2
  double vz_error = 0.0;          // [m/s] simulated vz(T) + g T (exact for both methods)
};
FreeFall free_fall(Integrator integrator, double dt, double duration);

// ---- constant thrust with linear drag: exponential approach to terminal velocity ------------
// Level vehicle, equal rotor speeds (thrust 5.84 N > weight 4.59 N), drag C = (0.3, 0, 0.5)
// N s/m, initial vx = 3 m/s: vz(t) = v_inf (1 - exp(-t/tau_z)), vx(t) = 3 exp(-t/tau_x).
struct LinearDrag {
  double max_velocity_error = 0.0;  // [m/s] over every sample, both axes
  double max_position_error = 0.0;  // [m]
  double terminal_velocity = 0.0;   // [m/s] v_inf
  double final_vz = 0.0;            // [m/s]
};
LinearDrag linear_drag(Integrator integrator, double dt);

// ---- NASA/TM-2015-218675 check case 2: torque-free tumbling brick ---------------------------
// Murri, Jackson, Shelton, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
// Simulations", NASA/TM-2015-218675, Vol. I, 2015: Ixx, Iyy, Izz = 0.001894220, 0.006211019,
// 0.007194665 slug ft^2, initial body rates (10, 20, 30) deg/s, 30 s. Reference rates at 30 s:
// (12.6184, -17.3974, 31.1196) deg/s; the participating simulators agree within 0.004 deg/s.
constexpr double kSlugFt2 = 1.3558179483314004;  // [kg m^2] per slug ft^2
constexpr std::array<double, 3> kBrickReferenceRatesDeg = {12.6184, -17.3974, 31.1196};
constexpr double kBrickSpreadDeg = 0.004;
struct TumblingBrick {
  Eigen::Vector3d final_rates_deg{0, 0, 0};  // [deg/s] p, q, r at 30 s
  double max_reference_error_deg = 0.0;      // [deg/s] max |rate - reference| over p, q, r
  double momentum_drift = 0.0;               // max |H_W(t) - H_W(0)| / |H_W(0)|, H_W = R_WB J w
  double energy_drift = 0.0;                 // max |E(t) - E(0)| / E(0), E = w.J w / 2
};
TumblingBrick tumbling_brick(Integrator integrator, double dt,
                             DynamicsModel model = DynamicsModel::kRigidBody);

// The same brick under the paper model: Eq. (9) without w x (J w) keeps the Euler rates, so
// (phi, theta, psi) = (10, 20, 30) deg/s * t exactly; pitch reaches 90 deg at 4.5 s, where the
// Euler-angle form is singular and the run stops.
struct PaperBrick {
  double attitude_error_at_4s = 0.0;  // [rad] against the closed form (40, 80, 120) deg
  double stop_time = -1.0;            // [s] when the run stopped (-1: it did not)
};
PaperBrick paper_model_brick(Integrator integrator, double dt);

// ---- observed order of convergence on a closed-loop flight -----------------------------------
// The paper controller flying back to a tilted hover (pitch 10 deg, Theorem 2) at (0, 0, 1) from
// an offset start (position, attitude and rates), ground off, 2 s. The error of a run is
// |p - p*| + |v - v*| + angle(q, q*) + |w - w*| at 2 s against a reference run of the
// continuous closed loop (controller evaluated at every RK4 stage) with dt = 1e-5.
enum class ControllerTiming {
  kContinuous,  // controller evaluated inside the derivative: the integrator's own order
  kSampled,     // as tiltsim runs: controller once per step, held over it (zero-order hold)
};
struct Convergence {
  std::array<double, 3> dt{};     // [s] 4e-3, 2e-3, 1e-3
  std::array<double, 3> error{};  // at each dt
  double order_coarse = 0.0;      // log2(error[0] / error[1])
  double order_fine = 0.0;        // log2(error[1] / error[2])
};
Convergence closed_loop_convergence(Integrator integrator, ControllerTiming timing,
                                    DynamicsModel model = DynamicsModel::kRigidBody);

// ---- actuator responses ------------------------------------------------------------------------
struct Response {
  double max_error = 0.0;           // [rad/s] or [deg] against the analytic response
  double max_discrete_error = 0.0;  // Euler only: against its exact discrete solution
  double final_value = 0.0;
};
// Motor lag tau = 0.02 s, 0 -> 600 rad/s command: w(t) = 600 (1 - exp(-t/tau)); Euler's exact
// discrete response 600 (1 - (1 - dt/tau)^k). `limit` > 0 clamps the command (1500 rad/s) to it.
Response motor_step(Integrator integrator, double dt, double limit = 0.0);
// Servo lag tau = 0.03 s, 0 -> 20 deg: theta(t) = 20 (1 - exp(-t/tau)) deg.
Response servo_step(Integrator integrator, double dt);
// Slew limit 100 deg/s, ideal servo, 0 -> 30 deg: theta(t) = min(100 t, 30) deg.
Response servo_ramp(Integrator integrator, double dt);
// Slew limit 300 deg/s with lag 0.03 s, 0 -> 30 deg: a ramp until 30 - 300 tau = 21 deg, then
// theta = 30 - 9 exp(-(t - t_s)/tau) deg.
Response servo_ramp_then_lag(Integrator integrator, double dt);

// ---- every model x every integrator on the shipped scenarios ----------------------------------
std::vector<std::string> shipped_scenarios();  // paths relative to the source tree

}  // namespace tiltsim::verification
