// Integrators: the known error of Euler and the exactness of RK4 on constant acceleration, the
// manifold update of the quaternion, observed orders on rotation problems with exact solutions,
// and the invariants of torque-free rotation.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/sim/integrators.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::kEps;
using tiltsim::test::max_abs_diff;
using tiltsim::test::reference_vehicle;

namespace {

const Integrator kAllIntegrators[] = {Integrator::kEuler, Integrator::kRk4};

// Step sizes and counts for the free-fall checks (T = 1 s, 3 s, 2 s).
struct StepCase {
  double dt;  // [s]
  long n;
};
const StepCase kFreeFallCases[] = {{1e-3, 1000}, {1e-2, 300}, {0.05, 40}};

// Integrates `x0` for `steps` steps of `dt` with the derivative `f`.
template <class Fn>
State integrate_steps(Integrator integrator, State x, double dt, long steps, const Fn& f) {
  for (long k = 0; k < steps; ++k) x = step(integrator, x, dt, f);
  return x;
}

// The rigid body with its rotors stopped: free fall plus torque-free rotation.
auto unpowered(const Vehicle& v) {
  return [v](const State& s) { return rigid_body_derivative(v, s, ActuatorValues{}); };
}

// Pure attitude kinematics with a constant body-frame angular acceleration (no translation).
auto constant_angular_acceleration(const Eigen::Vector3d& alpha) {
  return [alpha](const State& s) {
    StateDot d;
    const Eigen::Quaterniond w(0.0, s.w_WB_B.x(), s.w_WB_B.y(), s.w_WB_B.z());
    d.q_dot = 0.5 * (s.q_WB * w).coeffs();
    d.w_dot = alpha;
    return d;
  };
}

// Vehicle with an isotropic inertia: w x J w = 0, so a body rate stays constant. A power of two,
// so that J w is exact and the cross product cancels exactly.
Vehicle isotropic_vehicle() {
  Vehicle v = reference_vehicle();
  v.inertia = {0.5, 0.5, 0.5};
  return v;
}

// Attitude error [rad] after integrating to T with N steps, for each N in `steps`.
template <class Fn>
std::vector<double> attitude_errors(Integrator integrator, const State& x0, double T,
                                    const std::vector<long>& steps, const Fn& f,
                                    const Eigen::Quaterniond& exact) {
  std::vector<double> errors;
  for (long n : steps) {
    const State x = integrate_steps(integrator, x0, T / static_cast<double>(n), n, f);
    errors.push_back(x.q_WB.angularDistance(exact));
  }
  return errors;
}

// Observed order of each halving of the step: log2(e(h) / e(h/2)).
std::vector<double> observed_orders(const std::vector<double>& errors) {
  std::vector<double> orders;
  for (std::size_t i = 1; i < errors.size(); ++i)
    orders.push_back(std::log2(errors[i - 1] / errors[i]));
  return orders;
}

}  // namespace

TEST_CASE("integrator names round-trip", "[integrators]") {
  for (Integrator i : kAllIntegrators) CHECK(integrator_from_name(integrator_name(i)) == i);
  CHECK(integrator_name(Integrator::kEuler) == "euler");
  CHECK(integrator_name(Integrator::kRk4) == "rk4");
  CHECK_FALSE(integrator_from_name("Euler").has_value());
  CHECK_FALSE(integrator_from_name("rk45").has_value());
}

