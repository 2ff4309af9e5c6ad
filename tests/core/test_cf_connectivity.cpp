// CF-connectivity (Alg. 1's "is this configuration in a node's region?"): the screw interpolation it
// falls back on, a pair of Example 2 configurations only the screw way joins, a pair only the
// roadmap joins, and the join of a grown graph's nodes that the roadmap connects.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>

#include "contact/analyse.h"
#include "contact/contact_formation.h"
#include "contact/pose.h"
#include "graph/region_join.h"
#include "io/graph_json.h"
#include "motion/cf_roadmap.h"
#include "motion/compliant_motion.h"
#include "motion/step_size.h"
#include "motion/transition_motion.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose turnAbout(const Vec3& axis, const Vec3& through, double angle) {
  Pose t = Pose::Identity();
  t.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  t.translation() = through - t.linear() * through;
  return t;
}

TEST(CfConnectivity, TheScrewBetweenTwoPosesTurnedAboutAnAxisFollowsTheTurn) {
  const Vec3 axis(0.2, -0.1, 1), through(1, 2, 0);
  const Pose a = poseFromVector({3, 2.5, 1, 0.3, -0.2, 0.5});
  const Pose b = turnAbout(axis, through, 2.5) * a;
  EXPECT_TRUE(screwBetween(a, b, 0).isApprox(a, 1e-12));
  EXPECT_TRUE(screwBetween(a, b, 1).isApprox(b, 1e-9));
  for (double t : {0.25, 0.5, 0.75}) {
    // Exactly the turn by t of the angle: every point of A on its circle round the axis.
    EXPECT_TRUE(screwBetween(a, b, t).isApprox(turnAbout(axis, through, 2.5 * t) * a, 1e-9)) << t;
  }
  // The straight interpolation cuts across: its midpoint's origin is nearer the axis.
  const auto distToAxis = [&](const Pose& p) {
    const Vec3 d = p.translation() - through, u = axis.normalized();
    return (d - d.dot(u) * u).norm();
  };
  EXPECT_NEAR(distToAxis(screwBetween(a, b, 0.5)), distToAxis(a), 1e-9);
  EXPECT_LT(distToAxis(poseBetween(a, b, 0.5)), 0.5 * distToAxis(a));
}

TEST(CfConnectivity, TheScrewDoesNotDependOnTheFrame) {
  const Pose a = poseFromVector({0.5, -1, 2, 1.0, 0.4, -0.3}), b = poseFromVector({-2, 0.3, 1, -0.6, 1.2, 0.9});
  const Pose c = poseFromVector({4, -3, 2, 0.7, -0.7, 0.2});
  for (double t : {0.3, 0.6}) EXPECT_TRUE((c * screwBetween(a, b, t)).isApprox(screwBetween(c * a, c * b, t), 1e-9));
}

TEST(CfConnectivity, AScrewStepIsAtMostOneStep) {
  const Pose a = poseFromVector({3, 0, 1, 0, 0, 0});
  const Pose b = turnAbout(Vec3::UnitZ(), Vec3::Zero(), 3.0) * a;  // half round, origin 3 from the axis
  const StepSize step{0.1309, 0.12};
  const Pose q = screwToward(a, b, step);
  EXPECT_LE(stepDistance(a, q, step), 1.0 + 1e-9);
  EXPECT_GT(stepDistance(a, q, step), 0.5);
  EXPECT_TRUE(screwToward(q, q, step).isApprox(q));
}

