// Algorithm 1 (generating an LN graph), run from each seed in turn on one shared graph: a seed whose
// CF-connected region is already a node joins it, which is the merging of LN graphs (Sec. 4).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "contact/realise.h"
#include "graph/audit.h"
#include "graph/generator.h"
#include "graph/ln_hypothesis.h"
#include "graph/off_curve_of_contact.h"
#include "graph/region_join.h"
#include "graph/transition_pool.h"
#include "motion/transition_motion.h"

namespace catlas {
namespace {

struct Generation {
  const ContactModel& m;
  const GenerationParameters& params;
  GenerationControl* control;
  TransitionSettings settings;
  ContactGraph g;
  std::unique_ptr<TransitionPool> pool;  // searches every queued node's hypotheses ahead of its expansion
  std::vector<int> queue;  // FIFO (Alg. 1 line 2), as indices into g.states
  size_t head = 0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  std::uint64_t callsAtStart = m.analyseCalls.load();

  bool cancelled() const { return control && control->cancel.load(); }

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

  int addState(const ContactFormation& cf, const Pose& pose, const Analysis& an, bool seed, int graph) {
    GraphState s;
    s.id = int(g.states.size());
    s.cf = cf;
    s.pose = pose;
    s.regions = an.regions;
    s.dof = manifoldDof(m, cf, pose, &an);  // sees dependent constraints (two planes meeting in a line)
    s.seed = seed;
    s.graph = graph;
    g.states.push_back(s);
    queue.push_back(s.id);
    pool->submit(s, hypothesiseLN(cf, m.a(), m.b()));
    return s.id;
  }

  void addArc(int from, int to, const TransitionResult& tr, std::vector<Pose> motion) {
    if (from == to || g.hasArc(from, to)) return;
    g.arcs.push_back({from, to, tr.kind, std::move(motion), tr.search});
  }

  // Is `pose` CF-connected to node s's representative? The search (straight way, then obstacle
  // tracing) is not symmetric: it can fail from one end and succeed from the other (Example 1's rim on
  // the dish was three nodes, each reachable from another's pose), so when the way from `pose` fails
  // the way back is tried. *path: the poses from `pose` to just before s.pose.
  bool connectedTo(const GraphState& s, const Pose& pose, const Analysis& an, std::vector<Pose>* path) {
    if (cfConnected(m, s.cf, pose, an, s.pose, settings, path)) return true;
    if (cancelled()) return false;
    std::vector<Pose> back;
    if (!cfConnected(m, s.cf, s.pose, s.analysis(), pose, settings, &back)) return false;
    if (path) {
      // back runs from s.pose's first step to within a step of pose: reversed, it runs from next to
      // pose to next to s.pose (which the caller appends).
      path->assign(back.rbegin(), back.rend());
    }
    return true;
  }

  // When the straight, traced and screw ways to every node of cf fail: a roadmap to each of them with
  // freedom, in id order (region_join.h; the join's budget). *path: from `pose` to just before s.pose.
  int roadmapRegionOf(const ContactFormation& cf, const Pose& pose, const Analysis& an, std::vector<Pose>* path) {
    if (params.joinBudget <= 0) return -1;
    bool any = false;
    for (const GraphState& s : g.states) any |= s.cf == cf && s.dof > 0;
    if (!any || manifoldDof(m, cf, pose, &an) == 0) return -1;
    for (const GraphState& s : g.states) {
      if (!(s.cf == cf) || s.dof == 0 || cancelled()) continue;
      std::vector<Pose> way;  // from s.pose's first step to pose
      if (!roadmapJoins(m, cf, s.pose, s.analysis(), pose, an, settings.step, params.joinBudget, settings.cancel, &way)) {
        if (!cancelled()) roadmapFailed.push_back(s.id);
        continue;
      }
      if (path) {
        path->assign(way.rbegin(), way.rend());  // pose first: it is where the caller's motion ended
        if (!path->empty()) path->erase(path->begin());
      }
      return s.id;
    }
    return -1;
  }

