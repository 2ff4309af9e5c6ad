// Two planar faces in a line contact: App. A allows the PC (planes are ruled surfaces), but no pose
// shows it. A segment inside both faces means the faces' planes cross along it (one face enters the
// other's solid) or are one plane (the faces overlap in an area, or meet along an edge of one of
// them, and a line on an edge is the edge's, Def. 3.1). findTransition rejects such hypotheses before
// searching; these tests hold both halves: analyse() never reads the PC, and the hypothesis is
// rejected at once. On samples/cube_on_slab: a unit cube (bottom face fA1 at z = -0.5) on the slab
// whose top face fB0 is z = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "transition_fixture.h"

namespace catlas {
namespace {

inline constexpr char kCubeOnSlab[] = "cube_on_slab";

class NeverReadPcs : public test::TransitionSuite<kCubeOnSlab> {
 protected:
  // The cube tipped by `a` about its bottom edge along x at y = -0.5, that edge on the slab.
  static Pose tipped(double a) {
    const Vec3 pivotOnA(0, -0.5, -0.5), pivotOnB(0, -0.5, 0);
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
    p.translation() = pivotOnB - p.linear() * pivotOnA;
    return p;
  }
  static bool hasPlanarFacesInLine(const ContactFormation& c) {
    return pcAnalyseNeverReads(c, scene_->a, scene_->b).has_value();
  }
};

TEST_F(NeverReadPcs, TheBottomFaceTippedOffTheSlabReadsAsItsPlaneOrItsEdgeNeverAsALine) {
  bool sawPlane = false, sawEdgeLine = false;
  for (double a = 1e-9; a < 0.5; a *= 1.7) {
    const Analysis an = analyse(*model_, tipped(a));
    ASSERT_FALSE(an.penetration) << a;
    EXPECT_FALSE(hasPlanarFacesInLine(an.cf)) << "tipped by " << a << ": " << an.cf.text(scene_->a, scene_->b);
    for (const auto& [pc, n] : an.cf.entries()) {
      sawPlane |= pc.type == ContactType::Plane && pc.a.kind == ElementKind::Face;
      sawEdgeLine |= pc.type == ContactType::Line && pc.a.kind == ElementKind::Edge;
    }
  }
  // Both sides of the tilt within eps are met: flat on the slab, then on its edge.
  EXPECT_TRUE(sawPlane);
  EXPECT_TRUE(sawEdgeLine);
}

TEST_F(NeverReadPcs, AHypothesisOfTwoPlanarFacesInALineIsRejectedBeforeAnySearch) {
  const GraphState from = stateAt(tipped(0.2));
  ASSERT_EQ(from.cf.entries().size(), 1u) << from.cf.text(scene_->a, scene_->b);
  const PrincipalContact edge = from.cf.entries().begin()->first;
  ASSERT_EQ(edge.type, ContactType::Line);
  // The edge's line contact changed to one of its faces' (App. A keeps the line type possible).
  const std::string bottom = "{(fA1-L-fB0,1)}";
  const Hypothesis h = hypothesisTo(from, bottom);
  ASSERT_EQ(h.cf, cf(bottom));
  const TransitionResult r = findTransition(*model_, from, h, settings());
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.whyNot.find("fA1-L-fB0: two planar faces meet along a line only at an edge"), std::string::npos) << r.whyNot;
  // Its plane contact is a different hypothesis, searched as before.
  const Hypothesis flat = hypothesisTo(from, "{(fA1-PL-fB0,1)}");
  EXPECT_FALSE(pcAnalyseNeverReads(flat.cf, scene_->a, scene_->b));
  const TransitionResult down = findTransition(*model_, from, flat, settings());
  expectCompliant(down, from, flat);
}

}  // namespace
}  // namespace catlas
