// Hypotheses that change several PCs at once (action set 1 with two changes), on Example 3's octant
// and notch. From a state with no freedom the octant can only tip, and tipping one quarter disc off
// its face changes two PCs together; from a state with two or more DOF such a change is searched at
// C_i and by the pivot rotations only, unless TransitionSettings::multiChangeMotions asks for the
// finite keep motions too (transition_motion.h), and the reverse transition is found from the other
// state's side.
#include <gtest/gtest.h>

#include "contact/analyse.h"
#include "contact/realise.h"
#include "graph/ln_hypothesis.h"
#include "motion/step_size.h"
#include "motion/transition_motion.h"
#include "sample_fixture.h"

namespace catlas {
namespace {

class MultiChangeTest : public test::SampleSuite<test::kExample3> {
 protected:
  // The state of `text` realised from the pose "tx ty tz rx ry rz".
  static GraphState stateAt(const std::string& text, const std::array<double, 6>& pose) {
    const RealiseResult r = realise(*model_, cf(text), poseFromVector(pose));
    EXPECT_TRUE(r.ok) << text << ": " << r.message;
    GraphState s;
    s.cf = cf(text);
    s.pose = r.pose;
    s.regions = r.analysis.regions;
    s.dof = manifoldDof(*model_, s.cf, s.pose, &r.analysis);
    return s;
  }
  // The hypothesis of `from` whose CF is `to`.
  static Hypothesis hypothesisTo(const GraphState& from, const std::string& to) {
    for (const Hypothesis& h : hypothesiseLN(from.cf, scene_->a, scene_->b))
      if (h.cf == cf(to)) return h;
    ADD_FAILURE() << to << " is not hypothesised from " << from.cf.text(scene_->a, scene_->b);
    return {};
  }
  static TransitionSettings settings(bool multiChangeMotions) {
    TransitionSettings s;
    s.step = stepSizeFor(*model_, GenerationParameters{});
    s.multiChangeMotions = multiChangeMotions;
    return s;
  }
  static void expectReaches(const TransitionResult& t, const std::string& to) {
    ASSERT_TRUE(t.feasible) << t.whyNot;
    const Analysis end = analyse(*model_, t.reached);
    EXPECT_FALSE(end.penetration);
    EXPECT_EQ(end.cf, cf(to));
  }
};

TEST_F(MultiChangeTest, TheSeedTipsOffTwoFacesAtOnceByAPivot) {
  // The seed (three face contacts in the notch's corner) has no freedom: turning A about the notch's
  // y edge lifts fA2 off fB1 onto its edge eA1 and fA3 off fB3 onto its vertex vA1, together.
  const GraphState seed = stateAt("{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}", {0, 0, 0, 0, 0, -M_PI / 2});
  ASSERT_EQ(seed.dof, 0);
  const std::string tipped = "{(eA1-L-fB1,1),(fA1-PL-fB2,1),(vA1-P-fB3,1)}";
  const Hypothesis h = hypothesisTo(seed, tipped);
  EXPECT_EQ(h.changedFrom.size(), 2u);
  const TransitionResult t = findTransition(*model_, seed, h, settings(false));
  expectReaches(t, tipped);
  // A turn: one at the seed itself ("here") since a planar curved edge is a plane contact only when
  // it lies wholly in the plane (2026-12-17); before, the pivot search found it.
  EXPECT_TRUE(t.search == "here" || t.search == "pivot") << t.search;
  EXPECT_NE(t.kind.find("rotation"), std::string::npos) << t.kind;
}

TEST_F(MultiChangeTest, FromTwoDofFiniteMotionsAreSearchedOnlyWhenAsked) {
  // A standing on its vertex vA1 on fB3, vA3 on fB2 and its edge eA1 along fB1 (two DOF). Lowering
  // both faces fA1 onto fB2 and fA3 onto fB1 is a change of two PCs at the end of a finite motion.
  const GraphState up = stateAt("{(eA1-L-fB1,1),(vA1-P-fB3,1),(vA3-P-fB2,1)}",
                                {0.198884046, 0, 0.259024502, 0.181032020, 0.023620502, -1.560378468});
  ASSERT_EQ(up.dof, 2);
  const std::string down = "{(fA1-PL-fB2,1),(fA3-PL-fB1,1),(vA1-P-fB3,1)}";
  const Hypothesis h = hypothesisTo(up, down);
  ASSERT_EQ(h.changedFrom.size(), 2u);
  const TransitionResult cheap = findTransition(*model_, up, h, settings(false));
  EXPECT_FALSE(cheap.feasible);
  EXPECT_NE(cheap.whyNot.find("several PCs"), std::string::npos) << cheap.whyNot;
  const TransitionResult full = findTransition(*model_, up, h, settings(true));
  expectReaches(full, down);
  EXPECT_EQ(full.search, "tracing");
  // The reverse, from the 0-DOF state: tipping both faces off again, by a pivot.
  const GraphState low = stateAt(down, {0, 0, 2, 1.209199576, 1.209199576, -1.209199576});
  ASSERT_EQ(low.dof, 0);
  const TransitionResult back = findTransition(*model_, low, hypothesisTo(low, up.cf.text(scene_->a, scene_->b)), settings(false));
  expectReaches(back, up.cf.text(scene_->a, scene_->b));
  EXPECT_EQ(back.search, "pivot");
}

}  // namespace
}  // namespace catlas
