// analyse(pose): closed-form contacts (issue 3 "Done when"), the paper's Example 1 offsets, and for
// every case the penetration verdict 1e-3 lower and the empty CF 1e-3 higher.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include "contact/analyse.h"
#include "contact/appendix_a.h"
#include "contact/realise.h"
#include "graph/audit.h"
#include "test_helpers.h"
#include "topology/element_classes.h"

namespace catlas {
namespace {

struct Case {
  const char* sample;
  Pose pose;
  Vec3 approach;  // unit direction that moves A into B
  const char* cf;
  double depth = 1e-3;  // overlap 1e-3 along the approach gives (the deepest face normal's share of it)
};

Pose translated(const Pose& p, const Vec3& d) {
  Pose q = p;
  q.translation() += d;
  return q;
}

void expectCase(const Case& c) {
  const Scene s = test::loadSample(c.sample);
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis at = analyse(model, c.pose);
  EXPECT_FALSE(at.penetration) << c.sample << " depth " << at.depth;
  EXPECT_EQ(at.cf.text(s.a, s.b), c.cf) << c.sample;
  const Analysis lower = analyseDeepest(model, translated(c.pose, 1e-3 * c.approach));
  EXPECT_TRUE(lower.penetration) << c.sample << ": 1e-3 into B must penetrate, got " << lower.cf.text(s.a, s.b);
  EXPECT_NEAR(lower.depth, c.depth, 1e-5) << c.sample;
  // analyse() gives the same verdict, with an overlap beyond eps that need not be the deepest.
  const Analysis quick = analyse(model, translated(c.pose, 1e-3 * c.approach));
  EXPECT_TRUE(quick.penetration) << c.sample;
  EXPECT_GT(quick.depth, model.epsilon()) << c.sample;
  EXPECT_LE(quick.depth, lower.depth + 1e-12) << c.sample;
  const Analysis higher = analyse(model, translated(c.pose, -1e-3 * c.approach));
  EXPECT_FALSE(higher.penetration) << c.sample;
  EXPECT_EQ(higher.cf.text(s.a, s.b), "{}") << c.sample;
}

Pose pose6(double tx, double ty, double tz, double rx, double ry, double rz) { return poseFromVector({tx, ty, tz, rx, ry, rz}); }

// What analyse() reads in a sample's scene at a pose given as catlas prints it.
struct Reading {
  Scene scene;
  Analysis an;
  std::string cf;
};
Reading readAt(const char* sample, const char* pose) {
  Reading r{test::loadSample(sample), {}, {}};
  const ContactModel model(r.scene.a, r.scene.b, r.scene.tolerance);
  r.an = analyse(model, parsePose(pose));
  r.cf = r.an.cf.text(r.scene.a, r.scene.b);
  return r;
}

// At the pose the sample's objects do not penetrate and analyse reads exactly cf.
::testing::AssertionResult readsAt(const char* sample, const char* pose, const std::string& cf) {
  const Reading r = readAt(sample, pose);
  if (r.an.penetration) return ::testing::AssertionFailure() << sample << " penetrates at " << pose;
  if (r.cf != cf) return ::testing::AssertionFailure() << sample << " reads " << r.cf << ", not " << cf;
  return ::testing::AssertionSuccess();
}

TEST(Analyse, SphereRestingOnAPlaneIsAPointContact) {
  expectCase({"sphere_on_slab", pose6(0.3, -1.2, 1, 0.4, 0.1, 2), -Vec3::UnitZ(), "{(fA0-P-fB0,1)}"});
}

TEST(Analyse, CylinderLyingOnAPlaneIsALineContact) {
  expectCase({"cylinder_on_slab", pose6(0, 0, 1, 0, 0, 0.3), -Vec3::UnitZ(), "{(fA0-L-fB0,1)}"});
}

TEST(Analyse, CubeFaceOnAPlaneIsAPlaneContact) {
  expectCase({"cube_on_slab", pose6(1, 2, 0.5, 0, 0, 0.7), -Vec3::UnitZ(), "{(fA1-PL-fB0,1)}"});
}

// The area of a convex outline in the plane z = const (its points in order round it).
double areaInXY(const std::vector<Vec3>& poly) {
  double twice = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % poly.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(twice);
}

// The area of the unit square centred at (cx, 0), turned by a about z, left of the line x = 5.
double squareLeftOfFive(double cx, double a) {
  std::vector<Vec3> sq, clipped;
  for (const auto& [u, v] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
    sq.emplace_back(cx + u * std::cos(a) - v * std::sin(a), u * std::sin(a) + v * std::cos(a), 0);
  for (size_t i = 0; i < sq.size(); ++i) {
    const Vec3& p = sq[i];
    const Vec3& q = sq[(i + 1) % sq.size()];
    if (p.x() <= 5) clipped.push_back(p);
    if ((p.x() - 5) * (q.x() - 5) < 0) clipped.push_back(p + (q - p) * ((5 - p.x()) / (q.x() - p.x())));
  }
  return areaInXY(clipped);
}

// A plane contact's outline is the two faces' overlap, its corners where the faces' boundaries are
// or cross: the cube face down on the slab, turned by 0.3 and hanging 0.3 over the slab's edge
// x = 5, outlined only by the faces' interior samples, covered 0.93 of the overlap's area.
TEST(Analyse, APlaneContactsOutlineIsTheFacesOverlap) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  for (const auto& [cx, a] : {std::pair{0.0, 0.0}, {1.0, 0.7}, {4.8, 0.3}, {5.2, 0.0}, {4.9, 0.785}}) {
    const Analysis an = analyse(model, pose6(cx, 0, 0.5, 0, 0, a));
    ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA1-PL-fB0,1)}") << cx << " " << a;
    const std::vector<Vec3>& outline = an.regions.at(0).points;
    EXPECT_NEAR(areaInXY(outline), squareLeftOfFive(cx, a), 1e-4) << cx << " " << a;
    for (const Vec3& q : outline) {
      EXPECT_NEAR(q.z(), 0, model.epsilon());
      EXPECT_LE(q.x(), 5 + model.epsilon()) << cx << " " << a;
      const double u = (q.x() - cx) * std::cos(a) + q.y() * std::sin(a), v = -(q.x() - cx) * std::sin(a) + q.y() * std::cos(a);
      EXPECT_LE(std::max(std::abs(u), std::abs(v)), 0.5 + model.epsilon()) << cx << " " << a;
    }
  }
}

// A planar face tilted past a line of contact touches along that line alone: the unit cube face
// down at the slab's corner vB0 = (-5, -5, 0), turned about z and tilted about the slab's edge eB0
// (y = -5) so that it rises over the top. Its bottom edge beside eB0, or its face over the other
// edge eB3 (x = -5), stays within eps of the top for a while: the readings were
// {(eA5-L-fB0,1),(fA1-L-eB0,1)} and {(fA1-L-eB0,1),(fA1-L-eB3,1)}, which would hold only with the
// faces flush (two lines of one plane on another plane).
TEST(Analyse, APlanarFaceTiltedPastALineOfContactTouchesAlongThatLineAlone) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Vec3 pivot(0, -5, 0);
  for (const auto& [cx, cy, turn, tilt] : {std::tuple{-4.7, -5.0, -0.33, 5e-4}, {-4.7, -5.1, -0.33, 1e-3}, {-4.9, -5.1, 0.5, 5e-4},
                                           {-5.1, -5.1, 0.5, 5e-4}, {-4.7, -5.1, -0.33, 1e-2}}) {
    Pose flat = Pose::Identity();
    flat.linear() = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix();
    flat.translation() = Vec3(cx, cy, 0.5);
    const Analysis level = analyse(model, flat);
    EXPECT_EQ(level.cf.text(s.a, s.b), "{(fA1-PL-fB0,1)}") << cx << " " << cy << " " << turn;
    Pose tilted = Pose::Identity();
    tilted.linear() = Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix();
    tilted.translation() = pivot - tilted.linear() * pivot;
    const Analysis an = analyse(model, tilted * flat);
    EXPECT_FALSE(an.penetration);
    EXPECT_EQ(an.cf.text(s.a, s.b), "{(fA1-L-eB0,1)}") << cx << " " << cy << " " << turn << " " << tilt;
  }
  // The cylinder's end disc fA2 pivoting on the corner's rim eB6 (y = 0 on the top z = 2) along a
  // chord 0.03 from its centre, tilted by 0.0022 down into the notch: its rim passes 7e-5 below the
  // notch's other rim eB2 (x = 0), over no point of the top, and read as a second contact,
  // {(eA1-P-eB2,1),(fA2-L-eB6,1)} (a state of the twenty-eighth session's unseen-scene graph).
  EXPECT_TRUE(readsAt("cylinder_in_corner",
                      "1.0000291483527408 0.03576660065455844 3.9999260152785165 "
                      "-0.3702596894932346 1.5397202466489186 0.3668264698708848",
                      "{(fA2-L-eB6,1)}"));
}

// Flush faces overlapping by less than the plane contact's test of area are still one region of the
// two faces: the unit cube face down on the slab, its corner vA6 over the slab's corner vB0 by d
// each way, read the square's four corners, {(eA5-P-eB0,1),(eA6-P-eB3,1),(fA1-P-vB0,1),(vA6-P-fB0,1)},
// for d = 0.01 and 0.003 (local maxima of card(CF), which --auto-seeds picked). Narrower than eps
// the overlap is a point: the slab's corner on the face, then the two corners on each other.
TEST(Analyse, FacesFlushOverACornerTooSmallForTheirSamplesAreAPlaneContact) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  for (const auto& [d, cf] : {std::pair{0.01, "{(fA1-PL-fB0,1)}"}, {0.003, "{(fA1-PL-fB0,1)}"}, {3e-4, "{(fA1-P-vB0,1)}"},
                              {1e-4, "{(vA6-P-vB0,1)}"}}) {
    const Analysis an = analyse(model, pose6(-5.5 + d, -5.5 + d, 0.5, 0, 0, 0));
    EXPECT_FALSE(an.penetration) << d;
    EXPECT_EQ(an.cf.text(s.a, s.b), cf) << d;
    if (an.regions.size() == 1 && an.regions[0].pc.type == ContactType::Plane) {
      EXPECT_NEAR(areaInXY(an.regions[0].points), d * d, 1e-3 * d * d) << d;
    }
  }
}

