// The pair solver where its gap phase crawls: Example 1's lens caps against the dish, at poses taken
// from the kept graph's arcs, from starts analyse() gives them. Where the gap's stationary point lies
// beyond a side of a cap's parameter box the clamped steps crawl along that side; the search is given
// up after a stalled window instead of running all its iterations (kStallProgress, pair_solver.cpp),
// with the same verdict. A slow search that does converge is not cut short.
#include <gtest/gtest.h>

#include "contact/contact_model.h"
#include "contact/pair_solver.h"
#include "contact/pose.h"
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

// Two nearly parallel edges pinned at their ends: Example 3's A edge eA1 (fA2/fA3) lies 0.214 above B's
// crease eB1 (fB2/fB3), tipped by 4e-6 rad about x, so their common normal is almost horizontal and the
// separation, vertical, lies across it. Measured along that normal the gap was 1e-11, and analyse()
// read the closest points' bounding vertices vA2 and vB0 as a contact 0.107 from each (an audit pose of
// 2026-12-24). The gap is the distance between the ends.
TEST(PairSolver, NearlyParallelEdgesPinnedAtTheirEndsAreAsFarApartAsTheEnds) {
  const Scene s = test::loadSample("example3");
  const ContactModel model(s.a, s.b);
  const Pose pose = poseFromVector({-5.7914502288398422e-16, -1.9999999999931912, 0.2136293524411321,
                                    -3.6930273605163896e-06, 3.1940401339968301e-17, -1.7098596368007626e-16});
  const int eA1 = s.a.findElement("eA1")->index, eB1 = s.b.findElement("eB1")->index;
  const Feature ea = Feature::edgePiece(s.a, eA1, 0, pose), eb = Feature::edgePiece(s.b, eB1, 0, Pose::Identity());
  const double xa[1] = {1.9}, xb[1] = {0.1};
  const PairSolution sol = solvePair(ea, eb, xa, xb, Vec3::UnitZ(), model.lengthScale());
  EXPECT_FALSE(sol.inside);
  EXPECT_NEAR((sol.pa - sol.pb).norm(), 0.2136, 1e-3);
  EXPECT_NEAR(std::abs(sol.gap), (sol.pa - sol.pb).norm(), 1e-9);
  EXPECT_TRUE(sol.normalFromSeparation);
}

}  // namespace
}  // namespace catlas
