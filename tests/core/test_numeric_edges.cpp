// Numeric edge cases (robustness issue): poles and seams of parametrisations, contacts exactly at an
// edge or a vertex, nearly parallel faces, tiny and huge objects (scale 1e-3 and 1e3), rotations of
// exactly +-pi. Each case states the CF the geometry gives, and for the scaled scenes also the
// penetration verdict just below and the empty CF just above (the tolerance is relative to size).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "contact/analyse.h"
#include "graph/contact_graph.h"
#include "motion/compliant_motion.h"
#include "motion/step_size.h"
#include "motion/transition_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose pose6(double tx, double ty, double tz, double rx, double ry, double rz) { return poseFromVector({tx, ty, tz, rx, ry, rz}); }

std::string cfAt(const Scene& s, const Pose& p) {
  const ContactModel model(s.a, s.b, s.tolerance);
  const Analysis an = analyse(model, p);
  return an.penetration ? "penetration" : an.cf.text(s.a, s.b);
}

// The sphere's parametrisation (u around z, v from the north pole) has poles at v = 0 and v = pi and a
// seam at u = 0 = 2 pi: the contact at each is one point contact, not zero or two.
TEST(NumericEdges, SphereTouchingAtItsPolesAndSeam) {
  const Scene s = test::loadSample("sphere_on_slab");
  EXPECT_EQ(cfAt(s, pose6(0, 0, 1, 0, 0, 0)), "{(fA0-P-fB0,1)}");                   // south pole v = pi
  EXPECT_EQ(cfAt(s, pose6(0, 0, 1, M_PI, 0, 0)), "{(fA0-P-fB0,1)}");                // north pole v = 0
  EXPECT_EQ(cfAt(s, pose6(0, 0, 1, 0, M_PI / 2, 0)), "{(fA0-P-fB0,1)}");            // seam u = 0, v = pi/2
  EXPECT_EQ(cfAt(s, pose6(0, 0, 1, 0, -M_PI / 2, 0)), "{(fA0-P-fB0,1)}");           // u = pi, v = pi/2
  EXPECT_EQ(cfAt(s, pose6(0, 0, 1 - 1e-3, 0, M_PI / 2, 0)), "penetration");
}

// The motion from `from` to `to` and back keeps cf: the poses between, the middle one and both ends
// hold exactly cf, and the CF-connectivity test finds a way each way whose every pose holds it.
void expectCompliantBothWays(const Scene& s, const ContactModel& model, const ContactFormation& cf, const Pose& from,
                             const Pose& middle, const Pose& to) {
  for (const Pose& p : {from, middle, to}) {
    const Analysis an = analyse(model, p);
    ASSERT_FALSE(an.penetration);
    ASSERT_EQ(an.cf, cf) << an.cf.text(s.a, s.b);
  }
  TransitionSettings settings;
  settings.step = stepSizeFor(model, GenerationParameters{});
  for (const auto& [a, b] : {std::pair{from, to}, std::pair{to, from}}) {
    std::vector<Pose> path;
    ASSERT_TRUE(cfConnected(model, cf, a, analyse(model, a), b, settings, &path));
    ASSERT_FALSE(path.empty());
    for (const Pose& q : path) EXPECT_EQ(analyse(model, q).cf, cf);
  }
}

// The cylinder tipped onto its rim eA1 and spun about its own axis by theta touches the slab at the
// rim's point u = theta. The motion from theta0 - 0.3 to theta0 + 0.3, and back, must keep the rim
// contact at every step.
void expectRimRollsThrough(const std::string& sample, double theta0) {
  SCOPED_TRACE(sample + " at u = " + std::to_string(theta0));
  const Scene s = test::loadSample(sample);
  const ContactModel model(s.a, s.b, s.tolerance);
  const double tilt = 0.3;
  auto rolled = [&](double theta) {
    // Local y down (x about -pi/2), the +x end tipped down by `tilt`, then spun by theta about local x.
    Pose p = Pose::Identity();
    p.linear() = (Eigen::AngleAxisd(tilt, Vec3::UnitY()) * Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()) *
                  Eigen::AngleAxisd(theta, Vec3::UnitX())).toRotationMatrix();
    p.translation() = Vec3(0, 0, 2 * std::sin(tilt) + std::cos(tilt));  // the rim's lowest point at z = 0
    return p;
  };
  const ContactFormation rim = parseContactFormation("{(eA1-P-fB0,1)}", s.a, s.b);
  expectCompliantBothWays(s, model, rim, rolled(theta0 - 0.3), rolled(theta0), rolled(theta0 + 0.3));
}

// A closed edge of one piece (the cylinder's rim: the side u = 0 .. 2 pi of its disc) has a seam where
// its parameter wraps round, as a face's does. Rolling through u = 0 used to stop at the seam (the
// parameter clamped at 0, the projection onto the CF failing), so the two poses read as two
// CF-connected regions, and a cylinder rolling on its rim as two states.
TEST(NumericEdges, ARimContactSlidesThroughTheClosedEdgesSeam) { expectRimRollsThrough("cylinder_on_slab", 0); }

