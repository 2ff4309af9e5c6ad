// The speculative transition pool (core/graph/transition_pool.h): what take() hands back is what the
// searches give when run directly, in hypothesis order, for any number of workers and whichever node
// is taken first; a set cancel flag leaves the pending searches infeasible without running them.
#include <gtest/gtest.h>

#include "contact/analyse.h"
#include "graph/transition_pool.h"
#include "motion/step_size.h"
#include "test_helpers.h"

namespace catlas {
namespace {

struct SphereOnSlab {
  Scene s = test::loadSample("sphere_on_slab");
  ContactModel model{s.a, s.b, s.tolerance};
  TransitionSettings settings;
  GraphState seed;
  SphereOnSlab() {
    settings.step = stepSizeFor(model, GenerationParameters{});
    seed.id = 0;
    seed.cf = parseContactFormation(s.seeds[0].cf, s.a, s.b);
    seed.pose = poseFromVector(*s.seeds[0].pose);
    seed.regions = analyse(model, seed.pose).regions;
  }
  // The seed moved along x by dx (still on the top face): a second node with its own searches.
  GraphState shifted(int id, double dx) const {
    GraphState n = seed;
    n.id = id;
    n.pose.translation().x() += dx;
    n.regions = analyse(model, n.pose).regions;
    return n;
  }
};

void expectSame(const TransitionResult& a, const TransitionResult& b) {
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.analysis.cf, b.analysis.cf);
  EXPECT_TRUE(a.reached.isApprox(b.reached, 0.0));
  ASSERT_EQ(a.motion.size(), b.motion.size());
}

TEST(TransitionPool, TakeGivesTheDirectSearchesInOrderForAnyWorkerCount) {
  SphereOnSlab f;
  const std::vector<GraphState> nodes{f.seed, f.shifted(1, 0.5)};
  std::vector<std::vector<Hypothesis>> hyps;
  std::vector<std::vector<TransitionResult>> direct;
  for (const GraphState& n : nodes) {
    hyps.push_back(hypothesiseLN(n.cf, f.s.a, f.s.b));
    ASSERT_GE(hyps.back().size(), 2u);
    direct.emplace_back();
    for (const Hypothesis& h : hyps.back()) direct.back().push_back(findTransition(f.model, n, h, f.settings));
  }
  for (int workers : {0, 1, 2}) {
    TransitionPool pool(f.model, f.settings, workers);
    for (size_t k = 0; k < nodes.size(); ++k) pool.submit(nodes[k], hyps[k]);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const TransitionPool::Results r = pool.take(nodes[k].id);
      ASSERT_EQ(r.hyps.size(), hyps[k].size()) << workers << " workers";
      ASSERT_EQ(r.transitions.size(), hyps[k].size());
      for (size_t j = 0; j < hyps[k].size(); ++j) {
        EXPECT_EQ(r.hyps[j].cf, hyps[k][j].cf);
        expectSame(r.transitions[j], direct[k][j]);
      }
    }
  }
}

TEST(TransitionPool, ANodeWithoutHypothesesIsReadyAtOnce) {
  SphereOnSlab f;
  TransitionPool pool(f.model, f.settings, 1);
  pool.submit(f.seed, {});
  const TransitionPool::Results r = pool.take(0);
  EXPECT_TRUE(r.hyps.empty());
  EXPECT_TRUE(r.transitions.empty());
}

TEST(TransitionPool, CancelledSearchesComeBackInfeasible) {
  SphereOnSlab f;
  std::atomic<bool> cancel{true};
  f.settings.cancel = &cancel;
  TransitionPool pool(f.model, f.settings, 1);
  pool.submit(f.seed, hypothesiseLN(f.seed.cf, f.s.a, f.s.b));
  const TransitionPool::Results r = pool.take(0);
  ASSERT_FALSE(r.transitions.empty());
  for (const TransitionResult& t : r.transitions) EXPECT_FALSE(t.feasible);
}

}  // namespace
}  // namespace catlas
