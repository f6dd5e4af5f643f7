// Helpers shared by the test files: a scratch directory, tolerance comparisons for Eigen objects,
// expected-error helpers, and (from model_test_support.hpp) the reference vehicle, paths into the
// source tree and a sink that records a run's samples.
#pragma once

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "model_test_support.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim::test {

// Machine epsilon, the unit of every "to rounding" tolerance below.
constexpr double kEps = std::numeric_limits<double>::epsilon();

using testing::reference_vehicle;
using testing::source_path;

// The same vehicle without rotor reaction torque (Km = 0), the setting of Theorems 1-2's proof.
inline Vehicle vehicle_without_reaction_torque() {
  Vehicle v = reference_vehicle();
  v.torque_coefficient = 0.0;
  return v;
}

// Eq. (7): level-hover rotor speed sqrt(m g / (4 Kf)) [rad/s].
inline double level_hover_speed(const Vehicle& v) {
  return std::sqrt(v.mass * v.gravity / (4.0 * v.thrust_coefficient));
}

// Largest absolute component difference of two Eigen objects of the same shape.
template <class A, class B>
double max_abs_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

template <class A>
std::string str(const Eigen::MatrixBase<A>& m) {
  std::ostringstream os;
  os.precision(17);
  os << m.transpose();
  return os.str();
}

inline EulerAngles euler_deg(double roll_deg, double pitch_deg, double yaw_deg) {
  return {deg_to_rad(roll_deg), deg_to_rad(pitch_deg), deg_to_rad(yaw_deg)};
}

// A state at rest at `position` with attitude `attitude`.
inline State state_at_rest(const Eigen::Vector3d& position, const EulerAngles& attitude) {
  State s;
  s.p_WB = position;
  s.q_WB = quaternion_from_euler(attitude);
  return s;
}

// A scratch directory, removed with everything in it when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "tiltsim_test_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) FAIL("mkdtemp failed for " << pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes `text` to `name` inside the directory; returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) FAIL("cannot write " << file);
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

// The scratch directory of this test process (a TempDir made on first use, removed at exit): the
// place for a test's files, so that no test writes to a fixed name in a shared directory.
inline const std::filesystem::path& scratch_root() {
  static const TempDir dir;
  return dir.path();
}

inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The message of the InputError that `load` throws; fails the test when it throws nothing.
template <class Fn>
std::string input_error_message(const Fn& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError, but nothing was thrown");
  return {};
}

using testing::RecordingSink;
using RecordedSample = testing::Recorded;

}  // namespace tiltsim::test