TEST_CASE("integrate adds h times the derivative and renormalises the quaternion",
          "[integrators]") {
  State x;
  x.p_WB = {1, 2, 3};
  x.v_WB = {-1, 0, 1};
  x.w_WB_B = {0.5, 0.25, -0.5};
  StateDot d;
  d.p_dot = {2, 4, 8};
  d.v_dot = {0, -8, 16};
  d.q_dot = {0.5, 0, 0, 0};  // pushes q off the unit sphere
  d.w_dot = {-2, 2, 4};
  const State y = integrate(x, d, 0.25);
  CHECK(y.p_WB == Eigen::Vector3d(1.5, 3, 5));  // all values dyadic: exact
  CHECK(y.v_WB == Eigen::Vector3d(-1, -2, 5));
  CHECK(y.w_WB_B == Eigen::Vector3d(0, 0.75, 0.5));
  // (x, y, z, w) = (0.125, 0, 0, 1) normalised.
  const Eigen::Vector4d q = Eigen::Vector4d(0.125, 0, 0, 1).normalized();
  CHECK(max_abs_diff(y.q_WB.coeffs(), q) <= 2 * kEps);
  CHECK(std::abs(y.q_WB.norm() - 1.0) <= 2 * kEps);
}

TEST_CASE("rk4_combine weights the stages 1/6, 2/6, 2/6, 1/6", "[integrators]") {
  StateDot k[4];
  for (int i = 0; i < 4; ++i) {
    const double s = static_cast<double>(i + 1);
    k[i].p_dot.setConstant(s);
    k[i].v_dot.setConstant(10 * s);
    k[i].q_dot.setConstant(100 * s);
    k[i].w_dot.setConstant(1000 * s);
  }
  const StateDot c = rk4_combine(k[0], k[1], k[2], k[3]);
  // (1 + 4 + 6 + 4) / 6 = 2.5; one rounding of 1/6 and of the sum: 4 eps relative.
  CHECK(max_abs_diff(c.p_dot, Eigen::Vector3d::Constant(2.5)) <= 4 * kEps * 2.5);
  CHECK(max_abs_diff(c.v_dot, Eigen::Vector3d::Constant(25)) <= 4 * kEps * 25);
  CHECK(max_abs_diff(c.q_dot, Eigen::Vector4d::Constant(250)) <= 4 * kEps * 250);
  CHECK(max_abs_diff(c.w_dot, Eigen::Vector3d::Constant(2500)) <= 4 * kEps * 2500);
}

TEST_CASE("Euler free fall has exactly the known position error g T dt / 2", "[integrators]") {
  // v_n = -g n dt exactly, p_n = sum_{k<n} v_k dt = -g dt^2 n (n - 1) / 2, so
  // p_n - (-g T^2 / 2) = g T dt / 2. Rounding over n additions of terms <= |p|: <= n eps |p|.
  const Vehicle v = reference_vehicle();
  for (const auto& [dt, n] : kFreeFallCases) {
    const double T = dt * static_cast<double>(n), g = v.gravity;
    const State x = integrate_steps(Integrator::kEuler, State{}, dt, n, unpowered(v));
    const double exact = -0.5 * g * T * T;
    const double tol = static_cast<double>(n) * kEps * std::abs(exact) + 4 * kEps * g * T;
    INFO("dt " << dt << " T " << T);
    CHECK(std::abs((x.p_WB.z() - exact) - 0.5 * g * T * dt) <= tol);
    CHECK(std::abs(x.v_WB.z() + g * T) <= tol);
    CHECK(x.p_WB.x() == 0.0);
    CHECK(x.p_WB.y() == 0.0);
  }
}

TEST_CASE("RK4 free fall is exact to rounding", "[integrators]") {
  // RK4 integrates a quadratic trajectory exactly; what remains is rounding, <= n eps |p|.
  const Vehicle v = reference_vehicle();
  for (const auto& [dt, n] : kFreeFallCases) {
    const double T = dt * static_cast<double>(n), g = v.gravity;
    State x0;
    x0.v_WB = {1.0, -2.0, 3.0};
    const State x = integrate_steps(Integrator::kRk4, x0, dt, n, unpowered(v));
    const Eigen::Vector3d exact = x0.v_WB * T - Eigen::Vector3d(0, 0, 0.5 * g * T * T);
    const double tol = static_cast<double>(n) * kEps * exact.norm() + 4 * kEps * g * T;
    INFO("dt " << dt << " T " << T);
    CHECK(max_abs_diff(x.p_WB, exact) <= tol);
    CHECK(max_abs_diff(x.v_WB, x0.v_WB - Eigen::Vector3d(0, 0, g * T)) <= tol);
  }
}