  // The existing node of cf whose region holds `pose` (CF-connected to its representative), or -1.
  int regionOf(const ContactFormation& cf, const Pose& pose, const Analysis& an, std::vector<Pose>* path) {
    roadmapFailed.clear();
    for (const GraphState& s : g.states)
      if (s.cf == cf && connectedTo(s, pose, an, path)) return s.id;
    if (cancelled()) return -1;
    return roadmapRegionOf(cf, pose, an, path);
  }

  // The node just added for the configuration regionOf last placed in no region: the nodes its
  // roadmaps failed to are recorded apart from it, so that a resume's join does not test them again.
  void noteRoadmapFailures(int added) {
    for (int s : roadmapFailed) g.noteApart(s, added, params.joinBudget);
    roadmapFailed.clear();
  }

  void addSeed(const SeedState& seed, int index) {
    RealiseResult r = !seed.pose       ? realiseAnywhere(m, seed.cf)
                      : seed.sampled ? realiseKeepingHeldPose(m, seed.cf, *seed.pose)
                                     : realise(m, seed.cf, *seed.pose);
    if (!r.ok) {
      g.notes.push_back("seed " + seed.cf.text(m.a(), m.b()) + " not realised: " + r.message);
      return;
    }
    if (const std::optional<HeldConfiguration> off = offCurveOfContact(m, r.pose, r.analysis)) {
      g.notes.push_back("seed " + seed.cf.text(m.a(), m.b()) +
                        ": its pose touches along a curve, moved one compliant step off it");
      r.pose = off->pose, r.analysis = off->analysis;
    }
    const int existing = regionOf(seed.cf, r.pose, r.analysis, nullptr);
    if (existing >= 0) {
      g.states[existing].seed = true;
      return;
    }
    noteRoadmapFailures(addState(seed.cf, r.pose, r.analysis, true, index));
  }

  // The node of cf that `reached` belongs to, linked from node i by `motion` (then on to that node's
  // pose); a new node when none holds it (Alg. 1 lines 8-9 and 17-18). -1 when a cancel cut the
  // connection tests short (which proves nothing: no node is added). *isNew: whether it was added.
  int linkOrAdd(int i, int graphIndex, const ContactFormation& cf, const Pose& reached, const Analysis& an,
                const TransitionResult& tr, const std::vector<Pose>& motion, bool* isNew) {
    *isNew = false;
    std::vector<Pose> path;
    if (const int s = regionOf(cf, reached, an, &path); s >= 0) {
      std::vector<Pose> full = motion;
      full.insert(full.end(), path.begin(), path.end());
      full.push_back(g.states[size_t(s)].pose);
      addArc(i, s, tr, full);
      return s;
    }
    if (cancelled()) return -1;
    const int id = addState(cf, reached, an, false, graphIndex);
    noteRoadmapFailures(id);
    addArc(i, id, tr, motion);
    *isNew = true;
    return id;
  }

  // The contacts the searches of node i's hypotheses ran into (GenerationParameters::metContacts):
  // each a neighbour of node i, linked as a feasible hypothesis's configuration is.
  void linkMetContacts(int i, int graphIndex, const TransitionResult& tr) {
    for (const MetContact& c : tr.met) {
      if (cancelled()) return;
      TransitionResult arc;
      arc.kind = c.kind;
      arc.search = "met";
      bool isNew = false;
      linkOrAdd(i, graphIndex, c.analysis.cf, c.motion.back(), c.analysis, arc, c.motion, &isNew);
    }
  }

  // Alg. 1 lines 4-21 for one node; false when a cancel cut it short.
  bool expand(int i, int graphIndex) {
    const TransitionPool::Results searched = pool->take(i);
    const std::vector<Hypothesis>& hyps = searched.hyps;
    const std::vector<TransitionResult>& results = searched.transitions;
    for (size_t k = 0; k < hyps.size(); ++k) {
      if (cancelled()) return false;
      const Hypothesis& h = hyps[k];
      const TransitionResult& tr = results[k];
      HypothesisOutcome outcome{i, g.states[size_t(i)].cf, h.cf, h.removal, tr.feasible, -1, false, tr.search, tr.kind, tr.whyNot, tr.analyseCalls, tr.seconds};
      if (tr.feasible) {
        outcome.to = linkOrAdd(i, graphIndex, h.cf, tr.reached, tr.analysis, tr, tr.motion, &outcome.newNode);
        if (outcome.to < 0) return false;
      }
      tell(outcome);
      linkMetContacts(i, graphIndex, tr);
      // A cancel inside the links may have left a met contact unlinked: the node is not done (a
      // resumed run expands it again, finding what it had added).
      if (cancelled()) return false;
    }
    g.stats.hypothesized += long(hyps.size());  // counted once the node is done: a resumed run redoes a cut-short one
    return true;
  }

