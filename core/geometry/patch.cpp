#include "geometry/patch.h"

#include <cmath>
#include <sstream>

namespace catlas {
namespace {

// A finite-difference stencil: derivative ~ sum w_i f(x + off_i * h) / h^order.
struct Stencil {
  int n = 0;
  std::array<double, 6> off{};
  std::array<double, 6> w{};
};

// Stencil steps relative to the parameter range: small enough for 4th-order truncation error ~1e-12,
// large enough that rounding stays ~1e-12 (first derivatives) and ~1e-10 (second derivatives).
constexpr double kFirstStep = 1e-3;
constexpr double kSecondStep = 4e-3;

Stencil firstStencil(double x, const Interval& r, double h) {
  if (x - 2 * h >= r.lo && x + 2 * h <= r.hi) return {4, {-2, -1, 1, 2}, {1.0 / 12, -8.0 / 12, 8.0 / 12, -1.0 / 12}};
  if (x - 2 * h < r.lo) return {5, {0, 1, 2, 3, 4}, {-25.0 / 12, 4.0, -3.0, 4.0 / 3, -0.25}};
  return {5, {0, -1, -2, -3, -4}, {25.0 / 12, -4.0, 3.0, -4.0 / 3, 0.25}};
}

Stencil secondStencil(double x, const Interval& r, double h) {
  if (x - 2 * h >= r.lo && x + 2 * h <= r.hi)
    return {5, {-2, -1, 0, 1, 2}, {-1.0 / 12, 16.0 / 12, -30.0 / 12, 16.0 / 12, -1.0 / 12}};
  const double s = (x - 2 * h < r.lo) ? 1.0 : -1.0;
  return {6, {0, s, 2 * s, 3 * s, 4 * s, 5 * s},
          {45.0 / 12, -154.0 / 12, 214.0 / 12, -156.0 / 12, 61.0 / 12, -10.0 / 12}};
}

double stepFor(const Interval& r, double rel) {
  double len = std::abs(r.length());
  return rel * (len > 0 ? std::min(len, 1.0) : 1.0);
}

// +1 when the interior of r lies towards larger t from t (t nearer the low end), -1 otherwise.
double intoInterior(double t, const Interval& r) { return (t - r.lo <= r.hi - t) ? 1.0 : -1.0; }

Vec3 safeNormalized(const Vec3& v) {
  double n = v.norm();
  return n > 0 ? Vec3(v / n) : Vec3::Zero();
}

}  // namespace

const char* sideName(Side s) {
  switch (s) {
    case Side::V0: return "v=min";
    case Side::U1: return "u=max";
    case Side::V1: return "v=max";
    case Side::U0: return "u=min";
  }
  return "?";
}

std::string describeSide(Side s, const Interval& u, const Interval& v) {
  std::ostringstream os;
  os.precision(6);
  switch (s) {
    case Side::V0: os << "boundary v=" << v.lo << " (u in [" << u.lo << ", " << u.hi << "])"; break;
    case Side::V1: os << "boundary v=" << v.hi << " (u in [" << u.lo << ", " << u.hi << "])"; break;
    case Side::U0: os << "boundary u=" << u.lo << " (v in [" << v.lo << ", " << v.hi << "])"; break;
    case Side::U1: os << "boundary u=" << u.hi << " (v in [" << v.lo << ", " << v.hi << "])"; break;
  }
  return os.str();
}

Patch::Patch(Expression x, Expression y, Expression z, Interval u, Interval v)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), u_(u), v_(v),
      exact_(x_.hasJet() && y_.hasJet() && z_.hasJet()) {
  for (int k = 0; k <= kCoarse; ++k)
    for (int i = 0; i <= kCoarse; ++i)
      coarse_[k * (kCoarse + 1) + i] = point(coarseUV(i, k));
}

Vec3 Patch::point(double u, double v) const { return {x_(u, v), y_(u, v), z_(u, v)}; }

bool Patch::sideIsAPoint(int k, double at, double tol) const {
  const Interval& o = k == 0 ? v_ : u_;
  auto on = [&](double t) { return k == 0 ? point(at, t) : point(t, at); };
  const Vec3 a = on(o.lo), b = on(o.hi), c = on(o.mid());
  return (a - b).norm() < tol && (a - c).norm() < tol;
}

// Exact jet from the three formulas' programs; false when a formula has none or the jet is not finite
// there (sqrt at 0, a pole of the parametrisation's formulas): then the stencils below are used.
bool Patch::exactJet(double u, double v, SurfaceJet& j) const {
  if (!exact_) return false;
  const Jet2 x = x_.jet(u, v), y = y_.jet(u, v), z = z_.jet(u, v);
  j.p = {x.f, y.f, z.f};
  j.su = {x.fu, y.fu, z.fu};
  j.sv = {x.fv, y.fv, z.fv};
  j.suu = {x.fuu, y.fuu, z.fuu};
  j.suv = {x.fuv, y.fuv, z.fuv};
  j.svv = {x.fvv, y.fvv, z.fvv};
  return j.p.allFinite() && j.su.allFinite() && j.sv.allFinite() && j.suu.allFinite() && j.suv.allFinite() &&
         j.svv.allFinite();
}

