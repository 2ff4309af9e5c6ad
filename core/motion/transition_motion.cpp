#include "motion/transition_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "contact/never_read.h"
#include "contact/normal_cone.h"
#include "contact/projection.h"
#include "contact/realise.h"
#include "motion/cf_curve.h"
#include "motion/obstacle_tracing.h"

namespace catlas {

bool immediatelyInfeasible(const Hypothesis& h, const Object&, const Object&) {
  if (h.removal) return false;
  bool keepsVertexVertex = false;
  for (const auto& [pc, n] : h.kept.entries())
    keepsVertexVertex |= pc.a.kind == ElementKind::Vertex && pc.b.kind == ElementKind::Vertex;
  if (!keepsVertexVertex) return false;
  // Only a pure rotation keeps a v-v PC; an edge-edge PC becoming edge-vertex / vertex-edge needs sliding.
  for (size_t k = 0; k < h.changedFrom.size(); ++k) {
    const PrincipalContact& f = h.changedFrom[k];
    const PrincipalContact& t = h.changedTo[k];
    const bool eeToEv = f.a.kind == ElementKind::Edge && f.b.kind == ElementKind::Edge &&
                        (t.a.kind == ElementKind::Vertex) != (t.b.kind == ElementKind::Vertex);
    if (eeToEv) return true;
  }
  return false;
}

TransitionResult tryRemove(const ContactModel& m, const GraphState& from, const ContactFormation& keep, const StepSize& step) {
  TransitionResult r;
  // Directions: away along each removed contact's normal; turned about each kept contact (about its
  // normal and about the two axes across it); and along the coordinate axes.
  std::vector<Twist> tries;
  const double d = std::max(4 * m.epsilon(), 0.25 * step.length);
  for (const ContactRegion& reg : from.regions) {
    if (keep.contains(reg.pc)) continue;
    Twist t;
    t.translation = d * reg.normal;
    tries.push_back(t);
  }
  for (const ContactRegion& k : from.regions) {
    if (!keep.contains(k.pc)) continue;
    const Vec3 n = k.normal, u = n.unitOrthogonal(), v = n.cross(u);
    for (const Vec3& axis : {u, v, n, Vec3(-u), Vec3(-v), Vec3(-n)}) {
      Twist t;
      t.rotation = 0.5 * step.angular * axis;
      t.pivot = k.points.front();
      tries.push_back(t);
    }
  }
  for (int k = 0; k < 6; ++k) {
    Twist t;
    t.translation = Vec3::Zero();
    t.translation[k % 3] = (k < 3 ? 1 : -1) * d;
    tries.push_back(t);
  }
  const Analysis startAn = from.analysis();
  for (const Twist& t : tries) {
    const StepResult s = compliantStep(m, keep, applyTwist(from.pose, t), &startAn);
    if (!s.ok) continue;
    r.feasible = true;
    r.reached = s.pose;
    r.analysis = s.analysis;
    r.motion = {from.pose, s.pose};
    r.kind = "remove";
    r.search = "remove";
    return r;
  }
  r.whyNot = "no small motion keeping the kept PCs breaks the others without a new contact";
  return r;
}

namespace {

// Steps from p towards b on cf, each `toward` (stepToward or screwToward) projected back onto cf and
// checked by analyse(), while they keep cf; true within a step of b. p and steps: where it got.
template <class Toward>
bool walkOnCF(const ContactModel& m, const ContactFormation& cf, TracePoint& p, const Pose& b, const StepSize& step,
              int budget, const std::atomic<bool>* cancel, Toward toward, std::vector<Pose>& steps) {
  while (budget-- > 0) {
    if (cancel && cancel->load()) return false;
    if (stepDistance(p.pose, b, step) <= 1.0) return true;
    const std::optional<Pose> q = projectOntoCF(m, cf, toward(p.pose, b, step), &p.analysis);
    if (!q) return false;
    const Analysis an = analyse(m, *q);
    if (an.penetration || !(an.cf == cf)) return false;
    p = {*q, an};
    steps.push_back(*q);
  }
  return false;
}

}  // namespace

bool cfConnected(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA, const Pose& b,
                 const TransitionSettings& settings, std::vector<Pose>* path) {
  TraceProblem pb;
  pb.model = &m;
  pb.keep = cf;
  pb.target = cf;  // never "reached" early: the goal itself ends the path
  pb.goal = b;
  pb.step = settings.step;
  pb.M = settings.M;
  pb.N = settings.N;
  // Follow tau to b; reaching within a step of b on cf means connected.
  TracePoint p{a, anA};
  std::vector<Pose> steps;
  if (walkOnCF(m, cf, p, b, pb.step, settings.N, settings.cancel, stepToward, steps)) {
    if (path) *path = steps;
    return true;
  }
  if (settings.cancel && settings.cancel->load()) return false;
  // Blocked on the straight way (another contact, the edge of a face): trace around it (Alg. 2 with
  // the goal itself as target), from where the straight way stopped.
  pb.cancel = settings.cancel;
  const TraceResult r = obstacleTracing(pb, p);
  if (r.reached) {
    if (path) {
      steps.insert(steps.end(), r.path.begin(), r.path.end());
      *path = steps;
    }
    return true;
  }
  // The straight way cuts across where the two configurations lie round an axis from each other (a
  // contact on the far side of a rotationally symmetric B): follow the screw between them instead,
  // from a, for a few times its length in steps (Example 2's edge on the dish's rim, inside and
  // outside of it, joined so).
  TracePoint s{a, anA};
  std::vector<Pose> round;
  const int budget = 20 + 4 * int(std::ceil(stepDistance(a, b, pb.step)));
  if (!walkOnCF(m, cf, s, b, pb.step, std::min(budget, settings.N), settings.cancel, screwToward, round)) return false;
  if (path) *path = round;
  return true;
}

namespace {

// The point of element e (of A when ofA, posed; of B otherwise) nearest to q, in B's frame.
Vec3 nearestPointOf(const ContactModel& m, bool ofA, const ElementRef& e, const Pose& pose, const Vec3& q) {
  const Object& o = ofA ? m.a() : m.b();
  const Pose frame = ofA ? pose : Pose::Identity();
  const Vec3 local = frame.inverse() * q;
  Vec3 foot = local;
  if (e.kind == ElementKind::Vertex) foot = o.vertices[e.index].position;
  else if (e.kind == ElementKind::Edge) foot = projectToEdge(o, e.index, local).foot;
  else foot = projectToFace(o, e.index, local).foot;
  return frame * foot;
}

// The tangent of edge e (of A when ofA) at the point nearest q, in B's frame; zero for other elements.
Vec3 edgeTangentAt(const ContactModel& m, bool ofA, const ElementRef& e, const Pose& pose, const Vec3& q) {
  if (e.kind != ElementKind::Edge) return Vec3::Zero();
  const Object& o = ofA ? m.a() : m.b();
  const Pose frame = ofA ? pose : Pose::Identity();
  const Vec3 local = frame.inverse() * q;
  const Vec3 a = projectToEdge(o, e.index, local).foot;
  // The tangent from two nearby feet (edges may be curved).
  const double h = 1e-3 * o.size();
  Vec3 t = Vec3::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 b = projectToEdge(o, e.index, a + h * Vec3::Unit(axis)).foot;
    if ((b - a).norm() > t.norm()) t = b - a;
  }
  return t.norm() > 0 ? Vec3(frame.linear() * t.normalized()) : Vec3::Zero();
}

}  // namespace

