// The guided keep motion (Sec. 4.4: a keep motion to where the change can happen) for an edge of A
// onto a face of A it bounds, at an edge or vertex of B. On samples/dome_on_slab: a unit dome (fA0 the
// hemisphere, fA1 its disc, eA0 the rim between) beside the corner vB0 = (-5, -5, 0) of a slab whose
// top fB0 is z = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "transition_fixture.h"

namespace catlas {
namespace {

inline constexpr char kDomeOnSlab[] = "dome_on_slab";

class GuidedKeepMotion : public test::TransitionSuite<kDomeOnSlab> {
 protected:
  // The dome lying on its side at the corner: its disc vertical, its rim's lowest point on vB0, the
  // hemisphere bulging towards +x (over the slab's top, and past its side y = -5: its axis a radians
  // off +x, towards -y). The sphere is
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
  const TransitionResult r = findTransition(*model_, from, h, settings());
  expectCompliant(r, from, h);
  EXPECT_EQ(r.search, "guided");
  // The disc's outward normal is A's -z.
  const Vec3 discNormal = -r.reached.linear().col(2);
  EXPECT_GT(discNormal.x(), 0);
  EXPECT_GT(discNormal.y(), 0);
  EXPECT_LT(discNormal.z(), 0);
}

}  // namespace
}  // namespace catlas
