// Actuator faults (sim/faults.hpp, docs/faults.md): the rotor effectiveness scales the rotor's
// thrust and torque exactly, a fault changes nothing before its time (byte for byte), a stuck
// servo holds its tilt, and the schedule's step rounding.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/sim/faults.hpp"
#include "tiltsim/sim/simulation.hpp"

using namespace tiltsim;
using tiltsim::test::RecordedSample;
using tiltsim::test::RecordingSink;
using tiltsim::test::source_path;

namespace {

std::vector<RecordedSample> samples_of(const Scenario& s, RunResult* result = nullptr) {
  RecordingSink sink;
  const RunResult r = simulate(s, sink);
  if (result != nullptr) *result = r;
  return std::move(sink.samples);
}

bool same_bits(const RecordedSample& a, const RecordedSample& b) {
  const auto eq = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) ==
           0;
  };
  return a.t == b.t && eq(a.state.p_WB, b.state.p_WB) && eq(a.state.v_WB, b.state.v_WB) &&
         eq(a.state.q_WB.coeffs(), b.state.q_WB.coeffs()) && eq(a.state.w_WB_B, b.state.w_WB_B) &&
         eq(a.applied.rotor_speeds, b.applied.rotor_speeds) && eq(a.applied.tilts, b.applied.tilts);
}

Scenario mission() {
  Scenario s = load_scenario(source_path("scenarios/paper_pitch18.yaml"));
  s.sim.duration = 7.0;
  return s;
}

}  // namespace

TEST_CASE("rotor effectiveness scales thrust and torque exactly", "[faults]") {
  const Vehicle v = tiltsim::test::reference_vehicle();
  const RotorVector speeds(610.0, 620.0, 630.0, 640.0);
  const RotorVector tilts(0.1, -0.2, 0.3, -0.05);
  const Wrench plain = rotor_wrench_B(v, speeds, tilts);
  // Everything at one half: exactly half (a power of two scales without rounding).
  const Wrench half = rotor_wrench_B(v, speeds, tilts, RotorVector::Constant(0.5));
  CHECK(half.f_B == 0.5 * plain.f_B);
  CHECK(half.tau_B == 0.5 * plain.tau_B);
  // Ones: the plain wrench, bit for bit.
  const Wrench ones = rotor_wrench_B(v, speeds, tilts, RotorVector::Ones());
  CHECK(ones.f_B == plain.f_B);
  CHECK(ones.tau_B == plain.tau_B);
  // Rotor 3 lost: the wrench of the other three, as if rotor 3 stood still.
  RotorVector stopped = speeds;
  stopped[2] = 0.0;
  const Wrench lost = rotor_wrench_B(v, speeds, tilts, RotorVector(1.0, 1.0, 0.0, 1.0));
  const Wrench three = rotor_wrench_B(v, stopped, tilts);
  CHECK(lost.f_B == three.f_B);
  CHECK(lost.tau_B == three.tau_B);
}

TEST_CASE("a fault changes nothing before its time", "[faults]") {
  const Scenario plain = mission();
  const std::vector<RecordedSample> a = samples_of(plain);
  for (const Integrator integrator : {Integrator::kEuler, Integrator::kRk4}) {
    for (const FaultKind kind : {FaultKind::kRotor, FaultKind::kServo}) {
      Scenario faulty = plain;
      faulty.sim.integrator = integrator;
      Scenario reference = plain;
      reference.sim.integrator = integrator;
      faulty.faults = {Fault{6.0, kind, 1, 0.7}};
      const std::vector<RecordedSample> f = samples_of(faulty);
      const std::vector<RecordedSample> r =
          integrator == Integrator::kEuler ? a : samples_of(reference);
      REQUIRE(f.size() == r.size());
      std::size_t first_difference = f.size();
      for (std::size_t k = 0; k < f.size(); ++k) {
        if (!same_bits(f[k], r[k])) {
          first_difference = k;
          break;
        }
      }
      // The rotor fault acts over [6, 6.001): the state differs from t = 6.001 on. A stuck servo
      // holds its tilt from the row at t = 6 (the row carries what acts over the step from t).
      CHECK(first_difference == (kind == FaultKind::kRotor ? 6001u : 6000u));
    }
  }
}

TEST_CASE("a stuck servo stays where it was at the fault time", "[faults]") {
  for (const bool lagged : {false, true}) {
    Scenario s = mission();
    if (lagged) {
      s.vehicle.actuators.servo_time_constant = 0.02;
      s.vehicle.actuators.max_tilt_rate = 3.0;
    }
    s.faults = {Fault{5.0, FaultKind::kServo, 0, 1.0}};
    const std::vector<RecordedSample> r = samples_of(s);
    const double frozen = r[5000].applied.tilts[0];
    for (std::size_t k = 5000; k < r.size(); ++k) {
      CHECK(r[k].applied.tilts[0] == frozen);
      CHECK(r[k].state.actuators.tilts[0] == frozen);
    }
    // ...while the controller goes on asking for other tilts.
    CHECK(r.back().command.tilts[0] != frozen);
  }
}

TEST_CASE("a fault acts from the first step at or after its time", "[faults]") {
  const TimeGrid grid(0.001, 10000);
  CHECK(fault_step(grid, 0.0) == 0);
  CHECK(fault_step(grid, 6.0) == 6000);
  CHECK(fault_step(grid, 0.0015) == 2);
  CHECK(fault_step(grid, 0.003) == 3);  // 0.003 / 0.001 = 2.9999999999999996
}
