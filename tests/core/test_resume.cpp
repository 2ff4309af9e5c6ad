// Resuming a partial graph (generate --resume): a run stopped after some nodes and resumed from its
// JSON gives the graph the run would have given had it gone on, pose for pose and arc for arc; a
// node cut short is expanded again without duplicating what it had added; a graph that does not fit
// the scene is refused, naming the state.
#include <gtest/gtest.h>

#include "graph/audit.h"
#include "graph/generator.h"
#include "io/graph_json.h"
#include "test_helpers.h"

namespace catlas {
namespace {

struct SphereOnSlab {
  Scene s = test::loadSample("sphere_on_slab");
  ContactModel model{s.a, s.b, s.tolerance};
  std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};

  // Stops once `nodes` nodes are expanded (the progress report comes after each expansion).
  static void stopAfter(GenerationControl& control, int nodes) {
    control.progress = [&control, nodes](const GenerationProgress& p, const ContactGraph&) {
      if (p.states - p.queue >= nodes) control.cancel = true;
    };
  }

  ContactGraph grow(int nodes) {
    GenerationControl control;
    stopAfter(control, nodes);
    return generateGraph(model, seeds, GenerationParameters{}, &control);
  }

  ContactGraph resume(const ContactGraph& partial, int nodes, ResumeOptions options = {}) {
    GenerationControl control;
    stopAfter(control, nodes);
    return resumeGraph(model, partial, seeds, partial.parameters, &control, options);
  }

  ContactGraph resumeToTheEnd(const ContactGraph& partial, ResumeOptions options) {
    return resumeGraph(model, partial, seeds, partial.parameters, nullptr, options);
  }

