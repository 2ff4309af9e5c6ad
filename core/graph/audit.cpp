#include "graph/audit.h"

#include <algorithm>
#include <map>

#include "motion/compliant_motion.h"

namespace catlas {

VerifyReport verifyGraph(const ContactModel& m, const ContactGraph& g) {
  VerifyReport r;
  for (const GraphState& s : g.states) {
    ++r.statesChecked;
    const Analysis an = analyse(m, s.pose);
    if (an.penetration)
      r.failures.push_back("state " + std::to_string(s.id) + " " + s.cf.text(m.a(), m.b()) + ": penetration (depth " +
                           std::to_string(an.depth) + ")");
    else if (!(an.cf == s.cf))
      r.failures.push_back("state " + std::to_string(s.id) + " " + s.cf.text(m.a(), m.b()) + ": analyse finds " + an.cf.text(m.a(), m.b()));
  }
  for (const GraphArc& arc : g.arcs) {
    ++r.arcsChecked;
    const ContactFormation& ca = g.states[arc.from].cf;
    const ContactFormation& cb = g.states[arc.to].cf;
    for (size_t k = 0; k < arc.poses.size(); ++k) {
      ++r.posesChecked;
      const Analysis an = analyse(m, arc.poses[k]);
      if (!an.penetration && (an.cf == ca || an.cf == cb)) continue;
      r.failures.push_back("arc " + std::to_string(arc.from) + "-" + std::to_string(arc.to) + " pose " + std::to_string(k) + ": " +
                           (an.penetration ? std::string("penetration") : an.cf.text(m.a(), m.b())) + " is neither " +
                           ca.text(m.a(), m.b()) + " nor " + cb.text(m.a(), m.b()));
      break;
    }
  }
  return r;
}

Pose randomFirstContact(const ContactModel& m, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Vec3 axis(n(rng), n(rng), n(rng));
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(std::uniform_real_distribution<double>(0, M_PI)(rng), axis.normalized()).toRotationMatrix();
  Vec3 dir(n(rng), n(rng), n(rng));
  dir.normalize();
  const Vec3 cB = 0.5 * (m.b().boxMin + m.b().boxMax), cA = 0.5 * (m.a().boxMin + m.a().boxMax);
  // Start inside B's box (overlapping unless B is hollow there) and back out along dir.
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const Vec3 origin = cB + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(m.b().boxMax - m.b().boxMin);
  auto at = [&](double t) {
    Pose q = p;
    q.translation() = origin + t * dir - p.linear() * cA;
    return q;
  };
  double lo = 0, hi = m.a().size() + m.b().size();
  if (!analyse(m, at(lo)).penetration) {
    // Not overlapping at the start (a hollow): come in from the far side instead.
    dir = -dir;
  }
  for (int it = 0; it < 60 && hi - lo > 0.3 * m.epsilon(); ++it) {
    const double mid = 0.5 * (lo + hi);
    (analyse(m, at(mid)).penetration ? lo : hi) = mid;
  }
  return at(hi);
}

namespace {

void collect(std::map<ContactFormation, SampledCF>& seen, const Analysis& an, const Pose& pose) {
  if (an.penetration || an.cf.empty()) return;
  SampledCF& s = seen[an.cf];
  if (s.count++ == 0) s.cf = an.cf, s.pose = pose;
}

// From a contact pose: random small motions kept compliant with its CF, and random pushes that may
// add or change contacts; every result analysed.
void perturb(const ContactModel& m, const Pose& pose, const Analysis& an, std::mt19937& rng, int count,
             std::map<ContactFormation, SampledCF>& seen) {
  std::normal_distribution<double> n(0, 1);
  const double len = 0.05 * std::min(m.a().size(), m.b().size());
  for (int k = 0; k < count; ++k) {
    Twist t;
    t.translation = len * Vec3(n(rng), n(rng), n(rng));
    t.rotation = 0.15 * Vec3(n(rng), n(rng), n(rng));
    t.pivot = an.regions.empty() ? pose.translation() : an.regions.front().points.front();
    const StepResult s = compliantStep(m, an.cf, applyTwist(pose, t), &an);
    if (s.pose.matrix().allFinite()) collect(seen, s.analysis, s.pose);
  }
}

}  // namespace

AuditReport auditGraph(const ContactModel& m, const ContactGraph& g, int samples, unsigned seed, const std::atomic<bool>* cancel) {
  AuditReport r;
  std::mt19937 rng(seed);
  std::map<ContactFormation, SampledCF> seen;
  for (int i = 0; i < samples && !(cancel && cancel->load()); ++i) {
    const Pose p = randomFirstContact(m, rng);
    const Analysis an = analyse(m, p);
    collect(seen, an, p);
    if (!an.penetration && !an.cf.empty()) perturb(m, p, an, rng, 2, seen);
    ++r.samples;
  }
  for (auto& [cf, s] : seen) {
    r.distinct.push_back(s);
    if (g.findState(cf) < 0) r.missing.push_back(s);
  }
  return r;
}

std::vector<SampledCF> completionSeeds(const ContactModel& m, const ContactGraph& g, int samples, unsigned seed,
                                       const std::atomic<bool>* cancel) {
  std::vector<SampledCF> out = auditGraph(m, g, samples, seed, cancel).missing;
  std::stable_sort(out.begin(), out.end(), [](const SampledCF& x, const SampledCF& y) { return x.count > y.count; });
  return out;
}

std::vector<SampledCF> automaticSeeds(const ContactModel& m, int count, unsigned seed, int samples) {
  std::mt19937 rng(seed);
  std::map<ContactFormation, SampledCF> seen;
  for (int i = 0; i < samples; ++i) {
    const Pose p = randomFirstContact(m, rng);
    const Analysis an = analyse(m, p);
    collect(seen, an, p);
    if (!an.penetration && !an.cf.empty()) perturb(m, p, an, rng, 4, seen);
  }
  std::vector<SampledCF> all;
  for (auto& [cf, s] : seen) all.push_back(s);
  std::stable_sort(all.begin(), all.end(), [](const SampledCF& x, const SampledCF& y) { return x.cf.card() > y.cf.card(); });
  if (int(all.size()) > count) all.resize(count);
  return all;
}

}  // namespace catlas
