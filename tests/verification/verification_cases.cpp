#include "verification_cases.hpp"

#include <algorithm>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim::verification {
namespace {

using testing::open_loop_scenario;
using testing::reference_vehicle;
using testing::run;

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace

FreeFall free_fall(Integrator integrator, double dt, double duration) {
  const Vehicle v = reference_vehicle();
  const Scenario s = open_loop_scenario(v, ActuatorValues{}, dt, duration, integrator);
  const State end = run(s).back().state;
  FreeFall f;
  f.z_error = end.p_WB.z() - (-0.5 * v.gravity * duration * duration);
  f.euler_prediction = 0.5 * v.gravity * duration * dt;
  f.vz_error = end.v_WB.z() + v.gravity * duration;
  return f;
}

LinearDrag linear_drag(Integrator integrator, double dt) {
  Vehicle v = reference_vehicle();
  v.linear_drag = {0.3, 0.0, 0.5};
  ActuatorValues u;
  u.rotor_speeds.setConstant(700.0);
  const double duration = 5.0;
  Scenario s = open_loop_scenario(v, u, dt, duration, integrator);
  s.initial.v_WB = {3.0, 0.0, 0.0};
  const double thrust = 4.0 * v.thrust_coefficient * 700.0 * 700.0;
  const double v_inf = (thrust - v.mass * v.gravity) / v.linear_drag.z();
  const double tau_z = v.mass / v.linear_drag.z(), tau_x = v.mass / v.linear_drag.x();
  LinearDrag r;
  r.terminal_velocity = v_inf;
  for (const auto& sample : run(s)) {
    const double t = sample.t;
    const double vz = v_inf * (1.0 - std::exp(-t / tau_z));
    const double z = v_inf * (t - tau_z * (1.0 - std::exp(-t / tau_z)));
    const double vx = 3.0 * std::exp(-t / tau_x);
    const double x = 3.0 * tau_x * (1.0 - std::exp(-t / tau_x));
    const State& st = sample.state;
    r.max_velocity_error =
        std::max({r.max_velocity_error, std::abs(st.v_WB.z() - vz), std::abs(st.v_WB.x() - vx)});
    r.max_position_error =
        std::max({r.max_position_error, std::abs(st.p_WB.z() - z), std::abs(st.p_WB.x() - x)});
    r.final_vz = st.v_WB.z();
  }
  return r;
}

TumblingBrick tumbling_brick(Integrator integrator, double dt, DynamicsModel model) {
  Vehicle v = reference_vehicle();
  v.inertia = Eigen::Vector3d(0.001894220, 0.006211019, 0.007194665) * kSlugFt2;
  v.thrust_coefficient = 0.0;
  v.torque_coefficient = 0.0;
  Scenario s = open_loop_scenario(v, ActuatorValues{}, dt, 30.0, integrator);
  s.sim.model = model;
  s.initial.w_WB_B = Eigen::Vector3d(deg_to_rad(10.0), deg_to_rad(20.0), deg_to_rad(30.0));
  const auto samples = run(s);
  auto momentum = [&](const State& x) -> Eigen::Vector3d {
    return x.q_WB.toRotationMatrix() * v.inertia.cwiseProduct(x.w_WB_B);
  };
  auto energy = [&](const State& x) {
    return 0.5 * x.w_WB_B.dot(v.inertia.cwiseProduct(x.w_WB_B));
  };
  const Eigen::Vector3d H0 = momentum(samples.front().state);
  const double E0 = energy(samples.front().state);
  TumblingBrick b;
  for (const auto& sample : samples) {
    b.momentum_drift = std::max(b.momentum_drift, (momentum(sample.state) - H0).norm() / H0.norm());
    b.energy_drift = std::max(b.energy_drift, std::abs(energy(sample.state) - E0) / E0);
  }
  const Eigen::Vector3d w = samples.back().state.w_WB_B;
  b.final_rates_deg = {rad_to_deg(w.x()), rad_to_deg(w.y()), rad_to_deg(w.z())};
  for (int i = 0; i < 3; ++i) {
    b.max_reference_error_deg = std::max(
        b.max_reference_error_deg,
        std::abs(b.final_rates_deg[i] - kBrickReferenceRatesDeg[static_cast<std::size_t>(i)]));
  }
  return b;
}

PaperBrick paper_model_brick(Integrator integrator, double dt) {
  Vehicle v = reference_vehicle();
  v.inertia = Eigen::Vector3d(0.001894220, 0.006211019, 0.007194665) * kSlugFt2;
  v.thrust_coefficient = 0.0;
  v.torque_coefficient = 0.0;
  Scenario s = open_loop_scenario(v, ActuatorValues{}, dt, 30.0, integrator);
  s.sim.model = DynamicsModel::kPaper;
  s.initial.w_WB_B = Eigen::Vector3d(deg_to_rad(10.0), deg_to_rad(20.0), deg_to_rad(30.0));
  testing::RecordingSink sink;
  const RunResult result = simulate(s, sink);
  PaperBrick b;
  if (result.failure) b.stop_time = result.failure->t;
  const Eigen::Quaterniond exact =
      quaternion_from_euler({deg_to_rad(40.0), deg_to_rad(80.0), deg_to_rad(120.0)});
  for (const auto& r : sink.samples) {
    if (std::abs(r.t - 4.0) < 0.5 * dt) b.attitude_error_at_4s = angle_between(r.state.q_WB, exact);
  }
  return b;
}

namespace {

constexpr double kConvergenceDuration = 2.0;      // [s]
constexpr double kConvergenceSample = 0.02;       // [s] errors are compared at multiples of this
constexpr double kConvergenceReferenceDt = 1e-5;  // [s] RK4 reference (3e-13 from dt = 1e-4's)

Scenario convergence_scenario(DynamicsModel model) {
  Scenario s;
  s.name = "convergence";
  s.vehicle = reference_vehicle();
  s.sim.duration = kConvergenceDuration;
  s.sim.ground = false;
  s.sim.model = model;
  s.initial.p_WB = {0.2, -0.1, 0.9};
  s.initial.v_WB = {0.1, 0.05, -0.1};
  // Offsets small enough that no rotor command reaches 0 (the clamp at 0 is the one non-smooth
  // element of the loop; a 10 deg yaw offset would saturate rotors 1 and 3 and spoil the order).
  s.initial.q_WB = quaternion_from_euler({deg_to_rad(3.0), deg_to_rad(2.0), deg_to_rad(2.0)});
  s.initial.w_WB_B = {0.1, -0.1, 0.05};
  ClosedLoop c;
  c.gains = load_gains(testing::source_path("configs/gains.yaml"));
  c.reference =
      Reference({Waypoint{0.0, {0.0, 0.0, 1.0}}}, {AttitudeKey{0.0, {0.0, deg_to_rad(10.0), 0.0}}});
  s.control = c;
  return s;
}

// The closed loop with the controller evaluated at every stage of the integrator (the reference
// is constant, so the closed loop is an autonomous, smooth ODE). Returns the states at
// t = 0, kConvergenceSample, 2 kConvergenceSample, ...
std::vector<State> run_continuous(const Scenario& s, Integrator integrator, double dt) {
  const Vehicle& vehicle = s.vehicle;
  const ClosedLoop& c = std::get<ClosedLoop>(s.control);
  const ReferenceSample reference = c.reference.at(0.0);
  const ActuatorValues hover = theorem_hover(vehicle, reference.attitude);
  const VehicleDerivativeFn derivative = vehicle_derivative_for(s.sim.model);
  auto f = [&](const State& x) {
    const ActuatorValues command = paper_controller(vehicle, c.gains, reference, hover, x).command;
    const ActuatorDrive drive = actuator_drive(vehicle.actuators, command, x.actuators, dt);
    State y = x;
    y.actuators = actuators_at_step_start(vehicle.actuators, x.actuators, drive);
    return derivative(vehicle, y, drive);
  };
  State x = s.initial;
  const long steps = std::lround(kConvergenceDuration / dt);
  const long every = std::lround(kConvergenceSample / dt);
  std::vector<State> out{x};
  for (long k = 1; k <= steps; ++k) {
    x = step(integrator, x, dt, f);
    if (k % every == 0) out.push_back(x);
  }
  return out;
}

// The same states from tiltsim's own loop (controller once per step).
std::vector<State> run_sampled(Scenario s, Integrator integrator, double dt) {
  s.sim.dt = dt;
  s.sim.integrator = integrator;
  s.output.every = std::lround(kConvergenceSample / dt);
  std::vector<State> out;
  for (const auto& r : run(s)) out.push_back(r.state);
  return out;
}

double state_error(const State& a, const State& b) {
  return (a.p_WB - b.p_WB).norm() + (a.v_WB - b.v_WB).norm() + angle_between(a.q_WB, b.q_WB) +
         (a.w_WB_B - b.w_WB_B).norm();
}

double max_error(const std::vector<State>& run, const std::vector<State>& reference) {
  double e = 0.0;
  for (std::size_t j = 0; j < std::min(run.size(), reference.size()); ++j) {
    e = std::max(e, state_error(run[j], reference[j]));
  }
  return e;
}

}  // namespace

Convergence closed_loop_convergence(Integrator integrator, ControllerTiming timing,
                                    DynamicsModel model) {
  const Scenario s = convergence_scenario(model);
  const std::vector<State> reference = run_continuous(s, Integrator::kRk4, kConvergenceReferenceDt);
  Convergence c;
  c.dt = {4e-3, 2e-3, 1e-3};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<State> states = timing == ControllerTiming::kContinuous
                                          ? run_continuous(s, integrator, c.dt[i])
                                          : run_sampled(s, integrator, c.dt[i]);
    c.error[i] = max_error(states, reference);
  }
  c.order_coarse = std::log2(c.error[0] / c.error[1]);
  c.order_fine = std::log2(c.error[1] / c.error[2]);
  return c;
}

