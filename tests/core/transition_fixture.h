#pragma once
// A sample suite for tests of one transition (findTransition): the hypothesis of a target CF from a
// state, the generator's default settings, and verify's test of the motion found.
#include <gtest/gtest.h>

#include <string>

#include "contact/analyse.h"
#include "graph/ln_hypothesis.h"
#include "motion/compliant_motion.h"
#include "motion/transition_motion.h"
#include "sample_fixture.h"

namespace catlas::test {

template <const char* Sample>
class TransitionSuite : public SampleSuite<Sample> {
 protected:
  using Base = SampleSuite<Sample>;
  static Hypothesis hypothesisTo(const GraphState& from, const std::string& target) {
    const ContactFormation t = Base::cf(target);
    for (const Hypothesis& h : hypothesiseLN(from.cf, Base::scene_->a, Base::scene_->b))
      if (h.cf == t) return h;
    ADD_FAILURE() << "no hypothesis " << target;
    return {};
  }
  // The state at a pose: the CF and regions analyse() reads there (a pose that penetrates is a
  // broken test set-up).
  static GraphState stateAt(const Pose& pose) {
    GraphState st;
    st.id = 0;
    st.pose = pose;
    const Analysis an = analyse(*Base::model_, pose);
    EXPECT_FALSE(an.penetration) << "the state's pose penetrates, depth " << an.depth;
    st.cf = an.cf;
    st.regions = an.regions;
    return st;
  }
  // verify's test of an arc: every pose holds CF_i or CF_h, none penetrates, the last holds CF_h.
  static void expectCompliant(const TransitionResult& r, const GraphState& from, const Hypothesis& h) {
    ASSERT_TRUE(r.feasible) << r.whyNot;
    ASSERT_GE(r.motion.size(), 2u);
    for (size_t k = 0; k < r.motion.size(); ++k) {
      const Analysis an = analyse(*Base::model_, r.motion[k]);
      EXPECT_FALSE(an.penetration) << "pose " << k;
      EXPECT_TRUE(an.cf == from.cf || an.cf == h.cf) << "pose " << k << ": " << an.cf.text(Base::scene_->a, Base::scene_->b);
    }
    EXPECT_EQ(analyse(*Base::model_, r.motion.back()).cf, h.cf);
  }
  static TransitionSettings settings() {
    TransitionSettings s;
    s.step = stepSizeFor(*Base::model_, GenerationParameters{});
    return s;
  }
};

}  // namespace catlas::test
