#pragma once
// Joining nodes of one CF that are one CF-connected region (Alg. 1's several nodes per CF, checked
// again once the graph is grown). Alg. 1 adds a node for a configuration of an existing CF when no
// compliant motion to that CF's nodes is found; the straight, traced and screw ways of cfConnected
// miss many (a body swinging into B on the straight way: Example 2's contacts round the dish). The
// roadmap (cf_roadmap.h) searches harder, once per pair, after the run: nodes it connects become
// one, with their arcs. 0-DOF nodes are isolated configurations and stay apart.
#include <atomic>

#include "graph/contact_graph.h"
#include "motion/compliant_motion.h"

namespace catlas {

struct JoinSummary {
  int pairsTested = 0;
  int nodesJoined = 0;  // nodes merged into a lower-numbered node of their CF
  bool cancelled = false;
};

// Tests each node against the earlier nodes of its CF still standing on their own (each the lowest id
// of what it joined), with a roadmap of `budget` analyse() calls per pair, and merges the connected
// ones into the lower id: ids renumbered in order, arcs re-ended (an arc between two merged nodes,
// or a second arc between the same two nodes, dropped), seed flags joined. Deterministic: each
// pair's roadmap is seeded by the two poses. A note per join. Cancelled: the joins found so far are
// made, the rest not tested.
// The roadmap between two configurations of cf (a an existing node's, b the other), with at most
// `budget` analyse() calls and its random targets seeded by the two poses: the same pair, the same
// answer, whoever asks (Alg. 1 as a node is added, or the join after the run). *path as
// cfConnectedByRoadmap's: from a's first step to b.
bool roadmapJoins(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA, const Pose& b,
                  const Analysis& anB, const StepSize& step, int budget, const std::atomic<bool>* cancel, std::vector<Pose>* path);

// Nodes with freedom whose CF an earlier node with freedom has: what joinRegions would test.
int joinCandidates(const ContactGraph& g);

// tested: nodes already tested against every earlier node of their CF by roadmapJoins with this
// budget (Alg. 1 did as it added them): not tested again.
JoinSummary joinRegions(const ContactModel& m, ContactGraph& g, const StepSize& step, int budget,
                        const std::atomic<bool>* cancel = nullptr, const std::vector<char>* tested = nullptr);

}  // namespace catlas