// Example 2: the quarter ellipsoid's edge eA0, near its pole, on the dish's rim eB0 at one point of the
// rim, A inside the dish (first) and swung out over the rim (second). The straight way and obstacle
// tracing fail between them (A's body meets the dish or the wall on the way); the screw between them
// swings A over the rim with the contact kept.
TEST(CfConnectivity, Example2EdgeOnTheRimInsideAndOutsideIsOneRegion) {
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose inside = poseFromRowMajor({0.7869299895137603, -0.15015562808436228, -0.598493507866595, -0.3028526838240649,
                                        0.40915397647901786, -0.5990590144687467, 0.6882741610108145, 0.7256153511925627,
                                        -0.46188116992932227, -0.786499576947327, -0.40998073165259336, 6.118467641863196,
                                        0, 0, 0, 1});
  const Pose outside = poseFromRowMajor({0.8649016094964038, -0.3735539496407183, 0.33526504828023784, -2.4887714810648616,
                                         0.25111253234639574, -0.256321439630478, -0.9334033510140919, 4.879664358340967,
                                         0.4346121282121683, 0.8914913158823126, -0.1278887474225569, 5.233009484104274,
                                         0, 0, 0, 1});
  const Analysis ai = analyse(m, inside), ao = analyse(m, outside);
  ASSERT_EQ(ai.cf.text(s.a, s.b), "{(eA0-P-eB0,1)}");
  ASSERT_EQ(ao.cf, ai.cf);
  TransitionSettings set;
  set.step = stepSizeFor(m, GenerationParameters{});
  std::vector<Pose> path;
  ASSERT_TRUE(cfConnected(m, ai.cf, inside, ai, outside, set, &path));
  ASSERT_FALSE(path.empty());
  for (const Pose& p : path) {
    const Analysis an = analyse(m, p);
    EXPECT_FALSE(an.penetration);
    EXPECT_EQ(an.cf, ai.cf);
  }
  EXPECT_LE(stepDistance(path.back(), outside, set.step), 1.0);
}

// Example 2 configurations (tests/fixtures/example2_lower_rim_pair.poses): A's curved edge eA2
// across the dish's lower rim eB1 on two sides of B, and a neighbour of both, {(fA0-P-eB1,1)}. The
// straight way swings A into B at its first step, and neither tracing nor the screw gets round; the
// roadmap's trees meet.
const std::vector<Pose> kLowerRim = readPoseRows(std::string(CATLAS_FIXTURES_DIR) + "/example2_lower_rim_pair.poses");
const Pose kEdgeOnLowerRimWest = kLowerRim.at(0), kEdgeOnLowerRimEast = kLowerRim.at(1), kFaceOnLowerRim = kLowerRim.at(2);

TEST(CfConnectivity, Example2EdgeAcrossTheLowerRimOnTwoSidesIsOneRegionByTheRoadmap) {
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Analysis aw = analyse(m, kEdgeOnLowerRimWest), ae = analyse(m, kEdgeOnLowerRimEast);
  ASSERT_EQ(aw.cf.text(s.a, s.b), "{(eA2-P-eB1,1)}");
  ASSERT_EQ(ae.cf, aw.cf);
  TransitionSettings set;
  set.step = stepSizeFor(m, GenerationParameters{});
  EXPECT_FALSE(cfConnected(m, aw.cf, kEdgeOnLowerRimWest, aw, kEdgeOnLowerRimEast, set));
  EXPECT_FALSE(cfConnected(m, aw.cf, kEdgeOnLowerRimEast, ae, kEdgeOnLowerRimWest, set));
  std::vector<Pose> path;
  ASSERT_TRUE(cfConnectedByRoadmap(m, aw.cf, kEdgeOnLowerRimWest, aw, kEdgeOnLowerRimEast, ae, set.step, RoadmapBudget{}, nullptr, &path));
  ASSERT_GE(path.size(), 2u);
  EXPECT_TRUE(path.back().isApprox(kEdgeOnLowerRimEast));
  Pose previous = kEdgeOnLowerRimWest;
  for (const Pose& p : path) {
    const Analysis an = analyse(m, p);
    EXPECT_FALSE(an.penetration);
    EXPECT_EQ(an.cf, aw.cf);
    EXPECT_LE(stepDistance(previous, p, set.step), 1.5);  // a motion, not a jump
    previous = p;
  }
  // A cancel stops it at once, and claims nothing.
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(cfConnectedByRoadmap(m, aw.cf, kEdgeOnLowerRimWest, aw, kEdgeOnLowerRimEast, ae, set.step, RoadmapBudget{}, &stop));
  // A budget too small to get round finds nothing (and claims nothing).
  RoadmapBudget tiny;
  tiny.steps = 3;
  EXPECT_FALSE(cfConnectedByRoadmap(m, aw.cf, kEdgeOnLowerRimWest, aw, kEdgeOnLowerRimEast, ae, set.step, tiny));
}

