#pragma once
// The topological filter of App. A: which principal contacts a pair of elements can form at all,
// judged only from the elements' kinds and App. A classes (no geometry, no pose). The hypothesis step
// (Sec. 4.2) uses it so that it never proposes a PC that no configuration can realise. Besides the
// eleven rules of App. A it applies the type restrictions of Sec. 3.1 (which elements can form a line
// or a plane contact), which App. A's rules alone do not fully imply.
#include <string>
#include <vector>

#include "contact/contact_formation.h"
#include "contact/principal_contact.h"
#include "topology/object.h"

namespace catlas {

// True when element ea of a and element eb of b can form a PC of type t. Otherwise false, and
// *whyNot (when given) gets the PC's text and the first rule it breaks, in the paper's words, e.g.
// "eA0-L-fB0: no PC with a curved edge can be a line contact (App. A)".
bool topologicallyPossible(const Object& a, ElementRef ea, const Object& b, ElementRef eb, ContactType t,
                           std::string* whyNot = nullptr);

// The types (in the order P, L, PL) that ea and eb can form; empty when they can form no PC.
std::vector<ContactType> possibleTypes(const Object& a, ElementRef ea, const Object& b, ElementRef eb);

// True when every PC of cf is topologically possible; otherwise *whyNot explains the first one that
// is not (in the CF's stored order).
bool possibleContactFormation(const ContactFormation& cf, const Object& a, const Object& b,
                              std::string* whyNot = nullptr);

}  // namespace catlas
