// Obstacle tracing (Sec. 4.5, Alg. 2 and 3) on a hand-made obstacle: the unit sphere rolling on a
// 10 x 10 slab (top face at z = 0) with a 1 x 1 x 2 post standing on its centre. A sphere touching
// only the floor at (x, y) has its centre at (x, y, 1); it touches the post's west face (x = -0.5)
// as well exactly at x = -1.5, |y| < 0.5. The straight way from (-2.5, 0) to (2.5, 0) is blocked by
// the post, so every function of the tracer has a closed-form situation to be checked against.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact/analyse.h"
#include "contact/realise.h"
#include "motion/obstacle_tracing.h"
#include "test_helpers.h"

namespace catlas {
namespace {

Pose sphereAt(double x, double y) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, 1);
  return p;
}

class ObstacleTracing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(loadSceneFile(CATLAS_FIXTURES_DIR "/sphere_by_post.scene.yaml"));
    model_ = new ContactModel(scene_->a, scene_->b, scene_->tolerance);
  }
  static void TearDownTestSuite() {
    delete model_;
    delete scene_;
  }

  TracePoint at(double x, double y) const { return {sphereAt(x, y), analyse(*model_, sphereAt(x, y))}; }
  // The element of B the sphere touches at (x, y) besides the floor.
  ElementRef touched(double x, double y) const {
    const ElementRef floor = analyse(*model_, sphereAt(-2.5, 0)).regions.front().pc.b;
    for (const ContactRegion& r : analyse(*model_, sphereAt(x, y)).regions)
      if (!(r.pc.b == floor)) return r.pc.b;
    return {};
  }

  // keep: the floor contact alone; goal: a pose with `target`.
  TraceProblem problem(const ContactFormation& target, const Pose& goal) const {
    TraceProblem pb;
    pb.model = model_;
    pb.keep = floorOnly();
    pb.target = target;
    pb.goal = goal;
    pb.step.length = 0.2;  // coarser than the paper's steps: the situations here are metres wide
    pb.step.angular = 3.14159265358979323846 / 24;
    return pb;
  }
  ContactFormation floorOnly() const { return analyse(*model_, sphereAt(-2.5, 0)).cf; }

  // FollowPath from (-2.5, 0) on the floor alone towards the sphere at `goal`, with a budget of 100.
  struct Followed {
    TraceProblem pb;
    TracePoint p;
    std::vector<Pose> path;
    int budget = 100;
    StepOutcome outcome;
  };
  Followed followFromTheWest(const Pose& goal) const {
    Followed f{problem(floorOnly(), goal), at(-2.5, 0), {}, 100, {}};
    f.outcome = followPath(f.pb, f.p, f.path, f.budget);
    return f;
  }

  // Every pose of a path keeps the floor contact (alone, or with the target's contact at its end)
  // and never penetrates.
  void expectCompliant(const std::vector<Pose>& path, const ContactFormation& target) const {
    for (size_t k = 0; k < path.size(); ++k) {
      const Analysis an = analyse(*model_, path[k]);
      EXPECT_FALSE(an.penetration) << "pose " << k;
      EXPECT_TRUE(an.cf == floorOnly() || an.cf == target) << "pose " << k << ": " << an.cf.text(scene_->a, scene_->b);
    }
  }

  static Scene* scene_;
  static ContactModel* model_;
};
Scene* ObstacleTracing::scene_ = nullptr;
ContactModel* ObstacleTracing::model_ = nullptr;

TEST_F(ObstacleTracing, TheSceneIsAsDescribed) {
  EXPECT_EQ(floorOnly().card(), 1);
  EXPECT_EQ(analyse(*model_, sphereAt(-1.5, 0)).cf.card(), 2);  // floor and the post's west face
  EXPECT_EQ(analyse(*model_, sphereAt(1.5, 0)).cf.card(), 2);   // floor and the east face
  EXPECT_FALSE(touched(-1.5, 0) == touched(1.5, 0));
  EXPECT_TRUE(analyse(*model_, sphereAt(-1.4, 0)).penetration);
}

