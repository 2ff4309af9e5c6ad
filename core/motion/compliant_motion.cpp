#include "motion/compliant_motion.h"

#include <algorithm>
#include <cmath>

#include "contact/pc_conditions.h"
#include "contact/realise.h"

namespace catlas {

StepSize stepSizeFor(const ContactModel& m, const GenerationParameters& p) {
  StepSize s;
  s.angular = p.angularStep;
  for (const auto& [face, v] : p.faceAngular) s.angular = std::min(s.angular, v);
  // The paper's "1/25 unit in the parametric domain" as a length: that fraction of the smallest face
  // of B (its bounding-box diagonal), B being what A slides on; per-face overrides apply to that face.
  const Object& B = m.b();
  double len = 1e300;
  for (const Face& f : B.faces) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int pi : f.patches) {
      const Patch& pa = B.patches[pi];
      for (int i = 0; i <= Patch::kCoarse; ++i)
        for (int k = 0; k <= Patch::kCoarse; ++k) lo = lo.cwiseMin(pa.coarsePoint(i, k)), hi = hi.cwiseMax(pa.coarsePoint(i, k));
    }
    const auto it = p.faceParametric.find(f.name);
    len = std::min(len, (it != p.faceParametric.end() ? it->second : p.parametricStep) * (hi - lo).norm());
  }
  s.length = len;
  return s;
}

Pose applyTwist(const Pose& p, const Twist& t) { return catlas::applyTwist(p, t.translation, t.rotation, t.pivot); }

std::optional<Pose> projectOntoCF(const ContactModel& m, const ContactFormation& cf, const Pose& pose, const Analysis* hint,
                                  bool translationOnly) {
  if (cf.empty()) return pose;
  std::vector<PCCondition> conds = buildConditions(m, cf, pose, hint);
  Pose out = pose;
  const double res = solveConditions(m, conds, out, 80, translationOnly);
  // Good to a small fraction of the contact tolerance (analyse() checks the result anyway).
  if (res * m.lengthScale() > 0.2 * m.epsilon()) return std::nullopt;
  return out;
}

double stepDistance(const Pose& a, const Pose& b, const StepSize& step) {
  const double angle = Eigen::AngleAxisd(b.linear() * a.linear().transpose()).angle();
  const double dist = (b.translation() - a.translation()).norm();
  return std::max(angle / step.angular, dist / step.length);
}

namespace {
int stepsBetween(const Pose& a, const Pose& b, const StepSize& step) {
  return std::max(1, int(std::ceil(stepDistance(a, b, step) - 1e-9)));
}
}  // namespace

Pose poseBetween(const Pose& a, const Pose& b, double t) {
  Pose p = Pose::Identity();
  // Unit quaternions in and out: a matrix a little off orthonormal gives a quaternion a little off unit
  // length, and slerp and toRotationMatrix assume unit length. Unnormalised, a motion of many steps
  // fed back into poseBetween grew the rotation's error from 1e-15 to 1e-7 in 40 steps (Example 2),
  // and a graph file, which re-orthonormalises such rotations, then held poses that read another CF.
  const Eigen::Quaterniond qa = Eigen::Quaterniond(a.linear()).normalized(), qb = Eigen::Quaterniond(b.linear()).normalized();
  p.linear() = qa.slerp(t, qb).normalized().toRotationMatrix();
  p.translation() = (1 - t) * a.translation() + t * b.translation();
  return p;
}

std::vector<Pose> interpolate(const Pose& a, const Pose& b, const StepSize& step) {
  const int n = stepsBetween(a, b, step);
  std::vector<Pose> out;
  for (int k = 1; k <= n; ++k) out.push_back(poseBetween(a, b, double(k) / n));
  return out;
}

Pose stepToward(const Pose& a, const Pose& b, const StepSize& step) { return poseBetween(a, b, 1.0 / stepsBetween(a, b, step)); }

namespace {
Eigen::Matrix3d hat(const Vec3& w) {
  Eigen::Matrix3d h;
  h << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return h;
}
// V(w) of SE(3)'s exponential: exp([w, v]) translates by V(w) v.
Eigen::Matrix3d expTranslationMap(const Vec3& w) {
  const double th = w.norm();
  const Eigen::Matrix3d W = hat(w), I = Eigen::Matrix3d::Identity();
  if (th < 1e-8) return I + 0.5 * W;
  return I + (1 - std::cos(th)) / (th * th) * W + (th - std::sin(th)) / (th * th * th) * W * W;
}
}  // namespace

Pose screwBetween(const Pose& a, const Pose& b, double t) {
  const Pose d = b * a.inverse();
  const Eigen::AngleAxisd turn(d.linear());
  const Vec3 w = turn.angle() * turn.axis();
  const Vec3 v = expTranslationMap(w).inverse() * d.translation();  // log(d) = [w, v]; angle <= pi
  Pose e = Pose::Identity();
  e.linear() = Eigen::AngleAxisd(t * turn.angle(), turn.axis()).toRotationMatrix();
  e.translation() = expTranslationMap(t * w) * (t * v);
  return e * a;
}

Pose screwToward(const Pose& a, const Pose& b, const StepSize& step) {
  // A's origin travels on a helix, farther than the chord stepDistance measures: shorten the fraction
  // until the first step's own chord is one step.
  int n = stepsBetween(a, b, step);
  for (int it = 0; it < 4; ++it) {
    if (n <= 1) return b;
    const Pose q = screwBetween(a, b, 1.0 / n);
    const double k = stepDistance(a, q, step);
    if (k <= 1.0 + 1e-9) return q;
    n = int(std::ceil(n * k));
  }
  return screwBetween(a, b, 1.0 / n);
}

StepResult compliantStep(const ContactModel& m, const ContactFormation& cf, const Pose& target, const Analysis* hint) {
  StepResult r;
  const std::optional<Pose> p = projectOntoCF(m, cf, target, hint);
  if (!p) return r;
  r.pose = *p;
  r.analysis = analyse(m, r.pose);
  r.ok = !r.analysis.penetration && r.analysis.cf == cf;
  return r;
}

std::string motionKind(const Analysis& start, const Analysis& end, const Pose& a, const Pose& b) {
  // Contact points of the PCs both ends share: did A's (in A's frame) and B's move?
  bool movedA = false, movedB = false;
  const double tol = 1e-6;
  auto compare = [&](const ContactRegion& r0, const ContactRegion& r1) {
    if (r0.points.empty() || r1.points.empty()) return;
    const Vec3 pb0 = r0.points[0], pb1 = r1.points[0];
    const Vec3 pa0 = a.inverse() * pb0, pa1 = b.inverse() * pb1;
    movedB |= (pb1 - pb0).norm() > tol;
    movedA |= (pa1 - pa0).norm() > tol;
  };
  bool shared = false;
  for (const ContactRegion& r0 : start.regions)
    for (const ContactRegion& r1 : end.regions)
      if (r0.pc == r1.pc) compare(r0, r1), shared = true;
  // A change keeps no PC: follow the contact that changed (the first of each end).
  if (!shared && !start.regions.empty() && !end.regions.empty()) compare(start.regions.front(), end.regions.front());
  const double angle = Eigen::AngleAxisd(b.linear() * a.linear().transpose()).angle();
  const bool rotated = angle > 1e-6;
  std::string kind;
  if (movedA && movedB) kind = "slidingA+slidingB";
  else if (movedB) kind = "slidingA";
  else if (movedA) kind = "slidingB";
  if (kind.empty()) kind = rotated ? "rotation" : "translation";
  else if (rotated && kind != "slidingA+slidingB") kind += "+rotation";
  return kind;
}

}  // namespace catlas
