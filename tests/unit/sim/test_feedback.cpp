// The feedback stage (sim/feedback.hpp, docs/faults.md "Feedback"): the controller's rate and
// delay exactly (a command changes only every N steps; the sample is the state of step k - d, the
// initial state before), the noise's standard deviations and the gyro-bias walk's variance
// growth over many samples with a fixed seed, and a run with feedback end to end.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/sim/feedback.hpp"
#include "tiltsim/sim/simulation.hpp"

using namespace tiltsim;
using tiltsim::test::RecordingSink;
using tiltsim::test::source_path;

namespace {

// A state that names its step: p_WB.x = k.
State state_of_step(long k) {
  State s;
  s.p_WB.x() = static_cast<double>(k);
  return s;
}

// Sample standard deviation of `x` about a known mean of 0.
double rms(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

}  // namespace

TEST_CASE("the controller runs every N steps and sees the state d steps late", "[feedback]") {
  FeedbackSettings settings;
  settings.rate_hz = 200.0;  // N = 5 steps of 1 ms
  settings.delay_s = 0.003;  // d = 3 steps
  const State initial = state_of_step(-1);
  Feedback feedback(settings, 0.001, 7, initial);
  CHECK(feedback.period_steps() == 5);
  CHECK(feedback.delay_steps() == 3);
  for (long k = 0; k < 40; ++k) {
    feedback.push(state_of_step(k));
    CHECK(feedback.controller_runs() == (k % 5 == 0));
    if (feedback.controller_runs()) {
      const State& seen = feedback.measure();
      // Before k = d the controller sees the initial state.
      CHECK(seen.p_WB.x() == static_cast<double>(k < 3 ? -1 : k - 3));
    }
    // Between its runs the sample it used is held: that of its last run, c = 5 floor(k / 5).
    const long c = (k / 5) * 5;
    CHECK(feedback.measured().p_WB.x() == static_cast<double>(c < 3 ? -1 : c - 3));
  }
}

TEST_CASE("without rate and delay the controller sees every state unchanged", "[feedback]") {
  Feedback feedback(FeedbackSettings{}, 0.001, 1, State{});
  CHECK(feedback.period_steps() == 1);
  CHECK(feedback.delay_steps() == 0);
  for (long k = 0; k < 10; ++k) {
    State s = state_of_step(k);
    s.q_WB = quaternion_from_euler({0.1, -0.2, 0.3});
    s.w_WB_B = {0.5, -0.25, 1.0};
    feedback.push(s);
    REQUIRE(feedback.controller_runs());
    const State& seen = feedback.measure();
    CHECK(seen.p_WB == s.p_WB);
    CHECK(seen.v_WB == s.v_WB);
    CHECK(seen.q_WB.coeffs() == s.q_WB.coeffs());
    CHECK(seen.w_WB_B == s.w_WB_B);
  }
}

TEST_CASE("the feedback noise has the standard deviations asked for", "[feedback]") {
  FeedbackSettings settings;
  settings.noise.position = 0.001;
  settings.noise.velocity = 0.02;
  settings.noise.attitude = 0.002;
  settings.noise.body_rate = 0.05;
  Feedback feedback(settings, 0.001, 42, State{});
  constexpr int kSamples = 40000;
  std::vector<double> p, v, a, w;
  for (int k = 0; k < kSamples; ++k) {
    feedback.push(State{});
    const State& m = feedback.measure();
    for (int i = 0; i < 3; ++i) {
      p.push_back(m.p_WB[i]);
      v.push_back(m.v_WB[i]);
      w.push_back(m.w_WB_B[i]);
    }
    // The attitude noise is the rotation vector of R_m against the identity: 2 vec(q) for small
    // angles (to 1e-7 relative at 0.002 rad).
    const Eigen::Quaterniond q = m.q_WB.w() < 0 ? Eigen::Quaterniond(-m.q_WB.coeffs()) : m.q_WB;
    for (int i = 0; i < 3; ++i) a.push_back(2.0 * q.vec()[i]);
  }
  // 120000 draws each: the sample std is within 1 % of sigma (its relative std is 0.2 %).
  CHECK(rms(p) == Approx(0.001).epsilon(0.01));
  CHECK(rms(v) == Approx(0.02).epsilon(0.01));
  CHECK(rms(a) == Approx(0.002).epsilon(0.01));
  CHECK(rms(w) == Approx(0.05).epsilon(0.01));
}

TEST_CASE("the gyro-bias walk's variance grows by sigma^2 per second at any rate", "[feedback]") {
  // Over many independent walks (seeds), the bias after 1 s has std sigma_b sqrt(1 s), for a
  // controller at 1 kHz and at 100 Hz.
  constexpr double kSigma = 0.01;  // [rad/s/sqrt(s)]
  constexpr int kWalks = 4000;
  for (const double rate : {1000.0, 100.0}) {
    FeedbackSettings settings;
    settings.rate_hz = rate;
    settings.noise.gyro_bias_rate = kSigma;
    std::vector<double> bias;
    for (int seed = 1; seed <= kWalks; ++seed) {
      Feedback feedback(settings, 0.001, static_cast<std::uint64_t>(seed), State{});
      for (long k = 0; k < 1000; ++k) {
        feedback.push(State{});
        if (feedback.controller_runs()) feedback.measure();
      }
      for (int i = 0; i < 3; ++i) bias.push_back(feedback.gyro_bias()[i]);
    }
    // 12000 values: the sample std within 3 % of sigma sqrt(1 s) (its relative std 0.65 %).
    CHECK(rms(bias) == Approx(kSigma).epsilon(0.03));
  }
}

TEST_CASE("a run with feedback holds each command for N steps", "[feedback]") {
  Scenario s = load_scenario(source_path("scenarios/hover.yaml"));
  s.output.every = 1;
  s.sim.duration = 0.5;
  FeedbackSettings f;
  f.rate_hz = 100.0;  // N = 10
  f.delay_s = 0.005;
  s.feedback = f;
  RecordingSink sink;
  const RunResult result = simulate(s, sink);
  REQUIRE_FALSE(result.failure);
  REQUIRE(sink.samples.size() == 501);
  for (std::size_t k = 1; k < sink.samples.size(); ++k) {
    const bool same =
        sink.samples[k].command.rotor_speeds == sink.samples[k - 1].command.rotor_speeds &&
        sink.samples[k].command.tilts == sink.samples[k - 1].command.tilts;
    if (k % 10 != 0) CHECK(same);
  }
  // The reference is the one at each step's t, not held.
  for (const auto& sample : sink.samples) REQUIRE(sample.has_reference);
}
