#pragma once
// Generation of LN graphs (Alg. 1) from seed states, and their merging (Sec. 4): the API the CLI and
// the GUI's worker thread call. Runs on the calling thread; progress is reported through the
// callback (from that thread) and the run stops early, leaving a consistent partial graph, when the
// cancel flag is set.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "contact/contact_model.h"
#include "graph/contact_graph.h"

namespace catlas {

struct SeedState {
  ContactFormation cf;
  std::optional<Pose> pose;  // a start for realise (or the exact pose, when it holds the CF)
  bool sampled = false;      // pose is a sampled configuration of cf (completion): kept as it is
};

struct GenerationProgress {
  int states = 0;
  int queue = 0;
  long hypotheses = 0;
  double elapsed = 0;
  std::string phase;  // what runs now when it is not node expansion, e.g. a completion round's sampling
};

// One tested hypothesis of an expanded node (Alg. 1 lines 4-21), as `catlas generate
// --hypothesis-log` writes it: which CF was hypothesised from which state, whether a transition motion
// was found and by which search (or why not), the node its arc goes to, and what the search cost.
struct HypothesisOutcome {
  int from = -1;            // the expanded node
  ContactFormation fromCf;  // its CF, CF_i
  ContactFormation cf;      // CF_h
  bool removal = false;     // action set 2 (PCs removed) or 1 (PCs changed)
  bool feasible = false;
  int to = -1;              // the node the arc goes to (-1 when infeasible)
  bool newNode = false;     // that node was added for this hypothesis
  std::string search, kind, whyNot;
  std::uint64_t analyseCalls = 0;
  double seconds = 0;
};

struct GenerationControl {
  std::atomic<bool> cancel{false};
  // Called for every hypothesis of an expanded node, in node and hypothesis order (optional).
  std::function<void(const HypothesisOutcome&)> hypothesis;
  // Called after every expanded node with the graph so far (copy what you need).
  std::function<void(const GenerationProgress&, const ContactGraph&)> progress;
};

ContactGraph generateGraph(const ContactModel& model, const std::vector<SeedState>& seeds,
                           const GenerationParameters& parameters, GenerationControl* control = nullptr);

// Goes on with a partial graph (a cancelled or time-limited run, e.g. read back from its JSON): its
// unexpanded nodes (ids from partial.stats.expanded on) are expanded in order, then the seeds are
// grown from as generateGraph does (a seed already grown from joins its node), then completion. With
// the same model, seeds and parameters (the partial graph's own) and the same code, a run cancelled
// before completion sampling resumes to the graph an uninterrupted run gives, stats and notes aside
// (they add up both runs' work); completion starts at the round the partial run was cancelled in
// (stats.completionRound), which then goes on as it would have. Throws
// std::invalid_argument naming the state when a state's pose does not hold its CF on this model,
// unless options.dropStale.
struct ResumeOptions {
  // Drop the states whose poses do not hold their CFs here and the arcs one of whose poses holds
  // neither end's CF (as `catlas verify` finds them), each named in the notes, and expand again the
  // expanded nodes those arcs came from. For a graph written by an older build whose analyse() reads
  // a contact within the tolerance differently; not for a graph of another scene.
  bool dropStale = false;
};
ContactGraph resumeGraph(const ContactModel& model, const ContactGraph& partial, const std::vector<SeedState>& seeds,
                         const GenerationParameters& parameters, GenerationControl* control = nullptr,
                         const ResumeOptions& options = {});

}  // namespace catlas