// A straight edge lying in a face's plane across a hole in the face touches it along a line on each
// side: the prism's bottom edge eA1 on the corner's top z = 2, from the block's corner vB11 across
// the notch's mouth to 0.019 past its far rim. It read the four ends, {(eA1-P-eB2,1),(eA1-P-eB6,1),
// (vA1-P-vB11,1),(vA2-P-fB5,1)} (a pose --auto-seeds picked): the line between the two rims'
// crossings, over the mouth, is on no face, and the pair was not tried again between other ends.
TEST(Analyse, AnEdgeLyingAcrossAHoleInAFaceTouchesItOnEachSide) {
  const Reading r = readAt("prism_in_corner",
                           "-1.2639277238214586 0.57789605525493759 2.8281412769464742 "
                           "-0.93002708078446594 0.35839124262256072 -0.67524120486434391");
  EXPECT_FALSE(r.an.penetration);
  EXPECT_EQ(r.cf, "{(eA1-L-fB5,2)}");
}

// A face of A flush on B's floor, reaching across the floor's concave crease into the wall, is
// inside B: the prism on the corner's floor, turned by 0.0142 so that its bottom edge eA3 runs from
// the crease eB4 at x = 1.51 to 0.007 into the wall at x = 2. Its samples there lie in the floor's
// plane, nearest the crease, and read as no penetration: {(eA3-L-eB4,1),(fA0-PL-fB2,1),(vA0-P-eB4,1)}
// (a pose --auto-seeds picked as a local maximum of card(CF)). 0.01 away from the wall it is clear.
TEST(Analyse, AFaceFlushOnAFloorReachingIntoTheWallPenetrates) {
  const Scene s = test::loadSample("prism_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis into = analyseDeepest(model, pose6(3.0247080468115826, 0.97857511294115429, 0, 0, 0, -0.01421636964744636));
  EXPECT_TRUE(into.penetration) << into.cf.text(s.a, s.b);
  EXPECT_TRUE(analyse(model, pose6(3.0247080468115826, 0.97857511294115429, 0, 0, 0, -0.01421636964744636)).penetration);
  const Analysis clear = analyse(model, pose6(3.0247080468115826, 0.98857511294115429, 0, 0, 0, -0.01421636964744636));
  EXPECT_FALSE(clear.penetration);
  EXPECT_EQ(clear.cf.text(s.a, s.b), "{(fA0-PL-fB2,1)}");
}

TEST(Analyse, CubeEdgeOnAPlaneIsALineContact) {
  expectCase({"cube_on_slab", pose6(0, 0, std::sqrt(0.5), M_PI / 4, 0, 0), -Vec3::UnitZ(), "{(eA4-L-fB0,1)}"});
}

// A line contact's segment is the part of the line on both elements, ending where the first of them
// ends: the cube's bottom edge on the slab from x = -0.5 to 0.5 (it read 0.500284, the tolerance past
// each end), the cylinder's lowest line from rim to rim, the cube's vertical edge against the
// corner's wall from the floor to its top (it reached 1.4e-4 below the floor).
TEST(Analyse, ALineContactsSegmentEndsWhereTheElementsEnd) {
  struct LineCase {
    const char* sample;
    Pose pose;
    const char* pc;
    Vec3 end0, end1;  // either order
  };
  const double h = std::sqrt(0.5), c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  // The cube turned by -30 degrees about z with its vertical edge eA9 (at x = y = -0.5 in the cube)
  // on the wall x = 0: the cube's centre at x0, the edge's foot on the floor.
  const double x0 = 0.5 * (c + sn);
  const Vec3 foot(0, 1 + 0.5 * sn - 0.5 * c, 0);
  // The cylinder (length 4 along x) turned by 0.3 about z: its lowest line from rim to rim.
  const Vec3 rim(2 * std::cos(0.3), 2 * std::sin(0.3), 0);
  for (const LineCase& lc : {LineCase{"cube_on_slab", pose6(0, 0, h, M_PI / 4, 0, 0), "eA4-L-fB0", {-0.5, 0, 0}, {0.5, 0, 0}},
                             LineCase{"cube_on_slab", pose6(2, 1, h, M_PI / 4, 0, 0), "eA4-L-fB0", {1.5, 1, 0}, {2.5, 1, 0}},
                             LineCase{"cylinder_on_slab", pose6(0, 0, 1, 0, 0, 0.3), "fA0-L-fB0", -rim, rim},
                             LineCase{"cube_in_corner", pose6(x0, 1, 0.5, 0, 0, -M_PI / 6), "eA9-L-fB0", foot, foot + Vec3::UnitZ()}}) {
    const Scene s = test::loadSample(lc.sample);
    const ContactModel model(s.a, s.b, s.tolerance);
    const Analysis an = analyse(model, lc.pose);
    ASSERT_FALSE(an.penetration) << lc.sample;
    bool found = false;
    for (const ContactRegion& r : an.regions) {
      if (pcText(r.pc, s.a, s.b) != lc.pc) continue;
      found = true;
      ASSERT_EQ(r.points.size(), 2u) << lc.pc;
      const bool swapped = (r.points[0] - lc.end0).norm() > (r.points[0] - lc.end1).norm();
      EXPECT_NEAR((r.points[swapped ? 1 : 0] - lc.end0).norm(), 0, 1e-6) << lc.sample << " " << r.points[0].transpose();
      EXPECT_NEAR((r.points[swapped ? 0 : 1] - lc.end1).norm(), 0, 1e-6) << lc.sample << " " << r.points[1].transpose();
    }
    EXPECT_TRUE(found) << lc.sample << " " << an.cf.text(s.a, s.b);
  }
}

// A planar curved edge lies in a plane (a plane contact, the paper's Fig. 7b) only when the whole edge
// does: a planar curve that is no line lies in a plane only if its own plane is that one. The cone
// tipped by a onto one point of its rim has a stretch of the rim within the tolerance of the slab
// (about +-0.1 rad at a = 0.065, where samples of the rim lie 0.098 rad apart): that is a point
// contact of the rim. It read eA0-PL-fB0 while three samples within eps of the face made a plane
// contact. Standing on its base, the contact is the disc's plane contact. Tipped by less than about
// 0.0012 rad it read as no contact: the gap changes so little along the rim that the rim-plane solve
// stalled short of the lowest point (the pair solver's eliminated-face phase is for that).
TEST(Analyse, ARimTippedOntoAPlaneTouchesAtOnePoint) {
  for (double a : {0.0003, 0.0006, 0.001, 0.002, 0.02, 0.0654, 0.2})
    expectCase({"cone_on_slab", pose6(0, 0, std::sin(a), 0, a, 0), -Vec3::UnitZ(), "{(eA0-P-fB0,1)}"});
  expectCase({"cone_on_slab", pose6(0.5, -1, 0, 0, 0, 0.3), -Vec3::UnitZ(), "{(fA1-PL-fB0,1)}"});
}

// The rim of the dished cone (its base hollowed into a conical dish) is the one part of it in the
// slab's plane when it stands upright: the plane contact of the edge itself, anywhere on the slab and
// turned any way about z, also hanging over the slab's side. Tipped, one point of the rim touches.
TEST(Analyse, ARimStandingInAPlaneIsAPlaneContactOfTheEdge) {
  for (const Pose& p : {pose6(0, 0, 0, 0, 0, 0), pose6(0.3, 0.2, 0, 0, 0, 0.7), pose6(4.5, 0, 0, 0, 0, 0)})
    expectCase({"dished_cone_on_slab", p, -Vec3::UnitZ(), "{(eA0-PL-fB0,1)}"});
  for (double a : {0.0005, 0.002, 0.05})
    expectCase({"dished_cone_on_slab", pose6(0, 0, std::sin(a), 0, a, 0), -Vec3::UnitZ(), "{(eA0-P-fB0,1)}"});
}

// A planar face tilted so little that all of it stays within eps of the plane it rests on is that
// face's plane contact, as one tilted along an edge within eps is the edge's line contact. Before,
// its edges read as their own contacts (the cube's two opposite edges' line contacts, the cone's
// rim's plane contact), since the face pair's solve needs the normals opposite to 1e-6. Tilted so
// that its far side is 2 eps up, the lowest edge (or rim point) alone touches.
TEST(Analyse, AFaceTiltedWithinTheToleranceIsAPlaneContact) {
  for (const char* sample : {"cube_on_slab", "cone_on_slab"}) {
    const Scene s = test::loadSample(sample);
    const ContactModel model(s.a, s.b, s.tolerance);
    const bool cube = std::string(sample) == "cube_on_slab";
    const double across = cube ? 1 : 2;  // the face's extent along the tilt
    // The cube's lowest edge (x = 0.5 of its bottom face) or the cone's rim point at x = 1 on the slab.
    auto tilted = [&](double a) {
      return cube ? pose6(0, 0, 0.5 * std::cos(a) + 0.5 * std::sin(a), 0, a, 0) : pose6(0, 0, std::sin(a), 0, a, 0);
    };
    for (double rise : {0.2, 0.6}) {
      const Analysis an = analyse(model, tilted(rise * model.epsilon() / across));
      EXPECT_FALSE(an.penetration) << sample;
      EXPECT_EQ(an.cf.text(s.a, s.b), "{(fA1-PL-fB0,1)}") << sample << " far side " << rise << " eps up";
    }
    const Analysis an = analyse(model, tilted(2 * model.epsilon() / across));
    EXPECT_EQ(an.cf.text(s.a, s.b), cube ? "{(eA5-L-fB0,1)}" : "{(eA0-P-fB0,1)}") << sample;
  }
}

// Likewise a straight edge or a ruled face's line tilted along its length so little that all of it
// stays within eps of the plane: the line contact of the edge or face. Before, its two ends read as
// their own point contacts (the cube's edge as its end vertices vA4 and vA5, the cylinder's bottom
// line as a point of each rim). Tilted so that the far end is 2 eps up, the lower end alone touches.
TEST(Analyse, ALineTiltedWithinTheToleranceIsALineContact) {
  const Scene cubeScene = test::loadSample("cube_on_slab");
  const ContactModel cube(cubeScene.a, cubeScene.b, cubeScene.tolerance);
  // The cube's edge eA4 down (a quarter turn about x), tipped by b about y: vA5 at x = 0.5 lowest.
  auto edgeDown = [](double b) {
    Pose p = Pose::Identity();
    p.linear() = (Eigen::AngleAxisd(b, Vec3::UnitY()) * Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())).toRotationMatrix();
    p.translation() = Vec3(0, 0, 0.5 * std::sin(b) + std::sqrt(0.5) * std::cos(b));
    return p;
  };
  const Scene cylScene = test::loadSample("cylinder_on_slab");
  const ContactModel cyl(cylScene.a, cylScene.b, cylScene.tolerance);
  // The cylinder (length 4 along x) tipped by a about y: its rim eA1 at x = 2 lowest.
  auto tipped = [](double a) { return pose6(0, 0, 2 * std::sin(a) + std::cos(a), 0, a, 0); };
  for (double rise : {0.3, 0.8}) {
    const Analysis e = analyse(cube, edgeDown(rise * cube.epsilon()));
    EXPECT_FALSE(e.penetration);
    EXPECT_EQ(e.cf.text(cubeScene.a, cubeScene.b), "{(eA4-L-fB0,1)}") << "far end " << rise << " eps up";
    const Analysis c = analyse(cyl, tipped(rise * cyl.epsilon() / 4));
    EXPECT_FALSE(c.penetration);
    EXPECT_EQ(c.cf.text(cylScene.a, cylScene.b), "{(fA0-L-fB0,1)}") << "far end " << rise << " eps up";
  }
  EXPECT_EQ(analyse(cube, edgeDown(2 * cube.epsilon())).cf.text(cubeScene.a, cubeScene.b), "{(vA5-P-fB0,1)}");
  EXPECT_EQ(analyse(cyl, tipped(2 * cyl.epsilon() / 4)).cf.text(cylScene.a, cylScene.b), "{(eA1-P-fB0,1)}");
}

