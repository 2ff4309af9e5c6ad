// CFs App. A allows PC by PC but analyse() reads at no pose (contact/never_read.h). For each rule these
// tests hold both halves: analyse() never reads such a CF where the geometry comes closest to it, and
// findTransition rejects a hypothesis of one before searching, saying why.
//   - Two planar faces in a line contact: on samples/cube_on_slab, a unit cube (bottom face fA1 at
//     z = -0.5) on the slab whose top face fB0 is z = 0.
//   - A vertex in two PCs: on samples/cone_in_corner, the cone's apex vA0 pressed into the crease eB0
//     between the corner's wall fB0 (x = 0) and floor fB2 (z = 0).
//   - A straight edge in a point contact with a straight concave edge: on samples/cube_in_corner, a
//     cube edge across the same crease.
//   - A planar face in a point contact with a ruled face: on samples/cylinder_on_slab, the cylinder
//     (radius 1, length 4 along x) lying on the slab and lifted at one end.
// The hypotheses themselves come from states of Example 3's kept partial graph, where such
// hypotheses were searched in full before.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/never_read.h"
#include "transition_fixture.h"

namespace catlas {
namespace {

inline constexpr char kCubeOnSlab[] = "cube_on_slab";
inline constexpr char kConeInCorner[] = "cone_in_corner";
inline constexpr char kCubeInCorner[] = "cube_in_corner";
inline constexpr char kCylinderOnSlab[] = "cylinder_on_slab";
inline constexpr char kExample2[] = "example2";

template <const char* Sample>
class NeverReadSuite : public test::TransitionSuite<Sample> {
 protected:
  using Base = test::TransitionSuite<Sample>;
  static bool neverRead(const ContactFormation& c) { return whyNoPoseReads(c, Base::scene_->a, Base::scene_->b).has_value(); }
  static std::string text(const ContactFormation& c) { return c.text(Base::scene_->a, Base::scene_->b); }
  // A turned by `a` about `axis` through its point `onA`, which stays at `onB` (B's frame).
  static Pose turnedAbout(const Vec3& axis, const Vec3& onA, const Vec3& onB, double a) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(a, axis).toRotationMatrix();
    p.translation() = onB - p.linear() * onA;
    return p;
  }
  // The CFs read as A turns so by 1e-9 to 0.5 rad (a factor 1.7 a step): none penetrates, and none is
  // one that no pose reads.
  static std::vector<ContactFormation> readingsTurning(const Vec3& axis, const Vec3& onA, const Vec3& onB) {
    std::vector<ContactFormation> out;
    for (double a = 1e-9; a < 0.5; a *= 1.7) {
      const Analysis an = analyse(*Base::model_, turnedAbout(axis, onA, onB, a));
      EXPECT_FALSE(an.penetration) << "turned by " << a;
      EXPECT_FALSE(neverRead(an.cf)) << "turned by " << a << ": " << text(an.cf);
      out.push_back(an.cf);
    }
    return out;
  }
};

// ---- Two planar faces in a line contact ----

class PlanarFacesInALine : public NeverReadSuite<kCubeOnSlab> {
 protected:
  // The cube tipped by `a` about its bottom edge along x at y = -0.5, that edge on the slab.
  static Pose tipped(double a) { return turnedAbout(Vec3::UnitX(), kEdgeOnA, kEdgeOnB, a); }
  static inline const Vec3 kEdgeOnA{0, -0.5, -0.5}, kEdgeOnB{0, -0.5, 0};
};

TEST_F(PlanarFacesInALine, TheBottomFaceTippedOffTheSlabReadsAsItsPlaneOrItsEdgeNeverAsALine) {
  bool sawPlane = false, sawEdgeLine = false;
  for (const ContactFormation& c : readingsTurning(Vec3::UnitX(), kEdgeOnA, kEdgeOnB))
    for (const auto& [pc, n] : c.entries()) {
      sawPlane |= pc.type == ContactType::Plane && pc.a.kind == ElementKind::Face;
      sawEdgeLine |= pc.type == ContactType::Line && pc.a.kind == ElementKind::Edge;
    }
  // Both sides of the tilt within eps are met: flat on the slab, then on its edge.
  EXPECT_TRUE(sawPlane);
  EXPECT_TRUE(sawEdgeLine);
}

TEST_F(PlanarFacesInALine, AHypothesisOfTwoPlanarFacesInALineIsRejectedBeforeAnySearch) {
  const GraphState from = stateAt(tipped(0.2));
  ASSERT_EQ(from.cf.entries().size(), 1u) << text(from.cf);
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
  EXPECT_FALSE(neverRead(flat.cf));
  const TransitionResult down = findTransition(*model_, from, flat, settings());
  expectCompliant(down, from, flat);
}

// ---- A vertex in two PCs ----

class AVertexTouchesOnce : public NeverReadSuite<kConeInCorner> {
 protected:
  // The cone apex down, its axis along the crease's bisector (1, 0, 1)/sqrt 2 so that its body (half
  // angle 26.6 degrees) clears both faces of the 90-degree crease, the apex at `apex`.
  static Pose apexAt(const Vec3& apex) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(-0.75 * M_PI, Vec3::UnitY()).toRotationMatrix();  // A's +z to -(1, 0, 1)/sqrt 2
    p.translation() = apex - p.linear() * Vec3(0, 0, 2);
    return p;
  }
};

