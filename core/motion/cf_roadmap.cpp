#include "motion/cf_roadmap.h"

#include <Eigen/Geometry>
#include <random>

namespace catlas {
namespace {

struct Node {
  Pose pose;
  Analysis analysis;
  int parent = -1;
};
using Tree = std::vector<Node>;

int nearest(const Tree& t, const Pose& q, const StepSize& step) {
  int best = 0;
  double bd = 1e300;
  for (size_t i = 0; i < t.size(); ++i)
    if (const double d = stepDistance(t[i].pose, q, step); d < bd) bd = d, best = int(i);
  return best;
}

// The poses from the tree's root to node i, root excluded.
std::vector<Pose> branch(const Tree& t, int i) {
  std::vector<Pose> out;
  for (; i > 0; i = t[size_t(i)].parent) out.push_back(t[size_t(i)].pose);
  return {out.rbegin(), out.rend()};
}

// Random targets: half drawn near a random node of the tree (a turn about its contact and a shift,
// `reach` steps each: the manifold's neighbourhood, where a projected step stays), half anywhere
// round B (A's origin in B's box grown by A's size, any orientation: the pull into unexplored space).
class Targets {
 public:
  Targets(const ContactModel& m, const StepSize& step, double reach, std::uint32_t seed)
      : step_(step), reach_(reach), rng_(seed) {
    const double grow = m.a().size();
    lo_ = m.b().boxMin - Vec3::Constant(grow), hi_ = m.b().boxMax + Vec3::Constant(grow);
  }

  Pose draw(const Tree& t) {
    if (std::uniform_int_distribution<int>(0, 1)(rng_) == 0) return near(t[std::uniform_int_distribution<size_t>(0, t.size() - 1)(rng_)]);
    return anywhere();
  }

 private:
  Vec3 direction() {
    Vec3 d(n_(rng_), n_(rng_), n_(rng_));
    return d.norm() > 1e-12 ? d.normalized() : Vec3::UnitX();
  }
  Pose near(const Node& from) {
    Vec3 pivot = from.pose.translation();
    if (!from.analysis.regions.empty()) {
      pivot = Vec3::Zero();
      for (const ContactRegion& r : from.analysis.regions) pivot += r.centre();
      pivot /= double(from.analysis.regions.size());
    }
    Twist tw;
    tw.rotation = reach_ * step_.angular * u_(rng_) * direction();
    tw.pivot = pivot;
    tw.translation = reach_ * step_.length * u_(rng_) * direction();
    return applyTwist(from.pose, tw);
  }
  Pose anywhere() {
    Pose p = Pose::Identity();
    const Eigen::Quaterniond q(n_(rng_), n_(rng_), n_(rng_), n_(rng_));
    p.linear() = q.normalized().toRotationMatrix();
    for (int k = 0; k < 3; ++k) p.translation()[k] = std::uniform_real_distribution<double>(lo_[k], hi_[k])(rng_);
    return p;
  }

  StepSize step_;
  double reach_;
  std::mt19937 rng_;
  std::normal_distribution<double> n_{0, 1};
  std::uniform_real_distribution<double> u_{0, 1};
  Vec3 lo_, hi_;
};

struct Growth {
  const ContactModel& m;
  const ContactFormation& cf;
  const StepSize& step;
  int tried = 0;

  // One projected step from node i towards q; the new node's index, or -1 where cf does not hold.
  // Every step tried counts against the budget, one the projection refuses too (else a CF whose
  // projections all fail would never end the search).
  int extend(Tree& t, int i, const Pose& q) {
    ++tried;
    const Node& from = t[size_t(i)];
    const std::optional<Pose> p = projectOntoCF(m, cf, stepToward(from.pose, q, step), &from.analysis);
    if (!p) return -1;
    Analysis an = analyse(m, *p);
    if (an.penetration || !(an.cf == cf)) return -1;
    // A projection that jumped is not a step; one that came back where it started (a CF without
    // freedom that way) adds nothing.
    const double moved = stepDistance(from.pose, *p, step);
    if (moved > 1.5 || moved < 0.05) return -1;
    t.push_back({*p, std::move(an), i});
    return int(t.size()) - 1;
  }
};

}  // namespace

bool cfConnectedByRoadmap(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA,
                          const Pose& b, const Analysis& anB, const StepSize& step, const RoadmapBudget& budget,
                          const std::atomic<bool>* cancel, std::vector<Pose>* path) {
  Tree trees[2] = {{{a, anA, -1}}, {{b, anB, -1}}};
  Targets targets(m, step, budget.localReach, budget.seed);
  Growth grow{m, cf, step};
  for (int round = 0; grow.tried < budget.steps; ++round) {
    if (cancel && cancel->load()) return false;
    Tree& t = trees[round % 2];
    Tree& other = trees[1 - round % 2];
    const Pose q = targets.draw(t);
    const int added = grow.extend(t, nearest(t, q, step), q);
    if (added < 0) continue;
    // Connect: the other tree walks towards the new node while its steps keep cf.
    const Pose goal = t[size_t(added)].pose;
    int at = nearest(other, goal, step);
    while (stepDistance(other[size_t(at)].pose, goal, step) > 1.0 && grow.tried < budget.steps) {
      if (cancel && cancel->load()) return false;
      const int next = grow.extend(other, at, goal);
      if (next < 0) break;
      at = next;
    }
    if (stepDistance(other[size_t(at)].pose, goal, step) > 1.0) continue;
    if (path) {
      const int ia = round % 2 == 0 ? added : at, ib = round % 2 == 0 ? at : added;
      *path = branch(trees[0], ia);
      const std::vector<Pose> back = branch(trees[1], ib);
      for (auto it = back.rbegin(); it != back.rend(); ++it) path->push_back(*it);
      path->push_back(b);
    }
    return true;
  }
  return false;
}

}  // namespace catlas
