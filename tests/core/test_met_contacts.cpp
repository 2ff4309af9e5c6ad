// Contacts met on the way (GenerationParameters::metContacts): a keep motion for a change that runs
// into a further contact records that configuration, CF_i and the new PC, with the motion to it.
// Example 1's seed, the lens wedged in the dish by its two caps: heading the lower cap's contact for
// the rim, the lens's rim comes down onto the dish's bottom first (a point 1.5 away from the caps'
// contacts), so the change fails, and the configuration met is the three-PC state the paper's
// hypotheses cannot reach (they never add a PC).
#include <gtest/gtest.h>

#include "contact/analyse.h"
#include "graph/audit.h"
#include "graph/generator.h"
#include "graph/ln_hypothesis.h"
#include "io/graph_json.h"
#include "motion/step_size.h"
#include "motion/transition_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

struct LensSeed {
  Scene s = test::loadSample("example1");
  ContactModel model{s.a, s.b, s.tolerance};
  TransitionSettings settings;
  GraphState seed;
  Hypothesis toRim;  // keep the upper cap's contact, the lower cap's onto the rim
  LensSeed() {
    settings.step = stepSizeFor(model, GenerationParameters{});
    seed.id = 0;
    seed.cf = parseContactFormation(s.seeds[0].cf, s.a, s.b);
    seed.pose = poseFromVector(*s.seeds[0].pose);
    const Analysis an = analyse(model, seed.pose);
    seed.regions = an.regions;
    const ContactFormation target = parseContactFormation("{(eA0-P-fB0,1),(fA0-P-fB0,1)}", s.a, s.b);
    for (const Hypothesis& h : hypothesiseLN(seed.cf, s.a, s.b))
      if (h.cf == target) toRim = h;
  }
};

TEST(MetContacts, ABlockedKeepMotionRecordsTheContactItRanIntoWithAMotionThatHoldsCFiUpToIt) {
  LensSeed f;
  ASSERT_EQ(analyse(f.model, f.seed.pose).cf, f.seed.cf) << "the seed's pose holds its CF";
  ASSERT_FALSE(f.toRim.cf.empty());
  f.settings.metContacts = true;
  const TransitionResult r = findTransition(f.model, f.seed, f.toRim, f.settings);
  EXPECT_FALSE(r.feasible) << "the rim meets the bottom before the cap's contact reaches it";
  ASSERT_FALSE(r.met.empty());
  const MetContact& c = r.met.front();
  EXPECT_EQ(c.analysis.cf.text(f.s.a, f.s.b), "{(eA0-P-fB0,1),(fA0-P-fB0,1),(fA1-P-fB0,1)}");
  ASSERT_GE(c.motion.size(), 2u);
  EXPECT_TRUE(c.motion.front().isApprox(f.seed.pose, 0.0)) << "the motion starts at C_i";
  // verify's test of an arc: every pose holds one of the two CFs, nothing penetrates; here all but
  // the last hold CF_i and the last the met CF.
  for (size_t k = 0; k + 1 < c.motion.size(); ++k) {
    const Analysis an = analyse(f.model, c.motion[k]);
    EXPECT_FALSE(an.penetration) << "pose " << k;
    EXPECT_EQ(an.cf, f.seed.cf) << "pose " << k;
  }
  const Analysis last = analyse(f.model, c.motion.back());
  EXPECT_FALSE(last.penetration);
  EXPECT_EQ(last.cf, c.analysis.cf);
  EXPECT_FALSE(c.kind.empty());
  for (size_t k = 1; k < r.met.size(); ++k) EXPECT_NE(r.met[k].analysis.cf, c.analysis.cf) << "one per CF";
}

TEST(MetContacts, NothingIsRecordedWhenTheSettingIsOff) {
  LensSeed f;
  const TransitionResult r = findTransition(f.model, f.seed, f.toRim, f.settings);
  EXPECT_FALSE(r.feasible);
  EXPECT_TRUE(r.met.empty());
}