// A straight edge lying in a face's plane over the face's edge by less than 1e-3 L (the shortest line
// a stretch within eps makes elsewhere) but more than a point region's tolerance (10 eps): the unit cube edge down (eA4 along
// x, its faces at 45 degrees), its end vA4 at x = 5 - s on the slab's top, the rest past the slab's
// edge eB1. It read {(eA4-P-eB1,1),(vA4-P-fB0,1)} for s from 0.006 to 0.014, the stretch's two ends
// as two PCs of one region; it is the edge's line on the top. (The prism's edge in the drum's disc,
// over its rim by 0.0066, read so in the thirtieth session's audit.) Across the top's corner, the
// same.
TEST(Analyse, AShortStretchOfAStraightEdgeOnAFaceIsItsLineContact) {
  const Scene sc = test::loadSample("cube_on_slab");
  const ContactModel model(sc.a, sc.b, sc.tolerance);
  ASSERT_LT(0.012, 1e-3 * model.lengthScale());
  ASSERT_LT(10 * model.epsilon(), 0.004);  // longer than a point region's tolerance
  for (double over : {0.004, 0.006, 0.012}) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()).toRotationMatrix();
    p.translation() = Vec3(5.5 - over, 0, std::sqrt(0.5));
    const Analysis an = analyse(model, p);
    ASSERT_FALSE(an.penetration) << over;
    EXPECT_EQ(an.cf.text(sc.a, sc.b), "{(eA4-L-fB0,1)}") << over;
    ASSERT_EQ(an.regions.size(), 1u) << over;
    ASSERT_EQ(an.regions[0].points.size(), 2u) << over;
    const double lo = std::min(an.regions[0].points[0].x(), an.regions[0].points[1].x());
    const double hi = std::max(an.regions[0].points[0].x(), an.regions[0].points[1].x());
    EXPECT_NEAR(lo, 5 - over, 2 * model.epsilon()) << over;
    EXPECT_NEAR(hi, 5, 2 * model.epsilon()) << over;
  }
  // The same edge turned by 45 degrees about z, across the top's corner vB1 = (5, -5, 0) from
  // (5 - a, -5) to (5, -5 + a): it read as its crossings of the corner's two edges,
  // {(eA4-P-eB0,1),(eA4-P-eB1,1)}, for a up to 0.01.
  for (double a : {0.003, 0.005, 0.009}) {
    Pose p = Pose::Identity();
    p.linear() = (Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()) * Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())).toRotationMatrix();
    p.translation() = Vec3(5 - a / 2, -5 + a / 2, std::sqrt(0.5));
    const Analysis an = analyse(model, p);
    ASSERT_FALSE(an.penetration) << a;
    EXPECT_EQ(an.cf.text(sc.a, sc.b), "{(eA4-L-fB0,1)}") << a;
  }
}

// The prism on the drum (samples/prism_on_drum, a settling audit's poses of the thirtieth session):
// its edges lying in a disc's plane over the rim by less than 1e-3 L (0.0069). Its edge eA2 from the
// corner vA2 on the disc fB1 to its crossing of the rim, 0.0066 (the edge exactly in the plane, and
// tilted 1e-5 out of it), read {(eA2-P-eB0,1),(vA2-P-fB1,1)}: one region, the line of the edge
// lying on the disc. The end face fA3's corner vA1 over the other disc, its edge eA4 on the disc for
// 0.0029 (21 eps) and its other edge eA0 crossing the rim 1.2 eps from the corner, read as the two
// edges' crossings of the rim, and with short lines as eA4's line and eA0's crossing: one region,
// eA4's line. The end face fA4's corner vA3 over the disc by 0.00075 (5.4 eps, within a point's
// tolerance) is one point contact, eA2's crossing of the rim.
TEST(Analyse, APrismsEdgeOverTheDrumsRimByAHairIsOneLine) {
  const Scene sc = test::loadSample("prism_on_drum");
  const ContactModel model(sc.a, sc.b, sc.tolerance);
  const std::pair<std::array<double, 6>, const char*> cases[] = {
      {{-3.1528521385424892, 3.1389069784295529, -0.53681748200970003, 2.4829696063131554, -0.23993747086196932, -0.89819809227740233},
       "{(eA2-L-fB1,1)}"},
      {{-3.1528346266836613, 3.1391357085326486, -0.53625353172732737, 2.4833921545626616, -0.23977234755197957, -0.8983579319469327},
       "{(eA2-L-fB1,1)}"},
      {{-3.5000000000001257, 2.6779353873297849, -1.2808736538500125, -0.24111127872209095, 7.2642477923557714e-14, 2.4762250206469785e-14},
       "{(eA2-P-eB0,1)}"},
      {{3.5000000000000004, -2.4991519440187497, -1.4347536457102803, 0.11953799304875891, -1.9065048116301486e-16, 3.9224535419317667e-17},
       "{(eA4-L-fB2,1)}"},
  };
  for (const auto& [pose, cf] : cases) {
    const Analysis an = analyse(model, poseFromVector(pose));
    EXPECT_FALSE(an.penetration) << cf;
    EXPECT_EQ(an.cf.text(sc.a, sc.b), cf);
  }
}

// A ruled face's ruling or a straight edge along a straight edge of the other object, tilted within
// eps along it: a line contact, as a ruling tilted within eps on a plane is. The cone of samples/cone_on_slab lies along
// the slab's edge eB1 (x = 5, z = 0) from outside, its ruling from the rim point (1, 0, 0) to the apex
// on the edge and its outward normal there the bisector (-1, 0, -1)/sqrt(2) of the slab's two faces,
// then turned by a about the axis through the apex across the ruling (in the plane of the edge's
// normals): its rim end rises (or sinks) by a sqrt(5). Within eps, it read as the ruling's two ends on
// the edge, {(eA0-P-eB1,1),(vA0-P-eB1,1)}, a CF no configuration has: two points of one straight
// edge hold the ruling between them. The cylinder of samples/cylinder_on_slab along the edge, its
// axis along y and tipped across the edge: its two rims' points read so too.
TEST(Analyse, ALineTiltedWithinTheToleranceAlongAStraightEdgeIsALineContact) {
  const Scene coneScene = test::loadSample("cone_on_slab");
  const ContactModel cone(coneScene.a, coneScene.b, coneScene.tolerance);
  auto coneAlongEdge = [](double a) {
    const Vec3 d = Vec3(-1, 0, 2).normalized(), n = Vec3(2, 0, 1).normalized();
    const Vec3 d2 = Vec3::UnitY(), n2 = Vec3(-1, 0, -1).normalized();
    Eigen::Matrix3d from, to;
    from << d, n, d.cross(n);
    to << d2, n2, d2.cross(n2);
    Pose p = Pose::Identity();
    p.linear() = to * from.transpose();
    p.translation() = Vec3(5, 0, 0) - p.linear() * Vec3(0.5, 0, 1);  // the ruling's middle on the edge
    const Vec3 apex = p * Vec3(0, 0, 2);
    Pose tilt = Pose::Identity();
    tilt.linear() = Eigen::AngleAxisd(a, d2.cross(n2)).toRotationMatrix();
    tilt.translation() = apex - tilt.linear() * apex;
    return Pose(tilt * p);
  };
  const Scene cylScene = test::loadSample("cylinder_on_slab");
  const ContactModel cyl(cylScene.a, cylScene.b, cylScene.tolerance);
  // The axis along y through (5, 0, 0) + (1, 0, 1)/sqrt(2), tipped by b about (-1, 0, 1)/sqrt(2)
  // through the line's middle (5, 0, 0): the rims' ends leave the edge by 2 b, one each way.
  auto cylinderAlongEdge = [](double b) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
    p.translation() = Vec3(5, 0, 0) + Vec3(1, 0, 1).normalized();
    Pose tilt = Pose::Identity();
    tilt.linear() = Eigen::AngleAxisd(b, Vec3(-1, 0, 1).normalized()).toRotationMatrix();
    tilt.translation() = Vec3(5, 0, 0) - tilt.linear() * Vec3(5, 0, 0);
    return Pose(tilt * p);
  };
  for (double off : {0.0, 0.4, -0.4, 0.8, -0.8}) {
    const Analysis c = analyse(cone, coneAlongEdge(off * cone.epsilon() / std::sqrt(5.0)));
    EXPECT_FALSE(c.penetration) << off;
    EXPECT_EQ(c.cf.text(coneScene.a, coneScene.b), "{(fA0-L-eB1,1)}") << "rim end " << off << " eps off the edge";
    const Analysis y = analyse(cyl, cylinderAlongEdge(off * cyl.epsilon() / 4));
    EXPECT_FALSE(y.penetration) << off;
    EXPECT_EQ(y.cf.text(cylScene.a, cylScene.b), "{(fA0-L-eB1,1)}") << "rims " << off / 2 << " eps off the edge";
  }
  // Farther, the apex alone touches (the rim end 2 eps off).
  EXPECT_EQ(analyse(cone, coneAlongEdge(2 * cone.epsilon() / std::sqrt(5.0))).cf.text(coneScene.a, coneScene.b), "{(vA0-P-eB1,1)}");
  // The unit cube's edge eA7 (x = z = -0.5) along the slab's edge, turned by 0.35 about it, and its
  // end vA7 moved off the edge by a (about (-1, 0, 1)/sqrt(2) through vA4's end at y = -0.5): it read
  // {(vA4-P-eB1,1),(vA7-P-eB1,1)}; the edges touch along their line (e-e touch).
  const Scene cubeScene = test::loadSample("cube_on_slab");
  const ContactModel cube(cubeScene.a, cubeScene.b, cubeScene.tolerance);
  auto cubeEdgeAlongEdge = [](double a) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(0.35, Vec3::UnitY()).toRotationMatrix();
    p.translation() = Vec3(5, 0, 0) - p.linear() * Vec3(-0.5, 0, -0.5);
    const Vec3 end(5, -0.5, 0);
    Pose tilt = Pose::Identity();
    tilt.linear() = Eigen::AngleAxisd(a, Vec3(-1, 0, 1).normalized()).toRotationMatrix();
    tilt.translation() = end - tilt.linear() * end;
    return Pose(tilt * p);
  };
  for (double off : {0.0, 0.4, -0.4, 0.7, -0.7}) {
    const Analysis e = analyse(cube, cubeEdgeAlongEdge(off * cube.epsilon()));
    EXPECT_FALSE(e.penetration) << off;
    EXPECT_EQ(e.cf.text(cubeScene.a, cubeScene.b), "{(eA7-L-eB1,1)}") << "far end " << off << " eps off the edge";
    ASSERT_EQ(e.regions.size(), 1u);
    EXPECT_FALSE(e.regions[0].cross);
  }
  EXPECT_EQ(analyse(cube, cubeEdgeAlongEdge(-2 * cube.epsilon())).cf.text(cubeScene.a, cubeScene.b), "{(vA4-P-eB1,1)}");
}