TEST_F(AVertexTouchesOnce, TheApexInTheCreaseReadsTheCreaseAndOffItOneFace) {
  // In the crease: the crease's PC alone (Def. 3.1), not the wall's and the floor's.
  EXPECT_EQ(text(analyse(*model_, apexAt(Vec3(0, 1.2, 0))).cf), "{(vA0-P-eB0,1)}");
  // On the wall 1e-3 above the floor (more than eps): the wall's.
  EXPECT_EQ(text(analyse(*model_, apexAt(Vec3(0, 1.2, 1e-3))).cf), "{(vA0-P-fB0,1)}");
  EXPECT_EQ(text(analyse(*model_, apexAt(Vec3(1e-3, 1.2, 0))).cf), "{(vA0-P-fB2,1)}");
  // Nowhere near the crease does the apex read as two PCs: off each face by 0 to 1e-3 (eps is
  // about 1e-4), including the poses within eps of both faces and a little inside them.
  int read = 0;
  const double offsets[] = {-1e-5, 0, 1e-7, 1e-5, 5e-5, 1e-4, 2e-4, 1e-3};
  for (double dx : offsets)
    for (double dz : offsets) {
      const Analysis an = analyse(*model_, apexAt(Vec3(dx, 1.2, dz)));
      if (an.penetration) continue;
      EXPECT_FALSE(neverRead(an.cf)) << dx << " " << dz << ": " << text(an.cf);
      EXPECT_LE(an.cf.entries().size(), 1u) << dx << " " << dz << ": " << text(an.cf);
      read += an.cf.entries().size() == 1;
    }
  EXPECT_GE(read, 40);
}

class NeverReadInExample3 : public NeverReadSuite<test::kExample3> {
 protected:
  // findTransition's verdict, and whether it analysed any pose on the way.
  static TransitionResult rejected(const GraphState& from, const Hypothesis& h, std::uint64_t& calls) {
    const std::uint64_t before = analyseCallsOnThisThread();
    TransitionResult r = findTransition(*model_, from, h, settings());
    calls = analyseCallsOnThisThread() - before;
    return r;
  }
};