// A CF no configuration near the trees holds (the cube's top and bottom both on the slab): every
// projection fails, and the budget, which counts refused steps too, still ends the search.
TEST(CfConnectivity, TheRoadmapEndsWithinItsBudgetWhereEveryProjectionFails) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose onFace = poseFromVector({0, 0, 0.5, 0, 0, 0}), beside = poseFromVector({1, 0, 0.5, 0, 0, 0});
  const Analysis an = analyse(m, onFace), bn = analyse(m, beside);
  ASSERT_EQ(an.cf.text(s.a, s.b), "{(fA1-PL-fB0,1)}");
  const ContactFormation impossible = parseContactFormation("{(fA0-PL-fB0,1),(fA1-PL-fB0,1)}", s.a, s.b);
  const StepSize step = stepSizeFor(m, GenerationParameters{});
  ASSERT_FALSE(projectOntoCF(m, impossible, onFace, &an).has_value());
  RoadmapBudget budget;
  budget.steps = 60;
  const std::uint64_t before = analyseCallsOnThisThread();
  EXPECT_FALSE(cfConnectedByRoadmap(m, impossible, onFace, an, beside, bn, step, budget));
  EXPECT_LE(analyseCallsOnThisThread() - before, 60u);
}

GraphState stateAt(const ContactModel& m, const Pose& pose, int id, int dof, bool seed) {
  GraphState s;
  s.id = id;
  s.pose = pose;
  const Analysis an = analyse(m, pose);
  s.cf = an.cf;
  s.regions = an.regions;
  s.dof = dof;
  s.seed = seed;
  return s;
}

// Two nodes of one CF and a neighbour of both: the roadmap joins the two. The arc to the later one
// ends at the earlier, its motion going on along the joining path to the earlier one's pose; the
// second arc to the neighbour and the arc between the two are dropped.
TEST(RegionJoin, NodesOfOneCfThatAreOneRegionBecomeOneNodeWithTheirArcs) {
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  ContactGraph g;
  g.states = {stateAt(m, kEdgeOnLowerRimWest, 0, 5, false), stateAt(m, kFaceOnLowerRim, 1, 5, false),
              stateAt(m, kEdgeOnLowerRimEast, 2, 5, true)};
  ASSERT_EQ(g.states[1].cf.text(s.a, s.b), "{(fA0-P-eB1,1)}");
  // The motions stand for a transition's: its two ends only.
  g.arcs = {{1, 2, "slidingB", {kFaceOnLowerRim, kEdgeOnLowerRimEast}, "here"},
            {0, 1, "slidingA", {kEdgeOnLowerRimWest, kFaceOnLowerRim}, "here"},
            {0, 2, "remove", {}, "remove"}};
  const StepSize step = stepSizeFor(m, GenerationParameters{});
  const JoinSummary j = joinRegions(m, g, step, 3000);
  EXPECT_EQ(j.pairsTested, 1);
  EXPECT_EQ(j.nodesJoined, 1);
  ASSERT_EQ(g.states.size(), 2u);
  EXPECT_EQ(g.states[0].id, 0);
  EXPECT_EQ(g.states[1].id, 1);
  EXPECT_TRUE(g.states[0].pose.isApprox(kEdgeOnLowerRimWest));
  EXPECT_TRUE(g.states[0].seed);  // the joined node's seed flag
  ASSERT_EQ(g.arcs.size(), 1u);
  const GraphArc& arc = g.arcs[0];
  EXPECT_EQ(arc.from, 1);
  EXPECT_EQ(arc.to, 0);
  EXPECT_EQ(arc.motion, "slidingB");
  ASSERT_GT(arc.poses.size(), 3u);
  EXPECT_TRUE(arc.poses[1].isApprox(kEdgeOnLowerRimEast));
  EXPECT_TRUE(arc.poses.back().isApprox(kEdgeOnLowerRimWest));
  for (size_t k = 2; k < arc.poses.size(); ++k) {
    const Analysis an = analyse(m, arc.poses[k]);
    EXPECT_EQ(an.cf, g.states[0].cf) << k;
    EXPECT_LE(stepDistance(arc.poses[k - 1], arc.poses[k], step), 1.5) << k;
  }
  EXPECT_EQ(g.stats.valid, 2);
  ASSERT_GE(g.notes.size(), 1u);
  EXPECT_NE(g.notes.back().find("joined node 2 into node 0"), std::string::npos) << g.notes.back();
  EXPECT_EQ(joinCandidates(g), 0);
}