  void tell(const HypothesisOutcome& outcome) const {
    if (control && control->hypothesis) control->hypothesis(outcome);
  }

  // Alg. 1's loop over the queue (lines 2-3), from its head.
  void runQueue(int graphIndex) {
    while (head < queue.size() && !cancelled()) {
      const int i = queue[head++];
      if (expand(i, graphIndex)) g.stats.expanded = long(head);
      report();
    }
  }

  // Alg. 1 from one seed, on the shared graph.
  void growFrom(const SeedState& seed, int graphIndex) {
    addSeed(seed, graphIndex);
    runQueue(graphIndex);
  }

  // Seeds the LN graphs cannot reach from the given ones (a CF whose neighbours only add PCs, which
  // hypotheses never do; or a search miss) are found by sampling, as the audit does, and grown from in
  // turn, most often sampled first. Each round samples afresh (random seed 1000 + round, so that
  // `catlas audit`'s default seed 1 stays an independent check) until one finds nothing new.
  // Deterministic: the sampling depends only on the round and on which CFs the graph has. So a run
  // cancelled while growing round k's seeds resumes at round k (resumeRound; stats.completionRound
  // records the last round whose list was not empty): its sampling then finds the CFs of that round's
  // list not yet reached, in the same order and with the same poses. That round is not the last even
  // when it finds nothing more: its first sampling, in the interrupted run, did find some.
  // firstRound: where a resumed finished graph's completion goes on (the rounds before it ran in
  // the earlier run); past completionRounds, none runs.
  void completeFromAudit(int nextGraphIndex, int resumeRound, int firstRound = 1) {
    if (params.completionSamples <= 0) return;
    const int start = resumeRound > 0 ? resumeRound : std::max(1, firstRound);
    for (int round = start; round <= params.completionRounds && !cancelled(); ++round) {
      if (round == resumeRound) g.notes.push_back("completion resumed at round " + std::to_string(round));
      report("completion round " + std::to_string(round) + ": sampling " + std::to_string(params.completionSamples) +
             " contact configurations");
      const std::vector<SampledCF> missing = completionSeeds(m, g, params.completionSamples, unsigned(1000 + round), settings.cancel,
                                                            params.completionSettles);
      if (cancelled()) return;  // an interrupted sampling proves nothing
      if (!missing.empty()) g.stats.completionRound = round;
      std::string added;
      int reachedEarlier = 0;
      for (const SampledCF& s : missing) {
        if (cancelled()) break;
        if (g.findState(s.cf) >= 0) {  // reached from an earlier seed of this round
          ++reachedEarlier;
          continue;
        }
        const size_t before = g.states.size();
        growFrom({s.cf, s.pose, true}, nextGraphIndex++);
        if (g.states.size() > before) added += (added.empty() ? "" : ", ") + s.cf.text(m.a(), m.b());
      }
      g.notes.push_back("completion round " + std::to_string(round) + ": " + std::to_string(params.completionSamples) +
                        " samples, " + std::to_string(missing.size()) + " CFs missing" + (added.empty() ? "" : "; seeded " + added) +
                        (reachedEarlier ? "; " + std::to_string(reachedEarlier) + " reached from those seeds" : ""));
      if (cancelled()) return;  // its seeds not all grown from: the round is not done
      const bool converged = missing.empty() && round != resumeRound;
      g.stats.completionRoundsDone = round;
      g.stats.completionRoundsSamples = params.completionSamples;
      g.stats.completionConverged = converged;
      if (converged) break;
    }
  }

