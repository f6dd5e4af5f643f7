// The shortcuts taken for speed change no bit of any result: each is compared, bit for bit, with
// the straightforward computation it replaces.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "control/feedforward_memo.hpp"
#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/sim/integrators.hpp"
#include "tiltsim/sim/simulation.hpp"
#include "tiltsim/sim/time_grid.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

namespace {

using namespace tiltsim;

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

template <class Derived>
bool same_bits(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (bits(a.derived().data()[i]) != bits(b.derived().data()[i])) return false;
  }
  return true;
}

bool same_bits(const State& a, const State& b) {
  return same_bits(a.p_WB, b.p_WB) && same_bits(a.v_WB, b.v_WB) &&
         same_bits(a.q_WB.coeffs(), b.q_WB.coeffs()) && same_bits(a.w_WB_B, b.w_WB_B);
}

bool same_bits(const ActuatorValues& a, const ActuatorValues& b) {
  return same_bits(a.rotor_speeds, b.rotor_speeds) && same_bits(a.tilts, b.tilts);
}

// wrap_angle before its shortcut.
double wrap_angle_by_remainder(double angle) {
  double a = std::remainder(angle, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

Scenario load(const char* name) {
  return load_scenario(test::source_path(std::string("scenarios/") + name));
}

}  // namespace

TEST_CASE("wrap_angle's shortcut returns what remainder() returns, bit for bit") {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> angles = {0.0,
                                -0.0,
                                kPi,
                                -kPi,
                                std::nextafter(kPi, 0.0),
                                std::nextafter(kPi, inf),
                                std::nextafter(-kPi, 0.0),
                                std::nextafter(-kPi, -inf),
                                2.0 * kPi,
                                -2.0 * kPi,
                                1e-300,
                                -1e-300,
                                1e300,
                                std::numeric_limits<double>::denorm_min(),
                                inf,
                                -inf,
                                std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> near(-4.0, 4.0);
  std::uniform_real_distribution<double> far(-1000.0, 1000.0);
  for (int i = 0; i < 100000; ++i) angles.push_back(near(rng));
  for (int i = 0; i < 10000; ++i) angles.push_back(far(rng));
  for (double a : angles) {
    INFO("angle " << fmt::format("{}", a));
    const double expected = wrap_angle_by_remainder(a);
    if (std::isnan(expected)) {
      CHECK(std::isnan(wrap_angle(a)));
    } else {
      CHECK(bits(wrap_angle(a)) == bits(expected));
    }
  }
}

TEST_CASE("world_up_B is the last row of rotation_from_euler, bit for bit") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 10000; ++i) {
    const EulerAngles e{angle(rng), angle(rng), angle(rng)};
    const Eigen::Vector3d expected = rotation_from_euler(e).row(2).transpose();
    const Eigen::Vector3d up = world_up_B(e);
    INFO("roll " << e.roll << " pitch " << e.pitch << " yaw " << e.yaw);
    CHECK(same_bits(up, expected));
  }
}

TEST_CASE("CsvWriter writes every number as fmt's run-time \"{}\" does") {
  // Edge cases of the shortest form (fixed below 1e16 and down to 1e-4, exponent outside; the
  // longest strings; non-finite values), then random bit patterns covering every exponent.
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1e-4,
                                9.999999999999999e-5,
                                1e15,
                                1e16,
                                9999999999999998.0,
                                1234567890123456.7,
                                -0.00012345678901234567,
                                -2.2250738585072014e-308,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(42);
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t b = rng();
    double x = 0.0;
    std::memcpy(&x, &b, sizeof x);
    values.push_back(x);
  }
  std::uniform_real_distribution<double> state_like(-700.0, 700.0);
  for (int i = 0; i < 20000; ++i) values.push_back(state_like(rng));

  std::string expected;
  constexpr std::size_t kRow = 27;  // a closed-loop row
  std::size_t longest = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string s = fmt::format("{}", values[i] + 0.0);
    longest = std::max(longest, s.size());
    expected += s;
    expected += (i % kRow == kRow - 1 || i + 1 == values.size()) ? '\n' : ',';
  }

  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  {
    CsvWriter writer(file, "(temporary)");
    for (std::size_t i = 0; i < values.size(); i += kRow) {
      writer.row(values.data() + i, std::min(kRow, values.size() - i));
    }
    writer.flush();
  }
  std::string written(expected.size() + 1, '\0');
  std::rewind(file);
  written.resize(std::fread(written.data(), 1, written.size(), file));
  std::fclose(file);
  CHECK(written == expected);
  CHECK(longest <= 24);  // the writer reserves 32 characters per number
}

