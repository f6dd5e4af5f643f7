#include "plane_search.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "tiltsim/core/frames.hpp"

namespace tiltsim::detail {
namespace {

// Sign changes of a degree-2 trigonometric polynomial are bracketed on this many equal intervals
// of [0, 2 pi): its roots (at most 4) are separated by more than 2 pi / kTrigSamples except at a
// near-double root, where the constraint boundaries are (almost) tangent.
constexpr int kTrigSamples = 32;
constexpr int kMaxRefineIterations = 60;

struct Trig2 {
  double c0, c1, s1, c2, s2;
  // f and f' at phi from one sin/cos pair (double-angle identities for 2 phi).
  void evaluate(double phi, double& f, double& df) const {
    const double c = std::cos(phi), s = std::sin(phi);
    const double cc = c * c - s * s, ss = 2.0 * s * c;
    f = c0 + c1 * c + s1 * s + c2 * cc + s2 * ss;
    df = -c1 * s + s1 * c - 2.0 * c2 * ss + 2.0 * s2 * cc;
  }
};

// A root of f in [lo, hi] with f(lo) f(hi) < 0: Newton steps kept inside the bracket, bisection
// otherwise, until a step no longer moves the iterate beyond rounding.
double refine(const Trig2& f, double lo, double hi, double f_lo) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < kMaxRefineIterations; ++it) {
    double fx = 0.0, d = 0.0;
    f.evaluate(x, fx, d);
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (f_lo < 0.0)) {
      lo = x;
      f_lo = fx;
    } else {
      hi = x;
    }
    double next = d != 0.0 ? x - fx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(x))) {
      return next;
    }
    x = next;
  }
  return x;
}

// The points where a . z = b meets the ellipse boundary center + U (cos phi, sin phi):
// alpha cos + beta sin = gamma (closed form). Returns how many (0 or 2).
int line_ellipse(const Eigen::Vector2d& a, double b, const Eigen::Vector2d& center,
                 const Eigen::Matrix2d& U, std::array<Eigen::Vector2d, 2>& out) {
  const Eigen::Vector2d g = U.transpose() * a;
  const double gamma = b - a.dot(center);
  const double rho = std::hypot(g[0], g[1]);
  if (!(rho > 0.0) || std::abs(gamma) > rho) return 0;
  const double base = std::atan2(g[1], g[0]);
  const double spread = std::acos(std::clamp(gamma / rho, -1.0, 1.0));
  for (int k = 0; k < 2; ++k) {
    const double phi = base + (k == 0 ? spread : -spread);
    out[static_cast<std::size_t>(k)] = center + U * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
  return 2;
}

}  // namespace

int trig_roots(double c0, double c1, double s1, double c2, double s2,
               std::array<double, 4>& roots) {
  const Trig2 f{c0, c1, s1, c2, s2};
  // The samples' cos and sin by rotation (no libm call); their rounding drift (~kTrigSamples eps)
  // only moves the brackets, the roots are refined on f itself.
  const double step = 2.0 * kPi / kTrigSamples;
  const double cos_step = std::cos(step), sin_step = std::sin(step);
  auto sample = [&](double c, double s) {
    return c0 + c1 * c + s1 * s + c2 * (c * c - s * s) + s2 * (2.0 * c * s);
  };
  int count = 0;
  double c = 1.0, s = 0.0;
  double lo = 0.0;
  const double f_first = sample(c, s);
  double f_lo = f_first;
  for (int k = 1; k <= kTrigSamples && count < 4; ++k) {
    const double c_next = c * cos_step - s * sin_step;
    const double s_next = s * cos_step + c * sin_step;
    c = c_next;
    s = s_next;
    const double hi = k * step;
    const double f_hi = k == kTrigSamples ? f_first : sample(c, s);
    if (f_lo == 0.0) {
      roots[static_cast<std::size_t>(count++)] = lo;
    } else if ((f_lo < 0.0) != (f_hi < 0.0) && f_hi != 0.0) {
      roots[static_cast<std::size_t>(count++)] = refine(f, lo, hi, f_lo);
    }
    lo = hi;
    f_lo = f_hi;
  }
  return count;
}

void PlaneRegion::add_line(const Eigen::Vector2d& a, double b) {
  if (line_count_ >= kMaxLines) return;
  lines_[static_cast<std::size_t>(line_count_++)] = Line{a, b};
}

void PlaneRegion::add_ellipse(const Eigen::Vector2d& p, const Eigen::Matrix2d& M,
                              const Eigen::Matrix2d& M_inverse, double R) {
  if (ellipse_count_ >= kMaxEllipses) return;
  Ellipse& e = ellipses_[static_cast<std::size_t>(ellipse_count_++)];
  e.p = p;
  e.M = M;
  e.R = R;
  // |p + M z| = R  <=>  z = M^-1 (R u - p), u on the unit circle.
  e.center = -(M_inverse * p);
  e.U = R * M_inverse;
}

bool PlaneRegion::contains(const Eigen::Vector2d& z, double tolerance) const {
  for (int j = 0; j < line_count_; ++j) {
    const Line& l = lines_[static_cast<std::size_t>(j)];
    if (!(l.a.dot(z) - l.b <= tolerance)) return false;
  }
  for (int k = 0; k < ellipse_count_; ++k) {
    const Ellipse& e = ellipses_[static_cast<std::size_t>(k)];
    if (!((e.p + e.M * z).norm() - e.R <= tolerance)) return false;
  }
  return true;
}

