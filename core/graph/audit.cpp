#include "graph/audit.h"

#include <algorithm>
#include <functional>
#include <map>
#include <thread>

#include "graph/settle.h"
#include "motion/compliant_motion.h"

namespace catlas {

std::string stateFailure(const ContactModel& m, const GraphState& s) {
  const Analysis an = analyse(m, s.pose);
  const std::string head = "state " + std::to_string(s.id) + " " + s.cf.text(m.a(), m.b()) + ": ";
  if (an.penetration) return head + "penetration (depth " + std::to_string(analyseDeepest(m, s.pose).depth) + ")";
  if (!(an.cf == s.cf)) return head + "analyse finds " + an.cf.text(m.a(), m.b());
  return {};
}

std::string arcFailure(const ContactModel& m, const ContactGraph& g, const GraphArc& arc, int* posesChecked) {
  const ContactFormation& ca = g.states[arc.from].cf;
  const ContactFormation& cb = g.states[arc.to].cf;
  for (size_t k = 0; k < arc.poses.size(); ++k) {
    if (posesChecked) ++*posesChecked;
    const Analysis an = analyse(m, arc.poses[k]);
    if (!an.penetration && (an.cf == ca || an.cf == cb)) continue;
    return "arc " + std::to_string(arc.from) + "-" + std::to_string(arc.to) + " pose " + std::to_string(k) + ": " +
           (an.penetration ? std::string("penetration") : an.cf.text(m.a(), m.b())) + " is neither " + ca.text(m.a(), m.b()) +
           " nor " + cb.text(m.a(), m.b());
  }
  return {};
}

VerifyReport verifyGraph(const ContactModel& m, const ContactGraph& g) {
  VerifyReport r;
  for (const GraphState& s : g.states) {
    ++r.statesChecked;
    if (std::string why = stateFailure(m, s); !why.empty()) r.failures.push_back(why);
  }
  for (const GraphArc& arc : g.arcs) {
    ++r.arcsChecked;
    if (std::string why = arcFailure(m, g, arc, &r.posesChecked); !why.empty()) r.failures.push_back(why);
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

// What the sampling saw: per CF, how often, and a pose from the lowest-numbered sample that saw it.
struct Seen {
  SampledCF cf;
  long firstSample = 0;
};
using SeenMap = std::map<ContactFormation, Seen>;

// weight: what the sighting counts for (a settled seed counts as often as its start was sampled).
void collect(SeenMap& seen, const Analysis& an, const Pose& pose, long sample, int weight = 1) {
  if (an.penetration || an.cf.empty()) return;
  // One thread's samples come in increasing order, so its first sighting is its lowest sample; the
  // merge of the threads' maps keeps the lowest overall.
  auto [it, fresh] = seen.try_emplace(an.cf);
  Seen& s = it->second;
  if (fresh) s.cf.cf = an.cf, s.cf.pose = pose, s.firstSample = sample;
  s.cf.count += weight;
}

// part's sightings added to all: counts summed, the pose of the lower-numbered sighting kept.
void mergeInto(SeenMap& all, const SeenMap& part) {
  for (const auto& [cf, s] : part) {
    auto [it, fresh] = all.try_emplace(cf, s);
    if (fresh) continue;
    Seen& a = it->second;
    if (s.firstSample < a.firstSample) a.cf.pose = s.cf.pose, a.firstSample = s.firstSample;
    a.cf.count += s.cf.count;
  }
}

// From a contact pose: random small motions kept compliant with its CF, and random pushes that may
// add or change contacts; every result analysed.
void perturb(const ContactModel& m, const Pose& pose, const Analysis& an, std::mt19937& rng, int count, long sample,
             SeenMap& seen) {
  std::normal_distribution<double> n(0, 1);
  const double len = 0.05 * std::min(m.a().size(), m.b().size());
  for (int k = 0; k < count; ++k) {
    Twist t;
    t.translation = len * Vec3(n(rng), n(rng), n(rng));
    t.rotation = 0.15 * Vec3(n(rng), n(rng), n(rng));
    t.pivot = an.regions.empty() ? pose.translation() : an.regions.front().points.front();
    const StepResult s = compliantStep(m, an.cf, applyTwist(pose, t), &an);
    if (s.pose.matrix().allFinite()) collect(seen, s.analysis, s.pose, sample);
  }
}

// Runs task(i, seen) for i in [0, n) on `threads` threads (stopping early on cancel) and merges what
// they saw: per CF the counts summed and the pose of the lowest-numbered task that saw it, so the
// result does not depend on the threads. *done: the tasks run.
SeenMap forEachTask(int n, int threads, const std::atomic<bool>* cancel, const std::function<void(int, SeenMap&)>& task,
                    int* done = nullptr) {
  std::atomic<int> next{0}, finished{0};
  threads = std::min(threads, std::max(1, n));
  std::vector<SeenMap> perThread(static_cast<size_t>(threads));
  auto work = [&](SeenMap& seen) {
    for (int i = next++; i < n && !(cancel && cancel->load()); i = next++) {
      task(i, seen);
      ++finished;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, std::ref(perThread[size_t(t)]));
  work(perThread[0]);
  for (std::thread& t : pool) t.join();
  SeenMap all;
  for (const SeenMap& part : perThread) mergeInto(all, part);
  if (done) *done = finished.load();
  return all;
}

std::vector<SampledCF> inCFOrder(const SeenMap& seen) {
  std::vector<SampledCF> out;
  for (const auto& [cf, s] : seen) out.push_back(s.cf);
  return out;
}

// `samples` first-contact configurations, each followed by `perturbations` compliant perturbations.
// Sample i draws from its own generator, seeded by (seed, i), so the samples can run on every core in
// any order: the counts and the pose kept per CF (the lowest sample's) do not depend on the threads.
SeenMap sampleContactMap(const ContactModel& m, int samples, unsigned seed, int perturbations, const std::atomic<bool>* cancel,
                         int wantedThreads, int* taken = nullptr) {
  auto sample = [&](int i, SeenMap& seen) {
    std::seed_seq seq{seed, unsigned(i)};
    std::mt19937 rng(seq);
    const Pose p = randomFirstContact(m, rng);
    const Analysis an = analyse(m, p);
    collect(seen, an, p, i);
    if (!an.penetration && !an.cf.empty()) perturb(m, p, an, rng, perturbations, i, seen);
  };
  return forEachTask(samples, m.usableThreads(wantedThreads), cancel, sample, taken);
}

std::vector<SampledCF> sampleContacts(const ContactModel& m, int samples, unsigned seed, int perturbations,
                                      const std::atomic<bool>* cancel, int wantedThreads, int* taken = nullptr) {
  return inCFOrder(sampleContactMap(m, samples, seed, perturbations, cancel, wantedThreads, taken));
}

// Each CF of `seen` settled `perCF` times from its pose, every configuration on the way added to
// seen (numbered after the samples, so a sampled pose stays the one kept). Settle (k, j) of the k-th
// CF draws from a generator seeded by (seed, k, j, a tag).
int settleEach(const ContactModel& m, SeenMap& seen, int perCF, unsigned seed, long firstNumber, const std::atomic<bool>* cancel,
               int wantedThreads) {
  const std::vector<SampledCF> starts = inCFOrder(seen);
  auto task = [&](int i, SeenMap& visited) {
    const size_t k = size_t(i / perCF);
    const long number = firstNumber + i;
    std::seed_seq seq{seed, unsigned(k), unsigned(i % perCF), 0xa0d17u};
    std::mt19937 rng(seq);
    SettleOptions options;
    options.visit = [&](const Pose& p, const Analysis& an) { collect(visited, an, p, number); };
    settle(m, starts[k].pose, analyse(m, starts[k].pose), rng, options);
  };
  int done = 0;
  mergeInto(seen, forEachTask(int(starts.size()) * perCF, m.usableThreads(wantedThreads), cancel, task, &done));
  return done;
}

}  // namespace

AuditReport auditGraph(const ContactModel& m, const ContactGraph& g, int samples, unsigned seed, const std::atomic<bool>* cancel,
                       int threads, int settlesPerCF) {
  AuditReport r;
  SeenMap seen = sampleContactMap(m, samples, seed, 2, cancel, threads, &r.samples);
  if (settlesPerCF > 0) r.settled = settleEach(m, seen, settlesPerCF, seed, samples, cancel, threads);
  r.distinct = inCFOrder(seen);
  for (const SampledCF& s : r.distinct)
    if (g.findState(s.cf) < 0) r.missing.push_back(s);
  return r;
}

std::vector<SampledCF> completionSeeds(const ContactModel& m, const ContactGraph& g, int samples, unsigned seed,
                                       const std::atomic<bool>* cancel, int settlesPerCF) {
  std::vector<SampledCF> out = auditGraph(m, g, samples, seed, cancel, 0, settlesPerCF).missing;
  std::stable_sort(out.begin(), out.end(), [](const SampledCF& x, const SampledCF& y) { return x.count > y.count; });
  return out;
}

std::vector<SampledCF> automaticSeeds(const ContactModel& m, int count, unsigned seed, int samples) {
  const std::vector<SampledCF> starts = sampleContacts(m, samples, seed, 4, nullptr, 0);
  // Each sampled CF settled from its pose (graph/settle.h), on every core; settle i draws from its
  // own generator. One seed per settled CF, at the pose of the lowest-numbered start that settled
  // into it, counted as often as those starts were sampled.
  auto task = [&](int i, SeenMap& settledInto) {
    std::seed_seq seq{seed, unsigned(i), 0x5e771eu};
    std::mt19937 rng(seq);
    const Settled s = settle(m, starts[size_t(i)].pose, analyse(m, starts[size_t(i)].pose), rng);
    collect(settledInto, s.analysis, s.pose, i, starts[size_t(i)].count);
  };
  std::vector<SampledCF> all = inCFOrder(forEachTask(int(starts.size()), m.usableThreads(0), nullptr, task));
  // Most constrained first, then most often reached.
  std::stable_sort(all.begin(), all.end(), [&](const SampledCF& x, const SampledCF& y) {
    if (moreConstrained(m, x.cf, y.cf) != moreConstrained(m, y.cf, x.cf)) return moreConstrained(m, x.cf, y.cf);
    return x.count > y.count;
  });
  if (int(all.size()) > count) all.resize(size_t(count));
  return all;
}

}  // namespace catlas