// The same rim made of two pieces (the lateral face of two half-cylinder patches): the contact passes
// from one piece to the other at u = pi, and from the last back to the first at u = 0.
TEST(NumericEdges, ARimContactSlidesFromOneEdgePieceToTheNext) {
  const Scene s = test::loadSample("two_patch_cylinder");
  ASSERT_EQ(s.a.edges[s.a.findElement("eA1")->index].pieces.size(), 2u);
  expectRimRollsThrough("two_patch_cylinder", M_PI);
  expectRimRollsThrough("two_patch_cylinder", 0);
}

// A face of two patches (a sphere's upper and lower hemispheres, joined smoothly along the equator,
// as Example 3's f_B0 is): a contact point rolling across the join passes from one patch to the other.
// The sphere turned about y by theta about its centre touches the slab at its point (sin theta, 0,
// -cos theta): on the lower patch for theta < pi/2, on the upper one beyond. A motion from
// pi/2 - 0.3 to pi/2 + 0.3 must keep the contact at every step. It used to stop at the join (the
// parameter clamped at the patch's side, the projection onto the CF failing).
TEST(NumericEdges, AContactRollsAcrossTheJoinOfTwoPatches) {
  const Scene s = test::loadSample("two_patch_sphere");
  const ContactModel model(s.a, s.b, s.tolerance);
  auto turned = [](double theta) { return pose6(0, 0, 1, 0, theta, 0); };
  const ContactFormation point = parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b);
  const Pose from = turned(M_PI / 2 - 0.3), to = turned(M_PI / 2 + 0.3);
  expectCompliantBothWays(s, model, point, from, turned(M_PI / 2), to);
  EXPECT_NE(analyse(model, from).regions[0].featureA, analyse(model, to).regions[0].featureA) << "two patches";
}

// Def. 3.1: a contact exactly at a point of an edge belongs to the edge, exactly at a vertex to the
// vertex, even though the faces around them touch at the same point.
// A pose from a generated motion (the sphere sliding under the slab's bottom face, fB1): tilted by
// 2e-5 rad, so the contact lies 2e-5 rad from the pole at v = pi, at an angle u the pair solver cannot
// reach from the pole (u does nothing there). It used to give {} (no contact at all). The rotation
// is as the motion left it, orthonormal to 1e-15.
TEST(NumericEdges, ContactJustOffThePoleAtAnotherAngle) {
  const Scene s = test::loadSample("sphere_on_slab");
  Pose p = Pose::Identity();
  p.matrix() << -0.90121227162018602, 0.43337794251829209, 2.0488919953185083e-05, 3.755557248498258,
      0.43337794260352841, 0.90121227181205044, -3.0913376021355177e-07, 2.7310177898006085,
      -1.8598837850949468e-05, 8.6008508372031883e-06, -0.99999999979005427, -1.9999999999999993, 0, 0, 0, 1;
  EXPECT_EQ(cfAt(s, p), "{(fA0-P-fB1,1)}");
}

TEST(NumericEdges, ContactExactlyAtAnEdgeOrAVertex) {
  const Scene s = test::loadSample("sphere_on_slab");
  EXPECT_EQ(cfAt(s, pose6(5, 0, 1, 0, 0, 0)), "{(fA0-P-eB1,1)}");
  EXPECT_EQ(cfAt(s, pose6(5, 5, 1, 0, 0, 0)), "{(fA0-P-vB2,1)}");
  EXPECT_EQ(cfAt(s, pose6(-5, -5, 1, 0, 0, 0)), "{(fA0-P-vB0,1)}");
  // The cube's vertex exactly on the slab's vertex, the cube otherwise off the slab.
  const Scene c = test::loadSample("cube_on_slab");
  EXPECT_EQ(cfAt(c, pose6(5.5, 5.5, 0.5, 0, 0, 0)), "{(vA4-P-vB2,1)}");
}

// Nearly parallel faces: tilted by 1e-7 the cube's bottom still lies on the slab within the contact
// tolerance (a plane contact); tilted by 0.05 rad only its lowest edge touches (a line contact).
TEST(NumericEdges, NearlyParallelFaces) {
  const Scene s = test::loadSample("cube_on_slab");
  auto restingTiltedBy = [](double t) { return pose6(0, 0, 0.5 * std::cos(t) + 0.5 * std::sin(t), t, 0, 0); };
  EXPECT_EQ(cfAt(s, restingTiltedBy(1e-7)), "{(fA1-PL-fB0,1)}");
  const std::string tilted = cfAt(s, restingTiltedBy(0.05));
  EXPECT_EQ(tilted.find("-L-fB0,1)}"), tilted.size() - 10) << tilted;
  EXPECT_EQ(tilted.rfind("{(eA", 0), 0u) << tilted;
}