namespace {

// Does the change f -> t put the contact onto an element bounding f's on the side that changes (a face
// tipping onto its edge or vertex, an edge onto its end vertex)? Such a change is infinitesimal: any
// small enough turn about the new element makes it, where nothing else is in the way.
bool ontoBoundingElement(const ContactModel& m, const PrincipalContact& f, const PrincipalContact& t) {
  const bool aSide = !(t.a == f.a);
  const Object& o = aSide ? m.a() : m.b();
  const ElementRef& from = aSide ? f.a : f.b;
  const ElementRef& to = aSide ? t.a : t.b;
  if (int(to.kind) <= int(from.kind)) return false;  // Face 0, Edge 1, Vertex 2: to is smaller
  const std::vector<ElementRef> adjacent = o.adjacentElements(from);
  return std::find(adjacent.begin(), adjacent.end(), to) != adjacent.end();
}

// A turned by each of the given multiples of the angular step about axes through pivot in the contact
// plane (along the new edge, along the contact segment, across the line to the region's centre, and
// four fixed directions), either way, until one gives CF_h; a turn that comes near is polished by
// realise (at most `polish` of them).
bool turnAbout(const ContactModel& m, const TraceProblem& pb, const GraphState& from, const Hypothesis& h,
               const ContactRegion& reg, const Vec3& pivot, std::initializer_list<double> stepMultiples, int polish,
               TracePoint& p, std::vector<Pose>& path) {
  const PrincipalContact& f = h.changedFrom.front();
  const PrincipalContact& t = h.changedTo.front();
  const bool aSide = !(t.a == f.a);
  const Vec3 centre = reg.centre();
  const Vec3 n = reg.normal.normalized();
  std::vector<Vec3> axes;
  auto addAxis = [&](Vec3 d) {
    d -= d.dot(n) * n;
    if (d.norm() < 1e-9) return;
    d.normalize();
    for (const Vec3& e : axes)
      if (std::abs(e.dot(d)) > 1 - 1e-9) return;
    axes.push_back(d);
  };
  addAxis(edgeTangentAt(m, aSide, aSide ? t.a : t.b, from.pose, pivot));
  if (reg.points.size() == 2) addAxis(reg.points[1] - reg.points[0]);
  addAxis(n.cross(pivot - centre));
  const Vec3 e0 = n.unitOrthogonal(), e1 = n.cross(e0);
  for (int k = 0; k < 4; ++k) addAxis(std::cos(k * M_PI / 4) * e0 + std::sin(k * M_PI / 4) * e1);
  int polished = 0;
  for (double steps : stepMultiples)
    for (const Vec3& axis : axes)
      for (double sense : {1.0, -1.0}) {
        if (pb.cancelled()) return false;
        Twist tw;
        tw.rotation = sense * steps * pb.step.angular * axis;
        tw.pivot = pivot;
        const Pose q = applyTwist(from.pose, tw);
        const Analysis an = analyse(m, q);
        if (!an.penetration && an.cf == h.cf) {
          p = {q, an};
          path.push_back(q);
          return true;
        }
        // Nearly there (the new contact is there, or A dips into B where a curved face meets its edge,
        // a second-order effect of turning about a point of the surface): polish it by realise.
        bool hasTarget = an.penetration;
        for (const ContactRegion& r : an.regions) hasTarget |= r.pc == t;
        if (!hasTarget || polished >= polish) continue;
        ++polished;
        RealiseOptions opt;
        opt.starts = 1;
        opt.iterations = 40;
        const RealiseResult rr = realise(m, h.cf, q, opt);
        if (!rr.ok || stepDistance(from.pose, rr.pose, pb.step) > 3.0) continue;
        p = {rr.pose, rr.analysis};
        path.push_back(rr.pose);
        return true;
      }
  return false;
}

}  // namespace