TEST_CASE("the quaternion stays unit over many steps", "[integrators]") {
  // Each step ends with a normalisation, leaving |q| - 1 within a couple of eps however far the
  // step pushed it: the error does not accumulate.
  Vehicle v = reference_vehicle();
  v.inertia = {1.0, 2.0, 3.0};
  for (Integrator integrator : kAllIntegrators) {
    State x;
    x.q_WB = quaternion_from_euler(euler_deg(10, 20, 30));
    x.w_WB_B = {3.0, -5.0, 7.0};
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      x = step(integrator, x, 1e-3, unpowered(v));
      worst = std::max(worst, std::abs(x.q_WB.norm() - 1.0));
    }
    INFO(integrator_name(integrator));
    CHECK(worst <= 4 * kEps);
  }
}

TEST_CASE("an Euler step at constant body rate is a rotation by 2 atan(h |w| / 2)",
          "[integrators]") {
  // normalise(q (x) (1 + h W)), W = (0, w / 2), is q times the unit quaternion of angle
  // 2 atan(h |w| / 2) about w: the renormalised Euler step is an exact rotation, slightly short.
  const Vehicle v = isotropic_vehicle();
  const Eigen::Vector3d w(0.6, -1.0, 1.4);
  State x;
  x.q_WB = quaternion_from_euler(euler_deg(5, -10, 60));
  x.w_WB_B = w;
  const double h = 0.05;
  const State y = step(Integrator::kEuler, x, h, unpowered(v));
  const Eigen::Quaterniond expected =
      x.q_WB *
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * std::atan(0.5 * h * w.norm()), w.normalized()));
  CHECK(y.q_WB.angularDistance(expected) <= 16 * kEps);  // a few products of unit quantities
  CHECK(y.w_WB_B == w);                                  // w x J w = 0 exactly (isotropic J)
}

TEST_CASE("at constant body rate Euler converges with order 2 and RK4 with order 4",
          "[integrators]") {
  // Exact solution q(T) = q0 (x) exp(w T / 2). By the test above, N renormalised Euler steps
  // rotate by 2 N atan(h |w| / 2) = |w| T - T |w|^3 h^2 / 12 + ...: second order, not the first
  // order of Euler in general (the renormalisation removes the first-order term). RK4: fourth.
  const Vehicle v = isotropic_vehicle();
  const Eigen::Vector3d w(0.6, -1.0, 1.4);
  State x0;
  x0.q_WB = quaternion_from_euler(euler_deg(5, -10, 60));
  x0.w_WB_B = w;
  const double T = 1.0;
  const Eigen::Quaterniond exact =
      x0.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * T, w.normalized()));
  const std::vector<long> steps = {10, 20, 40, 80};

  const std::vector<double> euler =
      attitude_errors(Integrator::kEuler, x0, T, steps, unpowered(v), exact);
  // Leading term of the error, checked at the coarsest step (relative size of the next term of
  // atan's series: (3/5) (h |w| / 2)^2 = 0.5 % at h = 0.1).
  const double h0 = T / static_cast<double>(steps[0]);
  CHECK(euler[0] == Approx(T * std::pow(w.norm(), 3) * h0 * h0 / 12.0).epsilon(0.01));
  for (double p : observed_orders(euler)) CHECK(p == Approx(2.0).margin(0.05));

  const std::vector<double> rk4 =
      attitude_errors(Integrator::kRk4, x0, T, steps, unpowered(v), exact);
  // The finest RK4 error is ~1e-10, far above the rounding floor (~1e-15 per step): the observed
  // order is the method's. Measured 3.997-4.000.
  for (double p : observed_orders(rk4)) CHECK(p == Approx(4.0).margin(0.1));
  CHECK(rk4.back() > 1e-13);
}

