// Hypotheses that change several PCs at once (action set 1 with two changes), on Example 3's octant
// and notch. From a state with two or more DOF such a change is searched at C_i and by the pivot
// rotations only, unless TransitionSettings::multiChangeMotions asks for the finite keep motions too
// (transition_motion.h).
#include <gtest/gtest.h>

#include <array>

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

// A standing on its vertex vA1 on fB3, vA3 on fB2 and its edge eA1 along fB1 (two DOF).
static const char* const kUp = "{(eA1-L-fB1,1),(vA1-P-fB3,1),(vA3-P-fB2,1)}";
static constexpr std::array<double, 6> kUpPose{0.198884046, 0, 0.259024502, 0.181032020, 0.023620502, -1.560378468};

TEST_F(MultiChangeTest, TwoPcsChangeAtOnceByAPivot) {
  // eA1 along fB1 becomes its end vA0 on fB1 and vA3 on fB2 becomes the arc eA3 it ends, on fB2: two
  // changes at once, found by a pivot rotation, without a finite keep motion. (This used the seed
  // tipping its discs fA2 and fA3 off onto eA1 and vA1; that state is no state, as vA1 then lies in
  // the crease beside fA1's plane contact, Def. 3.1.)
  const GraphState up = stateAt(kUp, kUpPose);
  ASSERT_EQ(up.dof, 2);
  const std::string turned = "{(eA3-P-fB2,1),(vA0-P-fB1,1),(vA1-P-fB3,1)}";
  const Hypothesis h = hypothesisTo(up, turned);
  EXPECT_EQ(h.changedFrom.size(), 2u);
  const TransitionResult t = findTransition(*model_, up, h, settings(false));
  expectReaches(t, turned);
  EXPECT_EQ(t.search, "pivot");
  EXPECT_NE(t.kind.find("rotation"), std::string::npos) << t.kind;
}

TEST_F(MultiChangeTest, FromTwoDofFiniteMotionsAreSearchedOnlyWhenAsked) {
  // From the same state, eA1 along fB1 becoming its other end vA2 on fB1 while vA3 moves from fB2
  // onto B's curved edge eB4 bounding fB2 is a change of two PCs at the end of a finite motion.
  const GraphState up = stateAt(kUp, kUpPose);
  ASSERT_EQ(up.dof, 2);
  const std::string moved = "{(vA1-P-fB3,1),(vA2-P-fB1,1),(vA3-P-eB4,1)}";
  const Hypothesis h = hypothesisTo(up, moved);
  ASSERT_EQ(h.changedFrom.size(), 2u);
  const TransitionResult cheap = findTransition(*model_, up, h, settings(false));
  EXPECT_FALSE(cheap.feasible);
  EXPECT_NE(cheap.whyNot.find("several PCs"), std::string::npos) << cheap.whyNot;
  const TransitionResult full = findTransition(*model_, up, h, settings(true));
  expectReaches(full, moved);
  EXPECT_EQ(full.search, "tracing");
}

}  // namespace
}  // namespace catlas
