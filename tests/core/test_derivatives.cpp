// Accuracy of Patch's finite-difference derivatives, outward normals and principal curvatures against
// ANALYTIC derivatives of the App. C surfaces, written out by hand below (DESIGN.md: "Accuracy must be
// tested against analytic derivatives; a tolerance that hides a wrong normal is a bug").
//
// Tolerances (stated once, used everywhere):
//   point                  |p - p*|    <= 1e-13 * max(|p*|, 1)
//   first derivatives      |s_u - s_u*| <= 1e-8 * max(|s_u*|, |s_v*|)          (and the same for s_v)
//   second derivatives     |s_uu - s_uu*| <= 1e-6 * max(|s_uu*|, |s_uv*|, |s_vv*|) (and s_uv, s_vv)
//   unit outward normal    |n - n*|    <= 1e-8   (a wrong normal is off by O(1); a tilted one by far more)
//   principal curvatures   |k - k*|    <= 1e-6 * max(|k1*|, |k2*|) * max(1, (0.05 / rho)^2)
//     where rho = min(|s_u*|, |s_v*|) / max(|s_u*|, |s_v*|). Near a collapsed side (a pole, an apex) the
//     curvature across it is a ratio of two quantities that both vanish like rho^2 (-s_uu . n and
//     |s_u|^2), so its conditioning degrades like 1/rho^2; away from such sides rho >= 0.05 and the
//     tolerance is the plain 1e-6. At a pole itself the curvature is reported invalid.
// The points tested are interior ones and points on and near every side of the rectangle: distances
// 0, h/2, 3h/2, 3h and 7h from a side, with h = 1e-3 * min(side length, 1) the first-derivative step, so
// every regime of the stencils is exercised (one-sided for both orders, one-sided for the second order
// only, central). The patches come from the sample files, oriented by the B-rep builder, so the normals
// checked are the outward normals the rest of Contact Atlas uses.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <vector>

#include "geometry/differential.h"
#include "test_helpers.h"