// A's arc eA3 on the notch's floor fB3 and its vertex vA1 on the wall fB1 (state 87 of the kept
// partial graph); the arc's contact moved to vA1 would put vA1 on both faces.
TEST_F(NeverReadInExample3, AHypothesisPuttingAVertexOnTwoFacesIsRejectedBeforeAnySearch) {
  const GraphState from = stateAt(
      poseFromRowMajor({-0.0002410415974210878, 0.9999999709494723, 4.98401722303282e-08, 0.029410325063936822,
                        0.12944784501493656, 3.125173708158976e-05, -0.991586231471735, -0.258895690029873, -0.9915862026671894,
                        -0.00023900707751181062, -0.129447848787377, 1.9999999428756141, 0, 0, 0, 1}));
  ASSERT_EQ(text(from.cf), "{(eA3-P-fB3,1),(vA1-P-fB1,1)}");
  const Hypothesis h = hypothesisTo(from, "{(vA1-P-fB1,1),(vA1-P-fB3,1)}");
  std::uint64_t calls = 1;
  const TransitionResult r = rejected(from, h, calls);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.whyNot.find("vA1 is in 2 PCs"), std::string::npos) << r.whyNot;
  EXPECT_EQ(calls, 0u);
  // The arc's contact moved onto the crease between the floor and the wall instead: searched.
  EXPECT_FALSE(neverRead(hypothesisTo(from, "{(eA3-P-eB0,1),(vA1-P-fB1,1)}").cf));
}

// ---- A straight edge across a straight concave edge ----

class AStraightEdgeAcrossAValley : public NeverReadSuite<kCubeInCorner> {
 protected:
  // The cube's edge along A's x at y = z = -0.5 laid in the crease eB0 (x = z = 0, along y), its
  // middle at (0, 1, 0) and its faces flush with the wall and the floor; then turned by `phi` about
  // the crease's bisector (1, 0, 1)/sqrt 2 through that point, so that the edge crosses the crease.
  static Pose across(double phi) {
    const Vec3 bisector = Vec3(1, 0, 1).normalized();
    Eigen::Matrix3d fromA, toB;  // right-handed frames: edge, body, across
    fromA << Vec3::UnitX(), Vec3(0, 1, 1).normalized(), Vec3(0, -1, 1).normalized();
    toB << Vec3::UnitY(), bisector, Vec3::UnitY().cross(bisector);
    Pose laid = Pose::Identity();
    laid.linear() = toB * fromA.transpose();
    laid.translation() = Vec3(0, 1, 0) - laid.linear() * Vec3(0, -0.5, -0.5);
    Pose turn = Pose::Identity();
    turn.linear() = Eigen::AngleAxisd(phi, bisector).toRotationMatrix();
    turn.translation() = Vec3(0, 1, 0) - turn.linear() * Vec3(0, 1, 0);
    return turn * laid;
  }
};

TEST_F(AStraightEdgeAcrossAValley, CrossingTheCreaseTheEdgeEntersAFace) {
  // Laid in the crease, the cube's faces lie flush: their plane contacts, which hold the edge.
  const Analysis laid = analyse(*model_, across(0));
  ASSERT_FALSE(laid.penetration);
  EXPECT_EQ(text(laid.cf), "{(fA1-PL-fB0,1),(fA4-PL-fB2,1)}");
  // Turned across it, one half of the edge enters the wall and the other the floor: 0.5 sin(phi)
  // deep (over 1/sqrt 2) at the ends, more than eps from phi = 1e-3 on.
  for (double phi = 1e-3; phi < 0.6; phi *= 2) {
    const Analysis an = analyse(*model_, across(phi));
    EXPECT_TRUE(an.penetration) << phi << ": " << text(an.cf);
  }
  // Below that no reading is the edge's point contact with the crease.
  for (double phi = 1e-9; phi < 1e-3; phi *= 4) {
    const Analysis an = analyse(*model_, across(phi));
    if (an.penetration) continue;
    EXPECT_FALSE(neverRead(an.cf)) << phi << ": " << text(an.cf);
  }
}

