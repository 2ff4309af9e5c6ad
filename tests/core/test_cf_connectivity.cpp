// CF-connectivity (Alg. 1's "is this configuration in a node's region?"): the screw interpolation it
// falls back on, and a pair of Example 2 configurations only the screw way joins.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/analyse.h"
#include "motion/compliant_motion.h"
#include "motion/step_size.h"
#include "motion/transition_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose turnAbout(const Vec3& axis, const Vec3& through, double angle) {
  Pose t = Pose::Identity();
  t.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  t.translation() = through - t.linear() * through;
  return t;
}

TEST(CfConnectivity, TheScrewBetweenTwoPosesTurnedAboutAnAxisFollowsTheTurn) {
  const Vec3 axis(0.2, -0.1, 1), through(1, 2, 0);
  const Pose a = poseFromVector({3, 2.5, 1, 0.3, -0.2, 0.5});
  const Pose b = turnAbout(axis, through, 2.5) * a;
  EXPECT_TRUE(screwBetween(a, b, 0).isApprox(a, 1e-12));
  EXPECT_TRUE(screwBetween(a, b, 1).isApprox(b, 1e-9));
  for (double t : {0.25, 0.5, 0.75}) {
    // Exactly the turn by t of the angle: every point of A on its circle round the axis.
    EXPECT_TRUE(screwBetween(a, b, t).isApprox(turnAbout(axis, through, 2.5 * t) * a, 1e-9)) << t;
  }
  // The straight interpolation cuts across: its midpoint's origin is nearer the axis.
  const auto distToAxis = [&](const Pose& p) {
    const Vec3 d = p.translation() - through, u = axis.normalized();
    return (d - d.dot(u) * u).norm();
  };
  EXPECT_NEAR(distToAxis(screwBetween(a, b, 0.5)), distToAxis(a), 1e-9);
  EXPECT_LT(distToAxis(poseBetween(a, b, 0.5)), 0.5 * distToAxis(a));
}

TEST(CfConnectivity, TheScrewDoesNotDependOnTheFrame) {
  const Pose a = poseFromVector({0.5, -1, 2, 1.0, 0.4, -0.3}), b = poseFromVector({-2, 0.3, 1, -0.6, 1.2, 0.9});
  const Pose c = poseFromVector({4, -3, 2, 0.7, -0.7, 0.2});
  for (double t : {0.3, 0.6}) EXPECT_TRUE((c * screwBetween(a, b, t)).isApprox(screwBetween(c * a, c * b, t), 1e-9));
}

TEST(CfConnectivity, AScrewStepIsAtMostOneStep) {
  const Pose a = poseFromVector({3, 0, 1, 0, 0, 0});
  const Pose b = turnAbout(Vec3::UnitZ(), Vec3::Zero(), 3.0) * a;  // half round, origin 3 from the axis
  const StepSize step{0.1309, 0.12};
  const Pose q = screwToward(a, b, step);
  EXPECT_LE(stepDistance(a, q, step), 1.0 + 1e-9);
  EXPECT_GT(stepDistance(a, q, step), 0.5);
  EXPECT_TRUE(screwToward(q, q, step).isApprox(q));
}

// Example 2: the quarter ellipsoid's edge eA0, near its pole, on the dish's rim eB0 at one point of the
// rim, A inside the dish (first) and swung out over the rim (second). The straight way and obstacle
// tracing fail between them (A's body meets the dish or the wall on the way); the screw between them
// swings A over the rim with the contact kept.
TEST(CfConnectivity, Example2EdgeOnTheRimInsideAndOutsideIsOneRegion) {
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose inside = poseFromRowMajor({0.7869299895137603, -0.15015562808436228, -0.598493507866595, -0.3028526838240649,
                                        0.40915397647901786, -0.5990590144687467, 0.6882741610108145, 0.7256153511925627,
                                        -0.46188116992932227, -0.786499576947327, -0.40998073165259336, 6.118467641863196,
                                        0, 0, 0, 1});
  const Pose outside = poseFromRowMajor({0.8649016094964038, -0.3735539496407183, 0.33526504828023784, -2.4887714810648616,
                                         0.25111253234639574, -0.256321439630478, -0.9334033510140919, 4.879664358340967,
                                         0.4346121282121683, 0.8914913158823126, -0.1278887474225569, 5.233009484104274,
                                         0, 0, 0, 1});
  const Analysis ai = analyse(m, inside), ao = analyse(m, outside);
  ASSERT_EQ(ai.cf.text(s.a, s.b), "{(eA0-P-eB0,1)}");
  ASSERT_EQ(ao.cf, ai.cf);
  TransitionSettings set;
  set.step = stepSizeFor(m, GenerationParameters{});
  std::vector<Pose> path;
  ASSERT_TRUE(cfConnected(m, ai.cf, inside, ai, outside, set, &path));
  ASSERT_FALSE(path.empty());
  for (const Pose& p : path) {
    const Analysis an = analyse(m, p);
    EXPECT_FALSE(an.penetration);
    EXPECT_EQ(an.cf, ai.cf);
  }
  EXPECT_LE(stepDistance(path.back(), outside, set.step), 1.0);
}

}  // namespace
}  // namespace catlas