// Sec. 4.4's rotation for a change onto an element bounding the contact (a face tipping onto its edge
// or vertex, an edge onto its end vertex or its face): A turned by an angular step or two about the
// point of the new element nearest the contact region's centre. Where the new element bounds the old
// one, smaller turns too, and about the new element's points nearest the region's far sides: a peg
// standing on the bottom of a hole tips onto its rim only away from the wall, and a peg just lifted
// off the bottom only by less than a step (samples/peg_in_hole).
bool pivotChange(const ContactModel& m, const TraceProblem& pb, const GraphState& from, const Hypothesis& h,
                 TracePoint& p, std::vector<Pose>& path) {
  if (h.changedFrom.empty()) return false;
  const PrincipalContact& f = h.changedFrom.front();
  const PrincipalContact& t = h.changedTo.front();
  const ContactRegion* reg = nullptr;
  for (const ContactRegion& r : from.regions)
    if (r.pc == f) reg = &r;
  if (!reg || reg->points.empty()) return false;
  const bool aSide = !(t.a == f.a);
  const ElementRef& onto = aSide ? t.a : t.b;
  const Vec3 centre = reg->centre();
  const Vec3 pivot = nearestPointOf(m, aSide, onto, from.pose, centre);
  if (turnAbout(m, pb, from, h, *reg, pivot, {1.0, 2.0, 0.5}, 3, p, path)) return true;
  if (!ontoBoundingElement(m, f, t)) return false;
  if (turnAbout(m, pb, from, h, *reg, pivot, {0.25, 0.125, 0.0625}, 3, p, path)) return true;
  // The region's farthest points from its centre along four directions of the contact plane.
  const Vec3 n = reg->normal.normalized();
  const Vec3 e0 = n.unitOrthogonal(), e1 = n.cross(e0);
  std::vector<Vec3> others{pivot};
  const double apart = 0.1 * pb.step.length;
  for (const Vec3& d : {e0, e1, Vec3(-e0), Vec3(-e1)}) {
    const Vec3* far = &reg->points.front();
    for (const Vec3& q : reg->points)
      if ((q - centre).dot(d) > (*far - centre).dot(d)) far = &q;
    const Vec3 other = nearestPointOf(m, aSide, onto, from.pose, *far);
    bool known = false;
    for (const Vec3& o : others) known |= (o - other).norm() < apart;
    if (known) continue;
    others.push_back(other);
    if (turnAbout(m, pb, from, h, *reg, other, {1.0, 0.5, 0.25, 0.125, 0.0625}, 1, p, path)) return true;
  }
  return false;
}