bool PlaneRegion::within_lines(const Eigen::Vector2d& z, double tolerance) const {
  for (int j = 0; j < line_count_; ++j) {
    const Line& l = lines_[static_cast<std::size_t>(j)];
    if (!(l.a.dot(z) - l.b <= tolerance)) return false;
  }
  return true;
}

template <class Consider>
void PlaneRegion::line_candidates(Consider& consider) const {
  // The origin, its projections onto the lines it violates, the lines' intersections.
  consider(Eigen::Vector2d::Zero());
  for (int j = 0; j < line_count_; ++j) {
    const Line& l = lines_[static_cast<std::size_t>(j)];
    if (l.b < 0.0) consider(l.a * (l.b / l.a.squaredNorm()));
  }
  for (int j = 0; j < line_count_; ++j) {
    const Line& l1 = lines_[static_cast<std::size_t>(j)];
    for (int m = j + 1; m < line_count_; ++m) {
      const Line& l2 = lines_[static_cast<std::size_t>(m)];
      const double det = l1.a[0] * l2.a[1] - l1.a[1] * l2.a[0];
      if (!(std::abs(det) > 1e-14 * l1.a.norm() * l2.a.norm())) continue;  // parallel
      consider(Eigen::Vector2d((l1.b * l2.a[1] - l2.b * l1.a[1]) / det,
                               (l2.b * l1.a[0] - l1.b * l2.a[0]) / det));
    }
  }
}

std::optional<Eigen::Vector2d> PlaneRegion::nearest_to_origin(double tolerance,
                                                              bool any_point) const {
  // The lines alone first (closed form, cheap): their polygon contains the region, so an empty
  // polygon empties the region, and the polygon's nearest point, if it is inside every ellipse
  // too, is the region's. Only otherwise are the ellipses' candidates needed.
  std::optional<Eigen::Vector2d> polygon;
  double polygon_norm2 = std::numeric_limits<double>::infinity();
  auto consider_polygon = [&](const Eigen::Vector2d& z) {
    if (!z.allFinite()) return;
    const double n2 = z.squaredNorm();
    if (n2 >= polygon_norm2 || !within_lines(z, tolerance)) return;
    polygon = z;
    polygon_norm2 = n2;
  };
  line_candidates(consider_polygon);
  if (!polygon) return std::nullopt;
  if (contains(*polygon, tolerance)) return polygon;

  std::optional<Eigen::Vector2d> best;
  double best_norm2 = std::numeric_limits<double>::infinity();
  bool done = false;
  // Keeps a candidate if it is feasible and nearer than the best so far.
  auto consider = [&](const Eigen::Vector2d& z) {
    if (done || !z.allFinite()) return;
    const double n2 = z.squaredNorm();
    if (n2 >= best_norm2 || !contains(z, tolerance)) return;
    best = z;
    best_norm2 = n2;
    done = any_point;
  };
  // 1. Nothing or only lines active (the polygon's own point is outside an ellipse, but another
  //    line candidate may be the region's optimum).
  line_candidates(consider);
  // 2. One active ellipse: the stationary points of |z|^2 on its boundary.
  std::array<double, 4> phis{};
  for (int k = 0; k < ellipse_count_; ++k) {
    const Ellipse& e = ellipses_[static_cast<std::size_t>(k)];
    if (e.p.norm() <= e.R) continue;  // the origin is inside this ellipse
    // d/dphi |center + U u|^2 / 2 = (center + U u) . U u', u = (cos, sin), u' = (-sin, cos).
    const Eigen::Vector2d q = e.U.transpose() * e.center;
    const Eigen::Matrix2d G = e.U.transpose() * e.U;
    const int n = trig_roots(0.0, q[1], -q[0], G(0, 1), 0.5 * (G(1, 1) - G(0, 0)), phis);
    for (int r = 0; r < n; ++r) {
      const double phi = phis[static_cast<std::size_t>(r)];
      consider(e.center + e.U * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
    }
  }

  // 3. An ellipse meeting a line, and two ellipses meeting.
  std::array<Eigen::Vector2d, 2> points;
  for (int k = 0; k < ellipse_count_; ++k) {
    const Ellipse& e = ellipses_[static_cast<std::size_t>(k)];
    for (int j = 0; j < line_count_; ++j) {
      const Line& l = lines_[static_cast<std::size_t>(j)];
      const int n = line_ellipse(l.a, l.b, e.center, e.U, points);
      for (int r = 0; r < n; ++r) consider(points[static_cast<std::size_t>(r)]);
    }
  }
  for (int k = 0; k < ellipse_count_; ++k) {
    const Ellipse& e1 = ellipses_[static_cast<std::size_t>(k)];
    for (int m = k + 1; m < ellipse_count_; ++m) {
      const Ellipse& e2 = ellipses_[static_cast<std::size_t>(m)];
      // |d + E u|^2 - R2^2 on e1's boundary, d = p2 + M2 center1, E = M2 U1.
      const Eigen::Vector2d d = e2.p + e2.M * e1.center;
      const Eigen::Matrix2d E = e2.M * e1.U;
      const Eigen::Matrix2d H = E.transpose() * E;
      const Eigen::Vector2d g = E.transpose() * d;
      const int n = trig_roots(d.squaredNorm() - e2.R * e2.R + 0.5 * (H(0, 0) + H(1, 1)), 2 * g[0],
                               2 * g[1], 0.5 * (H(0, 0) - H(1, 1)), H(0, 1), phis);
      for (int r = 0; r < n; ++r) {
        const double phi = phis[static_cast<std::size_t>(r)];
        consider(e1.center + e1.U * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
      }
    }
  }
  return best;
}

}  // namespace tiltsim::detail
