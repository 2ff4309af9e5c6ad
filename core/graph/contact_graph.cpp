#include "graph/contact_graph.h"

#include <algorithm>

namespace catlas {

int ContactGraph::findState(const ContactFormation& cf) const {
  for (const GraphState& s : states)
    if (s.cf == cf) return s.id;
  return -1;
}

bool ContactGraph::hasArc(int a, int b) const {
  for (const GraphArc& arc : arcs)
    if ((arc.from == a && arc.to == b) || (arc.from == b && arc.to == a)) return true;
  return false;
}

bool ContactGraph::knownApart(int a, int b, int budget) const {
  if (a > b) std::swap(a, b);
  for (const ApartPair& p : apart)
    if (p.a == a && p.b == b && p.budget >= budget) return true;
  return false;
}

void ContactGraph::noteApart(int a, int b, int budget) {
  if (a > b) std::swap(a, b);
  for (ApartPair& p : apart)
    if (p.a == a && p.b == b) {
      p.budget = std::max(p.budget, budget);
      return;
    }
  apart.push_back({a, b, budget});
}

}  // namespace catlas
