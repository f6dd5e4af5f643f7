#include "tiltsim/model/ground.hpp"

#include <algorithm>

namespace tiltsim {

bool in_ground_contact(const State& next) {
  return next.p_WB.z() < 0.0 || (next.p_WB.z() == 0.0 && next.v_WB.z() < 0.0);
}

State resting_on_ground(const State& previous, const State& next) {
  State s = next;
  s.p_WB = Eigen::Vector3d(previous.p_WB.x(), previous.p_WB.y(), 0.0);  // Eq. (F19)
  s.v_WB.setZero();
  s.q_WB = previous.q_WB;
  s.w_WB_B.setZero();
  return s;
}

State ground_contact(const State& previous, const State& next,
                     double vertical_acceleration_at_rest) {
  if (vertical_acceleration_at_rest <= 0.0) return resting_on_ground(previous, next);
  State s = next;  // Eq. (F18): lifting off
  s.p_WB.z() = 0.0;
  s.v_WB.z() = std::max(s.v_WB.z(), 0.0);
  return s;
}

}  // namespace tiltsim
