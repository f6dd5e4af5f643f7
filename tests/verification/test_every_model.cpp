// Every model x every integrator on the shipped scenarios runs to the end and stays finite; the
// closed-loop ones still reach their target.
#include <catch2/catch.hpp>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "verification_cases.hpp"

using namespace tiltsim;

TEST_CASE("every model and integrator flies every shipped scenario", "[verification]") {
  for (const std::string& name : verification::shipped_scenarios()) {
    for (DynamicsModel model : {DynamicsModel::kRigidBody, DynamicsModel::kPaper}) {
      for (Integrator integrator : {Integrator::kEuler, Integrator::kRk4}) {
        Scenario s = load_scenario(testing::source_path(name));
        s.sim.model = model;
        s.sim.integrator = integrator;
        testing::RecordingSink sink;
        const RunResult r = simulate(s, sink);
        INFO(name << " " << dynamics_model_name(model) << " " << integrator_name(integrator));
        CHECK_FALSE(r.failure.has_value());
        CHECK(r.t_end == s.sim.duration);
        bool finite = true;
        for (const auto& sample : sink.samples) {
          const State& x = sample.state;
          finite = finite && x.p_WB.allFinite() && x.v_WB.allFinite() &&
                   x.q_WB.coeffs().allFinite() && x.w_WB_B.allFinite() &&
                   x.actuators.rotor_speeds.allFinite() && x.actuators.tilts.allFinite();
        }
        CHECK(finite);
        if (std::holds_alternative<ClosedLoop>(s.control)) {
          // The shipped closed-loop scenarios end within 6 cm of their target (README); 0.2 m
          // catches a lost vehicle without pinning the controller's figures.
          CHECK(r.metrics.final_position_error < 0.2);
        }
      }
    }
  }
}
