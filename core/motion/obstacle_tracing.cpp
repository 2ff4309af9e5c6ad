#include "motion/obstacle_tracing.h"

#include <cmath>

#include "contact/realise.h"

namespace catlas {
namespace {

// A contact of `an` that is not in keep: the obstacle.
ElementRef obstacleOf(const Analysis& an, const ContactFormation& keep) {
  for (const ContactRegion& r : an.regions)
    if (!keep.contains(r.pc)) return r.pc.b;
  return {};
}

Vec3 pivotOf(const Analysis& an) { return an.regions.empty() ? Vec3::Zero() : an.regions.front().points.front(); }
Vec3 normalOf(const Analysis& an) { return an.regions.empty() ? Vec3::UnitZ() : an.regions.front().normal; }

// A pose displaced sideways from tau (the direction to the goal), by one step, in sense +1 or -1:
// A's translation turned by a quarter about the contact normal.
Pose sideways(const Pose& p, const Pose& goal, const Analysis& an, int sense, const StepSize& step) {
  const Vec3 n = normalOf(an);
  Vec3 d = goal.translation() - p.translation();
  d -= d.dot(n) * n;
  if (d.norm() < 1e-12) d = n.unitOrthogonal();
  const Vec3 side = n.cross(d.normalized()) * double(sense);
  Pose q = p;
  q.translation() += step.length * side;
  return q;
}

bool sameElement(const ElementRef& a, const ElementRef& b) { return a.kind == b.kind && a.index == b.index; }

// Does an analysis show CF_i with a new contact besides (every PC of keep, as often, and more)?
bool keepsAndMeets(const Analysis& an, const ContactFormation& keep) {
  if (an.penetration || an.cf.card() <= keep.card()) return false;
  for (const auto& [pc, n] : keep.entries())
    if (an.cf.count(pc) < n) return false;
  return true;
}

// A step from `from` (compliant) to `to` ended inside B: the element of B that A ran into, found by
// bisecting the step for the first pose with a contact outside keep. None when the overlap is with a
// kept element only (the step left the CF's region: an edge of f_B, not an obstacle).
// met: set to that first pose when CF_i still holds there besides the new contact.
ElementRef obstacleAlong(const ContactModel& m, const ContactFormation& keep, const Pose& from, const Pose& to,
                         std::optional<TracePoint>& met) {
  double lo = 0, hi = 1;
  for (int it = 0; it < 16; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Pose q = poseBetween(from, to, mid);
    const Analysis an = analyse(m, q);
    if (an.penetration) {
      hi = mid;
      continue;
    }
    const ElementRef hit = obstacleOf(an, keep);
    if (hit.index >= 0) {
      if (!met && keepsAndMeets(an, keep)) met = TracePoint{q, an};
      return hit;
    }
    lo = mid;
  }
  return {};
}

}  // namespace

StepOutcome tryPossibleStepMotions(const TraceProblem& pb, const TracePoint& p, const Pose& to) {
  StepOutcome out;
  if (pb.cancelled()) return out;
  const ContactModel& m = *pb.model;
  // Plain slidingA (a translation on a flat face), then combined with a rotation either way about the
  // axis through the contact point normal to the contact plane.
  const Vec3 pivot = pivotOf(p.analysis), n = normalOf(p.analysis);
  for (int variant = 0; variant < 3; ++variant) {
    Pose target = to;
    if (variant > 0) {
      Twist t;
      t.rotation = (variant == 1 ? 1.0 : -1.0) * pb.step.angular * n;
      t.pivot = pivot;
      target = applyTwist(to, t);
    }
    // Restore the contacts by moving A only (the turn stays as commanded), else by the nearest pose.
    std::optional<Pose> q = projectOntoCF(m, pb.keep, target, &p.analysis, true);
    if (!q) q = projectOntoCF(m, pb.keep, target, &p.analysis, false);
    if (!q) continue;
    const Analysis an = analyse(m, *q);
    if (an.penetration) {
      // Ran into something: name it (once; the turned variants run into the same element).
      if (out.obstacle.index < 0 && variant == 0) out.obstacle = obstacleAlong(m, pb.keep, p.pose, *q, out.met);
      continue;
    }
    if (an.cf == pb.target && !pb.connecting()) {
      out.reached = true;
      out.next = {*q, an};
      return out;
    }
    if (an.cf == pb.keep) {
      out.ok = true;
      out.next = {*q, an};
      return out;
    }
    if (out.obstacle.index < 0) out.obstacle = obstacleOf(an, pb.keep);
    if (!out.met && keepsAndMeets(an, pb.keep)) out.met = TracePoint{*q, an};
  }
  return out;
}

// Does CF_h hold the element pair of region reg with a type of fewer dimensions?
static bool lowersTypeOf(const ContactRegion& reg, const ContactFormation& target) {
  for (const auto& [pc, count] : target.entries())
    if (pc.a == reg.pc.a && pc.b == reg.pc.b && int(pc.type) < int(reg.pc.type)) return true;
  return false;
}

// Where CF_h turns a line contact of CF_i into a point contact of the same elements (a straight edge
// along a cylinder's ruling, turned to cross it), CF_h's conditions hold here already, so realise
// stays put and analyse finds CF_i again. Start turned by an angular step about the contact normal
// through the line's middle, each way: the two rulings then cross there.
static RealiseResult realiseTurnedOffLine(const TraceProblem& pb, const TracePoint& p, const RealiseOptions& opt) {
  RealiseResult r;
  for (const ContactRegion& reg : p.analysis.regions) {
    if (reg.pc.type != ContactType::Line || reg.points.size() != 2 || !lowersTypeOf(reg, pb.target)) continue;
    for (const double sense : {1.0, -1.0}) {
      Twist turn;
      turn.rotation = sense * pb.step.angular * reg.normal;
      turn.pivot = reg.centre();
      r = realise(*pb.model, pb.target, applyTwist(p.pose, turn), opt);
      if (r.ok) return r;
    }
  }
  return r;
}

// Where CF_h turns a plane contact of CF_i into a point or line contact of the same elements (a rim
// lying in a plane, tipped onto one point of it), CF_h's conditions hold here already, so realise
// stays put and analyse finds CF_i again. Start tipped by an angular step about the region's outline
// at some of its points (the tangent there), the rest of the region rising off B.
static RealiseResult realiseTipped(const TraceProblem& pb, const TracePoint& p, const RealiseOptions& opt) {
  RealiseResult r;
  for (const ContactRegion& reg : p.analysis.regions) {
    if (reg.pc.type != ContactType::Plane || reg.points.size() < 3 || !lowersTypeOf(reg, pb.target)) continue;
    const Vec3 centre = reg.centre();
    for (size_t k = 0; k < 4; ++k) {
      const Vec3 q = reg.points[k * reg.points.size() / 4], radial = q - centre;
      const Vec3 axis = reg.normal.cross(radial);
      if (axis.norm() < 1e-9 * pb.model->lengthScale()) continue;
      // Turning about the axis through q by +angle lifts the centre along the normal (B's, towards A).
      Twist tip;
      tip.rotation = pb.step.angular * axis.normalized();
      tip.pivot = q;
      r = realise(*pb.model, pb.target, applyTwist(p.pose, tip), opt);
      if (r.ok) return r;
    }
  }
  return r;
}

bool changeHere(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path) {
  if (pb.target == pb.keep || pb.cancelled()) return false;
  RealiseOptions opt;
  opt.starts = 1;
  opt.iterations = 60;
  RealiseResult r = realise(*pb.model, pb.target, p.pose, opt);
  // Where CF_i's element bounds CF_h's (a sphere rolled on an edge until it faces the side face), the
  // conditions of CF_h already hold here, but on the boundary, where the contact is the bounding
  // element's (Def. 3.1): realise stays put and analyse finds CF_i again. Start half a step away
  // along the contact plane, each way, so that the contact can land inside the new element.
  if (!r.ok && r.analysis.cf == pb.keep && !p.analysis.regions.empty()) {
    const Vec3 n = p.analysis.regions.front().normal, u = n.unitOrthogonal(), v = n.cross(u);
    for (const Vec3& d : {u, v, Vec3(-u), Vec3(-v)}) {
      Pose start = p.pose;
      start.translation() += 0.5 * pb.step.length * d;
      r = realise(*pb.model, pb.target, start, opt);
      if (r.ok) break;
    }
  }
  if (!r.ok && r.analysis.cf == pb.keep) {
    RealiseResult lowered = realiseTurnedOffLine(pb, p, opt);
    if (!lowered.ok) lowered = realiseTipped(pb, p, opt);
    if (lowered.ok) r = lowered;
  }
  if (!r.ok || stepDistance(p.pose, r.pose, pb.step) > 2.0) return false;
  p = {r.pose, r.analysis};
  path.push_back(r.pose);
  return true;
}

StepOutcome followPath(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path, int& budget) {
  StepOutcome last;
  while (budget-- > 0) {
    const double toGoal = stepDistance(p.pose, pb.goal, pb.step);
    if (pb.connecting() && toGoal <= 1.0) {
      // A CF-connectivity test ends within one step of the goal (the caller appends the goal).
      last.ok = last.reached = true;
      return last;
    }
    const bool atGoal = toGoal < 1e-6;
    if (atGoal) break;
    last = tryPossibleStepMotions(pb, p, stepToward(p.pose, pb.goal, pb.step));
    if (last.reached) {
      p = last.next, path.push_back(p.pose);
      return last;
    }
    if (!last.ok) {
      // The CF_i region ends here (no new contact): the change may happen at its boundary.
      if (last.obstacle.index < 0 && changeHere(pb, p, path)) last.reached = true;
      return last;
    }
    p = last.next;
    path.push_back(p.pose);
  }
  // At the goal with CF_i still holding: the change happens here, by the rotation or step that
  // turns CF_i into CF_h.
  last.ok = false;
  last.reached = changeHere(pb, p, path);
  return last;
}

StepOutcome obstacleTrace(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path, ElementRef first, int sense,
                          int& m, int& n, int& budget) {
  StepOutcome out;
  ElementRef g1 = first, g2 = first;
  while (budget > 0 && m < pb.M && n < pb.N) {
    // Trace step: sideways (turning D1).
    --budget;
    out = tryPossibleStepMotions(pb, p, sideways(p.pose, pb.goal, p.analysis, sense, pb.step));
    if (out.reached) {
      p = out.next, path.push_back(p.pose);
      return out;
    }
    if (!out.ok) {
      // Blocked sideways too: turn D1 again (the other way round the obstacle).
      g1 = g2;
      g2 = out.obstacle;
      sense = -sense;
      if (!sameElement(g2, g1) && sameElement(g2, first)) ++m;
      else if (m == 1 && sameElement(g2, first)) ++n;
      ++n;
      continue;
    }
    p = out.next, path.push_back(p.pose);
    // Approach steps (turning D2): towards the goal again while they succeed.
    bool feasible = true;
    int approaches = 0;
    while (feasible && budget-- > 0) {
      out = tryPossibleStepMotions(pb, p, stepToward(p.pose, pb.goal, pb.step));
      if (out.reached) {
        p = out.next, path.push_back(p.pose);
        return out;
      }
      if (!out.ok) {
        feasible = false;
        g1 = g2;
        g2 = out.obstacle;
        break;
      }
      p = out.next, path.push_back(p.pose);
      if (++approaches >= 2) return out;  // clear of the obstacle: back to FollowPath
    }
    if (!sameElement(g2, g1) && sameElement(g2, first)) ++m;
    else if (m == 1 && sameElement(g2, first)) ++n;
  }
  out.ok = false;
  return out;
}

StepOutcome followEdge(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path, int sense, int& budget) {
  // The region's boundary acts like an obstacle that cannot be crossed: trace along it.
  int m = 0, n = 0;
  return obstacleTrace(pb, p, path, {}, sense, m, n, budget);
}

TraceResult traceFrom(const TraceProblem& pb, const TracePoint& start) {
  TraceResult r;
  TracePoint p = start;
  // Steps: N at most, and a few times the straight way's length (a trace that long has looped).
  int budget = std::min(pb.N, 20 + 4 * int(std::ceil(stepDistance(start.pose, pb.goal, pb.step))));
  // The loop bounds hold over the whole trace: m counts re-encounters of the first obstacle (after
  // others), n collisions with it. Going round an obstacle of several faces is one trace, however
  // many times FollowPath resumes in between.
  ElementRef first;
  int m = 1, n = 1;
  for (int round = 0; budget > 0 && m < pb.M && n < pb.N; ++round) {
    StepOutcome s = followPath(pb, p, r.path, budget);
    if (s.reached) {
      r.reached = true;
      break;
    }
    const int sense = round % 2 ? -1 : 1;
    if (s.obstacle.index < 0 && !s.ok) {
      // Blocked with no other contact: the edge of the CF_i region.
      s = followEdge(pb, p, r.path, sense, budget);
    } else {
      if (first.index < 0) first = s.obstacle;
      else if (sameElement(s.obstacle, first)) ++m;
      s = obstacleTrace(pb, p, r.path, first, sense, m, n, budget);
    }
    if (s.reached) {
      r.reached = true;
      break;
    }
    if (!s.ok) break;
  }
  r.last = p.analysis;
  r.steps = int(r.path.size());
  return r;
}

std::vector<TracePoint> findNewStarts(const TraceProblem& pb, const TracePoint& start, int count) {
  std::vector<TracePoint> out;
  const Vec3 pivot = pivotOf(start.analysis), n = normalOf(start.analysis);
  for (int k = 1; int(out.size()) < count && k <= count; ++k)
    for (int sgn : {1, -1}) {
      Twist t;
      t.rotation = double(sgn * k) * 2 * pb.step.angular * n;
      t.pivot = pivot;
      const StepResult s = compliantStep(*pb.model, pb.keep, applyTwist(start.pose, t), &start.analysis);
      if (s.ok) out.push_back({s.pose, s.analysis});
    }
  return out;
}

TraceResult obstacleTracing(const TraceProblem& pb, const TracePoint& start) {
  TraceResult r = traceFrom(pb, start);
  if (r.reached) return r;
  for (const TracePoint& s : findNewStarts(pb, start, 2)) {
    TraceResult again = traceFrom(pb, s);
    if (again.reached) {
      again.path.insert(again.path.begin(), s.pose);
      return again;
    }
  }
  return r;
}

}  // namespace catlas