// The peg of samples/peg_in_hole leaning on the hole's wall (radius 1.25) along a generator from
// its bottom rim at z = -1.9 to the mouth's rim, turned by b about the wall's normal through the
// middle of that stretch, and pushed out of the wall as far as it then penetrates (by more than
// eps). Its generator is skew to the wall's rulings now: in the cross-sections the peg's centre,
// offset by d = 0.95 b along the wall at the two ends, sinks 2 d^2 deeper there than in the middle
// (the circles' gap R - r - |c|, c the centre's offset). The bottom rim and the mouth's rim touch,
// and the gap along the side between them has a saddle in the middle. For 2 d^2 within eps the
// peg is not pushed at all: the middle touches and the ends overlap within eps, so its side lies
// within eps of the wall all along from the bottom rim to the mouth, a line contact, as a straight
// edge tilted within eps on a plane is (the saddle once read as a third contact, fA0-P-fB2, and then
// the two ends' contacts alone). Upright, the peg touches along its one line.
Pose pegLeaningSkew(const ContactModel& model, double middleGap) {
  const double b = std::sqrt(middleGap / 2) / 0.95;
  const Vec3 pivot(1.25, 0, -0.95);
  Pose upright = Pose::Identity();
  upright.translation() = Vec3(0.25, 0, 0.1);
  Pose turned = Pose::Identity();
  turned.linear() = Eigen::AngleAxisd(b, Vec3::UnitX()).toRotationMatrix();
  turned.translation() = pivot - turned.linear() * pivot;
  const Pose start = turned * upright;
  double lo = 0, hi = 0.01;  // pushed by lo along -x it overlaps, by hi it is clear
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    (analyse(model, translated(start, Vec3(-mid, 0, 0))).penetration ? lo : hi) = mid;
  }
  return translated(start, Vec3(-hi, 0, 0));
}

TEST(Analyse, APegLeaningSkewOnTheWallIsALineWithinEpsAndItsTwoEndsBeyond) {
  const Scene s = test::loadSample("peg_in_hole");
  const ContactModel model(s.a, s.b, s.tolerance);
  EXPECT_EQ(analyse(model, pegLeaningSkew(model, 0)).cf.text(s.a, s.b), "{(fA0-L-fB2,1)}");
  const Analysis within = analyse(model, pegLeaningSkew(model, 0.3 * model.epsilon()));
  ASSERT_FALSE(within.penetration);
  EXPECT_EQ(within.cf.text(s.a, s.b), "{(fA0-L-fB2,1)}");
  const Analysis beyond = analyse(model, pegLeaningSkew(model, 3 * model.epsilon()));
  ASSERT_FALSE(beyond.penetration);
  EXPECT_EQ(beyond.cf.text(s.a, s.b), "{(eA0-P-fB2,1),(fA0-P-eB0,1)}");
}

// The cylinder of samples/cylinder_rims (radius 1, 4 long) lying on the drum (radius 2, 4 long), its
// middle 0.5 along, turned by b about the vertical through its centre: the two axes are skew. A's
// lowest ruling stays at height 2 and runs sideways by s sin b at s along it from the turn, so it
// rises above the drum by sqrt(4 + (s sin b)^2) - 2, about (s b)^2 / 4, most at A's rim eA0 (s = -2):
// b^2. Where that stays within eps the ruling lies within eps of the drum over the whole stretch both
// hold, from eA0 to the drum's rim eB1: a line contact, however skew, as a straight edge tilted within
// eps on a plane is. Beyond eps it is a point contact at the turn.
TEST(Analyse, SkewCylindersWithinEpsAllAlongTouchAlongALine) {
  const Scene s = test::loadSample("cylinder_rims");
  const ContactModel model(s.a, s.b, s.tolerance);
  auto turned = [&](double farGap) { return pose6(0.5, 0, 3, 0, 0, std::sqrt(farGap)); };
  for (const double k : {1e-6, 0.01, 0.5, 0.95}) {
    const Analysis a = analyse(model, turned(k * model.epsilon()));
    ASSERT_FALSE(a.penetration) << k;
    EXPECT_EQ(a.cf.text(s.a, s.b), "{(fA0-L-fB0,1)}") << "far end " << k << " eps up";
    ASSERT_EQ(a.regions.size(), 1u);
    ASSERT_EQ(a.regions[0].points.size(), 2u);
    const double from = std::min(a.regions[0].points[0].x(), a.regions[0].points[1].x());
    const double to = std::max(a.regions[0].points[0].x(), a.regions[0].points[1].x());
    EXPECT_NEAR(from, -1.5, 1e-3) << k;  // A's rim eA0, turned by at most 0.013
    EXPECT_NEAR(to, 2.0, 1e-3) << k;     // the drum's rim eB1
  }
  for (const double k : {1.1, 10.0}) {
    const Analysis a = analyse(model, turned(k * model.epsilon()));
    ASSERT_FALSE(a.penetration) << k;
    EXPECT_EQ(a.cf.text(s.a, s.b), "{(fA0-P-fB0,1)}") << "far end " << k << " eps up";
  }
}

// The cylinder lying on the corner's top z = 2 along y, its lowest ruling at x = off: from y = -2 to
// 0 on the top's front part, then over the notch (x, y in [0, 2]), past the notch's rim eB2 (x = 0,
// z = 2) by off, where the cylinder is off^2 / 2 above the rim (within eps = 1.4e-4 for off up to
// 0.016). It lies in the top's closure all along, one line from y = -2 to 2 (Def. 3.1), whichever
// side of the rim it is on; farther off, the rim is out of reach and the line ends at the notch.
TEST(Analyse, ALineGoingOnPastItsFaceAlongTheFacesRimIsOneLine) {
  const Scene s = test::loadSample("cylinder_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  auto lyingAt = [](double off) { return pose6(off, 0, 3, 0, 0, M_PI / 2); };
  auto stretch = [](const Analysis& a) {
    const double y0 = a.regions.at(0).points.at(0).y(), y1 = a.regions.at(0).points.at(1).y();
    return std::make_pair(std::min(y0, y1), std::max(y0, y1));
  };
  for (const double off : {-0.005, 0.0, 1e-4, 0.002, 0.005, 0.01}) {
    const Analysis a = analyse(model, lyingAt(off));
    ASSERT_FALSE(a.penetration) << off;
    EXPECT_EQ(a.cf.text(s.a, s.b), "{(fA0-L-fB5,1)}") << "off " << off;
    ASSERT_EQ(a.regions.size(), 1u) << off;
    EXPECT_NEAR(stretch(a).first, -2, 1e-3) << off;
    EXPECT_NEAR(stretch(a).second, 2, 1e-3) << off;
  }
  const Analysis beyond = analyse(model, lyingAt(0.1));
  EXPECT_EQ(beyond.cf.text(s.a, s.b), "{(fA0-L-fB5,1)}");
  ASSERT_EQ(beyond.regions.size(), 1u);
  EXPECT_NEAR(stretch(beyond).first, -2, 1e-3);
  EXPECT_NEAR(stretch(beyond).second, 0, 1e-3);
}

// The cylinder standing on its end disc fA2 over the notch's mouth (the square x, y in [0, 2] of the
// top's plane z = 2), centred in it: the disc's rim eA1 lies in the top's plane but meets the top
// only where it is tangent to the notch's rims eB2 (x = 0) and eB6 (y = 0), at (0, 1, 2) and
// (1, 0, 2). Two point contacts of the rim with those edges: not the rim's plane contact with the
// top (which needs a stretch of the rim on it, Fig. 7b), nor the disc's line contacts with the
// edges, though each edge stays within eps of the disc over 2 sqrt(2 eps) = 0.034.
TEST(Analyse, ARimInscribedInTheMouthOfANotchTouchesItsSidesAtPoints) {
  const Scene s = test::loadSample("cylinder_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis inscribed = analyse(model, pose6(1, 1, 4, 0, M_PI / 2, 0));
  ASSERT_FALSE(inscribed.penetration);
  EXPECT_EQ(inscribed.cf.text(s.a, s.b), "{(eA1-P-eB2,1),(eA1-P-eB6,1)}");
}

TEST(Analyse, CubeVertexOnAPlaneIsAPointContact) {
  // The diagonal (-1,-1,-1) turned to point straight down: vertex vA4 at (-.5,-.5,-.5) touches.
  const Vec3 axis = Vec3(1, -1, 0).normalized();
  const double angle = std::acos(1 / std::sqrt(3.0));
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  p.translation() = Vec3(0.2, 0.1, std::sqrt(3.0) / 2);
  expectCase({"cube_on_slab", p, -Vec3::UnitZ(), "{(vA4-P-fB0,1)}"});
}

TEST(Analyse, CrossingStraightEdges) {
  // The cube's lowest edge eA4 (along x after a quarter turn about x) tilted down by beta about y so it
  // rests across the slab's edge eB1 (top face / x = 5 face) at (5, 0, 0).
  const double beta = 0.3;
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(beta, Vec3::UnitY()) * Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())).toRotationMatrix();
  p.translation() = Vec3(5 + std::sqrt(0.5) * std::sin(beta), 0, std::sqrt(0.5) * std::cos(beta));
  // Overlap is measured along the common normal of the two edges, which leans by beta.
  expectCase({"cube_on_slab", p, -Vec3::UnitZ(), "{(eA4-P-eB1,1)}", 1e-3 * std::cos(beta)});
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis an = analyse(model, p);
  ASSERT_EQ(an.regions.size(), 1u);
  EXPECT_TRUE(an.regions[0].cross);
  EXPECT_LT((an.regions[0].points[0] - Vec3(5, 0, 0)).norm(), 1e-6);
}