TEST_CASE("simulate() matches the straightforward step loop bit for bit") {
  // The straightforward loop: the hover, the whole controller and the rotors' wrench computed
  // afresh at every step and every integrator stage, no memo.
  const char* name = GENERATE("paper_pitch18.yaml", "roll_hover.yaml", "paper_pitch18_trim.yaml");
  const Integrator integrator = GENERATE(Integrator::kEuler, Integrator::kRk4);
  Scenario scenario = load(name);
  scenario.sim.integrator = integrator;
  scenario.output.every = 1;
  test::RecordingSink sink;
  const RunResult result = simulate(scenario, sink);
  REQUIRE_FALSE(result.failure);

  const ClosedLoop& loop = std::get<ClosedLoop>(scenario.control);
  // hover: trim: a schedule computed afresh here, not the one simulate() took from its cache.
  const std::unique_ptr<const TrimSchedule> trim =
      loop.hover == HoverMode::kTrim
          ? std::make_unique<const TrimSchedule>(scenario.vehicle, loop.reference.attitude(),
                                                 trim_limits(scenario.vehicle))
          : nullptr;
  const TimeGrid grid(scenario.sim.dt, TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration));
  REQUIRE(sink.samples.size() == static_cast<std::size_t>(grid.steps() + 1));
  State state = scenario.initial;
  long mismatches = 0;
  for (long k = 0; k <= grid.steps(); ++k) {
    const ReferenceSample reference = loop.reference.at(grid.time(k));
    const ActuatorValues hover =
        trim ? trim->at(grid.time(k)) : theorem_hover(scenario.vehicle, reference.attitude);
    const ActuatorValues applied = apply_actuators(
        paper_controller(scenario.vehicle, loop.gains, reference, hover, state).command);
    const std::size_t i = static_cast<std::size_t>(k);
    if (!same_bits(sink.samples[i].state, state) || !same_bits(sink.samples[i].applied, applied)) {
      ++mismatches;
    }
    state = step(integrator, state, grid.dt(), [&](const State& s) {
      return rigid_body_derivative(scenario.vehicle, s, applied);
    });
  }
  INFO(name << ", integrator " << integrator_name(integrator));
  CHECK(mismatches == 0);
}

TEST_CASE("the hover and feedforward memos return what a fresh call returns, bit for bit") {
  // A reference that holds, ramps, steps back, and crosses -0 / +0 (which trigonometry tells
  // apart), with operating points that change on their own: each memo must notice every change.
  const Scenario scenario = load("paper_pitch18.yaml");
  const Vehicle& vehicle = scenario.vehicle;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-0.5, 0.5);
  std::uniform_int_distribution<int> pick(0, 5);
  TheoremHoverMemo hover_memo;
  FeedforwardMemo feedforward_memo;
  ReferenceSample reference;
  ActuatorValues trim_like = theorem_hover(vehicle, reference.attitude);
  bool use_trim_like = false;  // the operating point: the theorem's or another one
  long hover_mismatches = 0, feedforward_mismatches = 0;
  for (int k = 0; k < 4000; ++k) {
    switch (pick(rng)) {
      case 0:
        reference.attitude.pitch = angle(rng);
        break;
      case 1:
        reference.attitude.roll = angle(rng);
        break;
      case 2:  // +0 -> -0 -> +0: equal as numbers, but sin(-0) = -0
        reference.attitude.yaw = std::signbit(reference.attitude.yaw) ? 0.0 : -0.0;
        break;
      case 3:
        reference.attitude_rate.pitch = angle(rng);
        break;
      case 4:
        trim_like.rotor_speeds[k % 4] += 1.0;
        use_trim_like = !use_trim_like;
        break;
      default:
        break;  // held
    }
    const ActuatorValues& hover = hover_memo.get(vehicle, reference.attitude);
    if (!same_bits(hover, theorem_hover(vehicle, reference.attitude))) ++hover_mismatches;
    const ActuatorValues& operating = use_trim_like ? trim_like : hover;
    const ControllerFeedforward& ff = feedforward_memo.get(vehicle, reference, operating);
    const ControllerFeedforward fresh = controller_feedforward(vehicle, reference, operating);
    const bool same =
        bits(ff.cos_yaw) == bits(fresh.cos_yaw) && bits(ff.sin_yaw) == bits(fresh.sin_yaw) &&
        bits(ff.cos_pitch) == bits(fresh.cos_pitch) && same_bits(ff.w_des, fresh.w_des) &&
        bits(ff.vertical_gain) == bits(fresh.vertical_gain);
    if (!same) ++feedforward_mismatches;
  }
  CHECK(hover_mismatches == 0);
  CHECK(feedforward_mismatches == 0);
}
