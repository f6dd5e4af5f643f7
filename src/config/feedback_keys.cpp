#include "config/feedback_keys.hpp"

#include <fmt/format.h>

#include <cmath>

#include "config/key_tables.hpp"
#include "config/section_reader.hpp"
#include "tiltsim/core/frames.hpp"

namespace tiltsim {
namespace {

using config::SectionReader;

constexpr double kWholeStepTolerance = 1e-9;  // relative, as TimeGrid::steps_for

bool whole_steps(double seconds, double dt) {
  const double n = seconds / dt;
  return std::abs(n - std::round(n)) <= kWholeStepTolerance * std::max(1.0, std::round(n));
}

FeedbackNoise read_noise(const YamlValue& value) {
  SectionReader m(value, config::kFeedbackNoiseSection);
  FeedbackNoise n;
  if (m.has("position_m")) n.position = m.number("position_m");
  if (m.has("velocity_m_s")) n.velocity = m.number("velocity_m_s");
  if (m.has("attitude_deg")) n.attitude = deg_to_rad(m.number("attitude_deg"));
  if (m.has("rate_rad_s")) n.body_rate = m.number("rate_rad_s");
  if (m.has("gyro_bias_rate_rad_s_sqrt_s"))
    n.gyro_bias_rate = m.number("gyro_bias_rate_rad_s_sqrt_s");
  m.finish();
  return n;
}

}  // namespace

FeedbackSettings read_feedback(const YamlValue& value, const SimSettings& sim) {
  SectionReader m(value, config::kFeedbackSection);
  FeedbackSettings f;
  if (m.has("rate_hz")) {
    const YamlValue rate = m.take("rate_hz");
    f.rate_hz = config::read_number(rate, m.spec("rate_hz"));
    const double period = 1.0 / f.rate_hz;
    if (period < sim.dt * (1.0 - kWholeStepTolerance) || !whole_steps(period, sim.dt)) {
      rate.fail(fmt::format(
          "must be a whole number of steps of sim.dt: 1 / (rate_hz dt) = {} is not a whole "
          "number >= 1 (dt {} s)",
          period / sim.dt, sim.dt));
    }
  }
  if (m.has("delay_s")) {
    const YamlValue delay = m.take("delay_s");
    f.delay_s = config::read_number(delay, m.spec("delay_s"));
    if (!whole_steps(f.delay_s, sim.dt)) {
      delay.fail(fmt::format("must be a whole number of steps of sim.dt (got {} / {} = {})",
                             f.delay_s, sim.dt, f.delay_s / sim.dt));
    }
    if (!(f.delay_s < sim.duration)) {
      delay.fail(fmt::format("must be shorter than the run (sim.duration {} s, got {} s)",
                             sim.duration, f.delay_s));
    }
  }
  if (m.has("noise")) f.noise = read_noise(m.take("noise"));
  m.finish();
  return f;
}

std::vector<Fault> read_faults(const std::vector<YamlValue>& items) {
  std::vector<Fault> faults;
  for (const YamlValue& item : items) {
    SectionReader e(item, config::kFaultSection);
    Fault f;
    f.t = e.number("t");
    const bool rotor = e.has("rotor"), servo = e.has("servo");
    if (rotor == servo) item.fail("a fault names exactly one of 'rotor' and 'servo'");
    if (rotor) {
      f.kind = FaultKind::kRotor;
      f.index = static_cast<int>(e.whole_number("rotor")) - 1;
      if (e.has("stuck")) e.take("stuck").fail("a rotor fault has effectiveness, not stuck");
      if (!e.has("effectiveness"))
        item.fail("a rotor fault needs 'effectiveness' (the fraction of thrust left)");
      f.effectiveness = e.number("effectiveness");
    } else {
      f.kind = FaultKind::kServo;
      f.index = static_cast<int>(e.whole_number("servo")) - 1;
      if (e.has("effectiveness"))
        e.take("effectiveness").fail("a servo fault has stuck: true, not effectiveness");
      if (!e.has("stuck")) item.fail("a servo fault needs 'stuck: true'");
      const YamlValue stuck = e.take("stuck");
      if (!stuck.as_bool()) stuck.fail("must be true (a servo fault freezes the servo)");
    }
    e.finish();
    faults.push_back(f);
  }
  return faults;
}

}  // namespace tiltsim
