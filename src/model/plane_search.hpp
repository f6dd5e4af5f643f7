// The nearest point to the origin of a convex region of the plane bounded by lines and ellipses:
// the constrained step of the wrench allocation (docs/control.md §1.4, Eq. (C6)-(C7)).
//
// The region is the set of z in R^2 with
//   a_j . z <= b_j                 for every line j     (a tilt limit of one rotor)
//   |p_k + M_k z| <= R_k           for every ellipse k  (a rotor-speed limit, M_k invertible)
// Minimising |z|^2 over it is a convex problem whose optimum makes at most two constraints active
// (the plane has two dimensions). So it is among finitely many candidates: the origin, the
// projection of the origin onto one constraint, and the points where the boundaries of two
// constraints meet. Each is computed in closed form or, on an ellipse, as a root of a
// trigonometric polynomial of degree <= 2 in the ellipse's parameter; the feasible candidate of
// least norm is the optimum (every feasible point has at least its norm). No memory is allocated.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

namespace tiltsim::detail {

class PlaneRegion {
 public:
  static constexpr int kMaxLines = 12;
  static constexpr int kMaxEllipses = 4;

  void clear() {
    line_count_ = 0;
    ellipse_count_ = 0;
  }
  // a . z <= b; `a` nonzero.
  void add_line(const Eigen::Vector2d& a, double b);
  // |p + M z| <= R with M invertible (M_inverse its inverse), R > 0.
  void add_ellipse(const Eigen::Vector2d& p, const Eigen::Matrix2d& M,
                   const Eigen::Matrix2d& M_inverse, double R);

  // True when z violates no constraint by more than `tolerance` (in the constraints' units).
  bool contains(const Eigen::Vector2d& z, double tolerance) const;

  // The point of the region nearest the origin (within `tolerance` of every constraint), or
  // nullopt when the region is empty. With `any_point`, the first feasible candidate found (a
  // feasibility test, cheaper).
  std::optional<Eigen::Vector2d> nearest_to_origin(double tolerance, bool any_point = false) const;

 private:
  bool within_lines(const Eigen::Vector2d& z, double tolerance) const;
  // Calls consider(z) for the candidates of the lines alone.
  template <class Consider>
  void line_candidates(Consider& consider) const;

  struct Line {
    Eigen::Vector2d a{0, 0};
    double b = 0.0;
  };
  struct Ellipse {
    Eigen::Vector2d p{0, 0};
    Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
    double R = 0.0;
    // Boundary: z(phi) = center + U (cos phi, sin phi).
    Eigen::Vector2d center{0, 0};
    Eigen::Matrix2d U = Eigen::Matrix2d::Zero();
  };
  std::array<Line, kMaxLines> lines_{};
  std::array<Ellipse, kMaxEllipses> ellipses_{};
  int line_count_ = 0;
  int ellipse_count_ = 0;
};

// The roots in [0, 2 pi) of f(phi) = c0 + c1 cos(phi) + s1 sin(phi) + c2 cos(2 phi) +
// s2 sin(2 phi) where f changes sign (a tangential double root is not reported); at most 4.
// Returns how many were written to `roots`.
int trig_roots(double c0, double c1, double s1, double c2, double s2, std::array<double, 4>& roots);

}  // namespace tiltsim::detail
