// Sec. 4.4's rotation for a change onto an element bounding the contact, on a peg in a blind hole
// (samples/peg_in_hole: peg radius 1, hole radius 1.25 and depth 2, so 0.25 of play). A face tipping
// onto its rim is an infinitesimal change, so it must be found wherever some small turn makes it:
// the peg standing on the hole's bottom next to the wall tips only away from the wall, and the peg
// just lifted off the bottom along the wall tips only by less than the angular step π/24.
#include <gtest/gtest.h>

#include "contact/analyse.h"
#include "contact/realise.h"
#include "graph/ln_hypothesis.h"
#include "motion/compliant_motion.h"
#include "motion/transition_motion.h"
#include "transition_fixture.h"

namespace catlas {
namespace {

inline constexpr char kPegInHole[] = "peg_in_hole";

class PegInHole : public test::TransitionSuite<kPegInHole> {
 protected:
  static Pose translated(double x, double z) {
    Pose p = Pose::Identity();
    p.translation() = Vec3(x, 0, z);
    return p;
  }
  static GraphState stateAt(const std::string& cfText, const Pose& pose) {
    const GraphState st = TransitionSuite::stateAt(pose);
    EXPECT_EQ(st.cf, cf(cfText)) << st.cf.text(scene_->a, scene_->b);
    return st;
  }
  // The change from the state of fromCf at pose to toCf, found by the rotation of Sec. 4.4.
  static TransitionResult pivotTo(const std::string& fromCf, const Pose& pose, const std::string& toCf) {
    const GraphState from = stateAt(fromCf, pose);
    const Hypothesis h = hypothesisTo(from, toCf);
    const TransitionResult r = findTransition(*model_, from, h, settings());
    expectCompliant(r, from, h);
    EXPECT_EQ(r.search, "pivot");
    return r;
  }
};

TEST_F(PegInHole, TheSeedIsTheBottomDiscOnTheBottomAndAWallLineWithTwoDof) {
  const Pose seed = translated(0.25, 0);
  const Analysis an = analyse(*model_, seed);
  EXPECT_EQ(an.cf, cf("{(fA0-L-fB2,1),(fA1-PL-fB3,1)}"));
  for (const ContactRegion& r : an.regions) {
    if (r.pc.type != ContactType::Line) continue;
    ASSERT_EQ(r.points.size(), 2u);
    for (const Vec3& q : r.points) {
      EXPECT_NEAR(q.x(), 1.25, 1e-6);
      EXPECT_NEAR(q.y(), 0, 1e-6);
    }
    // From the hole's bottom to its mouth: the part of the peg inside the hole.
    EXPECT_NEAR(std::min(r.points[0].z(), r.points[1].z()), -2, 1e-6);
    EXPECT_NEAR(std::max(r.points[0].z(), r.points[1].z()), 0, 1e-6);
  }
  EXPECT_EQ(manifoldDof(*model_, an.cf, seed, &an), 2) << "round the wall, and about its own axis";
  EXPECT_EQ(analyse(*model_, translated(0.25, 1e-3)).cf, cf("{(fA0-L-fB2,1)}"));
  EXPECT_EQ(analyse(*model_, translated(0.25 - 1e-3, 0)).cf, cf("{(fA1-PL-fB3,1)}"));
  EXPECT_TRUE(analyse(*model_, translated(0.25 + 1e-3, 0)).penetration);
  EXPECT_TRUE(analyse(*model_, translated(0.25, -1e-3)).penetration);
}

TEST_F(PegInHole, StandingNextToTheWallThePegTipsOntoItsRimAwayFromTheWall) {
  // 0.005 from the wall: turned about the rim point on the wall's side, the peg leans into the wall
  // within 0.0025 rad (π/24 / 16 is 0.008); about the opposite point it has the hole's whole width.
  const TransitionResult r = pivotTo("{(fA1-PL-fB3,1)}", translated(0.245, 0), "{(eA0-P-fB3,1)}");
  const Vec3 top = r.reached * Vec3(0, 0, 2);
  EXPECT_LT(top.x(), 0.245) << "the peg's top leans away from the wall";
}

TEST_F(PegInHole, JustOffTheBottomThePegTipsOntoItsRimAgainstTheWallByLessThanAStep) {
  // 0.035 above the bottom: turned by π/48 about the lowest point of the wall line, the far side of
  // the bottom disc (2 across) would go 0.054 down, into the hole's bottom.
  pivotTo("{(fA0-L-fB2,1)}", translated(0.25, 0.035), "{(eA0-P-fB2,1)}");
}

}  // namespace
}  // namespace catlas
