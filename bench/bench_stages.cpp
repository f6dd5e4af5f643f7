// The stages of one step, each alone, at a state in the paper mission's pitch ramp (t = 3.5 s):
// where the time of BM_Step goes.
#include <benchmark/benchmark.h>

#include "bench_fixtures.hpp"
#include "tiltsim/control/full_pose_controller.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/sim/integrators.hpp"

namespace tiltsim::bench {
namespace {

const ClosedLoop& paper_closed_loop() { return std::get<ClosedLoop>(paper_scenario().control); }

void BM_Reference(benchmark::State& st) {
  const Reference& reference = paper_closed_loop().reference;
  double t = ramp_flight_point().t;
  for (auto _ : st) {
    benchmark::DoNotOptimize(t);
    ReferenceSample r = reference.at(t);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Reference);

void BM_TheoremHover(benchmark::State& st) {
  const Vehicle& vehicle = paper_scenario().vehicle;
  EulerAngles attitude = paper_closed_loop().reference.at(ramp_flight_point().t).attitude;
  for (auto _ : st) {
    benchmark::DoNotOptimize(attitude);
    ActuatorValues hover = theorem_hover(vehicle, attitude);
    benchmark::DoNotOptimize(hover);
  }
}
BENCHMARK(BM_TheoremHover);

void BM_ControllerFeedforward(benchmark::State& st) {
  const Scenario& scenario = paper_scenario();
  const ReferenceSample reference = paper_closed_loop().reference.at(ramp_flight_point().t);
  const ActuatorValues hover = theorem_hover(scenario.vehicle, reference.attitude);
  for (auto _ : st) {
    benchmark::DoNotOptimize(hover);
    ControllerFeedforward ff = controller_feedforward(scenario.vehicle, reference, hover);
    benchmark::DoNotOptimize(ff);
  }
}
BENCHMARK(BM_ControllerFeedforward);

// The state-dependent part, run at every step (the feedforward is computed when the reference
// attitude changes).
void BM_PaperController(benchmark::State& st) {
  const Scenario& scenario = paper_scenario();
  const FlightPoint& point = ramp_flight_point();
  const ReferenceSample reference = paper_closed_loop().reference.at(point.t);
  const ActuatorValues hover = theorem_hover(scenario.vehicle, reference.attitude);
  const ControllerFeedforward ff = controller_feedforward(scenario.vehicle, reference, hover);
  State state = point.state;
  for (auto _ : st) {
    benchmark::DoNotOptimize(state);
    ControlOutput out =
        paper_controller(scenario.vehicle, paper_closed_loop().gains, reference, hover, ff, state);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_PaperController);

// The full-pose controller at the same state (controller.law: full_pose): the position and
// attitude loops with the wrench allocation (BM_FullPoseController), and the loops alone, without
// the allocation (BM_FullPoseLoops). The attitude target is made when the schedule's attitude
// changes (FullPoseDriver), as the paper law's feedforward is.
void BM_FullPoseController(benchmark::State& st) {
  const Vehicle& vehicle = paper_scenario().vehicle;
  const ReferenceSample reference = paper_closed_loop().reference.at(ramp_flight_point().t);
  const AttitudeTarget target = attitude_target(reference.attitude, reference.attitude_rate);
  const WrenchAllocator allocator(vehicle);
  const FullPoseGains gains{{16, 16, 16}, {8, 8, 8}, {1600, 1600, 1600}, {80, 80, 80}};
  State state = ramp_flight_point().state;
  const RotorVector previous = state.actuators.tilts;
  for (auto _ : st) {
    benchmark::DoNotOptimize(state);
    FullPoseOutput out =
        full_pose_controller(vehicle, gains, allocator, reference, target, previous, state);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_FullPoseController);

void BM_FullPoseLoops(benchmark::State& st) {
  const Vehicle& vehicle = paper_scenario().vehicle;
  const ReferenceSample reference = paper_closed_loop().reference.at(ramp_flight_point().t);
  const AttitudeTarget target = attitude_target(reference.attitude, reference.attitude_rate);
  const FullPoseGains gains{{16, 16, 16}, {8, 8, 8}, {1600, 1600, 1600}, {80, 80, 80}};
  State state = ramp_flight_point().state;
  for (auto _ : st) {
    benchmark::DoNotOptimize(state);
    const Eigen::Matrix3d R_WB = state.q_WB.toRotationMatrix();
    Wrench w;
    w.f_B = R_WB.transpose() * position_force_W(vehicle, gains, reference, state);
    w.tau_B = attitude_torque_B(vehicle, gains, target, R_WB, state.w_WB_B);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_FullPoseLoops);

void BM_AttitudeTarget(benchmark::State& st) {
  const ReferenceSample reference = paper_closed_loop().reference.at(ramp_flight_point().t);
  EulerAngles e = reference.attitude;
  for (auto _ : st) {
    benchmark::DoNotOptimize(e);
    AttitudeTarget target = attitude_target(e, reference.attitude_rate);
    benchmark::DoNotOptimize(target);
  }
}
BENCHMARK(BM_AttitudeTarget);

void BM_EulerFromQuaternion(benchmark::State& st) {
  Eigen::Quaterniond q = ramp_flight_point().state.q_WB;
  for (auto _ : st) {
    benchmark::DoNotOptimize(q);
    EulerAngles e = euler_from_quaternion(q);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_EulerFromQuaternion);

void BM_RotorWrench(benchmark::State& st) {
  const Vehicle& vehicle = paper_scenario().vehicle;
  ActuatorValues applied = ramp_flight_point().applied;
  for (auto _ : st) {
    benchmark::DoNotOptimize(applied);
    Wrench w = rotor_wrench_B(vehicle, applied.rotor_speeds, applied.tilts);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_RotorWrench);

void BM_RigidBodyDerivative(benchmark::State& st) {
  const Vehicle& vehicle = paper_scenario().vehicle;
  const FlightPoint& point = ramp_flight_point();
  const Wrench rotors = rotor_wrench_B(vehicle, point.applied.rotor_speeds, point.applied.tilts);
  State state = point.state;
  for (auto _ : st) {
    benchmark::DoNotOptimize(state);
    StateDot d = rigid_body_derivative(vehicle, state, rotors);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_RigidBodyDerivative);

// Dynamics and integrator as simulate() runs them: the rotors' wrench once, then one derivative
// (Euler) or four (RK4) and the state updates.
void BM_DynamicsStep(benchmark::State& st, Integrator integrator) {
  const Scenario& scenario = paper_scenario();
  const FlightPoint& point = ramp_flight_point();
  State state = point.state;
  const ActuatorValues applied = apply_actuators(point.applied);
  for (auto _ : st) {
    benchmark::DoNotOptimize(state);
    const Wrench rotors = rotor_wrench_B(scenario.vehicle, applied.rotor_speeds, applied.tilts);
    State next = step(integrator, state, scenario.sim.dt, [&](const State& s) {
      return rigid_body_derivative(scenario.vehicle, s, rotors);
    });
    benchmark::DoNotOptimize(next);
  }
}
BENCHMARK_CAPTURE(BM_DynamicsStep, euler, Integrator::kEuler);
BENCHMARK_CAPTURE(BM_DynamicsStep, rk4, Integrator::kRk4);

// The floor of a closed-loop step with this model and controller: a minimal hand-written loop of
// the same library calls, with nothing simulate() adds around them (no reference lookup, hover
// or feedforward recomputation, actuator limits, run statistics, abort check or output). The
// reference is held at the mission's final waypoint; the state flies on from the ramp.
void BM_MinimalStep(benchmark::State& st, Integrator integrator) {
  const Scenario& scenario = paper_scenario();
  const Vehicle& vehicle = scenario.vehicle;
  const Gains& gains = paper_closed_loop().gains;
  const ReferenceSample reference = paper_closed_loop().reference.at(scenario.sim.duration);
  const ActuatorValues hover = theorem_hover(vehicle, reference.attitude);
  const ControllerFeedforward ff = controller_feedforward(vehicle, reference, hover);
  State state = ramp_flight_point().state;
  for (auto _ : st) {
    const ActuatorValues applied =
        apply_actuators(paper_controller(vehicle, gains, reference, hover, ff, state).command);
    const Wrench rotors = rotor_wrench_B(vehicle, applied.rotor_speeds, applied.tilts);
    state = step(integrator, state, scenario.sim.dt,
                 [&](const State& s) { return rigid_body_derivative(vehicle, s, rotors); });
    benchmark::DoNotOptimize(state);
  }
}
BENCHMARK_CAPTURE(BM_MinimalStep, euler, Integrator::kEuler);
BENCHMARK_CAPTURE(BM_MinimalStep, rk4, Integrator::kRk4);

}  // namespace
}  // namespace tiltsim::bench