// A cylinder (radius 1, axis x) in a 90-degree V-groove (samples/cylinder_in_vgroove): two line
// contacts, its axis sqrt(2) above the groove's bottom, the lines at y = -+sqrt(2)/2, z = sqrt(2)/2
// over the cylinder's length. Lowered by 1e-3 it overlaps each wall by 1e-3 cos 45 degrees. Its
// configurations slide along the groove and turn about the axis (2 DOF); lifted off one wall, the line
// on the other has 4 (across the wall, along it, about the axis, about the wall's normal).
TEST(Analyse, CylinderInAVGrooveTouchesBothWallsAlongALine) {
  const double h = std::sqrt(2.0), r = std::sqrt(0.5);
  expectCase({"cylinder_in_vgroove", pose6(0, 0, h, 0, 0, 0), -Vec3::UnitZ(), "{(fA0-L-fB0,1),(fA0-L-fB1,1)}", 1e-3 * r});
  const Scene s = test::loadSample("cylinder_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis an = analyse(model, pose6(0.7, 0, h, 0.4, 0, 0));  // slid along and turned about its axis
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA0-L-fB0,1),(fA0-L-fB1,1)}");
  for (const ContactRegion& reg : an.regions) {
    ASSERT_EQ(reg.points.size(), 2u);
    const double side = reg.pc.b.index == 0 ? -1 : 1;  // fB0 is the wall y = -z
    for (const Vec3& p : reg.points) {
      EXPECT_NEAR(p.y(), side * r, 1e-6);
      EXPECT_NEAR(p.z(), r, 1e-6);
    }
    EXPECT_NEAR(std::abs(reg.points[0].x() - reg.points[1].x()), 4, 1e-6);
  }
  EXPECT_EQ(manifoldDof(model, an.cf, pose6(0.7, 0, h, 0.4, 0, 0), &an), 2);
  // Up the wall fB0 by 0.5: the line on fB1 is gone.
  const Pose up = pose6(0, -0.5 * r, h + 0.5 * r, 0, 0, 0);
  const Analysis one = analyse(model, up);
  ASSERT_EQ(one.cf.text(s.a, s.b), "{(fA0-L-fB0,1)}");
  EXPECT_EQ(manifoldDof(model, one.cf, up, &one), 4);
}

// Two circular rims tangent at one point, end to end (samples/cylinder_rims): the contact is the rims'
// own (Def. 3.1), a touch. Their tangents are parallel there, so the edges' common normal is no
// contact normal; with A turned by 1e-5..1e-3 about an axis through the point the tangents differ by
// that much and their cross product points anywhere, also outside both edges' normal cones. That read
// as A's lateral face fA0 touching B's rim, or A's rim touching B's lateral face fB0 (Example 1's
// completion met the same, the lens's rim tangent to the dish's, as two cap contacts at one point).
TEST(Analyse, TangentRimsTouchAtTheirCommonPoint) {
  expectCase({"cylinder_rims", pose6(-4, 3, 0, 0, 0, 0), Vec3(1, -1, 0).normalized(), "{(eA1-P-eB0,1)}", 1e-3 / std::sqrt(2.0)});
  const Scene s = test::loadSample("cylinder_rims");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Vec3 touch(-2, 2, 0);
  for (double angle : {1e-5, 1e-4, 1e-3})
    for (const Vec3& axis : {Vec3(1, 1, 0), Vec3(1, -1, 0), Vec3(-1, -1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}) {
      // A turned about the line through the touching point along axis.
      Pose p = Pose::Identity();
      p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
      p.translation() = p.linear() * (Vec3(-4, 3, 0) - touch) + touch;
      const Analysis an = analyse(model, p);
      EXPECT_FALSE(an.penetration) << angle << " about " << axis.transpose();
      EXPECT_EQ(an.cf.text(s.a, s.b), "{(eA1-P-eB0,1)}") << angle << " about " << axis.transpose();
      if (an.regions.size() == 1) {
        EXPECT_LT((an.regions[0].points[0] - touch).norm(), 1e-6);
      }
    }
}

// The same normal search must leave edges' ends to their vertices: on a motion of Example 3's graph A's
// arc eA4 ends at vA2 on the notch face fB1, right beside B's vertex vB3 where the rim eB3 ends, the
// two arcs nearly parallel there. That is not eA4-P-eB3 (the pose was arc 167-339's 7th in an earlier
// docs/results/example3.partial.graph.json). vA2 lies in the notch's crease eB2 there (1e-11 from it),
// a point of that edge, not of fB1, and vA2 and eB2 bound fA3 and fB2, whose plane region holds the
// point: no PC of its own (Def. 3.1). It read as vA2-P-fB1 beside the plane contact until 2026-12-18.
TEST(Analyse, AnEdgeTouchAtAnEdgesEndIsTheVertexContact) {
  EXPECT_TRUE(readsAt("example3", "3.2681490503380923e-16 -1.9999999786549425 3.0002803824144779 "
                                  "-0.00011474626348266378 1.5707963237489759 -0.00011474626348239313",
                      "{(fA3-PL-fB2,1)}"));
}

// A curved edge's point contact joined within eps to the vertex at its end is one region, the edge's
// (Def. 3.1: a contact at a point of an edge belongs to the edge). Example 3's audit pose: the arc eA4
// dips 2.7e-6 into the notch face fB2 0.0037 from its end vertex vA2, which lies on fB2, and the gap
// along the arc between stays within eps. It read as a second PC, vA2-P-fB2, until 2026-12-24.
TEST(Analyse, AVertexBesideItsEdgesPointContactIsTheEdgesContact) {
  EXPECT_TRUE(readsAt("example3", "1.5671706866626711 -2.0000000000053242 2.3141827439616063 "
                                  "-0.49725654524317559 0.23869248311859334 0.87876413606846349",
                      "{(eA4-P-fB2,1),(fA0-P-fB1,1)}"));
}

// Two nearly parallel edges' ends far apart are no contact. Example 3's audit pose: A's face fA2 lies
// on the notch face fB2 with its corner vA2 in the crease eB2, 0.214 above the notch's corner vB0, and
// A's edge eA1 (ending at vA2) runs 0.214 above B's crease eB1 (ending at vB0), tipped by 4e-6 rad.
// Measured along the two edges' common normal their gap was 1e-11, and the pinned solution's vertices
// read as vA2-P-vB0, a vertex in two PCs, until 2026-12-24.
TEST(Analyse, NearlyParallelEdgesFarApartAreNoContact) {
  EXPECT_TRUE(readsAt("example3", "-5.7914502288398422e-16 -1.9999999999931912 0.2136293524411321 "
                                  "-3.6930273605163896e-06 3.1940401339968301e-17 -1.7098596368007626e-16",
                      "{(fA2-PL-fB2,1),(vA2-P-eB2,1)}"));
}

// A vertex in a crease presses on both of its faces, and its edge's point on one of them holds only
// that one's normal: the vertex stays. Example 3's state 99 (the kept partial graph of 2026-12-24,
// 18:10): the arc eA5 touches the notch face fB3 beside its end vA1, which lies in the crease eB1
// between fB2 and fB3, and its other end vA2 is on fB1.
TEST(Analyse, AVertexInACreaseStaysBesideItsEdgesPointOnOneFace) {
  EXPECT_TRUE(readsAt("example3", "0.002247643063276478 -0.003457593707071615 1.999999988972723 "
                                  "1.2073166576003642 1.2107659602987855 -1.2088037324993794",
                      "{(eA5-P-fB3,1),(vA1-P-eB1,1),(vA2-P-fB1,1)}"));
}

// The same on a concave face: Example 2's elliptic edge eA2 lying almost conformally in the dish fB0,
// touching it 0.008 from its pole vA1, which is on the dish too, within eps all the way between (state
// 15 of the kept Example 2 (a) graph until 2026-12-24, read {(eA2-P-fB0,1),(vA1-P-fB0,1)}). Where the
// two contacts lie far apart, on the paraboloid fB2 (4.5 between them), they stay two PCs.
TEST(Analyse, AVertexJoinedToItsEdgesContactInADishIsTheEdgesContact) {
  EXPECT_TRUE(readsAt("example2", "0.47088150235232334 -0.07518492226219879 4.884366969100652 "
                                  "0.898220906155288 2.6770808514955022 -0.6888666709925817",
                      "{(eA2-P-fB0,1)}"));
  EXPECT_TRUE(readsAt("example2", "1.6438153161138815 -0.748273574086997 -3.2685081086007775 "
                                  "0.40530329195622483 2.280841503174582 1.292445343376403",
                      "{(eA2-P-fB2,1),(vA2-P-fB2,1)}"));
}

// Example 3's octant with its disc fA1 flat on the notch face fB2, its straight edge eA1 along fB1 and
// its corner vA1 down on fB3: vA1 is a corner of fA1, so it lies in the crease between fB2 and fB3, a
// point of that edge (Def. 3.1: of the edge, not of fB3), and on the boundary of fA1's plane contact
// with fB2, whose elements it and the crease bound. The CF is the line and the plane contact; with
// vA1-P-fB3 it is no CF at all, and realise says so.
TEST(Analyse, AVertexInACreaseBesideItsFlatFaceIsThePlaneContacts) {
  const Scene s = test::loadSample("example3");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Pose tipped = parsePose("4.00757e-16 3.2089e-16 0.251874 0.099162 0.099162 -1.56852");
  const RealiseResult r = realise(model, parseContactFormation("{(eA1-L-fB1,1),(fA1-PL-fB2,1)}", s.a, s.b), tipped);
  ASSERT_TRUE(r.ok) << r.message;
  const Analysis an = analyse(model, r.pose);
  EXPECT_FALSE(an.penetration);
  EXPECT_EQ(an.cf.text(s.a, s.b), "{(eA1-L-fB1,1),(fA1-PL-fB2,1)}");
  EXPECT_FALSE(realise(model, parseContactFormation("{(eA1-L-fB1,1),(fA1-PL-fB2,1),(vA1-P-fB3,1)}", s.a, s.b), tipped).ok);
}

// The cube's edge eA0 lying along the slab's edge eB0, the cube turned about it so that neither of its
// faces lies on the slab's: the two edges' e-e-touch, a line contact (Def. 3.1). The cube's face fA0
// holds the edge line in its plane, tangent to the slab's edge, and the edge lies on the plane of the
// slab's side fB4, but each only along its boundary; as those contacts it read {(fA0-L-eB0,1)}, and
// the cube's edges ending there crossed eB0 (eA1-P-eB0). The line runs the cube edge's length.
TEST(Analyse, AnEdgeLyingAlongAnEdgeIsTheirTouchLineContact) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  for (double turn : {-3 * M_PI / 4, -2.8, -1.9}) {
    // eA0 runs along x at y = -0.5, z = 0.5 in the cube's frame; the slab's eB0 along x at y = -5, z = 0.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(turn, Vec3::UnitX()).toRotationMatrix();
    Pose p = Pose::Identity();
    p.linear() = R;
    p.translation() = Vec3(0, -5, 0) - R * Vec3(0, -0.5, 0.5);
    const Vec3 intoSlab = Vec3(0, 1, -1).normalized();  // the slab edge's inward bisector
    if (turn == -3 * M_PI / 4) {
      // Symmetric: the overlap is the 1e-3 push's share along either of the slab's face normals.
      expectCase({"cube_on_slab", p, intoSlab, "{(eA0-L-eB0,1)}", 1e-3 / std::sqrt(2.0)});
    } else {
      EXPECT_TRUE(analyse(model, translated(p, 1e-3 * intoSlab)).penetration) << turn;
      EXPECT_EQ(analyse(model, translated(p, -1e-3 * intoSlab)).cf.text(s.a, s.b), "{}") << turn;
    }
    const Analysis an = analyse(model, p);
    EXPECT_FALSE(an.penetration) << turn;
    EXPECT_EQ(an.cf.text(s.a, s.b), "{(eA0-L-eB0,1)}") << turn;
    ASSERT_EQ(an.regions.size(), 1u) << turn;
    EXPECT_EQ(an.regions[0].pc.type, ContactType::Line);
    EXPECT_FALSE(an.regions[0].cross);
    ASSERT_EQ(an.regions[0].points.size(), 2u);
    EXPECT_NEAR(std::abs(an.regions[0].points[0].x() - an.regions[0].points[1].x()), 1.0, 1e-6) << turn;
  }
  // Upright beside the slab, its bottom face level with the slab's top: the cube's bottom edge along
  // the slab's edge, each face touching only along its boundary (it read as the cube's bottom face
  // and its side face each along the slab's edge, two PCs).
  EXPECT_EQ(analyse(model, parsePose("5.5 0 0.5 0 0 0")).cf.text(s.a, s.b), "{(eA7-L-eB1,1)}");
}

