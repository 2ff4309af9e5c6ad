// A 1-DOF CF's curve (motion/cf_curve.h), on Example 3's octant standing in the notch's edge: A's
// quarter discs fA1 and fA2 flat on the notch's faces fB2 (x = 0) and fB1 (y = 0). Two plane contacts
// on planes meeting in the z axis leave A one motion, sliding along that axis: down to the corner,
// where fA3 comes down on fB3 (the seed), and up until A's corner passes B's vertex at (0, 0, 3),
// the top of the notch's edge, where the discs leave the notch's faces.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/analyse.h"
#include "contact/contact_formation.h"
#include "contact/realise.h"
#include "graph/ln_hypothesis.h"
#include "motion/cf_curve.h"
#include "motion/step_size.h"
#include "sample_fixture.h"

namespace catlas {
namespace {

class CfCurveTest : public test::SampleSuite<test::kExample3> {
 protected:
  // A in the notch's edge, its corner at height z.
  static Pose slidUp(double z) { return poseFromVector({0, 0, z, 0, 0, -M_PI / 2}); }
};

TEST_F(CfCurveTest, TheOctantSlidUpTheNotchEdgeTouchesWithoutEntering) {
  // Every height up to the notch's top: the two plane contacts, no overlap (A's corner on B's edge
  // and B's vertex on A's edge once past z = 1 read as overlaps before: pair solutions pinned on an
  // element's boundary, and vertex pairs whose normal is only the direction between them).
  for (double z : {0.5, 1.0, 1.7, 2.0, 2.6, 2.9}) {
    const Analysis an = analyse(*model_, slidUp(z));
    EXPECT_FALSE(an.penetration) << "z = " << z << ", depth " << an.depth;
    EXPECT_EQ(an.cf.text(scene_->a, scene_->b), "{(fA1-PL-fB2,1),(fA2-PL-fB1,1)}") << "z = " << z;
  }
  // A pushed 1e-3 into either face does enter B.
  for (const Vec3& push : {Vec3(-1e-3, 0, 0), Vec3(0, 1e-3, 0)}) {
    Pose p = slidUp(1.7);
    p.translation() += push;
    EXPECT_TRUE(analyse(*model_, p).penetration) << push.transpose();
  }
}

TEST_F(CfCurveTest, TheOnlyTangentIsTheSlideAlongTheNotchEdge) {
  const ContactFormation two = cf("{(fA1-PL-fB2,1),(fA2-PL-fB1,1)}");
  const std::vector<PoseTangent> t = manifoldTangents(*model_, two, slidUp(1.0));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_LT(t[0].tail<3>().norm(), 1e-6 * t[0].norm());                         // no turn
  EXPECT_NEAR(std::abs(t[0].head<3>().normalized().z()), 1.0, 1e-6);            // along z
  EXPECT_TRUE(manifoldTangents(*model_, cf(scene_->seeds[0].cf), slidUp(0)).empty());  // the seed is fixed
}

TEST_F(CfCurveTest, TheCurveRunsDownToTheCornerAndUpToTheNotchTop) {
  GraphState from;
  from.cf = cf("{(fA1-PL-fB2,1),(fA2-PL-fB1,1)}");
  from.pose = slidUp(1.0);
  const Analysis an = analyse(*model_, from.pose);
  ASSERT_EQ(an.cf, from.cf);
  from.regions = an.regions;
  TransitionSettings settings;
  settings.step = stepSizeFor(*model_, GenerationParameters{});
  const CfCurve curve = traceCfCurve(*model_, from, settings);
  const CurveBranch* down = nullptr;
  const CurveBranch* up = nullptr;
  for (const CurveBranch& b : curve.branches) {
    ASSERT_FALSE(b.points.empty()) << b.end;
    (b.points.back().pose.translation().z() < 1.0 ? down : up) = &b;
    for (const TracePoint& p : b.points) {
      EXPECT_EQ(p.analysis.cf, from.cf);
      EXPECT_FALSE(p.analysis.penetration);
      EXPECT_NEAR(p.pose.translation().head<2>().norm(), 0, 1e-6);  // on the notch's edge
    }
  }
  ASSERT_TRUE(down && up);
  // Down: the corner, within the contact tolerance, where the seed's third plane contact appears.
  EXPECT_LT(down->points.back().pose.translation().z(), 2 * model_->epsilon());
  ASSERT_TRUE(down->beyond.has_value()) << down->end;
  EXPECT_EQ(down->beyond->analysis.cf, cf(scene_->seeds[0].cf));
  // Up: to the top of the notch's edge, within a step.
  EXPECT_NEAR(up->points.back().pose.translation().z(), 3.0, settings.step.length);
  EXPECT_FALSE(up->closed);
}

// Every hypothesis of a 1-DOF state is checked with a bounded number of analyse() calls: the curve
// is shared, not searched again per hypothesis. (This used the tipped state, A's disc fA1 flat on fB2,
// its edge eA1 along fB1 and its corner vA1 on fB3. That is no state: vA1 lies in the crease between
// fB2 and fB3 there, a point of that edge, on the plane contact's boundary (Def. 3.1; test
// Analyse.AVertexInACreaseBesideItsFlatFaceIsThePlaneContacts). The octant in the notch's edge is.)
TEST_F(CfCurveTest, EveryHypothesisOfAOneDofStateIsCheckedAlongItsSharedCurve) {
  GraphState from;
  from.cf = cf("{(fA1-PL-fB2,1),(fA2-PL-fB1,1)}");
  from.pose = slidUp(1.0);
  const Analysis an = analyse(*model_, from.pose);
  ASSERT_EQ(an.cf, from.cf);
  from.regions = an.regions;
  from.dof = manifoldDof(*model_, from.cf, from.pose, &an);
  ASSERT_EQ(from.dof, 1);
  TransitionSettings settings;
  settings.step = stepSizeFor(*model_, GenerationParameters{});
  const CfCurve curve = traceCfCurve(*model_, from, settings);
  int tried = 0, feasible = 0;
  for (const Hypothesis& h : hypothesiseLN(from.cf, scene_->a, scene_->b)) {
    if (h.removal) continue;
    ++tried;
    const std::uint64_t before = model_->analyseCalls.load();
    const TransitionResult t = findTransition(*model_, from, h, settings, &curve);
    EXPECT_LT(model_->analyseCalls.load() - before, 400u) << h.cf.text(scene_->a, scene_->b);
    if (t.feasible) {
      ++feasible;
      EXPECT_EQ(analyse(*model_, t.reached).cf, h.cf);
    }
  }
  EXPECT_GT(tried, 0);
  EXPECT_GT(feasible, 0);
}

}  // namespace
}  // namespace catlas
