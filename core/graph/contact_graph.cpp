#include "graph/contact_graph.h"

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

}  // namespace catlas