namespace {

// Runs a first-order-lag channel and compares each sample with `exact(t)` and, for Euler, with
// `discrete(k)`. `pick` reads the channel (in display units) from a sample.
template <class Pick, class Exact, class Discrete>
Response compare(const Scenario& s, Pick pick, Exact exact, Discrete discrete) {
  Response r;
  long k = 0;
  for (const auto& sample : run(s)) {
    const double value = pick(sample);
    r.max_error = std::max(r.max_error, std::abs(value - exact(sample.t)));
    if (s.sim.integrator == Integrator::kEuler) {
      r.max_discrete_error = std::max(r.max_discrete_error, std::abs(value - discrete(k)));
    }
    r.final_value = value;
    ++k;
  }
  return r;
}

constexpr double kStepDuration = 0.3;  // [s]

}  // namespace

Response motor_step(Integrator integrator, double dt, double limit) {
  Vehicle v = reference_vehicle();
  const double tau = 0.02;
  v.actuators.motor_time_constant = tau;
  double command_speed = 600.0, target = 600.0;
  if (limit > 0.0) {
    v.actuators.max_rotor_speed = limit;
    command_speed = 1500.0;
    target = limit;
  }
  ActuatorValues u;
  u.rotor_speeds.setConstant(command_speed);
  const Scenario s = open_loop_scenario(v, u, dt, kStepDuration, integrator);
  return compare(
      s, [](const testing::Recorded& r) { return r.state.actuators.rotor_speeds[0]; },
      [&](double t) { return target * (1.0 - std::exp(-t / tau)); },
      [&](long k) { return target * (1.0 - std::pow(1.0 - dt / tau, static_cast<double>(k))); });
}

