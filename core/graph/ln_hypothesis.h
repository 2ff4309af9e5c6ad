#pragma once
// Hypothesising locally-defined neighbour (LN) CFs (Sec. 4.2, Theorems 3.1-3.2):
//  - the neighbouring PCs of a PC: the same elements with another type, or one or both elements moved
//    to an adjacent element (Def. 2.3), any type; each filtered by App. A;
//  - for a single-PC CF: change the PC to a neighbour;
//  - for card >= 2: action set 1 keeps some occurrences and changes the others (at least one of
//    each); action set 2 keeps some and removes the others (at least one of each).
#include <vector>

#include "contact/contact_formation.h"

namespace catlas {

std::vector<PrincipalContact> neighbouringPCs(const PrincipalContact& pc, const Object& a, const Object& b);

struct Hypothesis {
  ContactFormation cf;
  bool removal = false;       // action set 2 (or: nothing changed, only removed)
  ContactFormation kept;      // the occurrences kept unchanged
  std::vector<PrincipalContact> changedFrom, changedTo;  // action set 1: which PC became which
};

// Distinct hypotheses in a deterministic order (by CF).
std::vector<Hypothesis> hypothesiseLN(const ContactFormation& cf, const Object& a, const Object& b);

}  // namespace catlas