  void report(const std::string& phase = {}) {
    if (!control || !control->progress) return;
    GenerationProgress p;
    p.phase = phase;
    p.states = int(g.states.size());
    p.queue = int(queue.size() - head);
    p.hypotheses = g.stats.hypothesized;
    p.elapsed = elapsed();
    control->progress(p, g);
  }

  void prepare() {
    g.parameters = params;
    g.stats.expanded = 0;
    settings.step = stepSizeFor(m, params);
    settings.M = params.M;
    settings.N = params.N;
    settings.multiChangeMotions = params.multiChangeMotions;
    settings.metContacts = params.metContacts;
    settings.cancel = control ? &control->cancel : nullptr;
    pool = std::make_unique<TransitionPool>(m, settings, m.usableThreads(params.threads) - 1);
  }

  // Nodes a partial graph without stats.expanded (written before it was recorded) had finished: the
  // last node with an arc out may have been cut short, and every node before it was expanded (FIFO).
  static long inferredExpanded(const ContactGraph& partial) {
    if (!partial.partial) return long(partial.states.size());
    long last = 0;
    for (const GraphArc& arc : partial.arcs) last = std::max(last, long(arc.from));
    return last;
  }

  // Expanded nodes of a resumed graph to expand again, first: they lost an arc to a dropped state, or
  // an arc that does not hold on this build (restore with dropStale), or a run cut them short before.
  std::vector<int> redo = {};
  size_t droppedStates = 0;  // by restore (dropStale)
  std::vector<int> roadmapFailed = {};  // the nodes regionOf's last roadmaps did not reach