Response servo_step(Integrator integrator, double dt) {
  Vehicle v = reference_vehicle();
  const double tau = 0.03;
  v.actuators.servo_time_constant = tau;
  ActuatorValues u;
  u.rotor_speeds.setConstant(620.0);
  u.tilts.setConstant(deg_to_rad(20.0));
  const Scenario s = open_loop_scenario(v, u, dt, kStepDuration, integrator);
  return compare(
      s, [](const testing::Recorded& r) { return rad_to_deg(r.state.actuators.tilts[0]); },
      [&](double t) { return 20.0 * (1.0 - std::exp(-t / tau)); },
      [&](long k) { return 20.0 * (1.0 - std::pow(1.0 - dt / tau, static_cast<double>(k))); });
}

Response servo_ramp(Integrator integrator, double dt) {
  Vehicle v = reference_vehicle();
  v.actuators.max_tilt_rate = deg_to_rad(100.0);
  ActuatorValues u;
  u.rotor_speeds.setConstant(620.0);
  u.tilts.setConstant(deg_to_rad(30.0));
  const Scenario s = open_loop_scenario(v, u, dt, kStepDuration, integrator);
  auto ramp = [](double t) { return std::min(100.0 * t, 30.0); };
  return compare(
      s, [](const testing::Recorded& r) { return rad_to_deg(r.state.actuators.tilts[0]); }, ramp,
      [&](long k) { return ramp(static_cast<double>(k) * dt); });
}

Response servo_ramp_then_lag(Integrator integrator, double dt) {
  Vehicle v = reference_vehicle();
  const double tau = 0.03, rate = 300.0;  // [s], [deg/s]
  v.actuators.servo_time_constant = tau;
  v.actuators.max_tilt_rate = deg_to_rad(rate);
  ActuatorValues u;
  u.rotor_speeds.setConstant(620.0);
  u.tilts.setConstant(deg_to_rad(30.0));
  const Scenario s = open_loop_scenario(v, u, dt, kStepDuration, integrator);
  const double t_switch = (30.0 - rate * tau) / rate;  // the lag's rate drops below the limit
  auto exact = [&](double t) {
    return t <= t_switch ? rate * t : 30.0 - rate * tau * std::exp(-(t - t_switch) / tau);
  };
  return compare(
      s, [](const testing::Recorded& r) { return rad_to_deg(r.state.actuators.tilts[0]); }, exact,
      [&](long) { return 0.0; });
}

std::vector<std::string> shipped_scenarios() {
  return {"scenarios/paper_pitch18.yaml",
          "scenarios/paper_pitch18_papermodel.yaml",
          "scenarios/paper_pitch18_actuators.yaml",
          "scenarios/hover.yaml",
          "scenarios/roll_hover.yaml",
          "scenarios/open_loop_climb.yaml",
          "scenarios/fullpose_paper_pitch18.yaml",
          "scenarios/fullpose_paper_pitch18_actuated.yaml",
          "scenarios/fullpose_hover_30_30.yaml",
          "scenarios/fullpose_translate_level.yaml",
          "scenarios/fullpose_attitude_sweep.yaml"};
}

}  // namespace tiltsim::verification
