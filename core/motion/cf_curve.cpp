#include "motion/cf_curve.h"

#include "contact/realise.h"

namespace catlas {
namespace {

// z measured in steps: translation against the step length, rotation against the angular step.
PoseTangent inSteps(const ContactModel& m, const PoseTangent& z, const StepSize& step) {
  PoseTangent s;
  s.head<3>() = z.head<3>() * (m.lengthScale() / step.length);
  s.tail<3>() = z.tail<3>() / step.angular;
  return s;
}

// z scaled to one step (the larger of its translation and its turn is one step).
PoseTangent oneStep(const ContactModel& m, const PoseTangent& z, const StepSize& step) {
  const PoseTangent s = inSteps(m, z, step);
  const double size = std::max(s.head<3>().norm(), s.tail<3>().norm());
  return size > 0 ? PoseTangent(z / size) : z;
}

// The tangent at p continuing `previous` (or along `sense` at the start): from a 1-D tangent space
// its direction; where the space is wider (a singular point), the part of `previous` in it.
std::optional<PoseTangent> tangentAt(const ContactModel& m, const ContactFormation& cf, const TracePoint& p,
                                     const PoseTangent* previous, double sense, const StepSize& step) {
  const std::vector<PoseTangent> basis = manifoldTangents(m, cf, p.pose, &p.analysis);
  if (basis.empty()) return std::nullopt;
  PoseTangent d = basis.front();
  if (basis.size() > 1) {
    if (!previous) return std::nullopt;
    d.setZero();
    for (const PoseTangent& b : basis) d += b.dot(*previous) * b;
    if (d.norm() < 1e-9) return std::nullopt;
  }
  if (previous) {
    if (inSteps(m, d, step).dot(inSteps(m, *previous, step)) < 0) d = -d;
  } else {
    d *= sense;
  }
  return oneStep(m, d, step);
}

// Where a fraction `t` of the step d from p lands on cf, with its analysis; nullopt when cf's
// conditions cannot be met there.
std::optional<TracePoint> stepOnto(const ContactModel& m, const ContactFormation& cf, const TracePoint& p, const PoseTangent& d,
                                   double t) {
  const std::optional<Pose> q = projectOntoCF(m, cf, moveAlong(m, p.pose, PoseTangent(t * d)), &p.analysis);
  if (!q) return std::nullopt;
  return TracePoint{*q, analyse(m, *q)};
}

bool holds(const std::optional<TracePoint>& q, const ContactFormation& cf) {
  return q && !q->analysis.penetration && q->analysis.cf == cf;
}

CurveBranch traceBranch(const ContactModel& m, const GraphState& from, const TracePoint& start, double sense,
                        const TransitionSettings& settings) {
  CurveBranch b;
  TracePoint p = start;
  std::optional<PoseTangent> previous;
  for (int k = 0; k < settings.N; ++k) {
    if (settings.cancel && settings.cancel->load()) {
      b.end = "cancelled";
      return b;
    }
    const std::optional<PoseTangent> d = tangentAt(m, from.cf, p, previous ? &*previous : nullptr, sense, settings.step);
    if (!d) {
      b.end = "no single tangent here";
      return b;
    }
    const std::optional<TracePoint> q = stepOnto(m, from.cf, p, *d, 1.0);
    if (!holds(q, from.cf)) {
      // The end lies within this step: halve towards it, keeping the last point where CF_i holds,
      // until the two are within half the contact tolerance: a CF that holds only at the end itself
      // (a third plane contact where the slide reaches a corner) is then the one past it.
      double lo = 0, hi = 1;
      std::optional<TracePoint> last, past = q;
      for (int it = 0; it < 24 && (hi - lo) * settings.step.length > 0.5 * m.epsilon(); ++it) {
        const double mid = 0.5 * (lo + hi);
        const std::optional<TracePoint> r = stepOnto(m, from.cf, p, *d, mid);
        if (holds(r, from.cf)) lo = mid, last = r;
        else hi = mid, past = r;
      }
      if (last) b.points.push_back(*last);
      if (past && !past->analysis.penetration) b.beyond = past;
      b.end = !past ? "CF_i's conditions cannot be met past here"
              : past->analysis.penetration ? "A would enter B"
                                           : "CF_i gives way to " + past->analysis.cf.text(m.a(), m.b());
      return b;
    }
    if (stepDistance(p.pose, q->pose, settings.step) < 0.25) {
      b.end = "the projection undoes the step";
      return b;
    }
    b.points.push_back(*q);
    if (k > 2 && stepDistance(q->pose, from.pose, settings.step) < 1.0) {
      b.closed = true;
      b.end = "back at C_i";
      return b;
    }
    previous = d;
    p = *q;
  }
  b.end = "step bound N";
  return b;
}

}  // namespace

CfCurve traceCfCurve(const ContactModel& m, const GraphState& from, const TransitionSettings& settings) {
  CfCurve c;
  const TracePoint start{from.pose, from.analysis()};
  c.branches[0] = traceBranch(m, from, start, 1.0, settings);
  if (c.branches[0].closed) return c;  // the other way round is the same curve
  c.branches[1] = traceBranch(m, from, start, -1.0, settings);
  return c;
}

}  // namespace catlas
