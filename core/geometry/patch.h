#pragma once
// A parametric surface patch s(u,v) = (x(u,v), y(u,v), z(u,v)) over a rectangle [u0,u1] x [v0,v1].
// Derivatives are exact (forward-mode differentiation of the formulas, see JetProgram) when the three
// formulas are in its subset; otherwise, and wherever the exact jet is not finite, 4th-order
// finite-difference stencils on the compiled formulas, turned one-sided near the rectangle's sides so
// formulas are never evaluated outside their domain. Both tested against analytic derivatives of the
// App. C surfaces.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>

#include "geometry/expression.h"

namespace catlas {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

struct Interval {
  double lo = 0.0;
  double hi = 1.0;
  double length() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
  bool contains(double t, double tol = 0.0) const { return t >= lo - tol && t <= hi + tol; }
  double clamp(double t) const { return t < lo ? lo : (t > hi ? hi : t); }
};

// Point and derivatives up to second order at one (u,v).
struct SurfaceJet {
  Vec3 p, su, sv, suu, suv, svv;
};

// The four sides of a patch's rectangle, in counter-clockwise order (that order and s_u x s_v agree).
enum class Side { V0 = 0, U1 = 1, V1 = 2, U0 = 3 };
const char* sideName(Side s);                 // "v=v0" style names are built by describeSide
std::string describeSide(Side s, const Interval& u, const Interval& v);

class Patch {
 public:
  Patch(Expression x, Expression y, Expression z, Interval u, Interval v);

  const Interval& u() const { return u_; }
  const Interval& v() const { return v_; }
  // Orientation: the outward normal is sign * (s_u x s_v) / |s_u x s_v|.
  double orientation() const { return flipped_ ? -1.0 : 1.0; }
  void setFlipped(bool f) { flipped_ = f; }
  bool flipped() const { return flipped_; }

  Vec3 point(double u, double v) const;
  Vec3 point(const Vec2& uv) const { return point(uv.x(), uv.y()); }
  // Is the side of the rectangle where parameter k (0: u, 1: v) is `at` one point, within tol (a
  // pole: a disc's centre in polar parameters, a sphere's apex)? Its ends and middle are compared.
  bool sideIsAPoint(int k, double at, double tol) const;
  // First derivatives only (Newton / Gauss-Newton steps need no more).
  void firstDerivatives(double u, double v, Vec3& su, Vec3& sv) const;
  // Point and first derivatives together (one pass of the formulas' programs when exact).
  void pointAndFirstDerivatives(double u, double v, Vec3& p, Vec3& su, Vec3& sv) const;
  // The unit outward normal from first derivatives already computed at (u, v).
  Vec3 normal(const Vec3& su, const Vec3& sv, double u, double v) const;
  SurfaceJet jet(double u, double v) const;
  // Unit outward normal. At a pole or other singular point (s_u x s_v = 0) the limit is taken from the
  // second derivatives (e.g. s_uv x s_v where s_u vanishes), which is exact for surfaces of revolution.
  Vec3 normal(double u, double v) const;
  // The same from a jet already computed at (u, v) of this patch.
  Vec3 normal(const SurfaceJet& j, double u, double v) const;
  // From a jet alone. intoU / intoV (+1 or -1) say in which direction of u / v the rectangle's interior
  // lies: the limit at a singular point is taken from that side (s_u ~ dv * s_uv changes sign with dv),
  // so a pole on a v = max side needs intoV = -1.
  static Vec3 normalOf(const SurfaceJet& j, double orientation, double intoU = 1.0, double intoV = 1.0);

  // Parameters of a side: the fixed coordinate and the running interval.
  Vec2 sidePoint(Side s, double t) const;   // (u,v) on side s at running parameter t
  Interval sideRange(Side s) const;
  std::string sideText(Side s) const { return describeSide(s, u_, v_); }

  // True when derivatives come from the formulas' programs (exact) rather than finite differences.
  bool exactDerivatives() const { return exact_; }
  // The finite-difference path alone (tests compare it with the exact one).
  SurfaceJet finiteDifferenceJet(double u, double v) const;

  // The 9 x 9 grid of points at (lo + length * i / 8) in u and v, i = 0..8, row k = v index: projection
  // starts search it, and evaluating the formulas 81 times per projection was a third of analyse().
  static constexpr int kCoarse = 8;
  Vec2 coarseUV(int i, int k) const { return {u_.lo + u_.length() * i / kCoarse, v_.lo + v_.length() * k / kCoarse}; }
  const Vec3& coarsePoint(int i, int k) const { return coarse_[k * (kCoarse + 1) + i]; }

  const Expression& x() const { return x_; }
  const Expression& y() const { return y_; }
  const Expression& z() const { return z_; }

 private:
  Expression x_, y_, z_;
  bool exactJet(double u, double v, SurfaceJet& j) const;
  bool exactFirst(double u, double v, Vec3& p, Vec3& su, Vec3& sv) const;
  void finiteDifferenceFirst(double u, double v, Vec3& su, Vec3& sv) const;
  Interval u_, v_;
  std::array<Vec3, (kCoarse + 1) * (kCoarse + 1)> coarse_;
  bool exact_ = false;
  bool flipped_ = false;
};

}  // namespace catlas
