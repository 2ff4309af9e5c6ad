// realise(CF, start): the paper's seeds, and the property that realise(analyse(pose).cf, pose) gives
// back a pose with the same CF for random first-contact poses.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "contact/analyse.h"
#include "contact/pc_conditions.h"
#include "contact/realise.h"
#include "motion/compliant_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose seedPose(const Scene& s) { return poseFromVector(*s.seeds.at(0).pose); }

// Every scene in samples/ loads, and each of its seeds holds at its pose or is realised from there
// (as generate does): a sample whose seed no longer reads as written would start its graph elsewhere.
TEST(Realise, EverySamplesSeedsHoldOrAreRealisedFromTheirPoses) {
  int scenes = 0;
  for (const auto& dir : std::filesystem::directory_iterator(test::samplePath(""))) {
    const std::filesystem::path file = dir.path() / "scene.yaml";
    if (!std::filesystem::exists(file)) continue;
    ++scenes;
    const Scene s = loadSceneFile(file.string());
    const ContactModel model(s.a, s.b, s.tolerance);
    for (const SeedSpec& seed : s.seeds) {
      const ContactFormation cf = parseContactFormation(seed.cf, s.a, s.b);
      const RealiseResult r = seed.pose ? realiseKeepingHeldPose(model, cf, poseFromVector(*seed.pose)) : realiseAnywhere(model, cf);
      EXPECT_TRUE(r.ok) << file << " " << seed.cf << ": " << r.message;
      EXPECT_EQ(r.analysis.cf, cf) << file << " " << seed.cf;
    }
  }
  EXPECT_GE(scenes, 29);
}

TEST(Realise, Example2SeedHasTwoSeparatePoints) {
  const Scene s = test::loadSample("example2");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation cf = parseContactFormation("{(fA0-P-fB0,2)}", s.a, s.b);
  const RealiseResult r = realise(model, cf, seedPose(s));
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.analysis.regions.size(), 2u);
  EXPECT_GT((r.analysis.regions[0].points[0] - r.analysis.regions[1].points[0]).norm(), 1.0);
  EXPECT_EQ(contactDof(cf, s.a, s.b), 4);
}

TEST(Realise, Example3SeedHasThreePlaneContacts) {
  const Scene s = test::loadSample("example3");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation cf = parseContactFormation(s.seeds[0].cf, s.a, s.b);
  // Start away from the seed: turned and lifted out of the notch a little.
  const Pose start = poseFromVector({0.05, -0.05, 0.08, 0.05, -0.03, -M_PI / 2 + 0.06});
  const RealiseResult r = realise(model, cf, start);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.analysis.cf.text(s.a, s.b), "{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}");
  EXPECT_EQ(contactDof(cf, s.a, s.b), 0);
  EXPECT_EQ(manifoldDof(model, cf, r.pose, &r.analysis), 0);
  // Two of the three plane contacts: the generic count says 0, but the two planes meet in a line and
  // A can still slide along it (one DOF): the rank of the conditions sees the dependency.
  const ContactFormation two = parseContactFormation("{(fA1-PL-fB2,1),(fA2-PL-fB1,1)}", s.a, s.b);
  RealiseResult r2;
  for (int k = 0; k < 6 && !r2.ok; ++k) {  // from the seed moved off along one axis or another
    Pose start = r.pose;
    start.translation()[k / 2] += (k % 2 ? -0.2 : 0.2);
    r2 = realise(model, two, start);
  }
  ASSERT_TRUE(r2.ok) << r2.message;
  EXPECT_EQ(contactDof(two, s.a, s.b), 0);
  EXPECT_EQ(manifoldDof(model, two, r2.pose, &r2.analysis), 1);
}

