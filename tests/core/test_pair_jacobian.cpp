// The pair solver's analytic Jacobian (from the elements' second derivatives) against central
// differences of its own residual, for every kind of element pair the solver meets: face-face (both
// phases), edge-face, face-edge, edge-edge, vertex-face and face-vertex, on curved faces of the paper's
// Example 1 (paraboloid caps) and the sphere, with A posed off the identity so the rotation is in play.
// Tolerance: 1e-6 of the Jacobian's largest entry (the differences' truncation and rounding error at a
// step of 1e-6 of the range is ~1e-9 relative, a wrong term is O(1)).
#include <gtest/gtest.h>

#include "contact/pair_solver.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose tiltedPose() {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(0.4, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  p.translation() = Vec3(0.2, -0.1, 0.7);
  return p;
}

void expectAgree(const Feature& a, const Feature& b, std::array<double, 2> xa, std::array<double, 2> xb,
                 const std::string& what) {
  for (bool distanceOnly : {true, false}) {
    const PairJacobians j = pairJacobians(a, b, xa.data(), xb.data(), distanceOnly);
    ASSERT_GT(j.analytic.size(), 0) << what << ": no analytic Jacobian";
    ASSERT_EQ(j.analytic.rows(), j.differenced.rows()) << what;
    ASSERT_EQ(j.analytic.cols(), j.differenced.cols()) << what;
    const double scale = std::max(1.0, j.differenced.cwiseAbs().maxCoeff());
    EXPECT_LE((j.analytic - j.differenced).cwiseAbs().maxCoeff(), 1e-6 * scale)
        << what << (distanceOnly ? " (distance)" : " (gap)") << "\nanalytic\n"
        << j.analytic << "\ndifferenced\n"
        << j.differenced;
  }
}

int faceNamed(const Object& o, const std::string& name) {
  for (int f = 0; f < int(o.faces.size()); ++f)
    if (o.faces[f].name == name) return f;
  return -1;
}

TEST(PairJacobian, CurvedFacesEdgesAndVerticesOfExampleOne) {
  const Scene s = test::loadSample("example1");
  const Pose pose = tiltedPose();
  const int capA = s.a.faces[faceNamed(s.a, "fA1")].patches.front();
  const Feature fa = Feature::face(s.a, capA, pose);
  const Feature ea = Feature::edgePiece(s.a, 0, 0, pose);
  for (int pb = 0; pb < int(s.b.patches.size()); ++pb) {
    const Feature fb = Feature::face(s.b, pb, Pose::Identity());
    const Interval u = fb.range(0), v = fb.range(1);
    const std::array<double, 2> xb{u.lo + 0.37 * u.length(), v.lo + 0.61 * v.length()};
    const std::string name = s.b.faces[s.b.patchFace[pb]].name;
    expectAgree(fa, fb, {1.1, 0.45}, xb, "fA1-" + name);
    expectAgree(ea, fb, {2.3, 0}, xb, "eA0-" + name);
    expectAgree(fb, fa, xb, {1.1, 0.45}, name + " (as A)-fA1");  // A a face, B an edge below
  }
  for (int eb = 0; eb < int(s.b.edges.size()); ++eb) {
    const Feature fe = Feature::edgePiece(s.b, eb, 0, Pose::Identity());
    const double t = fe.range(0).lo + 0.3 * fe.range(0).length();
    expectAgree(fa, fe, {1.1, 0.45}, {t, 0}, "fA1-eB" + std::to_string(eb));
    expectAgree(ea, fe, {2.3, 0}, {t, 0}, "eA0-eB" + std::to_string(eb));
  }
  for (int vb = 0; vb < int(s.b.vertices.size()); ++vb)
    expectAgree(fa, Feature::vertex(s.b, vb, Pose::Identity()), {1.1, 0.45}, {0, 0}, "fA1-vB" + std::to_string(vb));
}

