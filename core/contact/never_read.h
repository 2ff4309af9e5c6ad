#pragma once
// Contact formations that App. A allows PC by PC but that analyse() reads at no pose, because of what
// the elements are (Def. 3.1 attributes a contact to the element whose interior holds it) or of how
// they meet. A transition search towards one can only fail, after a full search; findTransition
// rejects such hypotheses at once and says why. The hypothesis counts stay App. A's.
//   - Two planar faces in a line contact: a segment inside both faces means their planes cross along
//     it (one face enters the other's solid) or are one plane, and then the faces overlap in an area
//     or meet along an edge of one of them (that edge's line contact).
//   - A vertex in two PCs, or in one PC twice: a vertex is one point; it touches the other object at
//     one point, and that point lies inside one element of it.
//   - A straight edge in a point contact with a straight concave edge: the free space at a point of a
//     concave edge is a wedge narrower than a half-space, and a straight line through a point of its
//     apex stays in it only along the apex (a line contact). Crossing it, the edge enters a face.
// (In Example 3's expansion these were 20 %, 5 % and 2 % of the hypotheses; the last two took 3 %
// and 4 % of the time.)
#include <optional>
#include <string>

#include "contact/contact_formation.h"
#include "topology/object.h"

namespace catlas {

// Why no pose reads cf, naming the PC or element (e.g. "vA3 is in 2 PCs: ..."); nullopt when none of
// the rules above rules it out.
std::optional<std::string> whyNoPoseReads(const ContactFormation& cf, const Object& a, const Object& b);

}  // namespace catlas
