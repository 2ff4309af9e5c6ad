// Generation (Alg. 1) on a hand-checkable scene: a sphere resting on the slab's top face reaches every
// edge and vertex of that face (slide there, then the contact moves onto the bounding element), and a
// run cancelled after the seed's expansion is a consistent partial graph that verify accepts.
#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "graph/audit.h"
#include "graph/generator.h"
#include "graph/off_curve_of_contact.h"
#include "test_helpers.h"

namespace catlas {
namespace {

TEST(Generation, SphereOnTheSlabReachesEveryEdgeAndVertexOfTheTopFace) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  GenerationControl control;
  int reports = 0;
  control.progress = [&](const GenerationProgress& p, const ContactGraph&) {
    ++reports;
    EXPECT_GE(p.states, 1);
    control.cancel = true;  // stop after the seed's expansion
  };
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  const ContactGraph g = generateGraph(model, seeds, GenerationParameters{}, &control);
  EXPECT_EQ(reports, 1);
  EXPECT_TRUE(g.partial);
  std::set<std::string> cfs;
  for (const GraphState& st : g.states) cfs.insert(st.cf.text(s.a, s.b));
  EXPECT_EQ(cfs, (std::set<std::string>{"{(fA0-P-fB0,1)}", "{(fA0-P-eB0,1)}", "{(fA0-P-eB1,1)}", "{(fA0-P-eB2,1)}",
                                        "{(fA0-P-eB3,1)}", "{(fA0-P-vB0,1)}", "{(fA0-P-vB1,1)}", "{(fA0-P-vB2,1)}",
                                        "{(fA0-P-vB3,1)}"}));
  EXPECT_TRUE(g.states[0].seed);
  EXPECT_EQ(g.stats.hypothesized, 8);
  // Every new state hangs off the seed, by a recorded motion from its pose to theirs.
  EXPECT_EQ(g.arcs.size(), 8u);
  for (const GraphArc& arc : g.arcs) {
    EXPECT_EQ(arc.from, 0);
    ASSERT_GE(arc.poses.size(), 2u);
    EXPECT_TRUE(arc.poses.front().isApprox(g.states[0].pose));
    EXPECT_TRUE(arc.poses.back().isApprox(g.states[arc.to].pose));
  }
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

// samples/sphere_in_hole: the unit sphere on the hole's bottom against its wall. It rolls up the
// wall over the mouth's rim onto the top, round the outer rim and down the side, round the
// underside's rim onto the underside: one point contact with each face and convex rim, never with
// the hole's bottom rim (App. A: a convex-in-valley edge and a face), never two at once outside the
// hole. That is the whole contact state space (nine CFs), and an audit of it finds nothing missing.
// A sample's complete graph from its scene's first seed (one thread), and the CFs of its nodes, each
// one node. The model refers to the scene's objects, so both stay where they were made.
struct Grown {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<ContactModel> model;
  ContactGraph graph;
  std::set<std::string> cfs;
};
Grown growTheScenesSeed(const char* sample) {
  Grown out;
  out.scene = std::make_unique<Scene>(test::loadSample(sample));
  const Scene& s = *out.scene;
  out.model = std::make_unique<ContactModel>(s.a, s.b, s.tolerance);
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  GenerationParameters params;
  params.threads = 1;
  out.graph = generateGraph(*out.model, seeds, params);
  EXPECT_FALSE(out.graph.partial);
  for (const GraphState& st : out.graph.states) out.cfs.insert(st.cf.text(s.a, s.b));
  EXPECT_EQ(out.graph.states.size(), out.cfs.size());
  return out;
}

TEST(Generation, ASphereInAHoleReachesEveryElementItCanTouch) {
  const Grown grown = growTheScenesSeed("sphere_in_hole");
  const Scene& s = *grown.scene;
  const ContactModel& model = *grown.model;
  const ContactGraph& g = grown.graph;
  EXPECT_EQ(grown.cfs, (std::set<std::string>{"{(fA0-P-fB2,1),(fA0-P-fB3,1)}", "{(fA0-P-fB2,1)}", "{(fA0-P-fB3,1)}",
                                        "{(fA0-P-eB0,1)}", "{(fA0-P-fB0,1)}", "{(fA0-P-eB1,1)}", "{(fA0-P-fB1,1)}",
                                        "{(fA0-P-eB2,1)}", "{(fA0-P-fB4,1)}"}));
  EXPECT_TRUE(g.states[0].seed);
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  const AuditReport a = auditGraph(model, g, 300, 3, nullptr, 1);
  EXPECT_TRUE(a.missing.empty()) << a.missing.front().cf.text(s.a, s.b);
  EXPECT_GE(a.distinct.size(), 4u);
}

// An ellipsoid on the slab (samples/ellipsoid_on_slab): two convex solids, so one point contact with
// each of the slab's 26 elements and nothing else. Tilted near an edge or a corner the ellipsoid's
// flat underside passes within eps over the edge as well, and the settling audit below (500 samples)
// read 11 two-PC CFs such as {(fA0-P-eB1,1),(fA0-P-fB0,1)}, all "missing"; they are one region, the
// face's.
TEST(Generation, AnEllipsoidOnTheSlabTouchesEachElementOnceAndNothingElse) {
  const Grown grown = growTheScenesSeed("ellipsoid_on_slab");
  const Scene& s = *grown.scene;
  const ContactModel& model = *grown.model;
  const ContactGraph& g = grown.graph;
  std::set<std::string> expected;
  for (int k = 0; k < int(s.b.faces.size()); ++k) expected.insert("{(fA0-P-" + s.b.faces[k].name + ",1)}");
  for (int k = 0; k < int(s.b.edges.size()); ++k) expected.insert("{(fA0-P-" + s.b.edges[k].name + ",1)}");
  for (int k = 0; k < int(s.b.vertices.size()); ++k) expected.insert("{(fA0-P-" + s.b.vertices[k].name + ",1)}");
  ASSERT_EQ(expected.size(), 26u);
  EXPECT_EQ(grown.cfs, expected);
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  const AuditReport a = auditGraph(model, g, 500, 1, nullptr, 1, 2);
  EXPECT_TRUE(a.missing.empty()) << a.missing.size() << " missing, e.g. " << a.missing.front().cf.text(s.a, s.b);
}

// The unit sphere seated on a round rim (samples/sphere_on_rim): its pose touches along the whole rim,
// so the seed is moved one compliant step off that circle (offCurveOfContact) and grows from there.
// Too big for the hole, it touches the rim, the block's top and outer wall, their edge, the bottom
// edge and the bottom, each at one point, never two at once.
TEST(Generation, ASphereSeatedOnARimReachesEveryElementItCanTouch) {
  const Grown grown = growTheScenesSeed("sphere_on_rim");
  const Scene& s = *grown.scene;
  const ContactModel& model = *grown.model;
  const ContactGraph& g = grown.graph;
  EXPECT_EQ(grown.cfs, (std::set<std::string>{"{(fA0-P-eB0,1)}", "{(fA0-P-fB0,1)}", "{(fA0-P-eB1,1)}", "{(fA0-P-fB1,1)}",
                                        "{(fA0-P-eB2,1)}", "{(fA0-P-fB4,1)}"}));
  ASSERT_TRUE(g.states[0].seed);
  EXPECT_FALSE(onCurveOfContact(analyse(model, g.states[0].pose)));
  ASSERT_FALSE(g.notes.empty());
  EXPECT_NE(g.notes.front().find("moved one compliant step off it"), std::string::npos) << g.notes.front();
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  const AuditReport a = auditGraph(model, g, 300, 3, nullptr, 1);
  EXPECT_TRUE(a.missing.empty()) << a.missing.front().cf.text(s.a, s.b);
}

// A torus seeded lying flat on the slab: from the flat pose a keep motion had no contact point to
// steer (the reported one could be anywhere on the circle) and slid flat to an edge the torus meets
// it at two points, so the seed grew nothing. Moved off the circle, its first ring holds the top
// face's 4 edges and 4 corners, as a sphere's does.
TEST(Generation, ATorusSeededFlatGrowsFromOneCompliantStepOff) {
  const Scene s = test::loadSample("torus_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const Pose flat = poseFromVector(*s.seeds[0].pose);
  const Analysis an = analyse(model, flat);
  ASSERT_TRUE(onCurveOfContact(an));
  const std::optional<HeldConfiguration> off = offCurveOfContact(model, flat, an);
  ASSERT_TRUE(off);
  EXPECT_EQ(off->analysis.cf, an.cf);
  EXPECT_FALSE(onCurveOfContact(off->analysis));
  EXPECT_FALSE(offCurveOfContact(model, off->pose, off->analysis));  // nothing to move there
  GenerationControl control;
  control.progress = [&](const GenerationProgress&, const ContactGraph&) { control.cancel = true; };
  const std::vector<SeedState> seeds{{an.cf, flat}};
  GenerationParameters params;
  params.threads = 1;
  const ContactGraph g = generateGraph(model, seeds, params, &control);
  std::set<std::string> cfs;
  for (const GraphState& st : g.states) cfs.insert(st.cf.text(s.a, s.b));
  for (const char* cf : {"{(fA0-P-eB0,1)}", "{(fA0-P-eB1,1)}", "{(fA0-P-eB2,1)}", "{(fA0-P-eB3,1)}", "{(fA0-P-vB0,1)}",
                         "{(fA0-P-vB1,1)}", "{(fA0-P-vB2,1)}", "{(fA0-P-vB3,1)}"})
    EXPECT_EQ(cfs.count(cf), 1u) << cf;
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

// Audit-guided completion's seeds: sampled CFs the graph lacks, each at a pose where it holds, most
// often sampled first. From the seed's first ring on the slab's top face, sampling finds contacts on
// the slab's other faces.
TEST(Generation, CompletionSeedsAreSampledCFsTheGraphLacks) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  GenerationControl control;
  control.progress = [&](const GenerationProgress&, const ContactGraph&) { control.cancel = true; };
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  const ContactGraph g = generateGraph(model, seeds, GenerationParameters{}, &control);
  const std::vector<SampledCF> found = completionSeeds(model, g, 40, 1001);
  ASSERT_FALSE(found.empty());
  const ElementRef top = *s.b.findElement("fB0");
  bool otherFace = false;
  for (size_t k = 0; k < found.size(); ++k) {
    const SampledCF& c = found[k];
    EXPECT_LT(g.findState(c.cf), 0) << c.cf.text(s.a, s.b) << " is in the graph";
    const Analysis an = analyse(model, c.pose);
    EXPECT_FALSE(an.penetration);
    EXPECT_EQ(an.cf, c.cf) << c.cf.text(s.a, s.b);
    if (k > 0) {
      EXPECT_GE(found[k - 1].count, c.count);
    }
    for (const auto& [pc, n] : c.cf.entries())
      if (pc.b.kind == ElementKind::Face && !(pc.b == top)) otherFace = true;
  }
  EXPECT_TRUE(otherFace);
  // A cancelled sampling stops at once.
  std::atomic<bool> cancel{true};
  EXPECT_TRUE(completionSeeds(model, g, 40, 1001, &cancel).empty());
}

// The whole run with completion: the sphere on the slab's LN graph already holds all 26 CFs (a sphere
// touches a convex slab at one point: 6 faces, 12 edges, 8 vertices), so the first completion round
// finds nothing missing and ends the completion; the progress callback says when it samples.
TEST(Generation, CompletionOfACompleteGraphStopsAfterOneRound) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  GenerationParameters params;
  params.completionSamples = 40;
  params.completionRounds = 2;
  std::vector<std::string> phases;
  GenerationControl control;
  control.progress = [&](const GenerationProgress& p, const ContactGraph&) {
    if (!p.phase.empty()) phases.push_back(p.phase);
  };
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  const ContactGraph g = generateGraph(model, seeds, params, &control);
  EXPECT_FALSE(g.partial);
  std::set<ContactFormation> cfs;
  for (const GraphState& st : g.states) cfs.insert(st.cf);
  EXPECT_EQ(cfs.size(), 26u);
  EXPECT_EQ(phases, std::vector<std::string>{"completion round 1: sampling 40 contact configurations"});
  ASSERT_FALSE(g.notes.empty());
  EXPECT_EQ(g.notes.back(), "completion round 1: 40 samples, 0 CFs missing");
  EXPECT_EQ(g.parameters.completionSamples, 40);
}

// The audit's samples each draw from their own generator, so one and two threads see the same CFs,
// as often, with the same pose kept for each.
TEST(Generation, AuditIsTheSameForOneAndTwoThreads) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactGraph empty;
  const AuditReport one = auditGraph(model, empty, 30, 7, nullptr, 1), two = auditGraph(model, empty, 30, 7, nullptr, 2);
  EXPECT_EQ(one.samples, 30);
  EXPECT_EQ(two.samples, 30);
  ASSERT_FALSE(one.distinct.empty());
  ASSERT_EQ(one.distinct.size(), two.distinct.size());
  for (size_t k = 0; k < one.distinct.size(); ++k) {
    EXPECT_EQ(one.distinct[k].cf, two.distinct[k].cf);
    EXPECT_EQ(one.distinct[k].count, two.distinct[k].count);
    EXPECT_TRUE(one.distinct[k].pose.isApprox(two.distinct[k].pose, 0.0));
  }
  EXPECT_EQ(one.missing.size(), one.distinct.size());  // an empty graph lacks every CF
}

// Every queued node's hypotheses are searched on a thread pool, ahead of the node's expansion, and
// merged in order: one and two threads give the same graph (states, ids, poses, arcs and their
// motions) over several expansions.
TEST(Generation, OneAndTwoThreadsGiveTheSameGraph) {
  const Scene s = test::loadSample("sphere_on_slab");
  auto run = [&](int threads) {
    const ContactModel model(s.a, s.b, s.tolerance);
    GenerationControl control;
    int expanded = 0;  // three nodes: the searches of later nodes run ahead of their expansion
    control.progress = [&](const GenerationProgress&, const ContactGraph&) {
      if (++expanded == 3) control.cancel = true;
    };
    GenerationParameters params;
    params.threads = threads;
    const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
    return generateGraph(model, seeds, params, &control);
  };
  const ContactGraph one = run(1), two = run(2);
  ASSERT_EQ(one.states.size(), two.states.size());
  ASSERT_GT(one.states.size(), 1u);
  for (size_t k = 0; k < one.states.size(); ++k) {
    EXPECT_EQ(one.states[k].id, two.states[k].id);
    EXPECT_EQ(one.states[k].cf, two.states[k].cf);
    EXPECT_TRUE(one.states[k].pose.isApprox(two.states[k].pose, 0.0)) << "state " << k;
  }
  ASSERT_EQ(one.arcs.size(), two.arcs.size());
  for (size_t k = 0; k < one.arcs.size(); ++k) {
    EXPECT_EQ(one.arcs[k].from, two.arcs[k].from);
    EXPECT_EQ(one.arcs[k].to, two.arcs[k].to);
    EXPECT_EQ(one.arcs[k].motion, two.arcs[k].motion);
    ASSERT_EQ(one.arcs[k].poses.size(), two.arcs[k].poses.size());
    for (size_t j = 0; j < one.arcs[k].poses.size(); ++j) EXPECT_TRUE(one.arcs[k].poses[j].isApprox(two.arcs[k].poses[j], 0.0));
  }
}

// The cube on the slab's top face: from the face-down seed, generation reaches all 26 states of the
// cube on that face -- 6 face (PL), 12 edge (L) and 8 vertex (P) contacts -- by tipping about edges and
// vertices. The run stops once all 26 are there (the slab's edges and vertices give further states
// this test does not wait for); the partial graph passes verify.
TEST(Generation, CubeOnTheSlabReachesAll26TopFaceStates) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ElementRef top = *s.b.findElement("fB0");
  auto topFaceCFs = [&](const ContactGraph& g) {
    std::set<std::string> out;
    for (const GraphState& st : g.states)
      if (st.cf.card() == 1 && st.cf.entries().front().first.b == top) out.insert(st.cf.text(s.a, s.b));
    return out;
  };
  GenerationControl control;
  control.progress = [&](const GenerationProgress&, const ContactGraph& g) {
    if (topFaceCFs(g).size() >= 26) control.cancel = true;
  };
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  const ContactGraph g = generateGraph(model, seeds, GenerationParameters{}, &control);
  const std::set<std::string> found = topFaceCFs(g);
  int faces = 0, edges = 0, vertices = 0;
  for (const std::string& cf : found) {
    faces += cf.find("-PL-") != std::string::npos && cf.rfind("{(f", 0) == 0;
    edges += cf.find("-L-") != std::string::npos && cf.rfind("{(e", 0) == 0;
    vertices += cf.find("-P-") != std::string::npos && cf.rfind("{(v", 0) == 0;
  }
  EXPECT_EQ(found.size(), 26u);
  EXPECT_EQ(faces, 6);
  EXPECT_EQ(edges, 12);
  EXPECT_EQ(vertices, 8);
  // Every state is connected to the seed by arcs with recorded motions (the LN graph is connected).
  std::set<int> reached{0};
  for (bool grew = true; grew;) {
    grew = false;
    for (const GraphArc& arc : g.arcs)
      if (reached.count(arc.from) && !reached.count(arc.to)) reached.insert(arc.to), grew = true;
  }
  EXPECT_EQ(reached.size(), g.states.size());
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

}  // namespace
}  // namespace catlas
