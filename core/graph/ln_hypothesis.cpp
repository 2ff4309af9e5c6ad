#include "graph/ln_hypothesis.h"

#include <algorithm>
#include <map>

#include "contact/appendix_a.h"

namespace catlas {
namespace {

// The element itself and its adjacent elements (Def. 2.3).
std::vector<ElementRef> sameOrAdjacent(const Object& o, const ElementRef& e) {
  std::vector<ElementRef> out{e};
  for (const ElementRef& r : o.adjacentElements(e)) out.push_back(r);
  return out;
}

}  // namespace

std::vector<PrincipalContact> neighbouringPCs(const PrincipalContact& pc, const Object& a, const Object& b) {
  std::vector<PrincipalContact> out;
  // Sec. 4.2: a neighbouring PC changes the type, or alpha_A, or alpha_B to an adjacent element (with
  // the types App. A allows there) -- one of the two elements at a time, never both at once.
  for (const ElementRef& ea : sameOrAdjacent(a, pc.a))
    for (const ElementRef& eb : sameOrAdjacent(b, pc.b)) {
      if (!(ea == pc.a) && !(eb == pc.b)) continue;
      for (ContactType t : possibleTypes(a, ea, b, eb)) {
        const PrincipalContact n{ea, eb, t};
        if (n == pc) continue;
        out.push_back(n);
      }
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Hypothesis> hypothesiseLN(const ContactFormation& cf, const Object& a, const Object& b) {
  // Occurrences, one per unit of multiplicity.
  std::vector<PrincipalContact> occ;
  for (const auto& [pc, n] : cf.entries())
    for (int k = 0; k < n; ++k) occ.push_back(pc);
  std::map<PrincipalContact, std::vector<PrincipalContact>> neighbours;
  for (const PrincipalContact& pc : occ)
    if (!neighbours.count(pc)) neighbours[pc] = neighbouringPCs(pc, a, b);
  std::map<ContactFormation, Hypothesis> found;
  const int n = int(occ.size());
  auto record = [&](Hypothesis h) {
    if (h.cf == cf || h.cf.empty()) return;
    std::string why;
    if (!possibleContactFormation(h.cf, a, b, &why)) return;
    found.emplace(h.cf, std::move(h));  // keeps the first way found (deterministic order)
  };
  if (n == 1) {
    for (const PrincipalContact& to : neighbours[occ[0]]) {
      Hypothesis h;
      h.cf.add(to);
      h.changedFrom = {occ[0]};
      h.changedTo = {to};
      record(h);
    }
  } else {
    // Each occurrence is kept (0), changed (1) or removed (2); set 1 mixes 0 and 1, set 2 mixes 0 and 2.
    for (int set = 1; set <= 2; ++set)
      for (int mask = 1; mask < (1 << n) - 1; ++mask) {  // bit set: this occurrence acts (changes/removed)
        ContactFormation kept;
        std::vector<int> acting;
        for (int k = 0; k < n; ++k) {
          if (mask & (1 << k)) acting.push_back(k);
          else kept.add(occ[k]);
        }
        if (set == 2) {
          Hypothesis h;
          h.cf = kept, h.kept = kept, h.removal = true;
          record(h);
          continue;
        }
        // Every combination of neighbours for the changing occurrences.
        std::vector<size_t> pick(acting.size(), 0);
        for (;;) {
          Hypothesis h;
          h.cf = kept, h.kept = kept;
          bool ok = true;
          for (size_t i = 0; i < acting.size(); ++i) {
            const auto& nb = neighbours[occ[acting[i]]];
            if (nb.empty()) { ok = false; break; }
            h.cf.add(nb[pick[i]]);
            h.changedFrom.push_back(occ[acting[i]]);
            h.changedTo.push_back(nb[pick[i]]);
          }
          if (ok) record(h);
          size_t i = 0;
          for (; i < acting.size(); ++i) {
            if (++pick[i] < neighbours[occ[acting[i]]].size()) break;
            pick[i] = 0;
          }
          if (i == acting.size() || !ok) break;
        }
      }
  }
  std::vector<Hypothesis> out;
  for (auto& [k, h] : found) out.push_back(std::move(h));
  return out;
}

}  // namespace catlas