  // A partial graph's states and arcs, with its unexpanded nodes queued again in id order, as they
  // were. Each state's regions and DOF come from analyse() at its pose (pure, so as first computed).
  // A pose that no longer holds its CF (another scene, changed geometry, or an oracle that now reads
  // a contact within the tolerance differently) is refused; with dropStale such a state is dropped
  // with its arcs, as is every arc one of whose poses holds neither end's CF, and the expanded nodes
  // at either end of those arcs are expanded again, so that what the dropped part held is searched
  // for afresh.
  void restore(const ContactGraph& partial, const ResumeOptions& options) {
    const long done = std::clamp(partial.stats.expanded >= 0 ? partial.stats.expanded : inferredExpanded(partial), 0L,
                                 long(partial.states.size()));
    g.notes = partial.notes;
    g.stats.hypothesized = partial.stats.hypothesized;
    g.stats.completionRound = partial.stats.completionRound;  // kept should this run stop before completion
    g.stats.completionRoundsDone = partial.stats.completionRoundsDone;
    g.stats.completionRoundsSamples = partial.stats.completionRoundsSamples;
    g.stats.completionConverged = partial.stats.completionConverged;
    std::vector<int> newId(partial.states.size(), -1);
    long kept = 0, keptDone = 0;
    for (const GraphState& saved : partial.states) {
      const Analysis an = analyse(m, saved.pose);
      if (an.penetration || !(an.cf == saved.cf)) {
        const std::string why = "state " + std::to_string(saved.id) + " " + saved.cf.text(m.a(), m.b()) + ": its pose " +
                                (an.penetration ? "penetrates" : "holds " + an.cf.text(m.a(), m.b())) + " here";
        if (!options.dropStale)
          throw std::invalid_argument(why + "; resume only with the scene and code that wrote the graph, or drop such states (--drop-stale)");
        g.notes.push_back("resume dropped " + why);
        continue;
      }
      GraphState s = saved;
      s.id = int(g.states.size());
      s.regions = an.regions;
      s.dof = manifoldDof(m, s.cf, s.pose, &an);
      newId[saved.id] = s.id;
      g.states.push_back(s);
      ++kept;
      if (saved.id < done) ++keptDone;
    }
    // Both ends of a lost arc: an arc is stored once (from the node that found it) though either
    // end's expansion may have found it, and the search from one end can fail where the other's works.
    auto queueAgain = [&](int savedId) {
      if (savedId < done && newId[savedId] >= 0 && std::find(redo.begin(), redo.end(), newId[savedId]) == redo.end())
        redo.push_back(newId[savedId]);
    };
    for (int savedId : partial.stats.expandAgain) queueAgain(savedId);  // an earlier resume's, cut short
    long withDroppedEnd = 0, notHolding = 0;
    for (const GraphArc& saved : partial.arcs) {
      GraphArc arc = saved;
      arc.from = newId[saved.from], arc.to = newId[saved.to];
      if (arc.from < 0 || arc.to < 0) {
        ++withDroppedEnd;
        queueAgain(saved.from), queueAgain(saved.to);
        continue;
      }
      if (options.dropStale) {
        if (const std::string why = arcFailure(m, g, arc); !why.empty()) {
          // arcFailure names the new ids; the notes name states as saved.
          const std::string ids = "arc " + std::to_string(saved.from) + "-" + std::to_string(saved.to);
          g.notes.push_back("resume dropped " + ids + why.substr(why.find(" pose")));
          ++notHolding;
          queueAgain(saved.from), queueAgain(saved.to);
          continue;
        }
      }
      g.arcs.push_back(std::move(arc));
    }
    for (const ApartPair& p : partial.apart)
      if (p.a >= 0 && p.b >= 0 && size_t(std::max(p.a, p.b)) < newId.size() && newId[size_t(p.a)] >= 0 && newId[size_t(p.b)] >= 0)
        g.noteApart(newId[size_t(p.a)], newId[size_t(p.b)], p.budget);
    droppedStates = partial.states.size() - size_t(kept);
    joinRestored(keptDone);
    std::sort(redo.begin(), redo.end());
    for (int i : redo) pool->submit(g.states[i], hypothesiseLN(g.states[i].cf, m.a(), m.b()));
    for (GraphState& s : g.states) {
      queue.push_back(s.id);
      if (s.id >= keptDone) pool->submit(s, hypothesiseLN(s.cf, m.a(), m.b()));
    }
    head = size_t(keptDone);
    g.stats.expanded = keptDone;
    std::string note = "resumed with " + std::to_string(done) + " of " + std::to_string(partial.states.size()) + " nodes expanded";
    if (kept < long(partial.states.size()) || withDroppedEnd + notHolding > 0)
      note += "; dropped " + std::to_string(partial.states.size() - kept) + " states that do not hold here, the " +
              std::to_string(withDroppedEnd) + " arcs to them, and " + std::to_string(notHolding) + " arcs that do not hold here";
    if (!redo.empty()) {
      std::string nodes;
      for (int i : redo) nodes += (nodes.empty() ? "" : ", ") + std::to_string(i);
      note += "; expanding again node(s) " + nodes + " (new ids)";
    }
    g.notes.push_back(note);
  }

  // A resumed graph's nodes of one CF that the roadmap connects are joined before the run goes on
  // (an older build's Alg. 1 did not ask it; a cancel may have cut its tests short). The expanded
  // nodes stay the first ids (a node joins an earlier one, and FIFO expanded that one first); the
  // nodes to expand again are re-pointed at the node they are now part of.
  void joinRestored(long& keptDone) {
    if (params.joinBudget <= 0 || joinCandidates(g) == 0) return;
    const JoinSummary j = joinRegions(m, g, settings.step, params.joinBudget, settings.cancel);
    g.notes.push_back("join: " + std::to_string(j.pairsTested) + " pairs of nodes of one CF tested, " +
                      std::to_string(j.nodesJoined) + " nodes joined" + (j.cancelled ? " (cancelled)" : "") +
                      (j.pairsKnownApart > 0 ? ", " + std::to_string(j.pairsKnownApart) + " pairs known apart not tested again" : ""));
    if (j.nodesJoined == 0) return;
    long done = 0;
    for (long old = 0; old < keptDone; ++old) done += j.stands[size_t(old)];
    keptDone = done;
    for (int& i : redo) i = j.newId[size_t(i)];
    std::sort(redo.begin(), redo.end());
    redo.erase(std::unique(redo.begin(), redo.end()), redo.end());
  }