namespace catlas {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPointTol = 1e-13;
constexpr double kFirstTol = 1e-8;
constexpr double kSecondTol = 1e-6;
constexpr double kNormalTol = 1e-8;
constexpr double kCurvatureTol = 1e-6;

// The analytic description of one surface: its jet and its outward unit normal at (u, v).
struct Analytic {
  std::function<SurfaceJet(double, double)> jet;
  std::function<Vec3(double, double)> normal;
};

// x = a cos u sin v, y = a sin u sin v, z = c cos v (a sphere when a = c). With zSign = -1 the z formula
// is -c cos v (Example 3's "lower" f_B0). The outward normal is the gradient of x^2/a^2 + y^2/a^2 + z^2/c^2.
Analytic spheroid(double a, double c, double zSign = 1.0) {
  const double cz = zSign * c;
  Analytic s;
  s.jet = [a, cz](double u, double v) {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    SurfaceJet j;
    j.p = {a * cu * sv, a * su * sv, cz * cv};
    j.su = {-a * su * sv, a * cu * sv, 0};
    j.sv = {a * cu * cv, a * su * cv, -cz * sv};
    j.suu = {-a * cu * sv, -a * su * sv, 0};
    j.suv = {-a * su * cv, a * cu * cv, 0};
    j.svv = {-a * cu * sv, -a * su * sv, -cz * cv};
    return j;
  };
  s.normal = [a, cz](double u, double v) {
    const Vec3 p(a * std::cos(u) * std::sin(v), a * std::sin(u) * std::sin(v), cz * std::cos(v));
    return Vec3(p.x() / (a * a), p.y() / (a * a), p.z() / (cz * cz)).normalized();
  };
  return s;
}

// x = R v cos u, y = R v sin u, z = z0 + k v^2: a paraboloid of revolution z = z0 + (k / R^2) r^2.
// up = +1 when the outward normal points up (+z) on it, -1 when down.
Analytic paraboloid(double R, double z0, double k, double up) {
  Analytic s;
  s.jet = [R, z0, k](double u, double v) {
    const double cu = std::cos(u), su = std::sin(u);
    SurfaceJet j;
    j.p = {R * v * cu, R * v * su, z0 + k * v * v};
    j.su = {-R * v * su, R * v * cu, 0};
    j.sv = {R * cu, R * su, 2 * k * v};
    j.suu = {-R * v * cu, -R * v * su, 0};
    j.suv = {-R * su, R * cu, 0};
    j.svv = {0, 0, 2 * k};
    return j;
  };
  s.normal = [R, k, up](double u, double v) {
    // The graph z = z0 + (k/R^2)(x^2 + y^2): upward normal (-dz/dx, -dz/dy, 1).
    const double c = k / (R * R), x = R * v * std::cos(u), y = R * v * std::sin(u);
    return Vec3(up * Vec3(-2 * c * x, -2 * c * y, 1).normalized());
  };
  return s;
}

// x = rho cos u, y = rho sin u, z = v: a cylinder about the z axis (Example 2's f_B1).
Analytic cylinderZ(double rho) {
  Analytic s;
  s.jet = [rho](double u, double v) {
    const double cu = std::cos(u), su = std::sin(u);
    SurfaceJet j;
    j.p = {rho * cu, rho * su, v};
    j.su = {-rho * su, rho * cu, 0};
    j.sv = {0, 0, 1};
    j.suu = {-rho * cu, -rho * su, 0};
    j.suv = Vec3::Zero();
    j.svv = Vec3::Zero();
    return j;
  };
  s.normal = [](double u, double) { return Vec3(std::cos(u), std::sin(u), 0); };
  return s;
}

// x = v, y = cos u, z = sin u: the unit cylinder along x of samples/cylinder_on_slab.
Analytic cylinderX() {
  Analytic s;
  s.jet = [](double u, double v) {
    const double cu = std::cos(u), su = std::sin(u);
    SurfaceJet j;
    j.p = {v, cu, su};
    j.su = {0, -su, cu};
    j.sv = {1, 0, 0};
    j.suu = {0, -cu, -su};
    j.suv = Vec3::Zero();
    j.svv = Vec3::Zero();
    return j;
  };
  s.normal = [](double u, double) { return Vec3(0, std::cos(u), std::sin(u)); };
  return s;
}

// Example 2's f_A1: x = v sin u, y = 0, z = 1.25 v cos u (a half disc fanned from the origin; its side
// v = 0 collapses to the centre, a singular point of the parametrisation on a planar face).
Analytic halfDiscY() {
  Analytic s;
  s.jet = [](double u, double v) {
    const double cu = std::cos(u), su = std::sin(u);
    SurfaceJet j;
    j.p = {v * su, 0, 1.25 * v * cu};
    j.su = {v * cu, 0, -1.25 * v * su};
    j.sv = {su, 0, 1.25 * cu};
    j.suu = {-v * su, 0, -1.25 * v * cu};
    j.suv = {cu, 0, -1.25 * su};
    j.svv = Vec3::Zero();
    return j;
  };
  s.normal = [](double, double) { return Vec3(0, -1, 0); };
  return s;
}

const Patch& patchOf(const Object& o, const std::string& face, int k = 0) {
  const std::optional<ElementRef> r = o.findElement(face);
  EXPECT_TRUE(r.has_value()) << face;
  return o.patches.at(o.faces.at(r->index).patches.at(k));
}

// Parameters at the distances from both ends of r that exercise every stencil regime, plus interior ones.
std::vector<double> probeParameters(const Interval& r) {
  const double h = 1e-3 * std::min(r.length(), 1.0);
  std::vector<double> t;
  for (double d : {0.0, 0.5 * h, 1.5 * h, 3.0 * h, 7.0 * h}) {
    t.push_back(r.lo + d);
    t.push_back(r.hi - d);
  }
  for (double f : {0.23, 0.5, 0.77}) t.push_back(r.lo + f * r.length());
  return t;
}

std::string at(const std::string& what, double u, double v) {
  std::ostringstream os;
  os.precision(17);
  os << what << " at u=" << u << ", v=" << v;
  return os.str();
}

// Checks point, derivatives and outward normal on every probe point of the patch, on both paths (the
// exact jets of the formulas' programs and the finite-difference stencils); returns the count.
int expectMatches(const Patch& patch, const Analytic& exact, const std::string& name) {
  EXPECT_TRUE(patch.exactDerivatives()) << name << ": the App. C formulas are in the JetProgram subset";
  int n = 0;
  for (double u : probeParameters(patch.u()))
    for (double v : probeParameters(patch.v()))
      for (bool finiteDifferences : {false, true}) {
      const SCOPED_TRACE(at(name + (finiteDifferences ? " (finite differences)" : " (exact)"), u, v));
      const SurfaceJet e = exact.jet(u, v);
      const SurfaceJet j = finiteDifferences ? patch.finiteDifferenceJet(u, v) : patch.jet(u, v);
      const double s1 = std::max(e.su.norm(), e.sv.norm());
      const double s2 = std::max({e.suu.norm(), e.suv.norm(), e.svv.norm()});
      EXPECT_GT(s1, 0.0);
      EXPECT_GT(s2, 0.0);
      EXPECT_LE((j.p - e.p).norm(), kPointTol * std::max(e.p.norm(), 1.0));
      EXPECT_LE((j.su - e.su).norm(), kFirstTol * s1) << "s_u " << j.su.transpose() << " vs " << e.su.transpose();
      EXPECT_LE((j.sv - e.sv).norm(), kFirstTol * s1) << "s_v " << j.sv.transpose() << " vs " << e.sv.transpose();
      EXPECT_LE((j.suu - e.suu).norm(), kSecondTol * s2) << "s_uu " << j.suu.transpose() << " vs " << e.suu.transpose();
      EXPECT_LE((j.suv - e.suv).norm(), kSecondTol * s2) << "s_uv " << j.suv.transpose() << " vs " << e.suv.transpose();
      EXPECT_LE((j.svv - e.svv).norm(), kSecondTol * s2) << "s_vv " << j.svv.transpose() << " vs " << e.svv.transpose();
      // firstDerivatives (used by Newton steps) must agree with the jet's.
      Vec3 su, sv;
      patch.firstDerivatives(u, v, su, sv);
      EXPECT_LE((su - e.su).norm(), kFirstTol * s1);
      EXPECT_LE((sv - e.sv).norm(), kFirstTol * s1);
      const Vec3 nExact = exact.normal(u, v);
      const Vec3 nFd = patch.normal(u, v);
      EXPECT_LE((nFd - nExact).norm(), kNormalTol) << "normal " << nFd.transpose() << " vs " << nExact.transpose();
      EXPECT_LE((patch.normal(j, u, v) - nExact).norm(), kNormalTol);
      ++n;
    }
  return n;
}

// ---------------------------------------------------------------------------------------------------
// Derivatives and normals, face by face.

TEST(Derivatives, Example1ObjectA) {
  const Scene s = test::loadSample("example1");
  // fA0: (1.5 v cos u, 1.5 v sin u, 2 - 2 v^2), the upper cap (outward up); fA1: z = 2 v^2 - 2 (down).
  EXPECT_EQ(expectMatches(patchOf(s.a, "fA0"), paraboloid(1.5, 2, -2, +1), "fA0"), 2 * 169);
  expectMatches(patchOf(s.a, "fA1"), paraboloid(1.5, -2, 2, -1), "fA1");
}

TEST(Derivatives, Example1ObjectB) {
  const Scene s = test::loadSample("example1");
  // fB0: the concave dish on top (outward up), fB1: sphere of radius 4 over v in [7pi/24, pi/2] (both
  // v sides are rims: one-sided stencils on both), fB2: the convex paraboloid underneath (outward down).
  expectMatches(patchOf(s.b, "fB0"), paraboloid(3.1734, -1.56495, 4, +1), "fB0");
  expectMatches(patchOf(s.b, "fB1"), spheroid(4, 4), "fB1");
  expectMatches(patchOf(s.b, "fB2"), paraboloid(4, -4, 4, -1), "fB2");
}

TEST(Derivatives, Example2) {
  const Scene s = test::loadSample("example2");
  // fA0: the ellipsoid (2 cos u sin v, 2 sin u sin v, 2.5 cos v) with poles on both v sides.
  expectMatches(patchOf(s.a, "fA0"), spheroid(2, 2.5), "fA0");
  expectMatches(patchOf(s.a, "fA1"), halfDiscY(), "fA1");
  // B: the cylinder of radius 3 (v in [-3, 5] after the fix) and the two paraboloids.
  expectMatches(patchOf(s.b, "fB1"), cylinderZ(3), "fB1");
  expectMatches(patchOf(s.b, "fB0"), paraboloid(3, 2, 3, +1), "fB0");
  expectMatches(patchOf(s.b, "fB2"), paraboloid(3, 0, -3, -1), "fB2");
}

TEST(Derivatives, Example3UpperAndLowerFB0) {
  const Scene s = test::loadSample("example3");
  // Upper f_B0: sphere radius 3, u in [0, 3pi/2] (the notch's side u = 3pi/2 is an edge), v in [0, pi/2].
  const Patch& upper = patchOf(s.b, "fB0", 0);
  EXPECT_NEAR(upper.u().hi, 1.5 * kPi, 1e-15);
  expectMatches(upper, spheroid(3, 3), "upper fB0");
  // Lower f_B0: z = -3 cos v, u in [0, 2pi].
  expectMatches(patchOf(s.b, "fB0", 1), spheroid(3, 3, -1), "lower fB0");
  // A's spherical face, radius 2, over a quarter of the upper hemisphere.
  expectMatches(patchOf(s.a, "fA0"), spheroid(2, 2), "fA0");
}

TEST(Derivatives, UnitCylinderAlongX) {
  const Scene s = test::loadSample("cylinder_on_slab");
  expectMatches(patchOf(s.a, "fA0"), cylinderX(), "cylinder fA0");
}

// ---------------------------------------------------------------------------------------------------
// Normals at poles and other collapsed sides: the limit from the interior, on both v sides.

TEST(Normals, PolesOfTheEllipsoid) {
  const Scene s = test::loadSample("example2");
  const Patch& p = patchOf(s.a, "fA0");
  for (double u : {0.0, 0.3, kPi / 4, kPi / 2}) {
    const SCOPED_TRACE(at("ellipsoid pole", u, 0));
    // North pole (v = 0, the low side) and south pole (v = pi, the high side).
    EXPECT_LE((p.normal(u, 0) - Vec3(0, 0, 1)).norm(), kNormalTol) << p.normal(u, 0).transpose();
    EXPECT_LE((p.normal(u, kPi) - Vec3(0, 0, -1)).norm(), kNormalTol) << p.normal(u, kPi).transpose();
    // Continuity: just inside the rectangle the normal is the analytic one and close to the limit.
    const Analytic e = spheroid(2, 2.5);
    for (double v : {1e-6, 1e-4, kPi - 1e-4, kPi - 1e-6}) {
      EXPECT_LE((p.normal(u, v) - e.normal(u, v)).norm(), 1e-6) << v;  // |s_u| ~ 2v: FD error ~1e-13/v
      EXPECT_GT(p.normal(u, v).dot(p.normal(u, v < 1 ? 0 : kPi)), 0.999) << v;
    }
  }
  // At the pole the curvature is not defined from this parametrisation: reported as invalid.
  EXPECT_FALSE(principalCurvatures(p, 0.3, 0).valid);
  EXPECT_FALSE(principalCurvatures(p, 0.3, kPi).valid);
}

TEST(Normals, PolesOfTheUnitSphere) {
  const Scene s = test::loadSample("sphere_on_slab");
  const Patch& p = patchOf(s.a, "fA0");
  for (double u : {0.0, 1.0, kPi, 2 * kPi}) {
    EXPECT_LE((p.normal(u, 0) - Vec3(0, 0, 1)).norm(), kNormalTol) << u;
    EXPECT_LE((p.normal(u, kPi) - Vec3(0, 0, -1)).norm(), kNormalTol) << u;
  }
}

TEST(Normals, ApexesOfTheParaboloids) {
  const Scene s1 = test::loadSample("example1");
  for (double u : {0.0, 2.0, 2 * kPi}) {
    EXPECT_LE((patchOf(s1.a, "fA0").normal(u, 0) - Vec3(0, 0, 1)).norm(), kNormalTol);
    EXPECT_LE((patchOf(s1.a, "fA1").normal(u, 0) - Vec3(0, 0, -1)).norm(), kNormalTol);
    EXPECT_LE((patchOf(s1.b, "fB0").normal(u, 0) - Vec3(0, 0, 1)).norm(), kNormalTol);
    EXPECT_LE((patchOf(s1.b, "fB2").normal(u, 0) - Vec3(0, 0, -1)).norm(), kNormalTol);
  }
  // Example 3's lower f_B0 has its pole (0, 0, -3) at v = 0.
  const Scene s3 = test::loadSample("example3");
  EXPECT_LE((patchOf(s3.b, "fB0", 1).normal(0.7, 0) - Vec3(0, 0, -1)).norm(), kNormalTol);
  EXPECT_LE((patchOf(s3.b, "fB0", 0).normal(0.7, 0) - Vec3(0, 0, 1)).norm(), kNormalTol);
}

TEST(Normals, StaticNormalOfTakesTheSideIntoAccount) {
  // The same singular jet gives opposite limits from the two sides of the collapsed boundary.
  const SurfaceJet south = spheroid(1, 1).jet(0.5, kPi);
  const Vec3 fromBelow = Patch::normalOf(south, 1.0, 1.0, -1.0), fromAbove = Patch::normalOf(south, 1.0, 1.0, 1.0);
  EXPECT_NEAR(fromBelow.dot(fromAbove), -1.0, 1e-12);
  // s_u x s_v just inside (v < pi) points the way of the limit taken with intoV = -1.
  const SurfaceJet inside = spheroid(1, 1).jet(0.5, kPi - 1e-3);
  EXPECT_GT(inside.su.cross(inside.sv).normalized().dot(fromBelow), 0.999);
}

// ---------------------------------------------------------------------------------------------------
// Principal curvatures (positive = convex: bending away from the outward normal).

void expectCurvatures(const Patch& p, double u, double v, double k1, double k2, const std::string& what) {
  const SCOPED_TRACE(at(what, u, v));
  const PrincipalCurvatures pc = principalCurvatures(p, u, v);
  ASSERT_TRUE(pc.valid);
  Vec3 su, sv;
  p.firstDerivatives(u, v, su, sv);
  const double rho = std::min(su.norm(), sv.norm()) / std::max(su.norm(), sv.norm());
  const double tol = kCurvatureTol * std::max(std::abs(k1), std::abs(k2)) * std::max(1.0, std::pow(0.05 / rho, 2));
  EXPECT_NEAR(pc.k1, k1, tol);
  EXPECT_NEAR(pc.k2, k2, tol);
  EXPECT_LE(pc.k1, pc.k2);
  // Principal directions are unit tangents.
  const Vec3 n = p.normal(u, v);
  EXPECT_NEAR(pc.d1.norm(), 1.0, 1e-12);
  EXPECT_NEAR(pc.d2.norm(), 1.0, 1e-12);
  EXPECT_NEAR(pc.d1.dot(n), 0.0, 1e-9);
  EXPECT_NEAR(pc.d2.dot(n), 0.0, 1e-9);
}

// Every probe point off the collapsed sides (where the curvature is undefined) of the patch.
template <typename F>
void forProbes(const Patch& p, F f, bool skipVlo = false, bool skipVhi = false) {
  for (double u : probeParameters(p.u()))
    for (double v : probeParameters(p.v())) {
      if ((skipVlo && v == p.v().lo) || (skipVhi && v == p.v().hi)) continue;
      f(u, v);
    }
}

TEST(Curvatures, SpheresAreConvexWithOneOverR) {
  const Scene s1 = test::loadSample("example1");
  const Patch& band = patchOf(s1.b, "fB1");  // radius 4, both v sides are rims
  forProbes(band, [&](double u, double v) { expectCurvatures(band, u, v, 0.25, 0.25, "fB1 radius 4"); });
  const Scene s3 = test::loadSample("example3");
  for (int k : {0, 1}) {
    const Patch& p = patchOf(s3.b, "fB0", k);  // radius 3; v = 0 is the pole
    forProbes(p, [&](double u, double v) { expectCurvatures(p, u, v, 1.0 / 3, 1.0 / 3, "fB0 radius 3"); }, true);
  }
  const Scene unit = test::loadSample("sphere_on_slab");
  const Patch& p = patchOf(unit.a, "fA0");
  forProbes(p, [&](double u, double v) { expectCurvatures(p, u, v, 1, 1, "unit sphere"); }, true, true);
}

TEST(Curvatures, CylindersHaveZeroAndOneOverR) {
  const Scene c = test::loadSample("cylinder_on_slab");
  const Patch& unit = patchOf(c.a, "fA0");
  forProbes(unit, [&](double u, double v) {
    expectCurvatures(unit, u, v, 0, 1, "unit cylinder");
    // The zero curvature runs along the axis (x), the other around it.
    EXPECT_NEAR(std::abs(principalCurvatures(unit, u, v).d1.x()), 1.0, 1e-9);
  });
  const Scene s2 = test::loadSample("example2");
  const Patch& b1 = patchOf(s2.b, "fB1");
  forProbes(b1, [&](double u, double v) { expectCurvatures(b1, u, v, 0, 1.0 / 3, "fB1 radius 3"); });
}

// Paraboloid of revolution z = z0 + c r^2: meridian curvature 2c / (1 + 4c^2 r^2)^(3/2), parallel
// curvature 2c / (1 + 4c^2 r^2)^(1/2); both 2c at the apex. sign = +1 for a convex face, -1 for a
// concave one (the dish whose outward normal points into its hollow).
void expectParaboloidCurvatures(const Patch& p, double R, double k, double sign, const std::string& what) {
  const double c = std::abs(k) / (R * R);
  forProbes(p, [&](double u, double v) {
    const double r = R * v, q = 1 + 4 * c * c * r * r;
    const double km = sign * 2 * c / std::pow(q, 1.5), kp = sign * 2 * c / std::sqrt(q);
    expectCurvatures(p, u, v, std::min(km, kp), std::max(km, kp), what);
  }, true);
}

TEST(Curvatures, ParaboloidsOffTheApex) {
  const Scene s1 = test::loadSample("example1");
  expectParaboloidCurvatures(patchOf(s1.a, "fA0"), 1.5, -2, +1, "fA0 lens cap");
  expectParaboloidCurvatures(patchOf(s1.a, "fA1"), 1.5, 2, +1, "fA1 lens cap");
  expectParaboloidCurvatures(patchOf(s1.b, "fB0"), 3.1734, 4, -1, "fB0 dish");
  expectParaboloidCurvatures(patchOf(s1.b, "fB2"), 4, 4, +1, "fB2 bottom");
  const Scene s2 = test::loadSample("example2");
  expectParaboloidCurvatures(patchOf(s2.b, "fB0"), 3, 3, -1, "Example 2 fB0 dish");
}

TEST(Curvatures, ConcaveDishAtItsApex) {
  // Example 1's f_B0 is z = 4 v^2 - 1.56495 with r = 3.1734 v, i.e. z = c r^2 + z0 with c = 4 / 3.1734^2:
  // curvature 2c at the apex, NEGATIVE here because the outward normal (up) points into the hollow.
  const Scene s = test::loadSample("example1");
  const Patch& p = patchOf(s.b, "fB0");
  const double c = 4 / (3.1734 * 3.1734);
  // The apex is a collapsed side (v = 0): the curvature in every direction through it is the normal
  // curvature along s_v(u, 0), which points in the direction u. The apex is an umbilic: all equal -2c.
  for (double u : {0.0, 0.4, 1.9, kPi, 5.0, 2 * kPi}) {
    const SurfaceJet j = p.jet(u, 0);
    const Vec3 n = p.normal(j, u, 0);
    EXPECT_LE((n - Vec3(0, 0, 1)).norm(), kNormalTol);
    EXPECT_NEAR(normalCurvature(j, n, 0, 1), -2 * c, kCurvatureTol * 2 * c) << u;
  }
  // Approaching the apex the principal curvatures tend to -2c from the exact formula's side.
  const PrincipalCurvatures near = principalCurvatures(p, 0.4, 1e-2);
  ASSERT_TRUE(near.valid);
  EXPECT_LT(near.k2, 0);
  EXPECT_NEAR(near.k1, -2 * c, 2e-3 * 2 * c);
  EXPECT_NEAR(near.k2, -2 * c, 2e-3 * 2 * c);
  // And the convex lens cap fA0 (z = 2 - (8/9) r^2) has +2c = +16/9 at its apex, by the same route.
  const Patch& a = patchOf(s.a, "fA0");
  const SurfaceJet ja = a.jet(1.0, 0);
  EXPECT_NEAR(normalCurvature(ja, a.normal(ja, 1.0, 0), 0, 1), 16.0 / 9, kCurvatureTol * 16 / 9);
}

TEST(Curvatures, EllipsoidOfExample2) {
  // Spheroid with equatorial semi-axis a = 2, polar c = 2.5, polar angle v: meridian curvature
  // a c / (a^2 cos^2 v + c^2 sin^2 v)^(3/2), parallel curvature c / (a sqrt(a^2 cos^2 v + c^2 sin^2 v)).
  const Scene s = test::loadSample("example2");
  const Patch& p = patchOf(s.a, "fA0");
  const double a = 2, c = 2.5;
  forProbes(p, [&](double u, double v) {
    const double w = a * a * std::cos(v) * std::cos(v) + c * c * std::sin(v) * std::sin(v);
    const double km = a * c / std::pow(w, 1.5), kp = c / (a * std::sqrt(w));
    expectCurvatures(p, u, v, std::min(km, kp), std::max(km, kp), "ellipsoid fA0");
  }, true, true);
}

}  // namespace
}  // namespace catlas
