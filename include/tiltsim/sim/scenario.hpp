// A validated scenario: what to simulate, for how long, and how it is driven (closed loop by the
// paper's controller, or open loop by a schedule of actuator commands). Data only: nothing in it is
// computed from other fields, so a program may change any field before simulate().
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tiltsim/control/full_pose_controller.hpp"
#include "tiltsim/control/gains.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/random.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/model/wind.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/faults.hpp"
#include "tiltsim/sim/feedback.hpp"
#include "tiltsim/sim/integrators.hpp"

namespace tiltsim {

struct SimSettings {
  double dt = 0.001;      // [s] fixed step
  double duration = 0.0;  // [s] a whole number of steps
  Integrator integrator = Integrator::kEuler;
  DynamicsModel model = DynamicsModel::kRigidBody;  // sim.model: rigid_body | paper
  bool ground = true;  // sim.ground: the vehicle cannot go below z = 0 (ground.hpp)
  AbortLimits abort;   // sim.abort: limits that stop the run as diverged
};

struct OutputSettings {
  long every = 1;         // write every Nth step (the last step is always written)
  bool measured = false;  // output.measured: add the controller's sample (the _meas columns)
};

struct ClosedLoop {
  ControlLaw law = ControlLaw::kPaper;    // controller.law
  Gains gains;                            // law == kPaper
  HoverMode hover = HoverMode::kTheorem;  // law == kPaper only
  FullPoseGains full_pose_gains;          // law == kFullPose
  // law == kFullPose: from each rotor fault's time (Scenario::faults) the allocation rescales the
  // rotor's columns by its effectiveness (controller.fault_aware; docs/faults.md)
  bool fault_aware = false;
  // hover == kTrim: simulate() flies the trims along reference.attitude(); law == kFullPose: the
  // attitude schedule is the attitude to hold, independent of the position.
  Reference reference;
};

// One entry of an open-loop schedule: `command` is held from t until the next entry's t.
struct OpenLoopKey {
  double t = 0.0;          // [s]
  ActuatorValues command;  // the four tilts are independent in open loop
};

struct OpenLoop {
  std::vector<OpenLoopKey> schedule;  // times strictly increasing, the first at t = 0

  ActuatorValues at(double t) const;
};

struct Scenario {
  std::string name;  // the scenario file's stem; names the default output file
  Vehicle vehicle;
  SimSettings sim;
  std::uint64_t seed = kDefaultSeed;  // every random stream derives from it (core/random.hpp)
  OutputSettings output;
  State initial;
  std::variant<ClosedLoop, OpenLoop> control;
  WindSettings wind;                         // environment.wind (wind.hpp); off by default
  std::optional<FeedbackSettings> feedback;  // closed loop; none: the true state at every step
  std::vector<Fault> faults;                 // faults.hpp, in the file's order
};

}  // namespace tiltsim