// A's straight edge eA2 along the notch's wall fB2 and its vertex vA2 on the other wall fB1 (state 24
// of the kept partial graph); the edge's contact moved onto the crease eB2 between them.
TEST_F(NeverReadInExample3, AHypothesisOfAStraightEdgeAcrossACreaseIsRejectedBeforeAnySearch) {
  const GraphState from =
      stateAt(poseFromRowMajor({0.12593646954873458, 0.9920383085534552, 1.0524716739417307e-11, -1.0560467441241822e-11,
                                -0.9920383085534552, 0.12593646954873458, 2.716914193334977e-09, -0.25187293909746905,
                                2.6939575144071128e-09, -3.5259950359702534e-10, 1.0, 0.04242524239716048, 0, 0, 0, 1}));
  ASSERT_EQ(text(from.cf), "{(eA2-L-fB2,1),(vA2-P-fB1,1)}");
  const Hypothesis h = hypothesisTo(from, "{(eA2-P-eB2,1),(vA2-P-fB1,1)}");
  std::uint64_t calls = 1;
  const TransitionResult r = rejected(from, h, calls);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.whyNot.find("eA2-P-eB2: a straight edge meeting a straight concave edge at a point"), std::string::npos)
      << r.whyNot;
  EXPECT_EQ(calls, 0u);
  // Along the crease it is a line contact, which is searched.
  EXPECT_FALSE(neverRead(hypothesisTo(from, "{(eA2-L-eB2,1),(vA2-P-fB1,1)}").cf));
}

// ---- A planar face in a point contact with a ruled face ----

class APlaneMeetsARuledFaceAlongARuling : public NeverReadSuite<kCylinderOnSlab> {
 protected:
  // The cylinder lying on the slab along its lowest ruling (y = 0, z = -1 in A's frame), turned about
  // the y axis through the ruling's end at x = 2, so that the other end lifts.
  static inline const Vec3 kEndOnA{2, 0, -1}, kEndOnB{2, 0, 0};
};

TEST_F(APlaneMeetsARuledFaceAlongARuling, TheCylinderLiftedAtOneEndReadsItsRulingOrItsRimNeverAPoint) {
  bool sawRuling = false, sawRim = false;
  for (const ContactFormation& c : readingsTurning(Vec3::UnitY(), kEndOnA, kEndOnB)) {
    sawRuling |= text(c) == "{(fA0-L-fB0,1)}";
    for (const auto& [pc, n] : c.entries()) sawRim |= pc.a.kind == ElementKind::Edge && pc.type == ContactType::Point;
  }
  // Within eps along its length it lies on the ruling; lifted more, on the rim's lowest point.
  EXPECT_TRUE(sawRuling);
  EXPECT_TRUE(sawRim);
}

class PlanarFaceOnTheCylinderInExample2 : public NeverReadSuite<kExample2> {};

// Example 2: A's planar face fA1 along the dish's cylinder fB1, in line contact on a ruling (state 29
// of the kept graph); the same PC as a point contact is rejected before any search.
TEST_F(PlanarFaceOnTheCylinderInExample2, ItsPointContactIsRejectedBeforeAnySearch) {
  const GraphState from =
      stateAt(poseFromRowMajor({-0.5470928555533534, -0.5376884043741027, -0.6415454677605539, -0.050509320098929805,
                                -0.34889130901160575, 0.8431436294022681, -0.40912549993191266, 3.5259018992736726,
                                0.7608970113613568, 0.0, -0.6488726670937472, 6.445254658524149, 0.0, 0.0, 0.0, 1.0}));
  ASSERT_EQ(text(from.cf), "{(fA1-L-fB1,1)}");
  const Hypothesis h = hypothesisTo(from, "{(fA1-P-fB1,1)}");
  const std::uint64_t before = analyseCallsOnThisThread();
  const TransitionResult r = findTransition(*model_, from, h, settings());
  EXPECT_EQ(analyseCallsOnThisThread() - before, 0u);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.whyNot.find("fA1-P-fB1: a planar face touching a ruled face inside both"), std::string::npos) << r.whyNot;
  // A straight edge on the cylinder at a point is no such case: it crosses the ruling.
  EXPECT_FALSE(neverRead(cf("{(eA1-P-fB1,1)}")));
}

}  // namespace
}  // namespace catlas