TEST(Analyse, SphereInAConcaveCornerTouchesAllThreeFaces) {
  expectCase({"sphere_in_corner", pose6(1, 1, 1, 0, 0, 0), -Vec3(1, 1, 1).normalized(),
              "{(fA0-P-fB0,1),(fA0-P-fB1,1),(fA0-P-fB2,1)}", 1e-3 / std::sqrt(3.0)});
}

// A's corner slid out of B's notch along one notch face's normal: A's vertex leaves B's concave vertex,
// which must not read as penetration (the concave vertex's outward direction is its faces' normals,
// not minus its star), and the two plane contacts it slides on remain.
TEST(Analyse, Example3CornerSlidOutOfTheNotch) {
  const Scene s = test::loadSample("example3");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis seated = analyse(model, parsePose("0 0 0 0 0 -1.5707963267948966"));
  EXPECT_EQ(seated.cf.text(s.a, s.b), "{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}");
  const Analysis out = analyse(model, parsePose("0.0424 0 0 0 0 -1.5707963267948966"));
  EXPECT_FALSE(out.penetration) << out.depth;
  EXPECT_EQ(out.cf.text(s.a, s.b), "{(fA2-PL-fB1,1),(fA3-PL-fB3,1)}");
  EXPECT_TRUE(analyse(model, parsePose("-0.0424 0 0 0 0 -1.5707963267948966")).penetration);
  // Sliding out along the other two notch faces' normals: A's corner vertex and its edge along B's
  // edge lie on the plane contacts' boundaries (at the poles of the quarter discs' parametrisations)
  // and belong to those plane contacts, not to PCs of their own.
  EXPECT_EQ(analyse(model, parsePose("0 -0.0424 0 0 0 -1.5707963267948966")).cf.text(s.a, s.b),
            "{(fA1-PL-fB2,1),(fA3-PL-fB3,1)}");
  EXPECT_EQ(analyse(model, parsePose("0 0 0.0424 0 0 -1.5707963267948966")).cf.text(s.a, s.b),
            "{(fA1-PL-fB2,1),(fA2-PL-fB1,1)}");
}

// A contact in B's crease presses on both of the crease's faces. The octant's quarter disc fA3 flat on
// the notch's floor fB3, turned so that its arc eA5 touches the wall fB2 at the crease eB1 between
// them (the arc's point (0, -2.1, 0), inside the arc): the floor's plane contact holds that point, but
// not the wall's push on it. Before, the pose read {(fA3-PL-fB3,1)} and the wall contact was lost.
TEST(Analyse, ADiscOnTheFloorWithItsArcAgainstTheWallAtTheCreaseTouchesBoth) {
  const Scene s = test::loadSample("example3");
  const ContactModel model(s.a, s.b, s.tolerance);
  const std::string turned = " 0 0 1.8707963267948966";  // a quarter turn and 0.3 about z
  EXPECT_EQ(analyse(model, parsePose("2 -2.1 0" + turned)).cf.text(s.a, s.b), "{(eA5-P-eB1,1),(fA3-PL-fB3,1)}");
  // Pressed into the wall by half eps, the same; off it by 5 eps, the floor alone; lifted off the
  // floor by 5 eps, the arc on the wall alone.
  const double eps = model.epsilon();
  EXPECT_EQ(analyse(model, parsePose(std::to_string(2 - 0.5 * eps) + " -2.1 0" + turned)).cf.text(s.a, s.b),
            "{(eA5-P-eB1,1),(fA3-PL-fB3,1)}");
  EXPECT_EQ(analyse(model, parsePose(std::to_string(2 + 5 * eps) + " -2.1 0" + turned)).cf.text(s.a, s.b), "{(fA3-PL-fB3,1)}");
  EXPECT_EQ(analyse(model, parsePose("2 -2.1 " + std::to_string(5 * eps) + turned)).cf.text(s.a, s.b), "{(eA5-P-fB2,1)}");
  // In the seed the three plane contacts hold every crease A's edges lie in: nothing is added.
  EXPECT_EQ(analyse(model, parsePose("0 0 0 0 0 -1.5707963267948966")).cf.text(s.a, s.b),
            "{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}");
}

TEST(Analyse, Example1LensAtTheBottomOfTheDish) {
  const Scene s = test::loadSample("example1");
  const ContactModel model(s.a, s.b, s.tolerance);
  EXPECT_EQ(analyse(model, parsePose("0 0 0.43505 0 0 0")).cf.text(s.a, s.b), "{(fA1-P-fB0,1)}");
  const Analysis higher = analyse(model, parsePose("0 0 0.44505 0 0 0"));
  EXPECT_FALSE(higher.penetration);
  EXPECT_EQ(higher.cf.text(s.a, s.b), "{}");
  EXPECT_TRUE(analyse(model, parsePose("0 0 0.42505 0 0 0")).penetration);
}

// Example 2's elliptic edge eA2 (radius of curvature up to 3.125) lying along the dish's circles
// (3.1 across the meridian there): over 0.6 of the edge the gap stays within 5e-5, against
// eps = 2.3e-4, and has three stationary points in that stretch. It is one contact region, so one PC
// (it read as {(eA2-P-fB0,3)} before the joined-within-eps test); A lowered by 2 eps enters B, raised
// by 2 eps leaves it, as for any contact within eps.
TEST(Analyse, ACurvedEdgeLyingAlmostConformallyAlongAFaceTouchesItOnce) {
  const Scene s = test::loadSample("example2");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Pose along = parsePose("0.138821813679 -0.972077403904 5.45607649671 -1.90650590707 -0.664893830123 2.07556948842");
  const Analysis an = analyse(model, along);
  ASSERT_FALSE(an.penetration);
  EXPECT_EQ(an.cf.text(s.a, s.b), "{(eA2-P-fB0,1)}");
  ASSERT_EQ(an.regions.size(), 1u);
  const Vec3 n = an.regions.front().normal;
  Pose lower = along, higher = along;
  lower.translation() -= 2 * model.epsilon() * n;
  higher.translation() += 2 * model.epsilon() * n;
  EXPECT_TRUE(analyse(model, lower).penetration);
  const Analysis off = analyse(model, higher);
  EXPECT_FALSE(off.penetration);
  EXPECT_EQ(off.cf.text(s.a, s.b), "{}");
}

// The same elliptic edge across the dish, touching it near both ends: two separate regions (the
// edge rises far above eps between them), which count twice.
TEST(Analyse, TwoSeparateContactsOfAnEdgeOnAFaceCountTwice) {
  const Scene s = test::loadSample("example2");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis an =
      analyse(model, parsePose("-0.0132632506871 -0.540639507515 4.78910401096 -1.51143214502 -0.94899300909 1.53179007465"));
  ASSERT_FALSE(an.penetration);
  EXPECT_EQ(an.cf.text(s.a, s.b), "{(eA2-P-fB0,2)}");
  ASSERT_EQ(an.regions.size(), 2u);
  EXPECT_GT((an.regions[0].points.front() - an.regions[1].points.front()).norm(), 1.0);
}

