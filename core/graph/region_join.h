#pragma once
// Joining nodes of one CF that are one CF-connected region (Alg. 1's several nodes per CF). Alg. 1
// adds a node for a configuration of an existing CF when no compliant motion to that CF's nodes is
// found; the straight, traced and screw ways of cfConnected miss many (a body swinging into B on the
// straight way: Example 2's contacts round the dish), and the generator asks the roadmap
// (cf_roadmap.h) where they fail. A graph an older build grew, or a run cut short, may still hold
// such nodes: a resume joins them first (ln_graph.cpp). 0-DOF nodes are isolated configurations and
// stay apart.
#include <atomic>

#include "graph/contact_graph.h"
#include "motion/compliant_motion.h"

namespace catlas {

struct JoinSummary {
  int pairsTested = 0;
  int pairsKnownApart = 0;  // skipped: a roadmap of at least this budget failed before (ContactGraph::apart)
  int nodesJoined = 0;  // nodes merged into a lower-numbered node of their CF
  bool cancelled = false;
  // Per node as it was: its id now (a joined node: the id of the node it joined), and whether it
  // stands on its own.
  std::vector<int> newId;
  std::vector<char> stands;
};

// The roadmap between two configurations of cf (a an existing node's, b the other), with at most
// `budget` analyse() calls and its random targets seeded by the two poses: the same pair, the same
// answer, whoever asks (Alg. 1 as a node is added, or a resume's join). *path as
// cfConnectedByRoadmap's: from a's first step to b.
bool roadmapJoins(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA, const Pose& b,
                  const Analysis& anB, const StepSize& step, int budget, const std::atomic<bool>* cancel, std::vector<Pose>* path);

// Nodes with freedom whose CF an earlier node with freedom has: what joinRegions would test.
int joinCandidates(const ContactGraph& g);

// Tests each node against the earlier nodes of its CF still standing on their own (each the lowest id
// of what it joined), with a roadmap of `budget` analyse() calls per pair, and merges the connected
// ones into the lower id: ids renumbered in order, arcs re-ended (an arc between two merged nodes,
// or a second arc between the same two nodes, dropped), seed flags joined. Deterministic: each
// pair's roadmap is seeded by the two poses. A note per join. Cancelled: the joins found so far are
// made, the rest not tested.
// A pair the graph knows apart at this budget or more is not tested again (the same roadmap would
// fail again); each pair that fails is recorded so (not one a cancel cut short).
JoinSummary joinRegions(const ContactModel& m, ContactGraph& g, const StepSize& step, int budget,
                        const std::atomic<bool>* cancel = nullptr);

// g.apart after a join: the pairs of nodes still standing, under their new ids (j.newId).
void renumberApart(ContactGraph& g, const JoinSummary& j);

}  // namespace catlas
