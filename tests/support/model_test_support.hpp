// Helpers shared by every test and by the verification report (no Catch2 here, so
// tests/verification's library can use them too): the shipped vehicle's numbers, scenarios built
// in code, a sink that keeps every sample, and paths into the source tree.
// tests/support/test_support.hpp adds the Catch2-based helpers.
#pragma once

#include <string>
#include <vector>

#include "tiltsim/sim/scenario.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim::testing {

// configs/vehicle.yaml's values (Luukkonen 2011, Table 1), ideal actuators, built in code so that
// the physics tests do not depend on the config loader.
inline Vehicle reference_vehicle() {
  Vehicle v;
  v.mass = 0.468;
  v.gravity = 9.81;
  v.arm_length = 0.225;
  v.inertia = {4.856e-3, 4.856e-3, 8.801e-3};
  v.thrust_coefficient = 2.98e-6;
  v.torque_coefficient = 1.14e-7;
  return v;
}

// One recorded output sample (copies of what the simulation handed to its sink).
struct Recorded {
  double t = 0.0;  // [s]
  State state;
  ActuatorValues applied;
  ActuatorValues command;
  bool has_reference = false;
  ReferenceSample reference;
};

// A sink that keeps every sample it is given.
class RecordingSink : public SampleSink {
 public:
  void write(const Sample& sample) override {
    Recorded r;
    r.t = sample.t;
    r.state = *sample.state;
    r.applied = *sample.applied;
    if (sample.command != nullptr) r.command = *sample.command;
    r.has_reference = sample.reference != nullptr;
    if (r.has_reference) r.reference = *sample.reference;
    samples.push_back(r);
  }
  std::vector<Recorded> samples;
};

// An open-loop scenario holding `command` from t = 0.
inline Scenario open_loop_scenario(const Vehicle& vehicle, const ActuatorValues& command, double dt,
                                   double duration, Integrator integrator) {
  Scenario s;
  s.name = "test";
  s.vehicle = vehicle;
  s.sim.dt = dt;
  s.sim.duration = duration;
  s.sim.integrator = integrator;
  s.sim.ground = false;
  OpenLoop open_loop;
  open_loop.schedule.push_back(OpenLoopKey{0.0, command});
  s.control = open_loop;
  return s;
}

inline std::vector<Recorded> run(const Scenario& scenario) {
  RecordingSink sink;
  simulate(scenario, sink);
  return sink.samples;
}

// Path of a file in the source tree.
inline std::string source_path(const std::string& relative) {
  return std::string(TILTSIM_SOURCE_DIR) + "/" + relative;
}

}  // namespace tiltsim::testing