  // The nodes restore chose to expand again, before the queue goes on. A cancel leaves the ones not
  // done in stats.expandAgain, so that a later resume expands them first.
  void expandAgain() {
    for (size_t k = 0; k < redo.size(); ++k) {
      if (!expand(redo[k], g.states[size_t(redo[k])].graph)) {
        g.stats.expandAgain.assign(redo.begin() + long(k), redo.end());
        return;
      }
      report();
    }
  }

  ContactGraph finish(int nextGraphIndex, long priorCalls, double priorSeconds, int resumeRound = 0, int firstRound = 1) {
    completeFromAudit(nextGraphIndex, resumeRound, firstRound);
    if (!cancelled()) g.stats.completionRound = 0;
    g.partial = cancelled();
    g.stats.cancelled = cancelled();
    g.stats.valid = long(g.states.size());
    g.stats.analyseCalls = priorCalls + long(m.analyseCalls.load() - callsAtStart);
    g.stats.seconds = priorSeconds + elapsed();
    pool.reset();  // joins the workers before g leaves
    return g;
  }

  ContactGraph run(const std::vector<SeedState>& seeds) {
    prepare();
    // The first seed is always added, however early a cancel comes: a partial graph holds at least the
    // state it was asked to grow from (the cancel-anywhere test found a run cancelled before the loop
    // began, under ASan's timing, that returned no state at all).
    for (size_t k = 0; k < seeds.size() && (k == 0 || !cancelled()); ++k) growFrom(seeds[k], int(k));
    return finish(int(seeds.size()), 0, 0);
  }

  // The queue first, as the interrupted run would have gone on (its states' LN graph index), then the
  // seeds in turn (each already grown from merges into its node), then completion.
  ContactGraph resume(const ContactGraph& partial, const std::vector<SeedState>& seeds, const ResumeOptions& options) {
    prepare();
    restore(partial, options);
    expandAgain();
    runQueue(g.states.empty() ? 0 : g.states.back().graph);
    for (size_t k = 0; k < seeds.size() && !cancelled(); ++k) growFrom(seeds[k], int(k));
    int nextGraphIndex = int(seeds.size());
    for (const GraphState& s : g.states) nextGraphIndex = std::max(nextGraphIndex, s.graph + 1);
    return finish(nextGraphIndex, partial.stats.analyseCalls, partial.stats.seconds, partial.stats.completionRound,
                  firstCompletionRound(partial));
  }

  // Where a resumed graph's completion goes on. A finished graph whose completion rounds ran with
  // these completion samples goes on after them (their samples would find what they found: seeded
  // already), or runs none when the last found nothing; a graph that lost states here (dropStale),
  // or was completed with other samples or not at all, starts at round 1.
  int firstCompletionRound(const ContactGraph& partial) {
    if (partial.partial || params.completionSamples <= 0 || partial.stats.completionRoundsDone <= 0) return 1;
    if (droppedStates > 0 || partial.stats.completionRoundsSamples != params.completionSamples) {
      g.notes.push_back("completion starts again at round 1: the resumed graph's rounds " +
                        std::string(droppedStates > 0 ? "had states dropped here" : "took other completion samples"));
      return 1;
    }
    const int done = partial.stats.completionRoundsDone;
    if (partial.stats.completionConverged) {
      g.notes.push_back("completion not run again: the resumed graph's round " + std::to_string(done) + " found nothing missing");
      return params.completionRounds + 1;
    }
    if (done < params.completionRounds) g.notes.push_back("completion goes on at round " + std::to_string(done + 1));
    return done + 1;
  }
};

}  // namespace

ContactGraph generateGraph(const ContactModel& model, const std::vector<SeedState>& seeds, const GenerationParameters& params,
                           GenerationControl* control) {
  Generation gen{model, params, control, {}, {}, {}, {}};
  return gen.run(seeds);
}

ContactGraph resumeGraph(const ContactModel& model, const ContactGraph& partial, const std::vector<SeedState>& seeds,
                         const GenerationParameters& params, GenerationControl* control, const ResumeOptions& options) {
  Generation gen{model, params, control, {}, {}, {}, {}};
  return gen.resume(partial, seeds, options);
}

}  // namespace catlas