// A sphere seated on a round hole's rim touches it all round, a torus lying flat touches the plane
// along a circle: one connected region of one element pair each, so one PC (Def. 3.1). Every point of
// the circle is a least gap; the candidate search found six of them on the rim and four on the torus,
// which read {(fA0-P-eB0,6)} and {(fA0-P-fB0,4)}. Lowered 1e-3 both penetrate, raised both leave.
// The dome's disc standing against the slab's edge eB3 along a diameter, its end 3e-6 past the
// slab's corner: one line contact. Seeds along the edge gave three overlapping pieces of it, the
// widest sorted last and inside neither of the others: {(fA1-L-eB3,3)}.
TEST(Analyse, ADiscAgainstAnEdgeIsOneLineContact) {
  const Scene s = test::loadSample("dome_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis an = analyse(model, poseFromVector({-5.0014452823104802, 4.0000028790485658, -0.0019155280955314867,
                                                     -1.3917229197505545, -0.01599684795256914, 2.7934924918869788}));
  ASSERT_FALSE(an.penetration);
  EXPECT_EQ(an.cf.text(s.a, s.b), "{(fA1-L-eB3,1)}");
  ASSERT_EQ(an.regions.size(), 1u);
  ASSERT_EQ(an.regions[0].points.size(), 2u);
  EXPECT_NEAR((an.regions[0].points[0] - an.regions[0].points[1]).norm(), 2.0, 1e-3);  // the disc's diameter
  // A hair lower and turned: the line's following stopped 0.027 from the disc's centre, where the
  // projection onto the disc stalled at its pole, and read two pieces, {(fA1-L-eB3,2)}.
  const Analysis lower = analyse(model, poseFromVector({-5.0023765575455625, 4.000007771348506, -0.0031455700358287903,
                                                        -1.3905200776559654, -0.016498353745918928, 2.7933437176488654}));
  EXPECT_EQ(lower.cf.text(s.a, s.b), "{(fA1-L-eB3,1)}");
}

TEST(Analyse, ConvexSolidsAreToldApartFromTheRest) {
  for (const char* convex : {"dome_on_slab", "sphere_on_slab", "cube_on_slab", "capsule_on_slab"}) {
    const Scene s = test::loadSample(convex);
    EXPECT_TRUE(isConvexSolid(s.a)) << convex;
    EXPECT_TRUE(isConvexSolid(s.b)) << convex;
  }
  const Scene ex2 = test::loadSample("example2");  // a dish on a cylinder: its dish is a valley
  EXPECT_FALSE(isConvexSolid(ex2.b));
  const Scene ex3 = test::loadSample("example3");  // a sphere's octant in a notched sphere
  EXPECT_TRUE(isConvexSolid(ex3.a));
  EXPECT_FALSE(isConvexSolid(ex3.b));
  const Scene torus = test::loadSample("torus_on_slab");
  EXPECT_FALSE(isConvexSolid(torus.a));
  const Scene peg = test::loadSample("peg_in_hole");  // the block's hole: a concave wall and rim
  EXPECT_TRUE(isConvexSolid(peg.a));
  EXPECT_FALSE(isConvexSolid(peg.b));
}