// The capsule of samples/capsule_on_slab: its seams eA0, eA1 join the cylinder and the hemispheres
// tangentially (smooth edges). A seam touching the slab's top edge eB0 does so with the capsule's
// surface tangent to that edge: the faces' common normal at the seam is the contact normal, so the
// CF has 4 DOF, not a crease's 5, and every step along its manifold stays a contact of the seam
// alone (with a crease's conditions the faces tilted across the seam ran into the slab). A seam on
// the slab's top alone does not exist: tangent there, the capsule lies on the slab.
TEST(Realise, ASmoothSeamTouchesWithItsFacesNormal) {
  const Scene s = test::loadSample("capsule_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation onEdge = parseContactFormation("{(eA1-P-eB0,1)}", s.a, s.b);
  EXPECT_EQ(contactDof(onEdge, s.a, s.b), 4);
  const RealiseResult r = realiseAnywhere(model, onEdge);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(manifoldDof(model, onEdge, r.pose, &r.analysis), 4);
  ASSERT_EQ(r.analysis.regions.size(), 1u);
  const ContactRegion& c = r.analysis.regions[0];
  const Feature seam = Feature::edgePiece(s.a, c.pc.a.index, c.featureA, r.pose);
  EXPECT_NEAR(seam.sideFaceNormal(c.xa.data()).dot(c.normal), -1.0, 1e-6);  // the normal points from B to A
  const std::vector<PoseTangent> tangents = manifoldTangents(model, onEdge, r.pose, &r.analysis);
  ASSERT_EQ(tangents.size(), 4u);
  for (const PoseTangent& t : tangents)
    for (double sense : {1.0, -1.0}) {
      const StepResult step = compliantStep(model, onEdge, moveAlong(model, r.pose, 0.02 * sense * t.normalized()), &r.analysis);
      EXPECT_TRUE(step.ok) << step.analysis.cf.text(s.a, s.b) << (step.analysis.penetration ? " (penetration)" : "");
    }
  EXPECT_FALSE(realiseAnywhere(model, parseContactFormation("{(eA1-P-fB0,1)}", s.a, s.b)).ok);
}

// Every small step of a realised CF along its manifold's tangents, both ways, stays in the CF. Small:
// 0.002 of the length scale (0.01 here), as a realised pose can lie 0.1 from its region's boundary.
void expectTangentStepsCompliant(const ContactModel& m, const ContactFormation& cf, const RealiseResult& r, const Scene& s) {
  for (const PoseTangent& t : manifoldTangents(m, cf, r.pose, &r.analysis))
    for (double sense : {1.0, -1.0}) {
      const StepResult step = compliantStep(m, cf, moveAlong(m, r.pose, 0.002 * sense * t.normalized()), &r.analysis);
      EXPECT_TRUE(step.ok) << cf.text(s.a, s.b) << " stepped to " << step.analysis.cf.text(s.a, s.b)
                           << (step.analysis.penetration ? " (penetration)" : "") << " along " << t.transpose();
    }
}

// A line of a cylinder is one of its rulings: a one-parameter family, where a plane holds a
// two-parameter one. The cube's edge along the drum's top can slide along the ruling, turn about it
// and go round the drum: 3 DOF, one fewer than on a plane. Its face on the drum keeps 4 (the ruling,
// two slides and a turn in the tangent plane); the peg's side along the hole's wall (two cylinders,
// parallel) has 3: round the wall, along it, and spinning about its own axis.
TEST(Realise, ALineOnACylinderIsOneOfItsRulings) {
  const Scene drum = test::loadSample("cube_on_drum");
  const ContactModel dm(drum.a, drum.b, drum.tolerance);
  const Scene peg = test::loadSample("peg_in_hole");
  const ContactModel pm(peg.a, peg.b, peg.tolerance);
  struct Case { const Scene& s; const ContactModel& m; const char* cf; int dof; };
  for (const Case& c : {Case{drum, dm, "{(eA4-L-fB0,1)}", 3}, Case{drum, dm, "{(fA1-L-fB0,1)}", 4},
                        Case{peg, pm, "{(fA0-L-fB2,1)}", 3}}) {
    const ContactFormation cf = parseContactFormation(c.cf, c.s.a, c.s.b);
    EXPECT_EQ(contactDof(cf, c.s.a, c.s.b), c.dof) << c.cf;
    const RealiseResult r = realiseAnywhere(c.m, cf);
    ASSERT_TRUE(r.ok) << c.cf << ": " << r.message;
    EXPECT_EQ(manifoldDof(c.m, cf, r.pose, &r.analysis), c.dof) << c.cf;
    expectTangentStepsCompliant(c.m, cf, r, c.s);
  }
  // Standing on the hole's bottom against its wall, the peg keeps 2 of them: round the wall and the
  // spin (the plane contact already holds the axes parallel).
  const ContactFormation seed = parseContactFormation(peg.seeds[0].cf, peg.a, peg.b);
  const RealiseResult r = realise(pm, seed, seedPose(peg));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(manifoldDof(pm, seed, r.pose, &r.analysis), 2);
}

TEST(Realise, ManifoldDofOfClosedFormContacts) {
  const Scene cube = test::loadSample("cube_on_slab");
  const ContactModel cm(cube.a, cube.b, cube.tolerance);
  const ContactFormation face = parseContactFormation("{(fA1-PL-fB0,1)}", cube.a, cube.b);
  EXPECT_EQ(manifoldDof(cm, face, poseFromVector({0, 0, 0.5, 0, 0, 0})), 3);  // slide x, y, turn about z
  const Scene sphere = test::loadSample("sphere_on_slab");
  const ContactModel sm(sphere.a, sphere.b, sphere.tolerance);
  const ContactFormation point = parseContactFormation(sphere.seeds[0].cf, sphere.a, sphere.b);
  const RealiseResult r = realise(sm, point, poseFromVector(*sphere.seeds[0].pose));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(manifoldDof(sm, point, r.pose, &r.analysis), 5);
}

// A contact a hair off a pole of the sphere's parametrisation (closer than the Jacobian's
// finite-difference step, where the normal flips across the pole) read 6 DOF: one huge column hid
// the normal's rows. The conditions now start 1 % of the range off the pole.
TEST(Realise, ManifoldDofNearAPoleIsAPointContacts) {
  const Scene sphere = test::loadSample("sphere_on_slab");
  const ContactModel sm(sphere.a, sphere.b, sphere.tolerance);
  const ContactFormation point = parseContactFormation(sphere.seeds[0].cf, sphere.a, sphere.b);
  for (double tilt : {0.0, 5e-7, -8e-7, 2e-6, 1e-3, M_PI - 5e-7, M_PI}) {
    const Pose pose = poseFromVector({0, 0, 1, tilt, 0, 0});
    const Analysis an = analyse(sm, pose);
    ASSERT_EQ(an.cf, point) << "tilt " << tilt;
    EXPECT_EQ(manifoldDof(sm, point, pose, &an), 5) << "tilt " << tilt;
    EXPECT_EQ(manifoldTangents(sm, point, pose, &an).size(), 5u) << "tilt " << tilt;
  }
}

TEST(Realise, Example1SeedFromTheScene) {
  const Scene s = test::loadSample("example1");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation cf = parseContactFormation(s.seeds[0].cf, s.a, s.b);
  const RealiseResult r = realise(model, cf, seedPose(s));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.analysis.cf, cf);
}