TEST(PairJacobian, SphereAgainstTheSlabAndItsEdges) {
  const Scene s = test::loadSample("sphere_on_slab");
  const Pose pose = tiltedPose();
  const Feature sphere = Feature::face(s.a, 0, pose);
  const Interval u = sphere.range(0), v = sphere.range(1);
  const std::array<double, 2> xa{u.lo + 0.3 * u.length(), v.lo + 0.7 * v.length()};
  for (int pb = 0; pb < int(s.b.patches.size()); ++pb) {
    const Feature fb = Feature::face(s.b, pb, Pose::Identity());
    const std::array<double, 2> xb{fb.range(0).mid(), fb.range(1).lo + 0.2 * fb.range(1).length()};
    expectAgree(sphere, fb, xa, xb, "sphere-patch" + std::to_string(pb));
  }
  for (int eb = 0; eb < int(s.b.edges.size()); ++eb) {
    const Feature fe = Feature::edgePiece(s.b, eb, 0, Pose::Identity());
    expectAgree(sphere, fe, xa, {fe.range(0).mid(), 0}, "sphere-eB" + std::to_string(eb));
  }
  for (int vb = 0; vb < int(s.b.vertices.size()); ++vb)
    expectAgree(Feature::vertex(s.b, vb, Pose::Identity()), sphere, {0, 0}, xa, "vB-sphere (B as A)");
}

// At a pole of a curved face the normal is a limit with no derivative: the gap phase must fall back to
// differences. The closest-point phase needs points and first derivatives only, which the pole has.
TEST(PairJacobian, AtTheSpheresPoleOnlyTheClosestPointPhaseIsAnalytic) {
  const Scene s = test::loadSample("sphere_on_slab");
  const Feature sphere = Feature::face(s.a, 0, Pose::Identity());
  const Feature floor = Feature::face(s.b, 0, Pose::Identity());
  int across = -1;
  for (double vPole : {sphere.range(1).lo, sphere.range(1).hi}) {
    const std::array<double, 2> xa{sphere.range(0).mid(), vPole};
    if (!sphere.atPole(xa.data(), across)) continue;
    const std::array<double, 2> xb{floor.range(0).mid(), floor.range(1).mid()};
    EXPECT_EQ(pairJacobians(sphere, floor, xa.data(), xb.data(), false).analytic.size(), 0);
    const PairJacobians closest = pairJacobians(sphere, floor, xa.data(), xb.data(), true);
    ASSERT_EQ(closest.analytic.rows(), 3);
    EXPECT_LE((closest.analytic - closest.differenced).cwiseAbs().maxCoeff(), 1e-6);
    return;
  }
  GTEST_SKIP() << "the sphere's parametrisation has no pole on a v side";
}

// Example 3's quarter discs are polar patches with a pole at the centre, where the corner contacts
// are. A planar face's normal is constant, so its derivatives there are zero and the Jacobian is
// analytic. (Central differences straddle the pole, where s_u x s_v and so the normal flip sign:
// only the tangential-gap rows, which do not change with the normal's sign, can be compared.)
TEST(PairJacobian, APlanarDiscAtItsPoleHasAnAnalyticJacobianWithAConstantNormal) {
  const Scene s = test::loadSample("example3");
  const Pose pose = tiltedPose();
  const int discA = s.a.faces[faceNamed(s.a, "fA3")].patches.front();
  const int discB = s.b.faces[faceNamed(s.b, "fB3")].patches.front();
  const Feature fa = Feature::face(s.a, discA, pose), fb = Feature::face(s.b, discB, Pose::Identity());
  const std::array<double, 2> pole{fa.range(0).mid(), 0.0};  // v = 0: the disc's centre
  int across = -1;
  ASSERT_TRUE(fa.atPole(pole.data(), across));
  const std::array<double, 2> xb{0.4, 1.3};
  const PairJacobians j = pairJacobians(fa, fb, pole.data(), xb.data(), false);
  ASSERT_EQ(j.analytic.rows(), 6);
  EXPECT_LE((j.analytic.topRows(3) - j.differenced.topRows(3)).cwiseAbs().maxCoeff(), 1e-6)
      << "analytic\n" << j.analytic << "\ndifferenced\n" << j.differenced;
  EXPECT_EQ(j.analytic.bottomRows(3).cwiseAbs().maxCoeff(), 0.0);
  const PairJacobians closest = pairJacobians(fa, fb, pole.data(), xb.data(), true);
  EXPECT_LE((closest.analytic - closest.differenced).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace catlas