// Rotations of exactly +-pi (the rotation vector's antipodal ambiguity): the same orientation, the
// same CF.
TEST(NumericEdges, RotationsOfPlusMinusPi) {
  const Scene s = test::loadSample("cube_on_slab");
  EXPECT_EQ(cfAt(s, pose6(0, 0, 0.5, M_PI, 0, 0)), "{(fA0-PL-fB0,1)}");   // upside down: the top face down
  EXPECT_EQ(cfAt(s, pose6(0, 0, 0.5, -M_PI, 0, 0)), "{(fA0-PL-fB0,1)}");
  EXPECT_EQ(cfAt(s, pose6(0, 0, 0.5, 0, 0, M_PI)), "{(fA1-PL-fB0,1)}");
  EXPECT_EQ(cfAt(s, pose6(0, 0, 0.5, 0, 0, -M_PI)), "{(fA1-PL-fB0,1)}");
  EXPECT_EQ(cfAt(s, parsePose("0 0 0.5 3.141592653589793 0 0")), "{(fA0-PL-fB0,1)}");
}

// A cube of half-size h on a slab of half-width 10 h and thickness 2 h, as one scene text.
Scene scaledCubeOnSlab(double h) {
  std::ostringstream t;
  t.precision(17);
  t << "name: cube on slab scaled " << h << "\n"
    << "A:\n  name: cube\n  constants: {h: " << h << "}\n  faces:\n"
    << "    - {name: fA0, x: u, y: v, z: h, u: [-h, h], v: [-h, h]}\n"
    << "    - {name: fA1, x: u, y: v, z: -h, u: [-h, h], v: [-h, h]}\n"
    << "    - {name: fA2, x: -h, y: u, z: v, u: [-h, h], v: [-h, h]}\n"
    << "    - {name: fA3, x: h, y: u, z: v, u: [-h, h], v: [-h, h]}\n"
    << "    - {name: fA4, x: u, y: -h, z: v, u: [-h, h], v: [-h, h]}\n"
    << "    - {name: fA5, x: u, y: h, z: v, u: [-h, h], v: [-h, h]}\n"
    << "B:\n  name: slab\n  constants: {w: " << 10 * h << ", d: " << 2 * h << "}\n  faces:\n"
    << "    - {name: fB0, x: u, y: v, z: 0, u: [-w, w], v: [-w, w]}\n"
    << "    - {name: fB1, x: u, y: v, z: -d, u: [-w, w], v: [-w, w]}\n"
    << "    - {name: fB2, x: -w, y: u, z: v, u: [-w, w], v: [-d, 0]}\n"
    << "    - {name: fB3, x: w, y: u, z: v, u: [-w, w], v: [-d, 0]}\n"
    << "    - {name: fB4, x: u, y: -w, z: v, u: [-w, w], v: [-d, 0]}\n"
    << "    - {name: fB5, x: u, y: w, z: v, u: [-w, w], v: [-d, 0]}\n";
  return loadSceneText(t.str(), "scaled-cube-on-slab.yaml", ".");
}

void expectScaleInvariantContacts(double h) {
  SCOPED_TRACE("half-size " + std::to_string(h));
  const Scene s = scaledCubeOnSlab(h);
  const double gap = 1e-3 * h;  // the unit cases' 1e-3, scaled with the objects
  EXPECT_EQ(cfAt(s, pose6(0, 0, h, 0, 0, 0.3)), "{(fA1-PL-fB0,1)}");
  EXPECT_EQ(cfAt(s, pose6(0, 0, h - gap, 0, 0, 0.3)), "penetration");
  EXPECT_EQ(cfAt(s, pose6(0, 0, h + gap, 0, 0, 0.3)), "{}");
  const std::string edge = cfAt(s, pose6(0, 0, h * std::sqrt(2.0), M_PI / 4, 0, 0));
  EXPECT_EQ(edge.rfind("{(eA", 0), 0u) << edge;
  EXPECT_NE(edge.find("-L-fB0,1)}"), std::string::npos) << edge;
  // A vertex down: the diagonal (-1,-1,-1) turned to point straight down.
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(std::acos(1 / std::sqrt(3.0)), Vec3(1, -1, 0).normalized()).toRotationMatrix();
  p.translation() = Vec3(0, 0, h * std::sqrt(3.0));
  const std::string vertex = cfAt(s, p);
  EXPECT_EQ(vertex.rfind("{(vA", 0), 0u) << vertex;
  EXPECT_NE(vertex.find("-P-fB0,1)}"), std::string::npos) << vertex;
}

TEST(NumericEdges, TinyObjects) { expectScaleInvariantContacts(5e-4); }
TEST(NumericEdges, HugeObjects) { expectScaleInvariantContacts(5e2); }

}  // namespace
}  // namespace catlas