bool Patch::exactFirst(double u, double v, Vec3& p, Vec3& su, Vec3& sv) const {
  if (!exact_) return false;
  const Jet1 x = x_.jet1(u, v), y = y_.jet1(u, v), z = z_.jet1(u, v);
  p = {x.f, y.f, z.f};
  su = {x.fu, y.fu, z.fu};
  sv = {x.fv, y.fv, z.fv};
  return p.allFinite() && su.allFinite() && sv.allFinite();
}

void Patch::firstDerivatives(double u, double v, Vec3& su, Vec3& sv) const {
  Vec3 p;
  if (!exactFirst(u, v, p, su, sv)) finiteDifferenceFirst(u, v, su, sv);
}

void Patch::pointAndFirstDerivatives(double u, double v, Vec3& p, Vec3& su, Vec3& sv) const {
  if (exactFirst(u, v, p, su, sv)) return;
  p = point(u, v);
  finiteDifferenceFirst(u, v, su, sv);
}

void Patch::finiteDifferenceFirst(double u, double v, Vec3& su, Vec3& sv) const {
  const double hu = stepFor(u_, kFirstStep), hv = stepFor(v_, kFirstStep);
  const Stencil a = firstStencil(u, u_, hu), b = firstStencil(v, v_, hv);
  su.setZero();
  sv.setZero();
  for (int i = 0; i < a.n; ++i) su += a.w[i] * point(u + a.off[i] * hu, v);
  for (int i = 0; i < b.n; ++i) sv += b.w[i] * point(u, v + b.off[i] * hv);
  su /= hu;
  sv /= hv;
}

SurfaceJet Patch::jet(double u, double v) const {
  if (SurfaceJet j; exactJet(u, v, j)) return j;
  return finiteDifferenceJet(u, v);
}

SurfaceJet Patch::finiteDifferenceJet(double u, double v) const {
  SurfaceJet j;
  j.p = point(u, v);
  finiteDifferenceFirst(u, v, j.su, j.sv);
  const double hu = stepFor(u_, kSecondStep), hv = stepFor(v_, kSecondStep);
  const Stencil a = secondStencil(u, u_, hu), b = secondStencil(v, v_, hv);
  j.suu.setZero();
  j.svv.setZero();
  for (int i = 0; i < a.n; ++i) j.suu += a.w[i] * point(u + a.off[i] * hu, v);
  for (int i = 0; i < b.n; ++i) j.svv += b.w[i] * point(u, v + b.off[i] * hv);
  j.suu /= hu * hu;
  j.svv /= hv * hv;
  // Mixed derivative: the product of two first-derivative stencils.
  const Stencil ma = firstStencil(u, u_, hu), mb = firstStencil(v, v_, hv);
  j.suv.setZero();
  for (int i = 0; i < ma.n; ++i)
    for (int k = 0; k < mb.n; ++k) j.suv += ma.w[i] * mb.w[k] * point(u + ma.off[i] * hu, v + mb.off[k] * hv);
  j.suv /= hu * hv;
  return j;
}

Vec3 Patch::normalOf(const SurfaceJet& j, double orientation, double intoU, double intoV) {
  const double scale = std::max({j.su.norm(), j.sv.norm(), 1e-300});
  Vec3 c = j.su.cross(j.sv);
  if (c.norm() > 1e-9 * scale * scale) return orientation * c.normalized();
  // Singular point: s_u (or s_v) vanishes along a collapsed side. Moving into the rectangle by dv,
  // s_u ~ dv * s_uv, so s_u x s_v ~ dv * (s_uv x s_v): the sign of dv (into the interior) matters.
  if (j.su.norm() < j.sv.norm()) c = intoV * j.suv.cross(j.sv);
  else c = intoU * j.su.cross(j.suv);
  return orientation * safeNormalized(c);
}

Vec3 Patch::normal(const SurfaceJet& j, double u, double v) const {
  return normalOf(j, orientation(), intoInterior(u, u_), intoInterior(v, v_));
}

Vec3 Patch::normal(double u, double v) const {
  Vec3 su, sv;
  firstDerivatives(u, v, su, sv);
  return normal(su, sv, u, v);
}

Vec3 Patch::normal(const Vec3& su, const Vec3& sv, double u, double v) const {
  const double scale = std::max({su.norm(), sv.norm(), 1e-300});
  Vec3 c = su.cross(sv);
  if (c.norm() > 1e-9 * scale * scale) return orientation() * c.normalized();
  return normal(jet(u, v), u, v);
}

Interval Patch::sideRange(Side s) const { return (s == Side::V0 || s == Side::V1) ? u_ : v_; }

Vec2 Patch::sidePoint(Side s, double t) const {
  switch (s) {
    case Side::V0: return {t, v_.lo};
    case Side::V1: return {t, v_.hi};
    case Side::U0: return {u_.lo, t};
    case Side::U1: return {u_.hi, t};
  }
  return {t, v_.lo};
}

}  // namespace catlas
