#pragma once
// Planning over a contact state graph: the shortest sequence of transitions between two states by
// breadth-first search over the arcs, each arc usable both ways (a compliant motion can be run
// backwards), and the concatenated motion of such a path for the 3D view to play. Pure graph search:
// no geometry, no Qt widgets.
#include <optional>
#include <vector>

#include "graph/contact_graph.h"

namespace catlas::ui {

struct GraphPath {
  std::vector<int> states;     // start ... goal (state ids)
  std::vector<int> arcs;       // indices into ContactGraph::arcs; arcs[i] joins states[i] and states[i+1]
  std::vector<bool> reversed;  // arc i is traversed from its `to` end to its `from` end
};

// Fewest arcs from start to goal; ties broken by arc order, so the answer is deterministic.
// nullopt when a state id is unknown or goal cannot be reached.
std::optional<GraphPath> shortestPath(const ContactGraph& graph, int start, int goal);

// The poses of one arc in the direction of travel; an arc without recorded poses yields its two
// end states' poses (so playback still shows where it goes).
std::vector<Pose> arcMotion(const ContactGraph& graph, int arcIndex, bool reversed);

// The motions of a path's arcs one after another (the pose shared at each junction kept once), and
// for each arc the index of its first pose in the result.
struct PathMotion {
  std::vector<Pose> poses;
  std::vector<int> arcStarts;
};
PathMotion pathMotion(const ContactGraph& graph, const GraphPath& path);

}  // namespace catlas::ui
