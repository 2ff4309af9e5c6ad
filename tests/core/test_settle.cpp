// Settling (graph/settle.h) and the automatic seeds built on it: from a contact, A moved in contact
// until further contacts join, into a locally most constrained CF. Closed-form cases: a sphere on
// one wall of a 90-degree V-groove settles on both walls (or, past the groove's end, on the two
// walls' end edges: as constrained, 4 DOF); a cube on one vertex settles flat on a face.
#include <gtest/gtest.h>

#include <algorithm>

#include "contact/realise.h"
#include "graph/audit.h"
#include "graph/generator.h"
#include "graph/settle.h"
#include "test_helpers.h"

namespace catlas {
namespace {

// The sphere's centre one radius off the wall fB0 (y = -z, y <= 0) at (0, -1.5, 1.5), 2.1 from fB1.
Pose sphereOnOneWall() { return poseFromVector({0, -1.5 + std::sqrt(0.5), 1.5 + std::sqrt(0.5), 0, 0, 0}); }

TEST(Settle, ASphereOnOneWallOfAVGrooveSettlesOnTwoContacts) {
  const Scene s = test::loadSample("sphere_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Pose start = sphereOnOneWall();
  const Analysis an = analyse(model, start);
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA0-P-fB0,1)}");
  const ContactFormation bothWalls = parseContactFormation("{(fA0-P-fB0,1),(fA0-P-fB1,1)}", s.a, s.b);
  int onBothWalls = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::mt19937 rng(seed);
    const Settled r = settle(model, start, an, rng);
    const std::string cf = r.analysis.cf.text(s.a, s.b);
    EXPECT_EQ(r.analysis.cf.card(), 2) << cf;
    EXPECT_EQ(contactDof(r.analysis.cf, s.a, s.b), 4) << cf;
    const Analysis again = analyse(model, r.pose);  // the pose holds what settle says
    EXPECT_FALSE(again.penetration);
    EXPECT_EQ(again.cf, r.analysis.cf) << cf;
    onBothWalls += r.analysis.cf == bothWalls;
  }
  EXPECT_GE(onBothWalls, 1);
}

TEST(Settle, ACubeOnOneVertexSettlesFlatOnAFace) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  // The corner (-0.5, -0.5, -0.5) turned straight down and put on the slab's top face (z = 0).
  Pose start = Pose::Identity();
  start.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3(-1, -1, -1).normalized(), Vec3(0, 0, -1)).toRotationMatrix();
  start.translation() = Vec3(0, 0, std::sqrt(0.75));
  const Analysis an = analyse(model, start);
  ASSERT_EQ(an.cf.card(), 1);
  ASSERT_EQ(an.regions.front().pc.a.kind, ElementKind::Vertex) << an.cf.text(s.a, s.b);
  std::mt19937 rng(7);
  const Settled r = settle(model, start, an, rng);
  EXPECT_LE(contactDof(r.analysis.cf, s.a, s.b), 3) << r.analysis.cf.text(s.a, s.b);
  EXPECT_EQ(analyse(model, r.pose).cf, r.analysis.cf);
}

TEST(Settle, MoreConstrainedMeansFewerDofThenMorePCs) {
  const Scene s = test::loadSample("sphere_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation one = parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b);
  const ContactFormation two = parseContactFormation("{(fA0-P-fB0,1),(fA0-P-fB1,1)}", s.a, s.b);
  EXPECT_TRUE(moreConstrained(model, two, one));
  EXPECT_FALSE(moreConstrained(model, one, two));
  EXPECT_FALSE(moreConstrained(model, one, one));
}

// --auto-seeds: sampled first contacts alone see the sphere on one wall; settled, the most
// constrained seed found is a two-contact CF, held at its pose.
TEST(Settle, AutomaticSeedsOfASphereInAVGrooveAreTwoContactCFs) {
  const Scene s = test::loadSample("sphere_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  const std::vector<SampledCF> seeds = automaticSeeds(model, 2, 1, 60);
  ASSERT_FALSE(seeds.empty());
  for (const SampledCF& seed : seeds) {
    EXPECT_EQ(seed.cf.card(), 2) << seed.cf.text(s.a, s.b);
    const Analysis an = analyse(model, seed.pose);
    EXPECT_FALSE(an.penetration);
    EXPECT_EQ(an.cf, seed.cf);
  }
}

// audit --settle: first contacts almost never touch both walls of the groove at once; settling the
// CFs they show reaches it, and every configuration on the way counts as seen.
TEST(Settle, AnAuditThatSettlesSeesTheSphereOnBothWalls) {
  const Scene s = test::loadSample("sphere_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation bothWalls = parseContactFormation("{(fA0-P-fB0,1),(fA0-P-fB1,1)}", s.a, s.b);
  auto sees = [&](const AuditReport& r) {
    return std::any_of(r.distinct.begin(), r.distinct.end(), [&](const SampledCF& c) { return c.cf == bothWalls; });
  };
  const AuditReport plain = auditGraph(model, ContactGraph{}, 40, 1, nullptr, 1);
  EXPECT_EQ(plain.settled, 0);
  EXPECT_FALSE(sees(plain));
  const AuditReport settled = auditGraph(model, ContactGraph{}, 40, 1, nullptr, 2, 1);
  EXPECT_EQ(settled.settled, int(plain.distinct.size()));  // one settle per CF the samples showed
  EXPECT_TRUE(sees(settled));
  EXPECT_EQ(settled.missing.size(), settled.distinct.size());  // the empty graph lacks them all
  for (const SampledCF& c : settled.distinct) EXPECT_EQ(analyse(model, c.pose).cf, c.cf) << c.cf.text(s.a, s.b);
  // The same report on one thread.
  const AuditReport one = auditGraph(model, ContactGraph{}, 40, 1, nullptr, 1, 1);
  ASSERT_EQ(one.distinct.size(), settled.distinct.size());
  for (size_t k = 0; k < one.distinct.size(); ++k) {
    EXPECT_EQ(one.distinct[k].cf, settled.distinct[k].cf);
    EXPECT_EQ(one.distinct[k].count, settled.distinct[k].count);
    EXPECT_TRUE(one.distinct[k].pose.isApprox(settled.distinct[k].pose, 0));
  }
}

// generate --complete with settling: grown from the sphere on one wall alone, Alg. 1 never adds the
// second wall; one completion round whose sampled CFs are settled seeds it, and the graph has it.
TEST(Settle, CompletionThatSettlesSeedsTheSphereOnBothWalls) {
  const Scene s = test::loadSample("sphere_in_vgroove");
  const ContactModel model(s.a, s.b, s.tolerance);
  const std::vector<SeedState> oneWall{{parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b), sphereOnOneWall()}};
  GenerationParameters params;
  params.threads = 2;
  params.completionSamples = 40;
  params.completionRounds = 1;
  params.completionSettles = 1;
  const ContactGraph g = generateGraph(model, oneWall, params);
  EXPECT_GE(g.findState(parseContactFormation("{(fA0-P-fB0,1),(fA0-P-fB1,1)}", s.a, s.b)), 0);
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

}  // namespace
}  // namespace catlas
