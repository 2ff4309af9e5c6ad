// The pair solver where its gap phase crawls: Example 1's lens caps against the dish, at poses taken
// from the kept graph's arcs, from starts analyse() gives them. Where the gap's stationary point lies
// beyond a side of a cap's parameter box the clamped steps crawl along that side; the search is given
// up after a stalled window instead of running all its iterations (kStallProgress, pair_solver.cpp),
// with the same verdict. A slow search that does converge is not cut short.
#include <gtest/gtest.h>

#include "contact/contact_model.h"
#include "contact/pair_solver.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose poseOf(const std::array<double, 12>& rows) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) p.matrix()(r, c) = rows[size_t(r * 4 + c)];
  return p;
}

struct Start {
  int patchA;
  std::array<double, 2> xa, xb;
};

PairSolution solveOnTheDish(const Scene& s, const Pose& pose, const Start& st) {
  const ContactModel model(s.a, s.b);
  return solvePair(Feature::face(s.a, st.patchA, pose), Feature::face(s.b, 0, Pose::Identity()), st.xa.data(),
                   st.xb.data(), Vec3::UnitZ(), model.lengthScale());
}

TEST(PairSolver, AGapSearchCrawlingAlongABoxSideGivesUpWithTheSameVerdict) {
  const Scene s = test::loadSample("example1");
  // The lower cap pinned at its rim (v at the top of its range): without the stall rule this ran 100
  // iterations and ended unconverged, residual 0.69.
  const Pose pose = poseOf({0.7315983553004396, 0.036468331647665435, 0.6807598014781181, 1.9303623560501488,
                            -0.0023367920642865551, 0.99869648556728974, -0.050988911720032455, -0.44295838366095025,
                            -0.68173190179464216, 0.035712609851155708, 0.73072992519335045, 3.2319861430445589});
  const PairSolution sol = solveOnTheDish(s, pose, {1, {0, 1}, {6.1455973077522961, 0.97297297297297303}});
  EXPECT_FALSE(sol.converged);
  EXPECT_GT(sol.residual, 0.5);
  EXPECT_LE(sol.iterations, 60);
}

TEST(PairSolver, ASlowGapSearchThatConvergesIsNotCutShort) {
  const Scene s = test::loadSample("example1");
  // 98 iterations, crawling before it converges: every window falls by more than 1 %.
  const Pose pose = poseOf({0.10417926133388077, 0.056538434332562434, 0.99295019359036796, -0.5148355624955171,
                            0.037709749687520451, 0.99744039560600362, -0.060750571946644759, 1.7066056410663417,
                            -0.99384337613450546, 0.04377285296347997, 0.10178055343240196, 2.84523835278616});
  const PairSolution sol = solveOnTheDish(s, pose, {1, {1.0633082827534683, 0.77777777777777779}, {1.9720946584578263, 0.97297297297297303}});
  EXPECT_TRUE(sol.converged) << "residual " << sol.residual << " after " << sol.iterations << " iterations";
  EXPECT_NEAR(sol.gap, 0, 1e-9);
  EXPECT_GT(sol.iterations, 60);
}

}  // namespace
}  // namespace catlas
