// Step-size measurement (Sec. 4.6) on closed-form cases: a unit sphere on the 10 x 10 slab slides on
// the top face until its contact point reaches an edge (x, y in [-5, 5]), cannot move along the
// normal, and spins freely about the normal; a sphere in a corner cannot translate at all.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/contact_model.h"
#include "contact/realise.h"
#include "motion/step_size.h"
#include "test_helpers.h"

namespace catlas {
namespace {

TEST(StepSize, SphereOnSlabSlidesToTheEdges) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation cf = parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b);
  const StepSizeMeasurement m = measureStepSizes(model, cf, poseFromVector({2, -1, 1, 0, 0, 0}));
  ASSERT_TRUE(m.ok) << m.message;
  EXPECT_NEAR(m.origin.x(), 2, 1e-6);
  EXPECT_NEAR(m.origin.y(), -1, 1e-6);
  EXPECT_NEAR(m.axes.col(2).z(), 1, 1e-9);  // the task frame's z is the contact normal
  const double tol = 0.02;  // the bound is found to resolution 2e-3 of A's size (3.46) plus the contact tolerance
  const DimensionRange& tx = m.ranges[0];
  const DimensionRange& ty = m.ranges[1];
  EXPECT_NEAR(tx.positive, 3, tol);  // x from 2 to the edge at 5
  EXPECT_NEAR(tx.negative, 7, tol);  // to -5
  EXPECT_NEAR(ty.positive, 6, tol);
  EXPECT_NEAR(ty.negative, 4, tol);
  EXPECT_EQ(tx.stopPositive, RangeStop::CfChanged);  // the contact point moves onto the edge
  EXPECT_EQ(ty.stopNegative, RangeStop::CfChanged);
  const DimensionRange& tz = m.ranges[2];
  EXPECT_FALSE(tz.free());  // the contact holds A's height
  EXPECT_EQ(tz.stopPositive, RangeStop::Constrained);
  const DimensionRange& rz = m.ranges[5];
  EXPECT_NEAR(rz.positive, M_PI, 1e-9);  // spinning on the spot never changes the CF
  EXPECT_NEAR(rz.negative, M_PI, 1e-9);
  EXPECT_EQ(rz.stopPositive, RangeStop::Bound);
  EXPECT_TRUE(m.ranges[3].free() && m.ranges[4].free());  // rolling about the contact plane's axes
  // Wide ranges: the paper's steps already lie far below them.
  EXPECT_NEAR(m.smallestLength, 10, 2 * tol);
  EXPECT_DOUBLE_EQ(m.proposedAngular, M_PI / 24);
  EXPECT_DOUBLE_EQ(m.proposedParametric, 1.0 / 25);
}

TEST(StepSize, SphereInCornerCannotTranslate) {
  const Scene s = test::loadSample("sphere_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation cf = parseContactFormation(s.seeds.at(0).cf, s.a, s.b);
  const RealiseResult r = realise(model, cf, poseFromVector(*s.seeds.at(0).pose));
  ASSERT_TRUE(r.ok) << r.message;
  const StepSizeMeasurement m = measureStepSizes(model, cf, r.pose);
  ASSERT_TRUE(m.ok) << m.message;
  for (int d = 0; d < 3; ++d) EXPECT_FALSE(m.ranges[size_t(d)].free()) << m.ranges[size_t(d)].name;
  EXPECT_EQ(m.smallestLength, 0);
  EXPECT_DOUBLE_EQ(m.proposedParametric, 1.0 / 25);  // nothing measured: the paper's step stays
}

TEST(StepSize, ProposalIsHalfTheSmallestFreeRangeCappedByThePaper) {
  StepSizeMeasurement m;
  for (int d = 0; d < 6; ++d) m.ranges[size_t(d)].angular = d >= 3;
  m.ranges[0].positive = 0.03, m.ranges[0].negative = 0.01;  // tx: width 0.04, the narrowest
  m.ranges[1].positive = 2.0;
  m.ranges[3].positive = 0.05, m.ranges[3].negative = 0.05;  // rx: width 0.1 rad < pi/24
  m.ranges[5].positive = M_PI;
  proposeSteps(m, 2.0);  // parametric step 1 is 2 length units
  EXPECT_DOUBLE_EQ(m.smallestLength, 0.04);
  EXPECT_DOUBLE_EQ(m.proposedParametric, 0.01);  // 0.04 / 2 / 2
  EXPECT_DOUBLE_EQ(m.smallestAngular, 0.1);
  EXPECT_DOUBLE_EQ(m.proposedAngular, 0.05);
}

TEST(StepSize, RefusesAPoseWhereTheCfDoesNotHold) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation cf = parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b);
  EXPECT_FALSE(measureStepSizes(model, cf, poseFromVector({0, 0, 1.5, 0, 0, 0})).ok);
}

}  // namespace
}  // namespace catlas