  ContactGraph throughJson(const ContactGraph& g) { return graphFromJson(graphToJson(g, s.name, s.a, s.b), s.a, s.b, "partial"); }
};

// Same states and arcs, bit for bit; with sameCounts, the same hypothesis and expansion counts too.
void expectSameGraph(const ContactGraph& got, const ContactGraph& want, bool sameCounts = true) {
  ASSERT_EQ(got.states.size(), want.states.size());
  for (size_t i = 0; i < want.states.size(); ++i) {
    SCOPED_TRACE("state " + std::to_string(i));
    EXPECT_TRUE(got.states[i].cf == want.states[i].cf);
    EXPECT_EQ(got.states[i].pose.matrix(), want.states[i].pose.matrix()) << "bit for bit";
    EXPECT_EQ(got.states[i].dof, want.states[i].dof);
    EXPECT_EQ(got.states[i].seed, want.states[i].seed);
    EXPECT_EQ(got.states[i].regions.size(), want.states[i].regions.size());
  }
  ASSERT_EQ(got.arcs.size(), want.arcs.size());
  for (size_t k = 0; k < want.arcs.size(); ++k) {
    SCOPED_TRACE("arc " + std::to_string(k));
    EXPECT_EQ(got.arcs[k].from, want.arcs[k].from);
    EXPECT_EQ(got.arcs[k].to, want.arcs[k].to);
    EXPECT_EQ(got.arcs[k].motion, want.arcs[k].motion);
    EXPECT_EQ(got.arcs[k].search, want.arcs[k].search);  // through the partial's JSON, for its arcs
    EXPECT_FALSE(want.arcs[k].search.empty());
    ASSERT_EQ(got.arcs[k].poses.size(), want.arcs[k].poses.size());
    for (size_t q = 0; q < want.arcs[k].poses.size(); ++q) EXPECT_EQ(got.arcs[k].poses[q].matrix(), want.arcs[k].poses[q].matrix());
  }
  EXPECT_EQ(got.stats.expanded, want.stats.expanded);
  if (sameCounts) {
    EXPECT_EQ(got.stats.hypothesized, want.stats.hypothesized);
  }
}

TEST(Resume, ARunStoppedAfterTwoNodesResumesToTheGraphOfARunStoppedAfterFive) {
  SphereOnSlab t;
  const ContactGraph reference = t.grow(5);
  ASSERT_EQ(reference.stats.expanded, 5);
  const ContactGraph early = t.grow(2);
  ASSERT_EQ(early.stats.expanded, 2);
  ASSERT_LT(early.states.size(), reference.states.size());
  const ContactGraph resumed = t.resume(t.throughJson(early), 5);
  expectSameGraph(resumed, reference);
  EXPECT_EQ(resumed.notes.back(), "resumed with 2 of " + std::to_string(early.states.size()) + " nodes expanded");
}

// A time limit can stop a node halfway: the node is expanded again, and what it had already added
// (its arcs, the states they reached) is found again rather than added twice.
TEST(Resume, ANodeCutShortIsExpandedAgainWithoutDuplicates) {
  SphereOnSlab t;
  const ContactGraph reference = t.grow(3);
  ContactGraph cutShort = t.throughJson(t.grow(3));
  cutShort.stats.expanded = 2;  // as if node 2's expansion had been interrupted at its end
  cutShort.stats.hypothesized = t.grow(2).stats.hypothesized;
  expectSameGraph(t.resume(cutShort, 3), reference);
}

// Files written before stats.expanded was recorded: the last node with an arc out is taken as cut
// short, and the graph is the same (its hypotheses are counted twice when it was in fact done).
TEST(Resume, WithoutTheExpandedCountTheLastExpandingNodeIsRedone) {
  SphereOnSlab t;
  const ContactGraph early = t.grow(2);
  nlohmann::json j = graphToJson(early, t.s.name, t.s.a, t.s.b);
  j["stats"].erase("expanded");
  const ContactGraph old = graphFromJson(j, t.s.a, t.s.b, "old.json");
  EXPECT_EQ(old.stats.expanded, -1);
  const ContactGraph resumed = t.resume(old, 4);
  expectSameGraph(resumed, t.grow(4), false);
}

// A partial graph holding a second node of an expanded node's CF, in the same region (an older
// build's Alg. 1 could leave one): the resume joins it into the first before going on, and the run
// ends with the graph an uninterrupted run gives.
TEST(Resume, ASecondNodeOfOneRegionIsJoinedBeforeTheRunGoesOn) {
  SphereOnSlab t;
  const ContactGraph reference = t.grow(4);
  ContactGraph early = t.throughJson(t.grow(2));
  GraphState twin = early.states[0];
  twin.id = int(early.states.size());
  twin.seed = false;
  twin.pose.translation() += Vec3(0.4, -0.3, 0);  // slid along the slab's top face
  ASSERT_EQ(analyse(t.model, twin.pose).cf, early.states[0].cf);
  early.states.push_back(twin);
  ASSERT_GT(twin.dof, 0);
  const ContactGraph resumed = t.resume(early, 4);
  expectSameGraph(resumed, reference);
  bool joined = false;
  for (const std::string& n : resumed.notes) joined |= n.rfind("joined node " + std::to_string(twin.id) + " into node 0 ", 0) == 0;
  EXPECT_TRUE(joined) << ::testing::PrintToString(resumed.notes);
}

TEST(Resume, AStateWhosePoseDoesNotHoldItsCfIsRefusedByName) {
  SphereOnSlab t;
  ContactGraph early = t.throughJson(t.grow(1));
  ASSERT_GE(early.states.size(), 2u);
  early.states[1].pose.translation().z() += 0.1;  // lifted off: the empty CF there
  try {
    t.resume(early, 2);
    FAIL() << "a state off its CF was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("state 1 " + early.states[1].cf.text(t.s.a, t.s.b)), std::string::npos) << e.what();
  }
}

bool hasNote(const ContactGraph& g, const std::string& part) {
  for (const std::string& n : g.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

// The CFs of the states node's arcs lead to, sorted.
std::vector<std::string> neighbourCfs(const ContactGraph& g, int node, const Scene& s) {
  std::vector<std::string> out;
  for (const GraphArc& arc : g.arcs)
    if (arc.from == node) out.push_back(g.states[arc.to].cf.text(s.a, s.b));
  std::sort(out.begin(), out.end());
  return out;
}

// A run cancelled while growing completion round k's seeds resumes at round k (the sampling of a
// round depends only on the round and the graph's CFs, so it goes on where it stopped), not at round
// 1; the round is kept in the graph file. Here every node counts as expanded, so completion starts
// at once, and the run is cancelled as the round begins, which leaves the round as it was.
TEST(Resume, ARunCancelledInACompletionRoundResumesAtThatRound) {
  SphereOnSlab t;
  ContactGraph partial = t.throughJson(t.grow(1));
  partial.stats.expanded = long(partial.states.size());
  partial.stats.completionRound = 2;
  partial = t.throughJson(partial);
  EXPECT_EQ(partial.stats.completionRound, 2) << "kept in the graph file";
  GenerationParameters params = partial.parameters;
  params.completionSamples = 20;
  GenerationControl control;
  std::string firstPhase;
  control.progress = [&](const GenerationProgress& p, const ContactGraph&) {
    if (firstPhase.empty() && !p.phase.empty()) firstPhase = p.phase, control.cancel = true;
  };
  const ContactGraph resumed = resumeGraph(t.model, partial, t.seeds, params, &control);
  EXPECT_EQ(firstPhase, "completion round 2: sampling 20 contact configurations");
  EXPECT_TRUE(hasNote(resumed, "completion resumed at round 2"));
  EXPECT_EQ(resumed.stats.completionRound, 2) << "cancelled in round 2 again";
  // Run to its end, the resumed round finds nothing more and round 3 still runs (the interrupted
  // run's round 2 had found CFs missing); a finished graph records no round.
  const ContactGraph finished = resumeGraph(t.model, partial, t.seeds, params);
  EXPECT_TRUE(hasNote(finished, "completion round 3: 20 samples")) << finished.notes.back();
  EXPECT_EQ(finished.stats.completionRound, 0);
}

// A finished graph keeps in its file which completion rounds ran and whether the last found nothing
// missing: resumed with the same completion samples, its completion is not sampled again from round
// 1 (that would find what it found, at the cost of the whole completion), but goes on after the
// rounds done, or runs none when they converged; other samples start afresh at round 1.
TEST(Resume, AFinishedGraphsCompletionGoesOnAfterTheRoundsItRan) {
  SphereOnSlab t;
  GenerationParameters params;
  params.completionSamples = 20;
  params.completionRounds = 2;
  const ContactGraph generated = generateGraph(t.model, t.seeds, params);
  const ContactGraph done = t.throughJson(generated);
  ASSERT_FALSE(done.partial);
  EXPECT_EQ(done.stats.completionRoundsDone, 1) << "the sphere's LN graph is complete: round 1 finds nothing";
  EXPECT_EQ(done.stats.completionRoundsSamples, 20);
  EXPECT_TRUE(done.stats.completionConverged) << "kept in the graph file";

  auto phasesOf = [&](const ContactGraph& g, const GenerationParameters& p, ContactGraph* out) {
    std::vector<std::string> phases;
    GenerationControl control;
    control.progress = [&](const GenerationProgress& pr, const ContactGraph&) {
      if (!pr.phase.empty()) phases.push_back(pr.phase);
    };
    *out = resumeGraph(t.model, g, t.seeds, p, &control);
    return phases;
  };
  ContactGraph again;
  EXPECT_TRUE(phasesOf(done, params, &again).empty()) << "converged: no round sampled again";
  EXPECT_TRUE(hasNote(again, "completion not run again: the resumed graph's round 1 found nothing missing"));
  expectSameGraph(again, generated, false);
  EXPECT_EQ(again.stats.completionRoundsDone, 1);

  // Had round 1 found CFs (not converged), the resume goes on with round 2.
  ContactGraph unfinished = done;
  unfinished.stats.completionConverged = false;
  EXPECT_EQ(phasesOf(unfinished, params, &again),
            std::vector<std::string>{"completion round 2: sampling 20 contact configurations"});
  EXPECT_TRUE(hasNote(again, "completion goes on at round 2"));
  EXPECT_EQ(again.stats.completionRoundsDone, 2);
  EXPECT_TRUE(again.stats.completionConverged);

  // Other completion samples: round 1 again.
  GenerationParameters more = params;
  more.completionSamples = 30;
  EXPECT_EQ(phasesOf(done, more, &again), std::vector<std::string>{"completion round 1: sampling 30 contact configurations"});
  EXPECT_TRUE(hasNote(again, "completion starts again at round 1: the resumed graph's rounds took other completion samples"));
  EXPECT_EQ(again.stats.completionRoundsSamples, 30);
}

// --drop-stale: a state whose pose no longer holds its CF (here lifted off, as an older build's
// oracle reading a contact within the tolerance differently would leave it) is dropped with its arcs,
// named in the notes; the node its arc came from is expanded again, first, and finds the CF anew: it
// has the neighbours it had, and verify passes.
TEST(Resume, DropStaleDropsAStateOffItsCfAndTheNodeThatReachedItFindsItAgain) {
  SphereOnSlab t;
  ContactGraph early = t.throughJson(t.grow(1));
  ASSERT_GE(early.states.size(), 2u);
  ASSERT_EQ(early.stats.expanded, 1);
  const std::string lost = early.states[1].cf.text(t.s.a, t.s.b);
  early.states[1].pose.translation().z() += 0.1;
  const ContactGraph resumed = t.resume(early, 1, {true});  // stops after node 0's second expansion
  EXPECT_TRUE(hasNote(resumed, "resume dropped state 1 " + lost + ": its pose holds {}")) << resumed.notes.front();
  EXPECT_TRUE(hasNote(resumed, "dropped 1 states that do not hold here, the 1 arcs to them, and 0 arcs that do not hold here; "
                               "expanding again node(s) 0"));
  const int found = resumed.findState(early.states[1].cf);
  ASSERT_GE(found, 0) << lost << " not found again";
  EXPECT_TRUE(resumed.hasArc(0, found));
  EXPECT_EQ(neighbourCfs(resumed, 0, t.s), neighbourCfs(early, 0, t.s));
  EXPECT_EQ(resumed.states.size(), early.states.size());
  const VerifyReport v = verifyGraph(t.model, resumed);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

// An arc one of whose poses holds neither end's CF is dropped and searched for again; without
// --drop-stale arcs are taken as they are (only the states are re-analysed).
TEST(Resume, DropStaleReplacesAnArcThatDoesNotHoldHere) {
  SphereOnSlab t;
  ContactGraph early = t.throughJson(t.grow(1));
  ASSERT_FALSE(early.arcs.empty());
  GraphArc& bad = early.arcs.front();
  ASSERT_GE(bad.poses.size(), 2u);
  bad.poses[bad.poses.size() / 2].translation().z() -= 0.5;  // into the slab
  const int from = bad.from, to = bad.to;
  const size_t middle = bad.poses.size() / 2;
  const ContactGraph kept = t.resume(early, 1);
  EXPECT_EQ(kept.arcs.front().poses[middle].matrix(), early.arcs.front().poses[middle].matrix());
  const ContactGraph resumed = t.resume(early, 1, {true});
  EXPECT_TRUE(hasNote(resumed, "resume dropped arc " + std::to_string(from) + "-" + std::to_string(to)));
  EXPECT_TRUE(hasNote(resumed, "dropped 0 states that do not hold here, the 0 arcs to them, and 1 arcs that do not hold here"));
  EXPECT_TRUE(resumed.hasArc(from, to)) << "found again by the second expansion";
  const VerifyReport v = verifyGraph(t.model, resumed);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

// A dropped state that was itself expanded takes its arcs out with it; both ends of each, where
// expanded and kept, are expanded again. A cancel before they are done leaves them in
// stats.expand_again (kept in the file), and the next resume expands them first, without --drop-stale.
TEST(Resume, ExpansionsAgainLeftUndoneByACancelAreDoneByTheNextResume) {
  SphereOnSlab t;
  ContactGraph early = t.throughJson(t.grow(2));
  ASSERT_EQ(early.stats.expanded, 2);
  early.states[1].pose.translation().z() += 0.1;  // state 1 was expanded: its arcs out go too
  GenerationControl stopAtOnce;
  stopAtOnce.cancel = true;
  const ContactGraph cut = t.throughJson(resumeGraph(t.model, early, t.seeds, early.parameters, &stopAtOnce, {true}));
  EXPECT_EQ(cut.stats.expanded, 1) << "node 0 expanded; node 1 dropped";
  EXPECT_EQ(cut.stats.expandAgain, std::vector<int>{0});
  EXPECT_EQ(cut.states.size(), early.states.size() - 1);
  const ContactGraph resumed = t.resume(cut, 1);  // stops after the second expansion
  EXPECT_TRUE(resumed.stats.expandAgain.empty());
  EXPECT_TRUE(hasNote(resumed, "expanding again node(s) 0"));
  EXPECT_GE(resumed.findState(early.states[1].cf), 0) << "found again from node 0";
  const VerifyReport v = verifyGraph(t.model, resumed);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
}

// stats.expand_again names states of the file; one it lacks is refused, naming the field.
TEST(Resume, AnExpandAgainIdTheGraphLacksIsRefusedNamingTheField) {
  SphereOnSlab t;
  nlohmann::json j = graphToJson(t.grow(1), t.s.name, t.s.a, t.s.b);
  j["stats"]["expand_again"] = {999};
  try {
    (void)graphFromJson(j, t.s.a, t.s.b, "partial.json");
    FAIL() << "an expand_again id past the states was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stats.expand_again"), std::string::npos) << what;
    EXPECT_NE(what.find("no state 999"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace catlas