namespace {
// Is the change f -> t A's edge or vertex onto a face of A that it bounds? The contact point is on
// that face already, so the face's nearest point gives no direction to turn in.
bool ontoBoundedFace(const Object& a, const PrincipalContact& f, const PrincipalContact& t) {
  if (t.a.kind != ElementKind::Face || f.a.kind == ElementKind::Face) return false;
  const std::vector<ElementRef> adjacent = a.adjacentElements(f.a);
  return std::find(adjacent.begin(), adjacent.end(), t.a) != adjacent.end();
}

// The roll of A about contact point c (B frame; n the contact normal, B towards A) that turns the
// normal of A's face `face` there to -n, laying the face along B's tangent plane: its unit axis and
// angle, nullopt where the face lies so already.
struct Roll {
  Vec3 axis;
  double angle;
};
std::optional<Roll> rollOntoFace(const ContactModel& m, int face, const Pose& pose, const Vec3& c, const Vec3& n) {
  const Projection pr = projectToFace(m.a(), face, pose.inverse() * c);
  const Vec3 nf = pose.linear() * m.a().patches[pr.patch].normal(pr.uv.x(), pr.uv.y());
  const Vec3 axis = nf.cross(-n);
  if (axis.norm() < 1e-9) return std::nullopt;
  return Roll{axis.normalized(), std::atan2(axis.norm(), -nf.dot(n))};
}

// A representative normal of B's edge or vertex where region r touches it: the middle of its normal
// cone. An edge or vertex admits a range of contact normals, and the region's normal is one of them,
// often a face's beside it (the normal of A's surface there); a face of A laid along that face meets
// it as well. Turned to face the cone's middle instead, the face meets the edge or vertex alone.
std::optional<Vec3> coneMiddleOfB(const ContactModel& m, const ContactRegion& r) {
  const ElementRef& e = r.pc.b;
  if (e.kind == ElementKind::Face) return std::nullopt;
  const Feature f = e.kind == ElementKind::Edge ? Feature::edgePiece(m.b(), e.index, std::max(0, r.featureB), Pose::Identity())
                                                : Feature::vertex(m.b(), e.index, Pose::Identity());
  return coneAt(f, r.xb.data(), m.stars(false)).mean();
}
}  // namespace

// Where the keep motion should take A for the change: the contact moved onto the new element.
// A B-side change slides A along B's tangent plane until its contact point lies on the new element of
// B; an A-side change turns A about the contact point until the new element of A faces B there.
std::optional<Pose> keepMotionGoal(const ContactModel& m, const GraphState& from, const Hypothesis& h) {
  if (h.changedFrom.empty()) return std::nullopt;
  const PrincipalContact& f = h.changedFrom.front();
  const PrincipalContact& t = h.changedTo.front();
  const ContactRegion* reg = nullptr;
  for (const ContactRegion& r : from.regions)
    if (r.pc == f) reg = &r;
  if (!reg) return std::nullopt;
  const Vec3 p = reg->points.front(), n = reg->normal;
  if (!(t.b == f.b) && t.b.kind == ElementKind::Face && f.b.kind != ElementKind::Face) {
    // From B's edge or vertex onto one of its faces: roll A about the contact until the contact
    // normal is that face's normal there.
    const Projection pr = projectToFace(m.b(), t.b.index, p);
    const Vec3 nt = m.b().patches[pr.patch].normal(pr.uv.x(), pr.uv.y());
    const Vec3 axis = n.cross(nt);
    if (axis.norm() < 1e-9) return std::nullopt;
    Twist tw;
    tw.rotation = std::atan2(axis.norm(), n.dot(nt)) * axis.normalized();
    tw.pivot = p;
    return applyTwist(from.pose, tw);
  }
  if (!(t.b == f.b)) {
    Vec3 d = nearestPointOf(m, false, t.b, from.pose, p) - p;
    d -= d.dot(n) * n;
    Pose g = from.pose;
    g.translation() += d;
    return g;
  }
  if (!(t.a == f.a)) {
    if (ontoBoundedFace(m.a(), f, t)) {
      // The direction to the new face's nearest point would be rounding noise: roll it down instead.
      const std::optional<Roll> roll = rollOntoFace(m, t.a.index, from.pose, p, n);
      if (!roll) return std::nullopt;
      Twist tw;
      tw.rotation = roll->angle * roll->axis;
      tw.pivot = p;
      return applyTwist(from.pose, tw);
    }
    const Vec3 target = nearestPointOf(m, true, t.a, from.pose, p);
    Vec3 d = target - p;
    if (d.norm() < 1e-12) return std::nullopt;
    // Turn about the contact point, the new element towards B: axis across the direction to it, the
    // way that carries d's end along -n (n points from B to A), as guidedStep turns.
    const Vec3 axis = n.cross(d);
    if (axis.norm() < 1e-12) return std::nullopt;
    const double angle = std::atan2(d.norm(), std::max(1e-12, std::abs(d.dot(n)) + 0.5 * d.norm()));
    Twist tw;
    tw.rotation = angle * axis.normalized();
    tw.pivot = p;
    return applyTwist(from.pose, tw);
  }
  return std::nullopt;
}

