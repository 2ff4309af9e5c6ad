#include "graph/region_join.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>

#include "motion/cf_roadmap.h"

namespace catlas {
namespace {

bool isCancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(); }

// The roadmap's random seed for a pair: from the two poses' bits (FNV-1a), so that a pair gets the
// same roadmap whatever the ids (a join cancelled halfway renumbers them before a resume joins on).
std::uint32_t pairSeed(const Pose& a, const Pose& b) {
  std::uint64_t h = 1469598103934665603ull;
  for (const Pose* p : {&a, &b})
    for (int k = 0; k < 16; ++k) {
      const double v = p->matrix()(k / 4, k % 4);
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      for (int byte = 0; byte < 8; ++byte) h = (h ^ ((bits >> (8 * byte)) & 0xff)) * 1099511628211ull;
    }
  return std::uint32_t(h ^ (h >> 32));
}

// Keeps the standing nodes under their new ids and re-ends every arc at the node its end joined; an
// arc's motion then runs on from (or back to) that node's pose along the joining path, so that it
// still goes from its from-state's pose to its to-state's. path[j]: from node into[j]'s first step to
// j's pose; newId: JoinSummary::newId.
void mergeInto(ContactGraph& g, const std::vector<int>& into, const std::vector<int>& newId,
               const std::vector<std::vector<Pose>>& path) {
  const std::vector<GraphState> old = std::move(g.states);
  g.states.clear();
  for (const GraphState& s : old) {
    if (into[size_t(s.id)] != s.id) continue;
    g.states.push_back(s);
    g.states.back().id = newId[size_t(s.id)];
  }
  for (const GraphState& s : old)
    if (into[size_t(s.id)] != s.id && s.seed) g.states[size_t(newId[size_t(s.id)])].seed = true;
  std::vector<GraphArc> arcs = std::move(g.arcs);
  g.arcs.clear();
  for (GraphArc& arc : arcs) {
    const int from = into[size_t(arc.from)], to = into[size_t(arc.to)];
    if (from != arc.from) {
      const std::vector<Pose>& lead = path[size_t(arc.from)];
      arc.poses.insert(arc.poses.begin(), lead.begin(), lead.end());
    }
    if (to != arc.to) {
      // The arc ends at the joined node's pose, the path's last: back along the path from before it.
      const std::vector<Pose>& lead = path[size_t(arc.to)];
      if (!lead.empty()) arc.poses.insert(arc.poses.end(), lead.rbegin() + 1, lead.rend());
      arc.poses.push_back(old[size_t(to)].pose);
    }
    arc.from = newId[size_t(from)], arc.to = newId[size_t(to)];
    if (arc.from == arc.to || g.hasArc(arc.from, arc.to)) continue;
    g.arcs.push_back(std::move(arc));
  }
}

}  // namespace

void renumberApart(ContactGraph& g, const JoinSummary& j) {
  // A pair with a joined end no longer says anything: its node is now part of another's region.
  std::vector<ApartPair> kept;
  for (const ApartPair& p : g.apart)
    if (size_t(std::max(p.a, p.b)) < j.stands.size() && j.stands[size_t(p.a)] && j.stands[size_t(p.b)])
      kept.push_back({std::min(j.newId[size_t(p.a)], j.newId[size_t(p.b)]), std::max(j.newId[size_t(p.a)], j.newId[size_t(p.b)]), p.budget});
  g.apart = std::move(kept);
}

bool roadmapJoins(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA, const Pose& b,
                  const Analysis& anB, const StepSize& step, int budget, const std::atomic<bool>* cancel, std::vector<Pose>* path) {
  RoadmapBudget rb;
  rb.steps = budget;
  rb.seed = pairSeed(a, b);
  return cfConnectedByRoadmap(m, cf, a, anA, b, anB, step, rb, cancel, path);
}

int joinCandidates(const ContactGraph& g) {
  std::map<ContactFormation, int> withFreedom;
  int count = 0;
  for (const GraphState& s : g.states)
    if (s.dof > 0 && withFreedom[s.cf]++ > 0) ++count;
  return count;
}

JoinSummary joinRegions(const ContactModel& m, ContactGraph& g, const StepSize& step, int budget,
                        const std::atomic<bool>* cancel) {
  JoinSummary out;
  std::vector<int> into(g.states.size());
  std::iota(into.begin(), into.end(), 0);
  std::vector<std::vector<Pose>> path(g.states.size());
  std::map<ContactFormation, std::vector<int>> standing;  // per CF: the nodes not joined to an earlier one
  for (const GraphState& s : g.states) {
    std::vector<int>& alone = standing[s.cf];
    if (s.dof > 0 && budget > 0) {
      const Analysis an = analyse(m, s.pose);
      for (int r : alone) {
        const GraphState& rep = g.states[size_t(r)];
        if (rep.dof == 0) continue;
        if (isCancelled(cancel)) break;
        if (g.knownApart(r, s.id, budget)) {
          ++out.pairsKnownApart;
          continue;
        }
        ++out.pairsTested;
        std::vector<Pose>& way = path[size_t(s.id)];
        if (!roadmapJoins(m, s.cf, rep.pose, analyse(m, rep.pose), s.pose, an, step, budget, cancel, &way)) {
          if (!isCancelled(cancel)) g.noteApart(r, s.id, budget);
          continue;
        }
        into[size_t(s.id)] = r;
        ++out.nodesJoined;
        g.notes.push_back("joined node " + std::to_string(s.id) + " into node " + std::to_string(r) + " " + s.cf.text(m.a(), m.b()) +
                          ": a compliant path of " + std::to_string(way.size()) + " poses between them (ids as before the join)");
        break;
      }
    }
    if (isCancelled(cancel)) {
      out.cancelled = true;
      break;
    }
    if (into[size_t(s.id)] == s.id) alone.push_back(s.id);
  }
  out.stands.assign(g.states.size(), 0);
  out.newId.assign(g.states.size(), -1);
  int next = 0;
  for (size_t k = 0; k < g.states.size(); ++k)
    if (into[k] == int(k)) out.stands[k] = 1, out.newId[k] = next++;
  for (size_t k = 0; k < g.states.size(); ++k) out.newId[k] = out.newId[size_t(into[k])];
  if (out.nodesJoined > 0) mergeInto(g, into, out.newId, path);
  renumberApart(g, out);
  g.stats.valid = long(g.states.size());
  return out;
}

}  // namespace catlas
