#include "graph/settle.h"

#include <optional>

#include "contact/realise.h"
#include "motion/compliant_motion.h"

namespace catlas {

bool moreConstrained(const ContactModel& m, const ContactFormation& b, const ContactFormation& a) {
  const int db = contactDof(b, m.a(), m.b()), da = contactDof(a, m.a(), m.b());
  return db < da || (db == da && b.card() > a.card());
}

namespace {

enum class Outcome { Kept, Joined, Walked, Blocked };

// Where one step of a direction led: the CF kept; a further contact joined (more constrained); the
// contact passed to other elements, as constrained (A slid off a face over its edge); or blocked
// (penetration, the CF lost, or no pose holds it there).
struct StepOutcome {
  Outcome outcome = Outcome::Blocked;
  Pose pose;
  Analysis analysis;
};

StepOutcome classify(const ContactModel& m, const ContactFormation& cf, const StepResult& s) {
  StepOutcome o{Outcome::Blocked, s.pose, s.analysis};
  if (!s.pose.matrix().allFinite() || s.analysis.penetration || s.analysis.cf.empty()) return o;
  if (s.ok) o.outcome = Outcome::Kept;
  else if (moreConstrained(m, s.analysis.cf, cf)) o.outcome = Outcome::Joined;
  else if (!moreConstrained(m, cf, s.analysis.cf)) o.outcome = Outcome::Walked;
  return o;
}

StepOutcome stepAlong(const ContactModel& m, const Pose& from, const Analysis& an, const PoseTangent& z) {
  return classify(m, an.cf, compliantStep(m, an.cf, moveAlong(m, from, z), &an));
}

// A blocked step: bisect its length for the pose where the blocking contact is first touched, within
// eps. A further contact there joins; penetration without one is a wall met at too steep an angle to
// touch within the bisection's reach, and the direction ends.
std::optional<StepOutcome> boundaryOfBlockedStep(const ContactModel& m, const Pose& from, const Analysis& an, const PoseTangent& z) {
  double lo = 0, hi = 1;
  for (int it = 0; it < 16; ++it) {
    const double mid = 0.5 * (lo + hi);
    StepOutcome o = stepAlong(m, from, an, mid * z);
    if (o.outcome == Outcome::Joined) return o;
    (o.outcome == Outcome::Kept ? lo : hi) = mid;
  }
  return std::nullopt;
}

PoseTangent randomDirection(const std::vector<PoseTangent>& tangents, std::mt19937& rng, double length) {
  std::normal_distribution<double> n(0, 1);
  PoseTangent z = PoseTangent::Zero();
  for (const PoseTangent& t : tangents) z += n(rng) * t;
  return z.norm() > 0 ? PoseTangent(length * z.normalized()) : z;
}

// One direction from (pose, an): steps until a contact joins (true, pose and an moved there), or the
// direction is blocked or spent (false; pose and an are where it ended, still a contact as
// constrained as the start's). steps counts every step taken.
bool followDirection(const ContactModel& m, Pose& pose, Analysis& an, std::mt19937& rng, const SettleOptions& opt, int& steps) {
  const std::vector<PoseTangent> tangents = manifoldTangents(m, an.cf, pose, &an);
  if (tangents.empty()) return false;
  const PoseTangent z = randomDirection(tangents, rng, opt.step);
  for (int k = 0; k < opt.stepsPerDirection && steps < opt.totalSteps; ++k, ++steps) {
    StepOutcome o = stepAlong(m, pose, an, z);
    if (o.outcome == Outcome::Blocked) {
      const std::optional<StepOutcome> joined = boundaryOfBlockedStep(m, pose, an, z);
      if (!joined) return false;
      o = *joined;
    }
    pose = o.pose, an = o.analysis;
    if (opt.visit) opt.visit(pose, an);
    if (o.outcome == Outcome::Joined) return true;
  }
  return false;
}

}  // namespace

Settled settle(const ContactModel& m, const Pose& pose, const Analysis& an, std::mt19937& rng, const SettleOptions& options) {
  Settled best{pose, an};
  Pose p = pose;
  Analysis cur = an;
  int failures = 0, steps = 0;
  // Ends: a failed direction counts, and each join is to a strictly more constrained CF, of which
  // there are finitely many (DOF down to 0, PCs bounded by the element pairs).
  while (failures < options.directions && steps < options.totalSteps) {
    if (followDirection(m, p, cur, rng, options, steps)) failures = 0;
    else ++failures;
    if (moreConstrained(m, cur.cf, best.analysis.cf)) best = {p, cur};
  }
  return best;
}

}  // namespace catlas