namespace {

// One guided step of the keep motion for the change f -> t: the contact of f moves towards t's new
// element. On B's side A slides (a translation along B's tangent plane, slidingA); on A's side A turns
// about the contact point so that A's surface towards the new element comes down onto B (the contact
// point of A moves: slidingB with rotation); from B's edge or vertex onto a face A rolls about it.
// remaining: how far the new element still is, in steps (for CATLAS_DEBUG_MOTION's trace).
// aimAtCone: a roll onto a face of A lays it facing the middle of B's edge's or vertex's normal cone,
// not along the contact normal.
std::optional<Twist> guidedStep(const ContactModel& m, const TracePoint& p, const PrincipalContact& f, const PrincipalContact& t,
                                const StepSize& step, double turn, bool aimAtCone, double& remaining) {
  remaining = 0;
  const ContactRegion* reg = nullptr;
  for (const ContactRegion& r : p.analysis.regions)
    if (r.pc == f) reg = &r;
  if (!reg) return std::nullopt;
  const Vec3 c = reg->points.front(), n = reg->normal;
  Twist tw;
  tw.pivot = c;
  auto nearestB = [&](const ElementRef& e) {
    if (e.kind == ElementKind::Vertex) return Vec3(m.b().vertices[e.index].position);
    return (e.kind == ElementKind::Edge ? projectToEdge(m.b(), e.index, c) : projectToFace(m.b(), e.index, c)).foot;
  };
  if (!(t.b == f.b)) {
    if (t.b.kind == ElementKind::Face && f.b.kind != ElementKind::Face) {
      const Projection pr = projectToFace(m.b(), t.b.index, c);
      const Vec3 nt = m.b().patches[pr.patch].normal(pr.uv.x(), pr.uv.y());
      const Vec3 axis = n.cross(nt);
      if (axis.norm() < 1e-9) return std::nullopt;
      remaining = std::atan2(axis.norm(), n.dot(nt)) / step.angular;
      tw.rotation = std::min(step.angular, std::atan2(axis.norm(), n.dot(nt))) * axis.normalized();
      return tw;
    }
    Vec3 d = nearestB(t.b) - c;
    d -= d.dot(n) * n;
    if (d.norm() < 1e-12) return std::nullopt;
    remaining = d.norm() / step.length;
    tw.translation = std::min(step.length, d.norm()) * d.normalized();
    return tw;
  }
  if (!(t.a == f.a)) {
    if (ontoBoundedFace(m.a(), f, t)) {
      // Onto a face the contact is on already: roll towards laying it along B, a step at a time.
      const std::optional<Vec3> middle = aimAtCone ? coneMiddleOfB(m, *reg) : std::nullopt;
      const std::optional<Roll> roll = rollOntoFace(m, t.a.index, p.pose, c, middle ? *middle : n);
      if (!roll) return std::nullopt;
      remaining = roll->angle / step.angular;
      tw.rotation = std::min(step.angular, roll->angle) * roll->axis;
      return tw;
    }
    const Vec3 local = p.pose.inverse() * c;
    Vec3 target;
    if (t.a.kind == ElementKind::Vertex) target = m.a().vertices[t.a.index].position;
    else if (t.a.kind == ElementKind::Edge) target = projectToEdge(m.a(), t.a.index, local).foot;
    else target = projectToFace(m.a(), t.a.index, local).foot;
    Vec3 d = p.pose * target - c;
    d -= d.dot(n) * n;
    if (d.norm() < 1e-12) return std::nullopt;
    remaining = d.norm() / step.length;
    // turn != 0: head for another part of the new element (round the contact normal), when the
    // nearest part is out of reach.
    d = Eigen::AngleAxisd(turn, n) * d;
    tw.rotation = step.angular * n.cross(d.normalized());
    return tw;
  }
  return std::nullopt;
}

}  // namespace

