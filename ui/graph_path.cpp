#include "graph_path.h"

#include <algorithm>
#include <deque>
#include <tuple>

namespace catlas::ui {
namespace {

const GraphState* stateById(const ContactGraph& g, int id) {
  for (const GraphState& s : g.states)
    if (s.id == id) return &s;
  return nullptr;
}

struct Step {
  int previous = -1;  // state id we came from; -1 for the start and unvisited
  int arc = -1;
  bool reversed = false;
  bool visited = false;
};

// Adjacency in arc order: for each state id, (arc index, neighbour, reversed).
std::vector<std::vector<std::tuple<int, int, bool>>> adjacency(const ContactGraph& g, int maxId) {
  std::vector<std::vector<std::tuple<int, int, bool>>> next(size_t(maxId) + 1);
  for (size_t i = 0; i < g.arcs.size(); ++i) {
    const GraphArc& a = g.arcs[i];
    if (a.from < 0 || a.to < 0 || a.from > maxId || a.to > maxId) continue;  // malformed: ignore
    next[size_t(a.from)].emplace_back(int(i), a.to, false);
    next[size_t(a.to)].emplace_back(int(i), a.from, true);
  }
  return next;
}

}  // namespace

std::optional<GraphPath> shortestPath(const ContactGraph& graph, int start, int goal) {
  if (!stateById(graph, start) || !stateById(graph, goal)) return std::nullopt;
  int maxId = 0;
  for (const GraphState& s : graph.states) maxId = std::max(maxId, s.id);
  const auto next = adjacency(graph, maxId);
  std::vector<Step> steps(size_t(maxId) + 1);
  std::deque<int> queue{start};
  steps[size_t(start)].visited = true;
  while (!queue.empty() && !steps[size_t(goal)].visited) {
    const int at = queue.front();
    queue.pop_front();
    for (const auto& [arc, to, reversed] : next[size_t(at)]) {
      if (steps[size_t(to)].visited) continue;
      steps[size_t(to)] = {at, arc, reversed, true};
      queue.push_back(to);
    }
  }
  if (!steps[size_t(goal)].visited) return std::nullopt;
  GraphPath path;
  for (int at = goal; at != start; at = steps[size_t(at)].previous) {
    path.states.insert(path.states.begin(), at);
    path.arcs.insert(path.arcs.begin(), steps[size_t(at)].arc);
    path.reversed.insert(path.reversed.begin(), steps[size_t(at)].reversed);
  }
  path.states.insert(path.states.begin(), start);
  return path;
}

std::vector<Pose> arcMotion(const ContactGraph& graph, int arcIndex, bool reversed) {
  if (arcIndex < 0 || arcIndex >= int(graph.arcs.size())) return {};
  const GraphArc& arc = graph.arcs[size_t(arcIndex)];
  std::vector<Pose> poses = arc.poses;
  if (poses.empty()) {
    const GraphState* from = stateById(graph, arc.from);
    const GraphState* to = stateById(graph, arc.to);
    if (from) poses.push_back(from->pose);
    if (to) poses.push_back(to->pose);
  }
  if (reversed) std::reverse(poses.begin(), poses.end());
  return poses;
}

PathMotion pathMotion(const ContactGraph& graph, const GraphPath& path) {
  PathMotion m;
  for (size_t i = 0; i < path.arcs.size(); ++i) {
    std::vector<Pose> poses = arcMotion(graph, path.arcs[i], path.reversed[i]);
    // Consecutive arcs meet at a state whose pose ends one motion and starts the next: keep one copy.
    size_t first = 0;
    if (!m.poses.empty() && !poses.empty() && m.poses.back().isApprox(poses.front(), 1e-12)) first = 1;
    m.arcStarts.push_back(int(m.poses.size()) - int(first));
    m.poses.insert(m.poses.end(), poses.begin() + long(first), poses.end());
  }
  return m;
}

}  // namespace catlas::ui