TEST_F(ObstacleTracing, AFreeStepKeepsTheFloorContact) {
  const TraceProblem pb = problem(floorOnly(), sphereAt(2.5, 0));
  const StepOutcome s = tryPossibleStepMotions(pb, at(-2.5, 0), sphereAt(-2.3, 0));
  ASSERT_TRUE(s.ok);
  EXPECT_TRUE(s.next.analysis.cf == floorOnly());
  EXPECT_NEAR(s.next.pose.translation().x(), -2.3, 1e-6);
  EXPECT_NEAR(s.next.pose.translation().z(), 1.0, 1e-6);
}

TEST_F(ObstacleTracing, AStepIntoThePostNamesItAsTheObstacle) {
  const TraceProblem pb = problem(floorOnly(), sphereAt(2.5, 0));
  // From x = -1.6 a step of 0.2 would push 0.1 into the post: no variant keeps the floor alone.
  const StepOutcome s = tryPossibleStepMotions(pb, at(-1.6, 0), sphereAt(-1.4, 0));
  EXPECT_FALSE(s.ok);
  EXPECT_FALSE(s.reached);
  EXPECT_TRUE(s.obstacle == touched(-1.5, 0));
}

TEST_F(ObstacleTracing, AStepOntoTheTargetContactIsReached) {
  const Analysis two = analyse(*model_, sphereAt(-1.5, 0));
  const TraceProblem pb = problem(two.cf, sphereAt(-1.5, 0));
  const StepOutcome s = tryPossibleStepMotions(pb, at(-1.7, 0), sphereAt(-1.5, 0));
  ASSERT_TRUE(s.reached);
  EXPECT_TRUE(s.next.analysis.cf == two.cf);
}

TEST_F(ObstacleTracing, FollowPathStopsAtThePost) {
  const Followed f = followFromTheWest(sphereAt(2.5, 0));
  EXPECT_FALSE(f.outcome.ok);
  EXPECT_FALSE(f.outcome.reached);
  EXPECT_TRUE(f.outcome.obstacle == touched(-1.5, 0));
  ASSERT_FALSE(f.path.empty());
  EXPECT_LT(f.p.pose.translation().x(), -1.5);               // stopped before the post
  EXPECT_GT(f.p.pose.translation().x(), -1.5 - 0.2 - 1e-9);  // within a step of it
  expectCompliant(f.path, floorOnly());
}

TEST_F(ObstacleTracing, FollowPathReachesAFreeGoal) {
  // A CF-connectivity test (target == keep) on open floor ends within a step of the goal.
  const Followed f = followFromTheWest(sphereAt(-2.5, 3));
  EXPECT_TRUE(f.outcome.reached);
  EXPECT_LE((f.p.pose.translation() - Vec3(-2.5, 3, 1)).norm(), 0.2 + 1e-6);
  expectCompliant(f.path, floorOnly());
}

TEST_F(ObstacleTracing, ObstacleTraceStepsSidewaysAroundThePost) {
  Followed f = followFromTheWest(sphereAt(2.5, 0));
  ASSERT_FALSE(f.outcome.ok);
  int m = 1, n = 1;
  const double y0 = f.p.pose.translation().y();
  const StepOutcome s = obstacleTrace(f.pb, f.p, f.path, f.outcome.obstacle, +1, m, n, f.budget);
  EXPECT_TRUE(s.ok);  // clear of the post: back to FollowPath
  EXPECT_GT(std::abs(f.p.pose.translation().y() - y0), 0.2 - 1e-9);  // at least one sideways step
  expectCompliant(f.path, floorOnly());
}