namespace {

// A blocked step's met contact, with the motion to it (path from the motion's start), when its CF is
// not one recorded already.
void noteMet(const StepOutcome& o, const std::vector<Pose>& path, std::vector<MetContact>* met) {
  if (!met || !o.met || met->size() >= kMaxMetContacts) return;
  for (const MetContact& c : *met)
    if (c.analysis.cf == o.met->analysis.cf) return;
  MetContact c;
  c.analysis = o.met->analysis;
  c.motion = path;
  c.motion.push_back(o.met->pose);
  met->push_back(std::move(c));
}

bool guidedKeepMotionTurned(const ContactModel& m, const TraceProblem& pb, const Hypothesis& h, TracePoint& p,
                            std::vector<Pose>& path, double turn, bool aimAtCone, std::vector<MetContact>* met) {
  const PrincipalContact& f = h.changedFrom.front();
  const PrincipalContact& t = h.changedTo.front();
  const int maxSteps = std::min(pb.N, 200);
  int escapes = 0;
  // Held in place: steps that CF_i's projection undoes (A already as near the new element as CF_i
  // lets it come) repeat themselves to the step bound; a few in a row end the motion instead.
  constexpr int kHeld = 4;
  int held = 0;
  for (int k = 0; k < maxSteps; ++k) {
    double remaining = 0;
    const std::optional<Twist> tw = guidedStep(m, p, f, t, pb.step, turn, aimAtCone, remaining);
    if (!tw) return changeHere(pb, p, path);
    const StepOutcome o = tryPossibleStepMotions(pb, p, applyTwist(p.pose, *tw));
    if (std::getenv("CATLAS_DEBUG_MOTION"))
      std::cerr << "guided step " << k << " remaining " << remaining << " ok " << o.ok << " reached " << o.reached << " obstacle "
                << (o.obstacle.index >= 0 ? m.b().elementName(o.obstacle) : "-") << " cf "
                << (o.ok ? o.next.analysis.cf.text(m.a(), m.b()) : "") << " xa "
                << (o.ok && !o.next.analysis.regions.empty() ? o.next.analysis.regions[0].xa[1] : -1.0) << " rot "
                << tw->rotation.norm() << "\n";
    if (o.reached) {
      p = o.next, path.push_back(p.pose);
      return true;
    }
    if (o.ok && stepDistance(p.pose, o.next.pose, pb.step) < 0.05) {
      if (++held >= kHeld) return changeHere(pb, p, path);
    } else {
      held = 0;
    }
    if (!o.ok) {
      noteMet(o, path, met);
      if (changeHere(pb, p, path)) return true;
      // Blocked by another contact: as FindNewStart does, slide one step back or sideways (slidingA
      // along the contact plane) and aim again from there.
      // (The second aim, at a normal cone's middle, gets fewer: where it helps it needs none.)
      if (o.obstacle.index < 0 || escapes >= (aimAtCone ? 4 : 24)) return false;
      bool moved = false;
      const Vec3 n = p.analysis.regions.empty() ? Vec3::UnitZ() : p.analysis.regions.front().normal;
      const Vec3 c = p.analysis.regions.empty() ? p.pose.translation() : p.analysis.regions.front().points.front();
      // Away from the obstacle first (from its nearest point to ours, along the contact plane).
      const ElementRef ob = o.obstacle;
      Vec3 q = c;
      if (ob.kind == ElementKind::Vertex) q = m.b().vertices[ob.index].position;
      else if (ob.kind == ElementKind::Edge) q = projectToEdge(m.b(), ob.index, c).foot;
      else q = projectToFace(m.b(), ob.index, c).foot;
      Vec3 away = c - q;
      away -= away.dot(n) * n;
      const Vec3 u = away.norm() > 1e-9 ? Vec3(away.normalized()) : n.unitOrthogonal(), v = n.cross(u);
      for (const Vec3& dir : {u, v, Vec3(-v), Vec3(-u)}) {
        Twist back;
        back.translation = pb.step.length * dir;
        const StepOutcome e = tryPossibleStepMotions(pb, p, applyTwist(p.pose, back));
        if (!e.ok) {
          noteMet(e, path, met);
          continue;
        }
        p = e.next, path.push_back(p.pose);
        moved = true;
        ++escapes;
        break;
      }
      if (!moved) return false;
      continue;
    }
    p = o.next, path.push_back(p.pose);
  }
  return false;
}

}  // namespace