TEST(Realise, ContactsOnTheSideAndUndersideOfBAreRealisedWithoutAStart) {
  // Starts above B cannot reach a contact on the cylinder's side or under the lower rim; starts with
  // A's element brought to B's from outside do.
  const Scene s = test::loadSample("example2");
  const ContactModel model(s.a, s.b, s.tolerance);
  for (const char* text : {"{(fA1-L-fB1,1)}", "{(vA2-P-fB1,1)}", "{(fA1-PL-eB1,1)}", "{(vA1-P-eB1,1)}"}) {
    const ContactFormation cf = parseContactFormation(text, s.a, s.b);
    const RealiseResult r = realiseAnywhere(model, cf);
    ASSERT_TRUE(r.ok) << text << ": " << r.message;
    EXPECT_EQ(r.analysis.cf, cf) << text;
    EXPECT_FALSE(analyse(model, r.pose).penetration) << text;
  }
}

TEST(Realise, ACubeInACornerIsTurnedBetweenQuarterTurnsWithoutAStart) {
  // The cube standing on the corner's floor with a vertical edge against one wall, and resting on a
  // bottom edge with a top vertex against the wall: a quarter-turned start lays a second face flush
  // (or straddles the wall, where B's face points are all on one side of its grid); each needs A
  // turned in between. The impossible ones are still refused: a top edge against the wall while the
  // bottom lies flat, and a vertex in the corner (that contact is with B's vertex).
  const Scene s = test::loadSample("cube_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  for (const char* text : {"{(eA9-L-fB0,1),(fA1-PL-fB2,1)}", "{(eA4-L-fB2,1),(vA0-P-fB0,1)}"}) {
    const ContactFormation cf = parseContactFormation(text, s.a, s.b);
    const RealiseResult r = realiseAnywhere(model, cf);
    ASSERT_TRUE(r.ok) << text << ": " << r.message;
    const Analysis an = analyse(model, r.pose);
    EXPECT_FALSE(an.penetration) << text;
    EXPECT_EQ(an.cf, cf) << text;
  }
  for (const char* text : {"{(eA0-L-fB0,1),(fA1-PL-fB2,1)}", "{(vA4-P-fB0,1),(vA4-P-fB1,1),(vA4-P-fB2,1)}"})
    EXPECT_FALSE(realiseAnywhere(model, parseContactFormation(text, s.a, s.b)).ok) << text;
}

TEST(Realise, ReportsWhyNotWhenImpossible) {
  // The sphere cannot touch the slab's top face twice.
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  RealiseOptions few;
  few.starts = 2;
  const RealiseResult r = realise(model, parseContactFormation("{(fA0-P-fB0,2)}", s.a, s.b), seedPose(s), few);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("not realisable from here"), std::string::npos) << r.message;
}

