#pragma once
// Contact formations (Def. 3.3): a multiset of principal contacts, CF = {(PC_1,n_1), ..., (PC_m,n_m)}
// with n_i >= 1, and card(CF) = n_1 + ... + n_m. Written {(fA0-P-fB0,1),(fA1-P-fB0,1)}; {} is empty.
#include <string>
#include <utility>
#include <vector>

#include "contact/principal_contact.h"

namespace catlas {

// Canonical forms, and why there are two orders:
//  - Stored order: entries are kept sorted by PrincipalContact's own order (element kind and index,
//    then type). That order needs no Object, so a CF is a plain value: equality, ordering and use as a
//    map key (graph nodes) work without the objects at hand, and two equal multisets are always equal
//    element by element.
//  - Printed order: text() sorts the entries by (A element name, type text, B element name), each
//    compared as a plain byte string ("fA10" < "fA2", "L" < "P" < "PL"). Element names come from
//    the object files, so this order needs the objects. Equal CFs therefore print equally, and the
//    text of a CF does not depend on the order in which its PCs were found or typed.
class ContactFormation {
 public:
  using Entry = std::pair<PrincipalContact, int>;  // a PC and its multiplicity (>= 1)

  ContactFormation() = default;

  // Adds n >= 1 occurrences of pc; throws std::invalid_argument for n < 1.
  void add(const PrincipalContact& pc, int n = 1);
  // Removes n >= 1 occurrences of pc (the entry goes when its count reaches 0). Throws
  // std::invalid_argument when n < 1 or when the CF holds fewer than n: that is a caller's bug.
  void remove(const PrincipalContact& pc, int n = 1);
  // Removes every occurrence of pc; no effect when pc is absent.
  void removeAll(const PrincipalContact& pc);

  int count(const PrincipalContact& pc) const;  // 0 when absent
  bool contains(const PrincipalContact& pc) const { return count(pc) > 0; }
  int card() const;                                                 // sum of multiplicities
  int distinctCount() const { return int(entries_.size()); }       // number of different PCs
  bool empty() const { return entries_.empty(); }

  // In stored order (see above).
  const std::vector<Entry>& entries() const { return entries_; }
  // In printed order (see above).
  std::vector<Entry> entriesInTextOrder(const Object& a, const Object& b) const;

  // E.g. "{(fA0-P-fB0,1),(fA1-P-fB0,1)}"; "{}" for the empty CF.
  std::string text(const Object& a, const Object& b) const;

  bool operator==(const ContactFormation&) const = default;
  auto operator<=>(const ContactFormation&) const = default;

 private:
  std::vector<Entry> entries_;  // sorted by PrincipalContact, counts >= 1
};

// Parses the text form. Whitespace may appear between any two tokens; the same PC listed more than
// once adds up its counts. Throws InputError (file "", line 0, element "CF", formula = text) for
// malformed syntax (with the 1-based character position and what was expected there), an element name
// neither object has, an element of B on the A side or vice versa, a type other than P, L, PL, or a
// count that is not an integer >= 1.
ContactFormation parseContactFormation(const std::string& text, const Object& a, const Object& b);

}  // namespace catlas
