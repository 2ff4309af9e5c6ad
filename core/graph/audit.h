#pragma once
// Trust (DESIGN): verify re-analyses every state and replays every arc; audit samples random contact
// configurations and lists every CF the graph lacks; automatic seeds are the sampled CFs of locally
// greatest cardinality.
#include <atomic>
#include <random>
#include <string>
#include <vector>

#include "graph/contact_graph.h"

namespace catlas {

struct VerifyReport {
  int statesChecked = 0, arcsChecked = 0, posesChecked = 0;
  std::vector<std::string> failures;
};
VerifyReport verifyGraph(const ContactModel& m, const ContactGraph& g);
// verify's two checks one by one: why the state's pose does not hold its CF, or why one of the arc's
// poses is compliant with neither end's CF (empty when it holds); posesChecked counts the poses analysed.
std::string stateFailure(const ContactModel& m, const GraphState& s);
std::string arcFailure(const ContactModel& m, const ContactGraph& g, const GraphArc& arc, int* posesChecked = nullptr);

// A random orientation, pushed along a random direction into first contact (bisection on the
// translation between overlapping and clear, to a third of the tolerance).
Pose randomFirstContact(const ContactModel& m, std::mt19937& rng);

struct SampledCF {
  ContactFormation cf;
  Pose pose;
  int count = 0;
};

struct AuditReport {
  int samples = 0;
  int settled = 0;  // settles from the sampled CFs' poses
  std::vector<SampledCF> distinct;  // every CF seen
  std::vector<SampledCF> missing;   // those no state of the graph has
};
// samples: first-contact configurations; each also takes a few random compliant perturbations. A set
// cancel flag ends the sampling early (the report then covers the samples taken). The samples run on
// `threads` threads (0: all cores); the report is the same for any count.
// settlesPerCF: then every CF seen is settled (graph/settle.h) that many times from its pose, and
// every configuration on the way counts as seen: thin CFs of several PCs, which first contacts
// almost never hit, lie on the ways into more constrained contacts.
constexpr int kDefaultSettlesPerCF = 2;  // catlas audit --settle, generate --complete-settle, the GUI's completion
AuditReport auditGraph(const ContactModel& m, const ContactGraph& g, int samples, unsigned seed,
                       const std::atomic<bool>* cancel = nullptr, int threads = 0, int settlesPerCF = 0);

// Audit-guided completion's seeds for one round: the audit's missing CFs, most often sampled first
// (ties in CF order), each with a sampled pose where it holds.
std::vector<SampledCF> completionSeeds(const ContactModel& m, const ContactGraph& g, int samples, unsigned seed,
                                       const std::atomic<bool>* cancel = nullptr, int settlesPerCF = 0);

// Seeds found by sampling (--auto-seeds): every CF that `samples` first contacts (and perturbations)
// see, settled into a local maximum of constraint (graph/settle.h); the `count` most constrained of
// the settled CFs (fewest DOF, then most PCs, then most often reached), each with a pose where it holds.
std::vector<SampledCF> automaticSeeds(const ContactModel& m, int count, unsigned seed, int samples = 200);

}  // namespace catlas
