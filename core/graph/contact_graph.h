#pragma once
// The contact state graph (Sec. 3.5): nodes are contact states <CF, C> (a CF and a representative pose
// of one CF-connected region; several nodes may share a CF), arcs are neighbouring transitions with
// the compliant motion that realises them (a list of poses the GUI animates and verify replays).
#include <map>
#include <string>
#include <vector>

#include "contact/analyse.h"
#include "contact/contact_formation.h"
#include "contact/pose.h"

namespace catlas {

struct GraphState {
  int id = -1;
  ContactFormation cf;
  Pose pose = Pose::Identity();         // representative configuration, A in B's frame
  std::vector<ContactRegion> regions;   // analyse() at pose
  int dof = 0;                          // the CF's manifold's dimension at pose (manifoldDof)
  bool seed = false;
  int graph = 0;                        // which LN graph (seed) found it first
  // analyse() at pose as recorded (CF and regions), a hint for the projections that start there.
  Analysis analysis() const {
    Analysis a;
    a.cf = cf;
    a.regions = regions;
    return a;
  }
};

struct GraphArc {
  int from = -1, to = -1;
  std::string motion;                   // e.g. "slidingA+rotation", "remove", "obstacle-trace"
  std::vector<Pose> poses;              // the transition motion, from's pose to to's pose
  std::string search;                   // which search found it (TransitionResult::search), for hand-checking
};

struct GenerationParameters {
  double angularStep = 3.14159265358979323846 / 24;  // radians (paper: pi/24)
  double parametricStep = 1.0 / 25;                  // fraction of a face's parameter range (paper: 1/25)
  std::map<std::string, double> faceParametric;      // per-face overrides
  std::map<std::string, double> faceAngular;
  double tolerance = 2e-5;                           // contact tolerance, relative to the objects' size
  int M = 4;                                         // Alg. 2: re-encounters of the first obstacle
  int N = 400;                                       // Alg. 2: collisions with one obstacle only
  int threads = 0;                                   // 0: all cores
  // Audit-guided completion (Sec. 4's several seeds, found by sampling): after the given seeds, up to
  // completionRounds rounds of completionSamples random contact configurations; every sampled CF the
  // graph lacks becomes a seed at its sampled pose. 0 samples: off (the paper's LN graph alone).
  int completionSamples = 0;
  int completionRounds = 3;
  // And each round's sampled CFs settled that many times each, every configuration on the way
  // counted (audit --settle): thin CFs of several PCs lie there. 0: first contacts only (the
  // graphs written before settling).
  int completionSettles = 0;
  // Changes of several PCs at once from a state with >= 2 DOF: also search finite keep motions
  // (TransitionSettings::multiChangeMotions; off: at C_i and by pivot rotations only).
  bool multiChangeMotions = false;
  // Contacts met on the way become states: where a keep motion for a change is blocked by a further
  // contact (CF_i and one or more new PCs, nothing penetrating), that configuration is a state of
  // its own, neighbouring CF_i (the motion holds CF_i up to the step that makes the new contact). The paper's hypotheses never add a PC, so such states (the lens wedged in the dish with
  // its rim on the bottom as well) are otherwise reached only from seeds. Off: the paper's LN graph.
  bool metContacts = false;
  // The roadmap that tells whether two configurations of one CF are one CF-connected region, where
  // Alg. 1's own test (straight way, tracing, screw) fails: at most this many compliant steps (each
  // at most one analyse() call) per pair; a resumed graph's nodes of one CF are joined by it first
  // (region_join.h). 0: off (Alg. 1's nodes as its own test leaves them).
  int joinBudget = 3000;
};

struct GenerationStats {
  long hypothesized = 0;  // LN CFs hypothesised (Sec. 4.2), over all nodes
  long valid = 0;         // states in the graph
  long analyseCalls = 0;
  double seconds = 0;
  bool cancelled = false;
  // Nodes whose expansion finished: the queue is FIFO over ids, so these are states 0 .. expanded-1
  // (a run cancelled inside an expansion leaves that node out). -1: not recorded (files written before
  // it was); a resumed run then infers it from the arcs (resumeGraph).
  long expanded = -1;
  // The last completion round whose sampling found CFs missing, when the run was cancelled before
  // completion ended (0: none, or a finished run): a resumed run's completion starts there.
  int completionRound = 0;
  // Completion rounds whose sampling and seeding finished (the last one's number), with the
  // completion samples they took, and whether the last of them found nothing missing (completion
  // converged). A resume of a finished graph with the same completion samples goes on after them
  // (or runs none when converged) instead of sampling the same rounds again.
  int completionRoundsDone = 0;
  int completionRoundsSamples = 0;
  bool completionConverged = false;
  // Expanded nodes a resume was to expand again (restore with dropStale) that a cancel left undone:
  // the next resume expands them first.
  std::vector<int> expandAgain;
};

// Two nodes of one CF (a < b) that a roadmap of `budget` steps did not join. The roadmap is seeded by
// the two poses, so the same pair with the same or a smaller budget fails again: a resume's join
// skips it (region_join.h) instead of spending the budget once more.
struct ApartPair {
  int a = -1, b = -1;
  int budget = 0;
};

struct ContactGraph {
  std::vector<GraphState> states;
  std::vector<GraphArc> arcs;
  std::vector<ApartPair> apart;
  GenerationParameters parameters;
  GenerationStats stats;
  bool partial = false;  // cancelled before the queue emptied
  std::vector<std::string> notes;  // e.g. a seed that could not be realised

  int findState(const ContactFormation& cf) const;  // first state with this CF, or -1
  bool hasArc(int a, int b) const;
  // Whether a roadmap of at least `budget` steps failed between nodes a and b; noteApart records one.
  bool knownApart(int a, int b, int budget) const;
  void noteApart(int a, int b, int budget);
};

}  // namespace catlas