// The sphere on the floor of the concave corner, clear of both walls: the paper's hypotheses change
// the floor contact onto the floor's edges only, so its LN graph has no state with two PCs. Sliding
// for the floor's concave edges, the sphere meets a wall; from there the other wall: the corner,
// three plane contacts, is reached from the one-PC seed by arcs the motions themselves found.
TEST(MetContacts, FromTheCornersFloorTheMotionsReachTheCornerAndEveryArcVerifies) {
  Scene s = test::loadSample("sphere_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  const ContactFormation floor = parseContactFormation("{(fA0-P-fB2,1)}", s.a, s.b);
  const ContactFormation corner = parseContactFormation("{(fA0-P-fB0,1),(fA0-P-fB1,1),(fA0-P-fB2,1)}", s.a, s.b);
  GenerationParameters params;
  params.threads = 1;
  params.metContacts = true;
  GenerationControl control;
  // Stop once the corner is a node: the rest of the graph (the sphere round B's outside) is not the point.
  control.progress = [&](const GenerationProgress&, const ContactGraph& g) {
    if (g.findState(corner) >= 0) control.cancel = true;
  };
  const ContactGraph g = generateGraph(model, {{floor, poseFromVector({1.3, 1.2, 1, 0, 0, 0})}}, params, &control);
  const int c = g.findState(corner);
  ASSERT_GE(c, 0) << "the corner reached from the floor";
  EXPECT_EQ(g.states[0].cf, floor);
  int metArcs = 0;
  for (const GraphArc& arc : g.arcs) {
    if (arc.search != "met") continue;
    ++metArcs;
    // A met contact keeps CF_i and adds to it.
    const ContactFormation& from = g.states[size_t(arc.from)].cf;
    const ContactFormation& to = g.states[size_t(arc.to)].cf;
    EXPECT_GT(to.card(), from.card());
    for (const auto& [pc, n] : from.entries()) EXPECT_GE(to.count(pc), n);
    // The motion runs from the one node's pose to the other's.
    ASSERT_GE(arc.poses.size(), 2u);
    EXPECT_TRUE(arc.poses.front().isApprox(g.states[size_t(arc.from)].pose, 0.0));
    EXPECT_TRUE(arc.poses.back().isApprox(g.states[size_t(arc.to)].pose, 0.0));
  }
  EXPECT_GE(metArcs, 3) << "floor to floor+wall, twice, and on to the corner";
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << (v.failures.empty() ? "" : v.failures.front());
  EXPECT_TRUE(g.parameters.metContacts);
}

// The setting travels with the graph: a run stopped early, written to JSON and resumed with the
// file's parameters, goes on with met contacts to the graph the run would have given.
TEST(MetContacts, AResumedRunKeepsTheSettingAndGivesTheUninterruptedGraph) {
  Scene s = test::loadSample("sphere_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  const std::vector<SeedState> seeds{{parseContactFormation("{(fA0-P-fB2,1)}", s.a, s.b), poseFromVector({1.3, 1.2, 1, 0, 0, 0})}};
  GenerationParameters params;
  params.threads = 1;
  params.metContacts = true;
  auto grow = [&](const ContactGraph* partial, int nodes) {
    GenerationControl control;
    control.progress = [&control, nodes](const GenerationProgress& p, const ContactGraph&) {
      if (p.states - p.queue >= nodes) control.cancel = true;
    };
    return partial ? resumeGraph(model, *partial, seeds, partial->parameters, &control) : generateGraph(model, seeds, params, &control);
  };
  const ContactGraph reference = grow(nullptr, 3);
  const ContactGraph early = graphFromJson(graphToJson(grow(nullptr, 1), s.name, s.a, s.b), s.a, s.b, "early");
  ASSERT_TRUE(early.parameters.metContacts) << "met_contacts read back from the file";
  const ContactGraph resumed = grow(&early, 3);
  ASSERT_EQ(resumed.states.size(), reference.states.size());
  for (size_t i = 0; i < reference.states.size(); ++i) {
    EXPECT_EQ(resumed.states[i].cf, reference.states[i].cf) << "state " << i;
    EXPECT_EQ(resumed.states[i].pose.matrix(), reference.states[i].pose.matrix()) << "state " << i;
  }
  ASSERT_EQ(resumed.arcs.size(), reference.arcs.size());
  int met = 0;
  for (size_t k = 0; k < reference.arcs.size(); ++k) {
    EXPECT_EQ(resumed.arcs[k].from, reference.arcs[k].from) << "arc " << k;
    EXPECT_EQ(resumed.arcs[k].to, reference.arcs[k].to) << "arc " << k;
    EXPECT_EQ(resumed.arcs[k].search, reference.arcs[k].search) << "arc " << k;
    met += reference.arcs[k].search == "met";
  }
  EXPECT_GE(met, 2) << "the floor meets both walls";
}

// The met contacts come with each hypothesis's search, which the transition pool runs ahead on other
// threads: one or two threads give the same graph.
TEST(MetContacts, OneAndTwoThreadsGiveTheSameGraph) {
  Scene s = test::loadSample("sphere_in_corner");
  const ContactModel model(s.a, s.b, s.tolerance);
  const std::vector<SeedState> seeds{{parseContactFormation("{(fA0-P-fB2,1)}", s.a, s.b), poseFromVector({1.3, 1.2, 1, 0, 0, 0})}};
  auto grow = [&](int threads) {
    GenerationParameters params;
    params.threads = threads;
    params.metContacts = true;
    GenerationControl control;
    control.progress = [&control](const GenerationProgress& p, const ContactGraph&) {
      if (p.states - p.queue >= 3) control.cancel = true;
    };
    return generateGraph(model, seeds, params, &control);
  };
  const ContactGraph one = grow(1), two = grow(2);
  ASSERT_EQ(one.states.size(), two.states.size());
  for (size_t i = 0; i < one.states.size(); ++i) {
    EXPECT_EQ(one.states[i].cf, two.states[i].cf) << "state " << i;
    EXPECT_EQ(one.states[i].pose.matrix(), two.states[i].pose.matrix()) << "state " << i;
  }
  ASSERT_EQ(one.arcs.size(), two.arcs.size());
  for (size_t k = 0; k < one.arcs.size(); ++k) {
    EXPECT_EQ(one.arcs[k].from, two.arcs[k].from) << "arc " << k;
    EXPECT_EQ(one.arcs[k].to, two.arcs[k].to) << "arc " << k;
    EXPECT_EQ(one.arcs[k].search, two.arcs[k].search) << "arc " << k;
    EXPECT_EQ(one.arcs[k].poses.size(), two.arcs[k].poses.size()) << "arc " << k;
  }
}

}  // namespace
}  // namespace catlas
