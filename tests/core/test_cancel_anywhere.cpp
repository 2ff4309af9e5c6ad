// Cancel anywhere (robustness issue): generation cancelled from another thread at 100 random moments
// -- before the seed is realised, inside a transition search, inside a connection test, between
// nodes -- always returns a consistent partial graph: verify accepts it, every arc joins two of its
// states, the seed is state 0, and the graph survives a JSON round trip unchanged in size.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "graph/audit.h"
#include "graph/generator.h"
#include "io/graph_json.h"
#include "test_helpers.h"

namespace catlas {
namespace {

struct CancelRun {
  ContactGraph graph;
  int delayMs = 0;
};

CancelRun generateAndCancelAfter(const Scene& s, const ContactModel& model, int delayMs) {
  GenerationControl control;
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    control.cancel = true;
  });
  GenerationParameters params;
  params.threads = 2;
  CancelRun run{generateGraph(model, seeds, params, &control), delayMs};
  canceller.join();
  return run;
}

void expectConsistentPartialGraph(const Scene& s, const ContactModel& model, const CancelRun& run) {
  const ContactGraph& g = run.graph;
  SCOPED_TRACE("cancelled after " + std::to_string(run.delayMs) + " ms, " + std::to_string(g.states.size()) + " states");
  ASSERT_FALSE(g.states.empty()) << "the seed is always a node";
  EXPECT_TRUE(g.states[0].seed);
  for (const GraphArc& arc : g.arcs) {
    ASSERT_GE(arc.from, 0);
    ASSERT_LT(arc.from, static_cast<int>(g.states.size()));
    ASSERT_GE(arc.to, 0);
    ASSERT_LT(arc.to, static_cast<int>(g.states.size()));
  }
  const VerifyReport v = verifyGraph(model, g);
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  const ContactGraph back = graphFromJson(graphToJson(g, s.name, s.a, s.b), s.a, s.b, "round-trip");
  EXPECT_EQ(back.states.size(), g.states.size());
  EXPECT_EQ(back.arcs.size(), g.arcs.size());
}

// A cancel that comes before generation starts (found under ASan, where the random delay of 0 ms
// landed first): the partial graph still holds the seed.
TEST(CancelAnywhere, CancelledBeforeTheStartStillHoldsTheSeed) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ContactModel model(s.a, s.b, s.tolerance);
  GenerationControl control;
  control.cancel = true;
  const std::vector<SeedState> seeds{{parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose)}};
  const ContactGraph g = generateGraph(model, seeds, GenerationParameters{}, &control);
  EXPECT_TRUE(g.partial);
  ASSERT_EQ(g.states.size(), 1u);
  EXPECT_TRUE(g.states[0].seed);
  EXPECT_TRUE(g.arcs.empty());
  EXPECT_TRUE(verifyGraph(model, g).failures.empty());
}

// Delays spread over the first 1.2 s of a run: the sphere's seed expansion (8 hypotheses) and the
// cube's (tipping about edges and vertices) both lie inside it, so cancels land in every phase.
TEST(CancelAnywhere, HundredRandomCancelsLeaveVerifiablePartialGraphs) {
  const Scene sphere = test::loadSample("sphere_on_slab");
  const Scene cube = test::loadSample("cube_on_slab");
  const ContactModel sphereModel(sphere.a, sphere.b, sphere.tolerance);
  const ContactModel cubeModel(cube.a, cube.b, cube.tolerance);
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> delay(0, 1200);
  int cancelledRuns = 0;
  for (int k = 0; k < 100; ++k) {
    const bool useCube = k % 2 == 1;
    const Scene& s = useCube ? cube : sphere;
    const ContactModel& model = useCube ? cubeModel : sphereModel;
    const int ms = k < 4 ? k : delay(rng);  // the first few cancel at once, before the seed is realised
    const CancelRun run = generateAndCancelAfter(s, model, ms);
    if (run.graph.partial) ++cancelledRuns;
    expectConsistentPartialGraph(s, model, run);
  }
  EXPECT_GE(cancelledRuns, 90) << "the delays are meant to land inside the runs";
}

}  // namespace
}  // namespace catlas
