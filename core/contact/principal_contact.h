#pragma once
// Principal contacts (Def. 3.1): a continuous contact region between an element of A and an element of
// B, typed by the region's extent (Sec. 3.1): point P, line L or plane PL. Written fA0-P-fB0.
#include <optional>
#include <string>
#include <string_view>

#include "topology/object.h"

namespace catlas {

// Enumerators in order of the region's dimension. A CF's printed order sorts by the written forms
// instead ("L" < "P" < "PL"), see contact_formation.h.
enum class ContactType { Point, Line, Plane };

// "P", "L" or "PL".
const char* toString(ContactType t);
// The inverse of toString; nullopt for anything else (case-sensitive, as the paper writes them).
std::optional<ContactType> parseContactType(std::string_view text);

// The identity of a PC: the two elements and the contact type. Two PCs with the same identity formed
// in separate regions are one PC with multiplicity 2 in the CF (Def. 3.3).
struct PrincipalContact {
  ElementRef a;  // element of object A (moving)
  ElementRef b;  // element of object B (fixed)
  ContactType type = ContactType::Point;
  bool operator==(const PrincipalContact&) const = default;
  auto operator<=>(const PrincipalContact&) const = default;
};

// Sec. 3.2: an edge-edge PC is "touch" when the two edges' tangent lines are collinear, "cross"
// otherwise. That depends on the pose, not on the elements: the contact analysis computes it for a
// given configuration. It is deliberately not part of PrincipalContact's identity or text, so that
// fA0-P-fB0 names one PC however the edges meet.
enum class EdgeEdgeMode { Touch, Cross };
const char* toString(EdgeEdgeMode m);  // "touch" or "cross"

// True when both elements are edges, i.e. when EdgeEdgeMode applies.
bool isEdgeEdge(const PrincipalContact& pc);

// The PC's text, e.g. "fA0-P-fB0", with a's element names on the left and b's on the right.
std::string pcText(const PrincipalContact& pc, const Object& a, const Object& b);

}  // namespace catlas
