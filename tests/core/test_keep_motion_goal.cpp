// The goal obstacle tracing heads for in a change of A's element (Sec. 4.4: the keep motion takes the
// contact to where the change can happen): A turned about the contact point so that the new element
// comes down towards B, never away from it.
#include <gtest/gtest.h>

#include "contact/analyse.h"
#include "contact/projection.h"
#include "graph/ln_hypothesis.h"
#include "motion/transition_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

// A at the pose at(z) with z the lowest height that does not penetrate B (bisection), as a state.
template <class At>
GraphState loweredOntoB(const ContactModel& m, At at) {
  double lo = -1, hi = 3;
  for (int k = 0; k < 60 && hi - lo > 0.3 * m.epsilon(); ++k) (analyse(m, at(0.5 * (lo + hi))).penetration ? lo : hi) = 0.5 * (lo + hi);
  GraphState s;
  s.pose = at(hi);
  const Analysis an = analyse(m, s.pose);
  s.cf = an.cf;
  s.regions = an.regions;
  return s;
}

TEST(KeepMotionGoal, AnASideChangeTurnsTheNewElementDownTowardsB) {
  // Example 1's lens resting on its lower cap at the bottom of the dish; the change to the rim on the
  // dish, {(eA0-P-fB0,1)}.
  const Scene s = test::loadSample("example1");
  const ContactModel m(s.a, s.b, s.tolerance);
  // Tilted a little and off the middle, lowered onto the dish.
  const GraphState from = loweredOntoB(m, [](double z) { return poseFromVector({0.3, -0.2, z, 0.2, 0.1, 0}); });
  ASSERT_EQ(from.cf.text(s.a, s.b), "{(fA1-P-fB0,1)}");
  const Hypothesis* change = nullptr;
  const std::vector<Hypothesis> hs = hypothesiseLN(from.cf, s.a, s.b);
  for (const Hypothesis& h : hs)
    if (h.cf.text(s.a, s.b) == "{(eA0-P-fB0,1)}") change = &h;
  ASSERT_NE(change, nullptr);
  const std::optional<Pose> goal = keepMotionGoal(m, from, *change);
  ASSERT_TRUE(goal.has_value());
  // The rim's point nearest the contact, measured along the contact normal from the contact point.
  const Vec3 p = from.regions.front().points.front(), n = from.regions.front().normal;
  const Vec3 rim = projectToEdge(s.a, change->changedTo.front().a.index, from.pose.inverse() * p).foot;
  const double before = (from.pose * rim - p).dot(n), after = (*goal * rim - p).dot(n);
  EXPECT_GT(before, 0.1);
  EXPECT_LT(after, 0.5 * before);
}

TEST(KeepMotionGoal, AnEdgeOntoAFaceItBoundsRollsThatFaceOntoBsTangentPlane) {
  // The lens tipped steeply, resting on its rim in the dish; the changes to either cap. The rim point
  // is on both caps already, so the goal is the roll about it that lays the cap along the dish there.
  const Scene s = test::loadSample("example1");
  const ContactModel m(s.a, s.b, s.tolerance);
  const GraphState from = loweredOntoB(m, [](double z) { return poseFromVector({1.0, 0.1, z, 1.4, 0, 0}); });
  ASSERT_EQ(from.cf.text(s.a, s.b), "{(eA0-P-fB0,1)}");
  const Vec3 p = from.regions.front().points.front(), n = from.regions.front().normal;
  int checked = 0;
  for (const Hypothesis& h : hypothesiseLN(from.cf, s.a, s.b)) {
    if (h.removal || h.changedTo.size() != 1 || h.changedTo.front().a.kind != ElementKind::Face) continue;
    const std::optional<Pose> goal = keepMotionGoal(m, from, h);
    ASSERT_TRUE(goal.has_value()) << h.cf.text(s.a, s.b);
    EXPECT_LT((*goal * (from.pose.inverse() * p) - p).norm(), 1e-9) << "the contact point stays";
    const Projection pr = projectToFace(s.a, h.changedTo.front().a.index, goal->inverse() * p);
    const Vec3 nf = goal->linear() * s.a.patches[pr.patch].normal(pr.uv.x(), pr.uv.y());
    EXPECT_NEAR(nf.dot(n), -1.0, 1e-6) << h.cf.text(s.a, s.b);
    ++checked;
  }
  EXPECT_EQ(checked, 2);  // fA0 and fA1
}

}  // namespace
}  // namespace catlas