TEST(Analyse, TwoConvexSolidsTouchInOneRegion) {
  // The dome tilted onto its rim on the slab's top, 0.002-0.004 from the corner vB0 (and, the second
  // pose, vB1): the corner is within eps of the rim as well, and the pose read as two contacts,
  // {(eA0-P-fB0,1),(eA0-P-vB0,1)}. Two convex solids touch in one region, which is the face's.
  const Scene s = test::loadSample("dome_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  ASSERT_TRUE(model.convexPair());
  for (const std::array<double, 6>& p :
       {std::array<double, 6>{-4.4840857264993561, -5.8404114165478296, 0.1659551546080601, -0.15177152457707765, 0.18812679969012661,
                              2.8674637013405873},
        std::array<double, 6>{5.9799689284520863, -4.853903413312544, 0.13533915408300079, -0.063140628883791586, -0.12959691051940972,
                              1.1921760264073751}}) {
    const Analysis an = analyse(model, poseFromVector(p));
    ASSERT_FALSE(an.penetration);
    EXPECT_EQ(an.cf.text(s.a, s.b), "{(eA0-P-fB0,1)}");
  }
  // Example 2's dish is no convex solid: A may touch it in two places.
  const Scene ex2 = test::loadSample("example2");
  EXPECT_FALSE(ContactModel(ex2.a, ex2.b, ex2.tolerance).convexPair());
}

TEST(Analyse, APointContactNearItsFacesEdgeIsOneRegion) {
  // The ellipsoid (semi-axes 2, 1, 0.5) upright on the V-block's top fB2 (z = 2), its lowest point d
  // inside the edge eB7 (x = 4): over the edge its underside is d^2/16 high, within eps for d below
  // 0.05. One region, on the face; at d = 0.005 it read {(fA0-P-eB7,1),(fA0-P-fB2,1)}. The V-block
  // is no convex solid, so the rule for two convex solids does not apply.
  const Scene s = test::loadSample("ellipsoid_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  ASSERT_FALSE(model.convexPair());
  ASSERT_GT(model.epsilon(), 0.005 * 0.005 / 16);
  for (double d : {0.005, 0.01, 0.03, 0.1}) {
    const Analysis an = analyse(model, poseFromVector({4 - d, 3, 2.5, 0, 0, 0}));
    ASSERT_FALSE(an.penetration) << d;
    EXPECT_EQ(an.cf.text(s.a, s.b), "{(fA0-P-fB2,1)}") << d;
  }
  // Over the edge, or a hair from it (the face's solution not inside the face), the contact is the
  // edge's (Def. 3.1).
  for (double d : {0.0, 0.002})
    EXPECT_EQ(analyse(model, poseFromVector({4 - d, 3, 2.5, 0, 0, 0})).cf.text(s.a, s.b), "{(fA0-P-eB7,1)}") << d;
  // A settling audit's pose, tipped and 1.4e-6 into the top 0.0037 from the edge: the slope rises
  // from inside the face.
  EXPECT_EQ(analyse(model, poseFromVector({3.5211715305020963, 3.3668949595467197, 2.8001559747701381, 0.74245241445170362,
                                           0.087710778195566191, -0.11697501632292859}))
                .cf.text(s.a, s.b),
            "{(fA0-P-fB2,1)}");
  // The seed: one point on each wall, far apart.
  EXPECT_EQ(analyse(model, poseFromVector(*s.seeds[0].pose)).cf.text(s.a, s.b), "{(fA0-P-fB0,1),(fA0-P-fB1,1)}");
}

TEST(Analyse, AStationaryPointUpTheSlopeBetweenTwoContactsIsNoContact) {
  // Example 1's settling audit pose (--seed 21): the lens's rim eA0 on the dish fB0 and the dish's
  // rim eB0 on the cap fA0, 0.007 apart. Between them the cap's gap to the dish has a stationary
  // point 5e-8 up the slope, which read as a third contact, {(eA0-P-fB0,1),(fA0-P-eB0,1),(fA0-P-fB0,1)}.
  EXPECT_TRUE(readsAt("example1", "2.0561618935363679 0.034832876253823565 3.4091708913188001 "
                                  "0.65212874058559067 0.5389828951714134 1.0114395781844183",
                      "{(eA0-P-fB0,1),(fA0-P-eB0,1)}"));
}

TEST(Analyse, TwoContactsWithARiseOfTheGapBetweenThemStayTwo) {
  // Example 1 (b)'s node 43 (2026-12-25): the cap fA0 on the dish fB0 and on the dish's rim eB0,
  // 0.03 apart, the gap rising and falling again between them: two regions, though related pairs.
  EXPECT_TRUE(readsAt("example1", "1.9349209930127076 -0.5260476863385354 3.2157970278795402 "
                                  "2.1596329198197797 -0.32684259447506514 0.05160112000884123",
                      "{(fA0-P-eB0,1),(fA0-P-fB0,1)}"));
}

TEST(Analyse, ADiscOverlappingASlabsCornerByAHairIsAPlaneContact) {
  // The dome standing on its disc (radius 1) in the slab's top plane, its centre (-5-s, -5-s) off the
  // corner vB0 = (-5, -5): the disc overlaps the top face in a curved triangle whose two straight
  // sides, along the edges at the corner, are sqrt(1-s^2)-s long. At s = 0.69 that is 0.034: no
  // sample of either face lies in it, and it read as the two edges' line contacts,
  // {(fA1-L-eB0,1),(fA1-L-eB3,1)}. Those lines outline it.
  const Scene s = test::loadSample("dome_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  for (double off : {0.5, 0.66, 0.68, 0.69}) {
    const Analysis an = analyse(model, poseFromVector({-5 - off, -5 - off, 0, 0, 0, 0}));
    ASSERT_FALSE(an.penetration) << off;
    EXPECT_EQ(an.cf.text(s.a, s.b), "{(fA1-PL-fB0,1)}") << off;
    ASSERT_EQ(an.regions.size(), 1u) << off;
    // The outline holds the corner and stays within the overlap: on the slab's top, in the disc.
    const Vec3 centre(-5 - off, -5 - off, 0);
    bool corner = false;
    for (const Vec3& q : an.regions[0].points) {
      corner |= (q - Vec3(-5, -5, 0)).norm() < 1e-6;
      EXPECT_GE(q.x(), -5 - model.epsilon()) << off;
      EXPECT_GE(q.y(), -5 - model.epsilon()) << off;
      EXPECT_LE((q - centre).norm(), 1 + model.epsilon()) << off;
    }
    EXPECT_TRUE(corner) << off;
  }
  // Tilted by 0.02 rad about the line through the corner across the diagonal, the disc rises over
  // the slab and touches it at the corner (its edges stay within eps of the top for 0.02 from the
  // corner): no plane contact. (Tilted at all, the edges read no lines here, so the outline of known
  // points is never tried; its tilt test, the faces' angle times the points' extent within eps, is a
  // safeguard.)
  const Vec3 corner(-5, -5, 0);
  Pose seated = Pose::Identity();
  seated.translation() = Vec3(-5.69, -5.69, 0);
  Pose tilt = Pose::Identity();
  tilt.linear() = Eigen::AngleAxisd(0.02, Vec3(1, -1, 0).normalized()).toRotationMatrix();
  tilt.translation() = corner - tilt.linear() * corner;
  const Analysis tilted = analyse(model, tilt * seated);
  EXPECT_FALSE(tilted.penetration);
  EXPECT_EQ(tilted.cf.text(s.a, s.b).find("PL"), std::string::npos) << tilted.cf.text(s.a, s.b);
}

TEST(Analyse, ACurvedEdgeLyingFlushBesideAFaceKeepsItsPlaneContact) {
  // Example 3's octant lying in the notch's plane beside its rim: at state 544 of the kept partial
  // graph B's rim arc eB3 lies along A's quarter disc fA1 (A's straight edge along the arc, a sliver
  // 0.0014 = 6.7 eps wide between them); at state 1143 A's arc eA3 lies on B's quarter disc fB3 by
  // its rim (0.0024 = 11.7 eps). Narrower than 20 eps, each reads as the curved edge's plane contact
  // (Fig. 7b), not the faces' overlap.
  const Scene s = test::loadSample("example3");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis at544 = analyse(model, poseFromRowMajor({-0.9752588378865297, 3.2484502222622703e-17, 0.2210660514964164, 2.502584937869553,
                                                          -3.778309353956051e-17, -1.0000000000000004, -1.9739772999916507e-17,
                                                          -3.1077522474746524e-15, 0.2210660514964164, -2.7603947378152864e-17,
                                                          0.9752588378865293, 2.50752438402178, 0, 0, 0, 1}));
  EXPECT_EQ(at544.cf.text(s.a, s.b), "{(fA1-PL-eB3,1)}");
  const Analysis at1143 = analyse(model, poseFromRowMajor({-0.15278594455031086, 1.4747480276560268e-10, -0.988259305621692, 4.995828584258874,
                                                           -0.9882593056216922, -4.524120726782446e-12, 0.15278594455031103,
                                                           -0.1290965571338995, 1.806098350634051e-11, 0.9999999999999997,
                                                           1.4643458565774335e-10, -2.9505045257589737e-10, 0, 0, 0, 1}));
  EXPECT_EQ(at1143.cf.text(s.a, s.b), "{(eA3-PL-fB3,1)}");
}

TEST(Analyse, ASphereSeatedOnARoundRimTouchesItOnce) {
  // The rim's circle, radius 0.6, lies 1 from the centre 0.8 above it: lowered by 1e-3 the sphere
  // overlaps it by 1 - sqrt(0.36 + 0.799^2) = 8.0e-4.
  expectCase({"sphere_on_rim", pose6(0, 0, 0.8, 0, 0, 0), -Vec3::UnitZ(), "{(fA0-P-eB0,1)}", 7.998e-4});
  const Reading r = readAt("sphere_on_rim", "0 0 0.8 0 0 0");
  ASSERT_EQ(r.an.regions.size(), 1u);
  EXPECT_TRUE(r.an.regions[0].alongCurve);
  EXPECT_NEAR(std::hypot(r.an.regions[0].points[0].x(), r.an.regions[0].points[0].y()), 0.6, 1e-6);
  // Off the axis it touches the rim at one point, an isolated one.
  const Reading off = readAt("sphere_on_rim", "0.05 0 0.8351646544 0 0 0");
  EXPECT_EQ(off.cf, "{(fA0-P-eB0,1)}");
  ASSERT_EQ(off.an.regions.size(), 1u);
  EXPECT_FALSE(off.an.regions[0].alongCurve);
}

TEST(Analyse, ATorusLyingFlatTouchesThePlaneOnce) {
  expectCase({"torus_on_slab", pose6(0.3, -0.2, 0.5, 0, 0, 0.7), -Vec3::UnitZ(), "{(fA0-P-fB0,1)}"});
  const Reading r = readAt("torus_on_slab", "0 0 0.5 0 0 0");
  ASSERT_EQ(r.an.regions.size(), 1u);
  EXPECT_TRUE(r.an.regions[0].alongCurve);
  EXPECT_NEAR(std::hypot(r.an.regions[0].points[0].x(), r.an.regions[0].points[0].y()), 2.0, 1e-3);
}

// Example 2's vertex vA1 on the concave bowl fB0, the straight edge eA1 ending there nearly tangent
// to the bowl (a 10^5 audit's pose): the edge stays within eps of the bowl for 0.05 beyond the
// vertex, farther than the vertex's point tolerance. App. A rules out a straight edge on a concave
// face, so that stretch is the vertex's contact (it read {(eA1-P-eB0,1),(eA1-P-fB0,1),(vA1-P-fB0,1)},
// a CF generate refuses). The edge crossing the bowl's rim eB0 is a contact of its own.
TEST(Analyse, AStraightEdgeBesideItsVertexOnAConcaveFaceIsTheVertexContact) {
  const Reading r = readAt("example2", "3.1622395250782693 -2.6825104350803328 6.282686762728904 "
                                       "-0.36271371938261887 -2.1060289680263531 0.26415581252061415");
  ASSERT_FALSE(r.an.penetration);
  EXPECT_EQ(r.cf, "{(eA1-P-eB0,1),(vA1-P-fB0,1)}");
  EXPECT_TRUE(possibleContactFormation(r.an.cf, r.scene.a, r.scene.b));
}

// Example 2's planar face fA2 along a generator of the cylinder wall fB1 (a 10^5 audit's pose,
// seventeenth session): the line leaves the face across its straight edge eA1, 0.02 rad off the
// generator, and the pole vA1 at eA1's end, 0.26 farther on, is 5e-6 from the wall, as is all of eA1
// between. One region, the face's line contact; it read {(fA2-L-fB1,1),(vA1-P-fB1,1)}, a CF no
// motion of the generator reaches.
TEST(Analyse, AVertexJoinedWithinEpsToItsFacesLineContactIsPartOfIt) {
  const Reading r = readAt("example2", "2.9961553206660057 -0.15875015868163778 -2.3212533288711246 "
                                       "-0.020805951404219619 0.00039001543927410419 -0.037485014465955188");
  ASSERT_FALSE(r.an.penetration);
  EXPECT_EQ(r.cf, "{(fA2-L-fB1,1)}");
  ASSERT_EQ(r.an.regions.size(), 1u);
  EXPECT_GT((r.an.regions[0].points.front() - r.an.regions[0].points.back()).norm(), 2.5);  // z from -0.08 to -3
}

// What analyse() reads is a CF some configuration can hold: random first contacts of every
// example and of the peg in its hole (the audit's sampling, with its compliant perturbations) read
// no PC that App. A rules out. (Example 2's straight edge beside its vertex on the bowl did, once
// in 10^5 samples; it is the test above.)
TEST(Analyse, RandomContactPosesReadCFsAppendixAAllows) {
  for (const char* sample : {"example1", "example2", "example3", "peg_in_hole", "cube_in_corner"}) {
    const Scene s = test::loadSample(sample);
    const ContactModel model(s.a, s.b, s.tolerance);
    const AuditReport seen = auditGraph(model, ContactGraph{}, 150, 5, nullptr, 1);
    EXPECT_GE(seen.distinct.size(), 3u) << sample;
    for (const SampledCF& c : seen.distinct) {
      std::string why;
      EXPECT_TRUE(possibleContactFormation(c.cf, s.a, s.b, &why)) << sample << ": " << why;
    }
  }
}

// The candidate search pairs an A sample with a B sample when they are within the candidate radius;
// a contact point must have such a pair near it. That holds when every surface point has a sample of
// its own patch within the covering distance c, and c_A + c_B <= radius. Checked on random points of
// every patch, including the paraboloids whose samples are spaced 1.6 times the nominal spacing apart.
TEST(Analyse, CandidateRadiusCoversEverySurfacePoint) {
  for (const char* sample : {"example1", "example2", "example3", "sphere_on_slab"}) {
    const Scene s = test::loadSample(sample);
    const ContactModel model(s.a, s.b, s.tolerance);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0, 1);
    double cover[2] = {0, 0};
    for (bool ofA : {true, false}) {
      const Object& o = ofA ? s.a : s.b;
      const auto& samples = model.samples(ofA);
      for (const PatchGrid& g : model.grids(ofA)) {
        const Patch& p = o.patches[samples[g.first].patch];
        for (int k = 0; k < 300; ++k) {
          const Vec3 x = p.point(p.u().lo + unit(rng) * p.u().length(), p.v().lo + unit(rng) * p.v().length());
          double nearest = 1e300;
          for (int i = g.first; i < g.first + (g.nu + 1) * (g.nv + 1); ++i) nearest = std::min(nearest, (samples[i].p - x).norm());
          cover[ofA ? 0 : 1] = std::max(cover[ofA ? 0 : 1], nearest);
        }
      }
    }
    EXPECT_LE(cover[0] + cover[1], model.candidateRadius()) << sample;
    // Not far above the need either: the pairs to test grow as the radius squared.
    EXPECT_GE(cover[0] + cover[1], 0.4 * model.candidateRadius()) << sample;
  }
}

TEST(Analyse, AttributionFollowsDefinition31) {
  // A sphere touching the slab's top face 0.01 inside its edge is a face contact; beyond the edge,
  // resting on the edge itself, it is an edge contact.
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  EXPECT_EQ(analyse(model, pose6(4.99, 0, 1, 0, 0, 0)).cf.text(s.a, s.b), "{(fA0-P-fB0,1)}");
  const double off = 0.3;  // centre beyond x = 5 so the sphere rests on the edge eB1
  EXPECT_EQ(analyse(model, pose6(5 + off, 0, std::sqrt(1 - off * off), 0, 0, 0)).cf.text(s.a, s.b), "{(fA0-P-eB1,1)}");
}

TEST(Analyse, ARepeatedPoseIsAnsweredFromTheMemoAlike) {
  // The same pose twice: the second answer is the memo's, equal to the first in every field; a
  // second model of the same objects (which may take the first one's address) computes afresh.
  const Scene s = test::loadSample("cube_on_slab");
  const Pose pose = pose6(0, 0, std::sqrt(0.5), M_PI / 4, 0, 0);
  Analysis first;
  {
    const ContactModel model(s.a, s.b, s.tolerance);
    first = analyse(model, pose);
    const Analysis again = analyse(model, pose);
    EXPECT_EQ(model.analyseCalls.load(), 1u);
    EXPECT_EQ(model.analyseMemoHits.load(), 1u);
    EXPECT_EQ(again.cf, first.cf);
    ASSERT_EQ(again.regions.size(), first.regions.size());
    for (size_t k = 0; k < first.regions.size(); ++k) {
      EXPECT_EQ(again.regions[k].points, first.regions[k].points);
      EXPECT_EQ(again.regions[k].normal, first.regions[k].normal);
    }
    // A pose one bit away is another pose.
    Pose nudged = pose;
    nudged.translation().z() = std::nextafter(pose.translation().z(), 1.0);
    analyse(model, nudged);
    EXPECT_EQ(model.analyseCalls.load(), 2u);
  }
  const ContactModel other(s.a, s.b, s.tolerance);
  EXPECT_EQ(analyse(other, pose).cf, first.cf);
  EXPECT_EQ(other.analyseCalls.load(), 1u);
  EXPECT_EQ(other.analyseMemoHits.load(), 0u);
}

}  // namespace
}  // namespace catlas