TEST_CASE("under constant angular acceleration Euler converges with order 1 and RK4 with order 4",
          "[integrators]") {
  // w(t) = alpha t about a fixed axis n (w0 = 0): a rotation about n by |alpha| t^2 / 2. Euler
  // advances the angle with the rate at the start of each step, lagging by |alpha| T h / 2:
  // first order. Measured orders: Euler 1.001-1.008, RK4 3.986-3.998.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2) / 3.0;
  const double alpha = 2.0, T = 1.0;
  State x0;
  x0.q_WB = quaternion_from_euler(euler_deg(-20, 15, 100));
  const Eigen::Quaterniond exact =
      x0.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * alpha * T * T, n));
  const std::vector<long> steps = {10, 20, 40, 80};
  const auto f = constant_angular_acceleration(alpha * n);

  const std::vector<double> euler = attitude_errors(Integrator::kEuler, x0, T, steps, f, exact);
  const double h0 = T / static_cast<double>(steps[0]);
  // Leading term; the next, atan's shortfall alpha^3 T^4 h^2 / 48, is 1.7 % of it at h = 0.1.
  CHECK(euler[0] == Approx(0.5 * alpha * T * h0).epsilon(0.03));
  for (double p : observed_orders(euler)) CHECK(p == Approx(1.0).margin(0.05));

  const std::vector<double> rk4 = attitude_errors(Integrator::kRk4, x0, T, steps, f, exact);
  for (double p : observed_orders(rk4)) CHECK(p == Approx(4.0).margin(0.1));
}

TEST_CASE("torque-free rotation keeps energy and world-frame angular momentum", "[integrators]") {
  // An asymmetric body spun near its intermediate axis tumbles (w changes a lot), yet
  // E = w.Jw/2 and H_W = R_WB J w are invariants. RK4's error per step ~ (h |w|)^5 = 3e-14 for
  // h = 1e-3 and |w| = 2 rad/s, over 1e4 steps <= 3e-10 relative (measured 2e-14 / 2e-13).
  // Euler's drift is first order, ~ h T |w|^2 / 2 = 2e-2 (measured 2.5e-3): bounded by that, and
  // well above RK4's, which checks the comparison is meaningful.
  Vehicle v = reference_vehicle();
  v.inertia = {1.0, 2.0, 3.0};
  const double h = 1e-3;
  const long n = 10000;
  auto energy = [&](const State& s) {
    return 0.5 * s.w_WB_B.dot(v.inertia.cwiseProduct(s.w_WB_B));
  };
  auto momentum = [&](const State& s) {
    return Eigen::Vector3d(s.q_WB * v.inertia.cwiseProduct(s.w_WB_B));
  };
  for (Integrator integrator : kAllIntegrators) {
    State x;
    x.w_WB_B = {0.1, 2.0, 0.1};
    const double E0 = energy(x);
    const Eigen::Vector3d H0 = momentum(x);
    double worst_E = 0.0, worst_H = 0.0, min_wy = x.w_WB_B.y();
    const auto f = unpowered(v);
    for (long k = 0; k < n; ++k) {
      x = step(integrator, x, h, f);
      worst_E = std::max(worst_E, std::abs(energy(x) - E0) / E0);
      worst_H = std::max(worst_H, (momentum(x) - H0).norm() / H0.norm());
      min_wy = std::min(min_wy, x.w_WB_B.y());
    }
    INFO(integrator_name(integrator) << ": energy " << worst_E << " momentum " << worst_H);
    // It did tumble: the intermediate-axis flip grows at sqrt((J2-J1)(J3-J2)/(J1 J3)) w_y =
    // 1.15 /s from 0.1 rad/s, reversing w_y after ~3 s.
    CHECK(min_wy < 0.0);
    if (integrator == Integrator::kRk4) {
      CHECK(worst_E <= 3e-10);
      CHECK(worst_H <= 3e-10);
    } else {
      CHECK(worst_E <= 2e-2);
      CHECK(worst_H <= 2e-2);
      CHECK(worst_E > 1e3 * 3e-10);
    }
  }
}