// A random orientation, pushed along a random direction until it first touches B.
Pose firstContact(const ContactModel& m, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  const Vec3 axis(n(rng), n(rng), n(rng));
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(std::uniform_real_distribution<double>(0, M_PI)(rng), axis.normalized()).toRotationMatrix();
  Vec3 dir(n(rng), n(rng), std::abs(n(rng)) + 0.5);
  dir.normalize();
  const Vec3 cB = 0.5 * (m.b().boxMin + m.b().boxMax), cA = 0.5 * (m.a().boxMin + m.a().boxMax);
  // lo: overlapping (A's centre inside B's box), hi: clear of B.
  double lo = 0, hi = 2 * (m.a().size() + m.b().size());
  auto at = [&](double t) {
    Pose q = p;
    q.translation() = cB + t * dir - p.linear() * cA;
    return q;
  };
  for (int it = 0; it < 60 && hi - lo > 0.3 * m.epsilon(); ++it) {
    const double mid = 0.5 * (lo + hi);
    const Analysis an = analyse(m, at(mid));
    (an.penetration ? lo : hi) = mid;
  }
  return at(hi);
}

TEST(Realise, RealiseOfAnalyseGivesTheSameCF) {
  std::mt19937 rng(7);
  int checked = 0;
  for (const char* sample : {"example1", "example2", "example3", "cube_on_slab"}) {
    const Scene s = test::loadSample(sample);
    const ContactModel model(s.a, s.b, s.tolerance);
    for (int k = 0; k < 5; ++k) {
      const Pose pose = firstContact(model, rng);
      const Analysis an = analyse(model, pose);
      if (an.penetration || an.cf.empty()) {
        ADD_FAILURE() << sample << ": first contact found no contact at the touching pose: "
                      << (an.penetration ? "penetration" : "{}") << " pose " << poseToVector(pose)[0] << " " << poseToVector(pose)[1] << " " << poseToVector(pose)[2] << " " << poseToVector(pose)[3] << " " << poseToVector(pose)[4] << " " << poseToVector(pose)[5];
        continue;
      }
      RealiseOptions few;
      few.starts = 3;
      const RealiseResult r = realise(model, an.cf, pose, few);
      const auto v = poseToVector(pose);
      EXPECT_TRUE(r.ok) << sample << " " << an.cf.text(s.a, s.b) << ": " << r.message << " from pose " << v[0] << " "
                        << v[1] << " " << v[2] << " " << v[3] << " " << v[4] << " " << v[5];
      if (r.ok) {
        EXPECT_EQ(r.analysis.cf, an.cf);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 15);
}

// The solver's Jacobian evaluates a contact parameter's column on its own point pair's rows only, by
// the rows' layout pairRowCount and pairParameterCount give: they must add up to what
// conditionResiduals and freeParameters give, for every kind of condition (plane contacts of three
// faces, lines of a ruled face, the cylinder in the groove, points of a vertex and of two edges).
TEST(Realise, ThePairLayoutAddsUpToTheResidualsAndParameters) {
  const std::vector<std::pair<const char*, const char*>> cases = {
      {"example3", "{(fA1-PL-fB2,1),(fA2-PL-fB1,1),(fA3-PL-fB3,1)}"},
      {"example3", "{(eA1-L-fB1,1),(fA1-PL-fB2,1),(vA1-P-fB3,1)}"},
      {"cylinder_in_vgroove", "{(fA0-L-fB0,1),(fA0-L-fB1,1)}"},
      {"example2", "{(fA0-P-fB0,2)}"},
      {"example1", "{(fA0-P-fB0,1),(fA1-P-fB0,1)}"},
      {"cube_on_slab", "{(eA0-L-fB0,1)}"}};
  for (const auto& [sample, text] : cases) {
    const Scene s = test::loadSample(sample);
    const ContactModel m(s.a, s.b, s.tolerance);
    const ContactFormation cf = parseContactFormation(text, s.a, s.b);
    // The conditions start from the nearest points wherever A is: the scene's seed pose will do.
    const Pose at = seedPose(s);
    const Analysis an = analyse(m, at);
    const std::vector<PCCondition> conds = buildConditions(m, cf, at, &an);
    std::vector<double> all;
    conditionResiduals(m, conds, at, all);
    size_t rows = 0, parameters = 0;
    std::vector<double> one, pieces;
    for (const PCCondition& c : conds)
      for (size_t k = 0; k < c.pairs.size(); ++k) {
        one.clear();
        pairResiduals(m, c, k, at, one);
        EXPECT_EQ(one.size(), size_t(pairRowCount(c, k))) << sample << " " << text;
        pieces.insert(pieces.end(), one.begin(), one.end());
        rows += size_t(pairRowCount(c, k));
        parameters += size_t(pairParameterCount(c, k));
      }
    EXPECT_EQ(rows, all.size()) << sample << " " << text;
    EXPECT_EQ(pieces, all) << sample << " " << text;  // the same numbers, pair after pair
    EXPECT_EQ(parameters, freeParameters(conds).size()) << sample << " " << text;
  }
}

}  // namespace
}  // namespace catlas