// Example 2's edge on the lower rim, west and east of B: two nodes of one CF with `dof` each.
ContactGraph bothSidesOfTheLowerRim(const ContactModel& m, int dof) {
  ContactGraph g;
  g.states = {stateAt(m, kEdgeOnLowerRimWest, 0, dof, false), stateAt(m, kEdgeOnLowerRimEast, 1, dof, false)};
  return g;
}

// Configurations of a CF without freedom are isolated: nodes of it are never tested, never joined;
// a budget of 0 tests nothing, and a cancelled join joins nothing.
TEST(RegionJoin, ZeroDofNodesAndAZeroBudgetJoinNothing) {
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  ContactGraph g = bothSidesOfTheLowerRim(m, 0);
  const StepSize step = stepSizeFor(m, GenerationParameters{});
  EXPECT_EQ(joinRegions(m, g, step, 3000).pairsTested, 0);
  g.states[0].dof = g.states[1].dof = 5;
  EXPECT_EQ(joinRegions(m, g, step, 0).pairsTested, 0);
  EXPECT_EQ(g.states.size(), 2u);
  // Cancelled: nothing joined, and the summary says so.
  const std::atomic<bool> stop{true};
  const JoinSummary cut = joinRegions(m, g, step, 3000, &stop);
  EXPECT_TRUE(cut.cancelled);
  EXPECT_EQ(cut.nodesJoined, 0);
  EXPECT_EQ(g.states.size(), 2u);
}

// A pair a roadmap did not join is recorded apart with its budget: a join with the same or a smaller
// budget does not test it again (the same roadmap, seeded by the two poses, would fail again), a
// larger one does. The record survives the graph file, and goes when one of its nodes is joined.
TEST(RegionJoin, APairThatFailedIsNotTestedAgainWithTheSameBudget) {
  const Scene s = test::loadSample("example2");
  const ContactModel m(s.a, s.b, s.tolerance);
  ContactGraph g = bothSidesOfTheLowerRim(m, 5);
  const StepSize step = stepSizeFor(m, GenerationParameters{});
  const JoinSummary small = joinRegions(m, g, step, 3);
  EXPECT_EQ(small.pairsTested, 1);
  EXPECT_EQ(small.nodesJoined, 0);
  EXPECT_TRUE(g.knownApart(1, 0, 3));
  EXPECT_FALSE(g.knownApart(0, 1, 4));
  const ContactGraph back = graphFromJson(graphToJson(g, "example 2", s.a, s.b), s.a, s.b, "test.json");
  ASSERT_EQ(back.apart.size(), 1u);
  EXPECT_TRUE(back.knownApart(0, 1, 3));
  const JoinSummary again = joinRegions(m, g, step, 2);
  EXPECT_EQ(again.pairsTested, 0);
  EXPECT_EQ(again.pairsKnownApart, 1);
  const JoinSummary full = joinRegions(m, g, step, 3000);
  EXPECT_EQ(full.pairsTested, 1);
  EXPECT_EQ(full.nodesJoined, 1);
  EXPECT_TRUE(g.apart.empty());
}

}  // namespace
}  // namespace catlas