bool guidedKeepMotion(const ContactModel& m, const TraceProblem& pb, const Hypothesis& h, TracePoint& p, std::vector<Pose>& path,
                      std::vector<MetContact>* met) {
  if (h.changedFrom.empty()) return false;
  // An A-side change may head for any part of A's new element: the nearest first, then others. (Not
  // onto a face the contact is on already: guidedStep rolls that face down, whatever the turn.)
  const PrincipalContact &f = h.changedFrom.front(), &t = h.changedTo.front();
  const bool onto = !(t.a == f.a) && t.b == f.b && ontoBoundedFace(m.a(), f, t);
  const bool aSide = !(t.a == f.a) && t.b == f.b && !onto;
  auto attempt = [&](double turn, bool aimAtCone) {
    TracePoint q = p;
    std::vector<Pose> steps;
    if (!guidedKeepMotionTurned(m, pb, h, q, steps, turn, aimAtCone, met)) return false;
    p = q;
    path.insert(path.end(), steps.begin(), steps.end());
    return true;
  };
  for (double turn : {0.0, M_PI / 2, -M_PI / 2, M_PI}) {
    if (attempt(turn, false)) return true;
    if (!aSide || pb.cancelled()) break;
  }
  // Onto a face of A bounded by the contact, at B's edge or vertex: laid along the contact normal the
  // face may come down on a face of B beside it instead (the rim of a dome on a slab's corner, the
  // normal the slab's top): lay it facing the middle of the edge's or vertex's normal cone.
  if (onto && f.b.kind != ElementKind::Face && !pb.cancelled()) return attempt(0.0, true);
  return false;
}

namespace {

// A change from a 1-DOF CF_i, checked one by one (Sec. 4.4) at the places along CF_i's curve where it
// can happen (C_i itself is tried before): where each branch ends, CF_h just past the end or the
// change made at the last point (CF_h realised within two steps of it); and the point of the curve
// nearest to the configuration of CF_h nearest C_i, for a change
// that can happen anywhere along the curve. On success p is the configuration of CF_h and path runs
// from the first step after C_i to p.
bool changeAlongCurve(const ContactModel& m, const TraceProblem& pb, const GraphState& from, const Hypothesis& h,
                      const CfCurve& curve, TracePoint& p, std::vector<Pose>& path) {
  auto posesTo = [](const CurveBranch& b, size_t count) {
    std::vector<Pose> out;
    for (size_t k = 0; k < count; ++k) out.push_back(b.points[k].pose);
    return out;
  };
  for (const CurveBranch& b : curve.branches) {
    if (pb.cancelled()) return false;
    if (b.beyond && b.beyond->analysis.cf == h.cf) {
      path = posesTo(b, b.points.size());
      path.push_back(b.beyond->pose);
      p = *b.beyond;
      return true;
    }
    if (b.points.empty() || b.closed) continue;
    TracePoint end = b.points.back();
    std::vector<Pose> steps = posesTo(b, b.points.size());
    if (changeHere(pb, end, steps)) {
      p = end, path = steps;
      return true;
    }
  }
  if (pb.cancelled()) return false;
  RealiseOptions opt;
  opt.starts = 1;
  const RealiseResult nearest = realise(m, h.cf, from.pose, opt);
  if (!nearest.ok) return false;
  const CurveBranch* best = nullptr;
  size_t bestIndex = 0;
  double bestDistance = stepDistance(from.pose, nearest.pose, pb.step);
  for (const CurveBranch& b : curve.branches)
    for (size_t k = 0; k < b.points.size(); ++k) {
      const double d = stepDistance(b.points[k].pose, nearest.pose, pb.step);
      if (d < bestDistance) best = &b, bestIndex = k, bestDistance = d;
    }
  if (!best || bestDistance > 2.0) return false;  // C_i nearest: tried already; or no point near it
  TracePoint q = best->points[bestIndex];
  std::vector<Pose> steps = posesTo(*best, bestIndex + 1);
  if (!changeHere(pb, q, steps)) return false;
  p = q, path = steps;
  return true;
}

}  // namespace

