// Line contacts whose line is B's (a straight edge of B, a ruling of B's curved face) under a planar
// face of A: compliant steps must keep them. The conditions place two points of B's line under A's
// face; those points have to lie on the part of the line that A's face covers.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/analyse.h"
#include "motion/compliant_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose turned(const Pose& p, const Vec3& rotation, const Vec3& pivot) {
  Twist t;
  t.rotation = rotation;
  t.pivot = pivot;
  return applyTwist(p, t);
}

void expectCompliant(const ContactModel& m, const ContactFormation& cf, const Pose& from, const Pose& target,
                     const char* what) {
  const Analysis at = analyse(m, from);
  const StepResult s = compliantStep(m, cf, target, &at);
  EXPECT_TRUE(s.ok) << what << ": " << (s.analysis.penetration ? "penetration" : s.analysis.cf.text(m.a(), m.b()));
}

TEST(LineConditions, CubeFaceAcrossTheSlabsEdgeSlidesAndTurnsOnIt) {
  // The unit cube tipped 30 degrees about y, its bottom face's middle line on the slab's edge at
  // x = 5, z = 0 (10 long: B's line runs far beyond A's face).
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel m(s.a, s.b, s.tolerance);
  const double th = M_PI / 6;
  const Pose pose = poseFromVector({5 + 0.5 * std::sin(th), 0, 0.5 * std::cos(th), 0, th, 0});
  const Analysis an = analyse(m, pose);
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA1-L-eB1,1)}");
  const ContactFormation& cf = an.cf;
  Pose along = pose;
  along.translation().y() += 0.1;
  expectCompliant(m, cf, pose, along, "slid along the edge");
  expectCompliant(m, cf, pose, turned(pose, Vec3(0, 0.05, 0), Vec3(5, 0, 0)), "turned about the edge");
  expectCompliant(m, cf, pose, turned(pose, Vec3(0, 0, 0.1), Vec3(5, 0, 0)), "turned about the face's normal");
  Pose lifted = pose;
  lifted.translation().z() += 0.01;
  expectCompliant(m, cf, pose, lifted, "lifted off and put back");
}

TEST(LineConditions, CubeFaceOnACylinderSlidesAlongAndRollsOverIt) {
  // The cube's bottom face (z = -0.5) on the top ruling of a cylinder of radius 1 lying along x, the
  // cube turned 0.4 about z and off the middle (A's frame far from B's).
  const Scene s = loadSceneFile(std::string(CATLAS_FIXTURES_DIR) + "/cube_on_cylinder.scene.yaml");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose pose = poseFromVector({1.2, 0, 1.5, 0, 0, 0.4});
  const Analysis an = analyse(m, pose);
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA1-L-fB0,1)}");
  const ContactFormation& cf = an.cf;
  Pose along = pose;
  along.translation().x() += 0.2;
  expectCompliant(m, cf, pose, along, "slid along the ruling");
  expectCompliant(m, cf, pose, turned(pose, Vec3(0, 0, 0.1), Vec3(1.2, 0, 1)), "turned about the normal");
  expectCompliant(m, cf, pose, turned(pose, Vec3(0.1, 0, 0), Vec3(1.2, 0, 1)), "rolled onto the next ruling");
  // Rolled: the contact is still a segment of a ruling, now at the angle rolled.
  const StepResult rolled = compliantStep(m, cf, turned(pose, Vec3(0.1, 0, 0), Vec3(1.2, 0, 1)), &an);
  ASSERT_TRUE(rolled.ok);
  ASSERT_EQ(rolled.analysis.regions.size(), 1u);
  for (const Vec3& q : rolled.analysis.regions[0].points) EXPECT_NEAR(std::hypot(q.y(), q.z()), 1.0, 1e-4);
}

TEST(LineConditions, AContactShorterThanTheSampleSpacingAtARulingsEndIsKept) {
  // The cube's face over the end of the cylinder: it touches the top ruling along its last 0.043,
  // a third of the spacing of the 33 samples along the ruling (4 / 32).
  const Scene s = loadSceneFile(std::string(CATLAS_FIXTURES_DIR) + "/cube_on_cylinder.scene.yaml");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose pose = poseFromVector({2.45, 0.1, 1.5, 0, 0, 0.3});
  const Analysis an = analyse(m, pose);
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA1-L-fB0,1)}");
  Pose back = pose;
  back.translation().x() -= 0.02;
  expectCompliant(m, an.cf, pose, back, "slid back onto the cylinder");
  expectCompliant(m, an.cf, pose, turned(pose, Vec3(0, 0, 0.05), Vec3(1.98, 0, 1)), "turned about the normal");
}

TEST(LineConditions, AHalfDiscUnderExample2sLowerRimSlidesAndTurnsUnderIt) {
  // Example 2's planar half-disc fA1 facing up in the plane of the lower rim eB1 (z = -3), under part
  // of the rim: a planar curved edge of B lying in A's plane (PL), held by three points of B's edge.
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose pose = poseFromVector({2.2, 0.3, -3, -M_PI / 2, 0, 0});
  const Analysis an = analyse(m, pose);
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA1-PL-eB1,1)}");
  Pose slid = pose;
  slid.translation() += Vec3(0.1, -0.1, 0);
  expectCompliant(m, an.cf, pose, slid, "slid under the rim");
  expectCompliant(m, an.cf, pose, turned(pose, Vec3(0, 0, 0.1), Vec3(3, 0, -3)), "turned about the vertical");
}

}  // namespace
}  // namespace catlas