TEST_F(ObstacleTracing, TraceGoesAroundThePostToTheFarSide) {
  // CF-connectivity from (-2.5, 0) to (2.5, 0): the floor-only region is connected around the post.
  const TraceProblem pb = problem(floorOnly(), sphereAt(2.5, 0));
  const TraceResult r = traceFrom(pb, at(-2.5, 0));
  ASSERT_TRUE(r.reached);
  EXPECT_LE((r.path.back().translation() - Vec3(2.5, 0, 1)).norm(), 0.2 + 1e-6);
  // It went round: some pose is beside the post (|y| >= 1.5 where |x| < 0.5).
  bool beside = false;
  for (const Pose& q : r.path) beside |= std::abs(q.translation().x()) < 0.5 && std::abs(q.translation().y()) >= 1.5 - 1e-6;
  EXPECT_TRUE(beside);
  expectCompliant(r.path, floorOnly());
}

TEST_F(ObstacleTracing, TraceReachesTheFarFaceOfThePost) {
  // The change to {floor, east face} (x = +0.5) from the west: blocked by the west face first.
  const Analysis east = analyse(*model_, sphereAt(1.5, 0));
  const TraceProblem pb = problem(east.cf, sphereAt(1.5, 0));
  const TraceResult r = obstacleTracing(pb, at(-2.5, 0));
  ASSERT_TRUE(r.reached);
  EXPECT_TRUE(r.last.cf == east.cf);
  EXPECT_GT(r.path.back().translation().x(), 0.5);
  expectCompliant(r.path, east.cf);
}

TEST_F(ObstacleTracing, LoopBoundsEndATraceThatCannotArrive) {
  // A goal inside the post cannot be reached: the budget and the bounds M, N end the trace.
  TraceProblem pb = problem(floorOnly(), sphereAt(0, 0));
  pb.M = 2;
  pb.N = 40;
  const TraceResult r = traceFrom(pb, at(-2.5, 0));
  EXPECT_FALSE(r.reached);
  EXPECT_LE(r.steps, 40);
  expectCompliant(r.path, floorOnly());
}

TEST_F(ObstacleTracing, NewStartsTurnTheSphereAboutTheContactNormal) {
  const TraceProblem pb = problem(floorOnly(), sphereAt(2.5, 0));
  const TracePoint start = at(-2.5, 0);
  const std::vector<TracePoint> starts = findNewStarts(pb, start, 2);
  ASSERT_EQ(starts.size(), 2u);
  for (const TracePoint& s : starts) {
    EXPECT_TRUE(s.analysis.cf == floorOnly());
    // Same place, turned about the vertical by two angular steps (one way or the other).
    EXPECT_NEAR((s.pose.translation() - start.pose.translation()).norm(), 0, 1e-6);
    const Eigen::AngleAxisd turn(s.pose.linear());
    EXPECT_NEAR(turn.angle(), 2 * pb.step.angular, 1e-6);
    EXPECT_NEAR(std::abs(turn.axis().z()), 1, 1e-6);
  }
}

TEST_F(ObstacleTracing, AChangeOntoTheFaceAnEdgeBoundsLandsInsideTheFace) {
  // The sphere rolled over the slab's outer edge (y = -5, z = 0) until it faces the side face: its
  // centre at (0, -6, 0) touches the edge, and is tangent to the side face exactly on the face's
  // boundary, where Def. 3.1 gives the contact to the edge. The change onto the side face must still
  // be found there (by starting realise off the boundary), landing with the side-face contact alone.
  Pose onEdge = Pose::Identity();
  onEdge.translation() = Vec3(0, -6, 0);
  Pose onSide = onEdge;
  onSide.translation().z() = -0.5;
  TracePoint p{onEdge, analyse(*model_, onEdge)};
  const ContactFormation side = analyse(*model_, onSide).cf;
  ASSERT_EQ(p.analysis.cf.card(), 1);
  ASSERT_EQ(p.analysis.regions.front().pc.b.kind, ElementKind::Edge);
  ASSERT_EQ(side.card(), 1);
  TraceProblem pb = problem(side, onSide);
  pb.keep = p.analysis.cf;
  std::vector<Pose> path;
  ASSERT_TRUE(changeHere(pb, p, path));
  EXPECT_TRUE(p.analysis.cf == side);
  EXPECT_FALSE(analyse(*model_, p.pose).penetration);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_LE(stepDistance(onEdge, path.back(), pb.step), 2.0);
}