TransitionResult findTransition(const ContactModel& m, const GraphState& from, const Hypothesis& h,
                                const TransitionSettings& settings, const CfCurve* curve) {
  TransitionResult r;
  if (immediatelyInfeasible(h, m.a(), m.b())) {
    r.whyNot = "Fig. 14: a kept v-v PC allows only rotation";
    return r;
  }
  if (std::optional<std::string> why = whyNoPoseReads(h.cf, m.a(), m.b())) {
    r.whyNot = std::move(*why);
    return r;
  }
  if (h.removal) return tryRemove(m, from, h.cf, settings.step);
  const Analysis startAn = from.analysis();
  // The change right here (a rotation or a type change needs no keep motion first).
  TraceProblem pb;
  pb.model = &m;
  pb.keep = from.cf;
  pb.target = h.cf;
  pb.step = settings.step;
  pb.M = settings.M;
  pb.N = settings.N;
  pb.cancel = settings.cancel;
  {
    TracePoint here{from.pose, startAn};
    std::vector<Pose> path;
    if (changeHere(pb, here, path)) {
      r.feasible = true;
      r.reached = here.pose;
      r.analysis = here.analysis;
      r.motion = {from.pose, here.pose};
      r.kind = motionKind(startAn, r.analysis, from.pose, r.reached);
      r.search = "here";
      return r;
    }
  }
  // A motion found by one of the searches below: from C_i along path to p.
  auto found = [&](const TracePoint& p, const std::vector<Pose>& path, const char* search) {
    r.feasible = true;
    r.search = search;
    r.reached = p.pose;
    r.analysis = p.analysis;
    r.motion.push_back(from.pose);
    r.motion.insert(r.motion.end(), path.begin(), path.end());
    r.kind = motionKind(startAn, r.analysis, from.pose, r.reached);
    return r;
  };
  // The rotation onto an element bounding the contact (Sec. 4.4), right here; else a keep motion of
  // CF_i aimed afresh at every step at where the change can happen.
  {
    std::vector<Pose> path;
    TracePoint p{from.pose, startAn};
    if (pivotChange(m, pb, from, h, p, path)) return found(p, path, "pivot");
  }
  // CF_i with no freedom (e.g. three plane contacts in a corner): no CF_i-compliant motion exists, so
  // the change can only happen right here, by the rotations above.
  const int dof = manifoldDof(m, from.cf, from.pose, &startAn);
  if (dof == 0) {
    r.whyNot = "CF_i allows no motion and the change cannot happen here";
    return r;
  }
  // CF_i with one DOF: its compliant motions run along one curve, traced once per state (the
  // generator shares it among the state's hypotheses); the change is checked where it can happen.
  std::optional<CfCurve> own;
  if (dof == 1 && !curve) curve = &own.emplace(traceCfCurve(m, from, settings));
  // (A curve with no step either way, where the tangent space is not one direction after all, as
  // at a parametrisation's pole: the general search below.)
  if (dof == 1 && curve->traced()) {
    std::vector<Pose> path;
    TracePoint p{from.pose, startAn};
    if (changeAlongCurve(m, pb, from, h, *curve, p, path)) return found(p, path, "curve");
    r.whyNot = "CF_i has 1 DOF: the change happens neither at C_i nor where its curve ends (" +
               curve->branches[0].end + "; " + curve->branches[1].end + ")";
    return r;
  }
  if (dof >= 2 && h.changedFrom.size() >= 2 && !settings.multiChangeMotions) {
    r.whyNot = "several PCs change at once: neither at C_i nor by a pivot rotation (finite motions not searched)";
    return r;
  }
  {
    std::vector<Pose> path;
    TracePoint p{from.pose, startAn};
    const bool reached = guidedKeepMotion(m, pb, h, p, path, settings.metContacts ? &r.met : nullptr);
    for (MetContact& c : r.met) {
      c.motion.insert(c.motion.begin(), from.pose);
      c.kind = motionKind(startAn, c.analysis, from.pose, c.motion.back());
    }
    if (reached) return found(p, path, "guided");
  }
  // The same keep motion towards a fixed goal, along tau, tracing obstacles (Alg. 2-3): the goal from
  // the geometry of the change, else (or when that fails) the configuration of CF_h nearest C_i (realise).
  TraceResult tr;
  if (const std::optional<Pose> goal = keepMotionGoal(m, from, h)) {
    pb.goal = *goal;
    tr = obstacleTracing(pb, {from.pose, startAn});
  }
  if (!tr.reached && !pb.cancelled()) {
    RealiseOptions opt;
    opt.starts = 1;
    const RealiseResult nearest = realise(m, h.cf, from.pose, opt);
    if (nearest.ok) {
      pb.goal = nearest.pose;
      tr = obstacleTracing(pb, {from.pose, startAn});
    }
  }
  if (!tr.reached) {
    r.whyNot = "no CF_i-compliant motion reaches the change";
    return r;
  }
  r.feasible = true;
  r.search = "tracing";
  r.reached = tr.path.back();
  r.analysis = analyse(m, r.reached);
  if (r.analysis.penetration || !(r.analysis.cf == h.cf)) {
    r.feasible = false;
    r.whyNot = "the traced motion ends elsewhere";
    return r;
  }
  r.motion.push_back(from.pose);
  r.motion.insert(r.motion.end(), tr.path.begin(), tr.path.end());
  r.kind = motionKind(startAn, r.analysis, from.pose, r.reached);
  return r;
}

}  // namespace catlas
