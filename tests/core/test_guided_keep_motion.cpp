// The guided keep motion (Sec. 4.4: a keep motion to where the change can happen) for an edge of A
// onto a face of A it bounds, at an edge or vertex of B. On samples/dome_on_slab: a unit dome (fA0 the
// hemisphere, fA1 its disc, eA0 the rim between) beside the corner vB0 = (-5, -5, 0) of a slab whose
// top fB0 is z = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/analyse.h"
#include "graph/ln_hypothesis.h"
#include "motion/compliant_motion.h"
#include "motion/transition_motion.h"
#include "sample_fixture.h"

namespace catlas {
namespace {

inline constexpr char kDomeOnSlab[] = "dome_on_slab";

class GuidedKeepMotion : public test::SampleSuite<kDomeOnSlab> {
 protected:
  // The dome lying on its side at the corner: its disc vertical, its rim's lowest point on vB0, the
  // hemisphere bulging over the slab's top (its axis a radians off +x, towards -y). The sphere is
  // tangent to the top face at that point, so the contact normal analyse reports is the top's, +z.
  static Pose rimOnCorner(double a) {
    Pose p = Pose::Identity();
    Eigen::Matrix3d r;
    r.col(0) = Vec3(0, 0, -1);                   // A's x: from the disc's centre down to the rim point
    r.col(2) = Vec3(std::cos(a), -std::sin(a), 0);  // A's z: the dome's axis
    r.col(1) = r.col(2).cross(r.col(0));
    p.linear() = r;
    p.translation() = Vec3(-5, -5, 1);
    return p;
  }
  static GraphState stateAt(const Pose& pose) {
    GraphState st;
    st.id = 0;
    st.pose = pose;
    const Analysis an = analyse(*model_, pose);
    st.cf = an.cf;
    st.regions = an.regions;
    return st;
  }
  static Hypothesis hypothesisTo(const GraphState& from, const std::string& target) {
    const ContactFormation t = cf(target);
    for (const Hypothesis& h : hypothesiseLN(from.cf, scene_->a, scene_->b))
      if (h.cf == t) return h;
    ADD_FAILURE() << "no hypothesis " << target;
    return {};
  }
};

TEST_F(GuidedKeepMotion, TheRimOnACornerTurnsTheDiscToFaceTheCornerAlone) {
  const GraphState from = stateAt(rimOnCorner(0.196));
  ASSERT_EQ(from.cf, cf("{(eA0-P-vB0,1)}")) << from.cf.text(scene_->a, scene_->b);
  ASSERT_EQ(from.regions.size(), 1u);
  EXPECT_NEAR(from.regions[0].normal.z(), 1.0, 1e-6);
  // Laid along +z, the disc would come down on the top face (fA1-PL-fB0). The corner's normal cone is
  // spanned by -x, -y and +z, so the disc must face into the corner: its outward normal a mix of +x,
  // +y and -z, the hemisphere above and outside the slab.
  const Hypothesis h = hypothesisTo(from, "{(fA1-P-vB0,1)}");
  TransitionSettings s;
  s.step = stepSizeFor(*model_, GenerationParameters{});
  const TransitionResult r = findTransition(*model_, from, h, s);
  ASSERT_TRUE(r.feasible) << r.whyNot;
  EXPECT_EQ(r.search, "guided");
  ASSERT_GE(r.motion.size(), 2u);
  for (size_t k = 0; k < r.motion.size(); ++k) {
    const Analysis an = analyse(*model_, r.motion[k]);
    EXPECT_FALSE(an.penetration) << "pose " << k;
    EXPECT_TRUE(an.cf == from.cf || an.cf == h.cf) << "pose " << k << ": " << an.cf.text(scene_->a, scene_->b);
  }
  EXPECT_EQ(analyse(*model_, r.motion.back()).cf, h.cf);
  // The disc's outward normal is A's -z.
  const Vec3 discNormal = -r.reached.linear().col(2);
  EXPECT_GT(discNormal.x(), 0);
  EXPECT_GT(discNormal.y(), 0);
  EXPECT_LT(discNormal.z(), 0);
}

}  // namespace
}  // namespace catlas