// The change from the CF read at p into target, with the generator's default step.
TraceProblem changeFrom(const ContactModel& m, const Scene& s, const TracePoint& p, const char* target) {
  TraceProblem pb;
  pb.model = &m;
  pb.keep = p.analysis.cf;
  pb.target = parseContactFormation(target, s.a, s.b);
  pb.step = stepSizeFor(m, GenerationParameters{});
  return pb;
}

// The dished cone's rim lying in the slab's plane (its base is hollow, so the rim alone touches): a
// plane contact of the edge, 3 DOF like a disc lying flat. Tipping it onto one point of the rim keeps
// the same elements in contact with another type, so the point contact's conditions hold already where
// it lies: realise alone stays put and reads the plane contact again. The change is the tip, one
// angular step about the rim's tangent at a point of it.
TEST(ChangeHereOnTheDishedCone, ARimLyingInAPlaneTipsOntoOnePointOfIt) {
  const Scene s = test::loadSample("dished_cone_on_slab");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Pose flat = Pose::Identity();
  TracePoint p{flat, analyse(m, flat)};
  ASSERT_EQ(p.analysis.cf.text(s.a, s.b), "{(eA0-PL-fB0,1)}");
  EXPECT_EQ(manifoldDof(m, p.analysis.cf, flat, &p.analysis), 3);
  const TraceProblem pb = changeFrom(m, s, p, "{(eA0-P-fB0,1)}");
  std::vector<Pose> path;
  ASSERT_TRUE(changeHere(pb, p, path));
  EXPECT_EQ(p.analysis.cf, pb.target);
  EXPECT_FALSE(p.analysis.penetration);
  const double tilt = std::acos(std::clamp((p.pose.linear() * Vec3::UnitZ()).z(), -1.0, 1.0));
  EXPECT_GT(tilt, 0.5 * pb.step.angular);
  EXPECT_LT(tilt, 1.5 * pb.step.angular);
  EXPECT_EQ(manifoldDof(m, p.analysis.cf, p.pose, &p.analysis), 5);
}

// The unit cube of cube_on_drum/ turned a quarter of a right angle about x, so that its edge eA4
// lies along the drum's top ruling: a line contact. Turning the edge about the contact normal keeps
// the same elements touching where it crosses the ruling, a point contact, whose conditions hold
// where the edge lies already: realise alone stays put and reads the line again (and since the
// twenty-seventh session a turn of up to about 0.01 rad still reads as the line, within eps all
// along). The change is the turn, one angular step about the normal through the line's middle.
TEST(ChangeHereOnTheDrum, AnEdgeAlongTheRulingTurnsToCrossIt) {
  const Scene s = test::loadSample("cube_on_drum");
  const ContactModel m(s.a, s.b, s.tolerance);
  Pose along = Pose::Identity();
  along.linear() = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()).toRotationMatrix();
  along.translation() = Vec3(0, 0, 2 + std::sqrt(0.5));
  TracePoint p{along, analyse(m, along)};
  ASSERT_EQ(p.analysis.cf.text(s.a, s.b), "{(eA4-L-fB0,1)}");
  const TraceProblem pb = changeFrom(m, s, p, "{(eA4-P-fB0,1)}");
  std::vector<Pose> path;
  ASSERT_TRUE(changeHere(pb, p, path));
  EXPECT_EQ(p.analysis.cf, pb.target);
  EXPECT_FALSE(p.analysis.penetration);
  const Vec3 edge = p.pose.linear() * Vec3::UnitX();  // eA4 runs along A's x
  const double turn = std::atan2(std::abs(edge.y()), std::abs(edge.x()));
  EXPECT_GT(turn, 0.5 * pb.step.angular);
  EXPECT_LT(turn, 1.5 * pb.step.angular);
  ASSERT_EQ(path.size(), 1u);
}

}  // namespace
}  // namespace catlas
