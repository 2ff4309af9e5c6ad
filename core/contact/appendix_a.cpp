#include "contact/appendix_a.h"

namespace catlas {
namespace {

// One element of one object, with the properties the rules ask about. The rules are symmetric in the
// two elements: App. A speaks of "a PC between X and Y" whichever object X belongs to.
struct Element {
  const Object& obj;
  ElementRef ref;

  bool isFace() const { return ref.kind == ElementKind::Face; }
  bool isEdge() const { return ref.kind == ElementKind::Edge; }
  bool isVertex() const { return ref.kind == ElementKind::Vertex; }
  const Face& face() const { return obj.faces.at(ref.index); }
  const Edge& edge() const { return obj.edges.at(ref.index); }
  const Vertex& vertex() const { return obj.vertices.at(ref.index); }
};

bool planarFace(const Element& e) { return e.isFace() && e.face().planar; }
// A plane is a ruled surface, whether or not the classifier set `ruled` on it.
bool ruledFace(const Element& e) { return e.isFace() && (e.face().ruled || e.face().planar); }
bool concaveFace(const Element& e) { return e.isFace() && e.face().shape == FaceShape::Concave; }
bool straightEdge(const Element& e) { return e.isEdge() && e.edge().straight; }
bool curvedEdge(const Element& e) { return e.isEdge() && !e.edge().straight; }
bool planarCurvedEdge(const Element& e) { return curvedEdge(e) && e.edge().planarCurve; }
bool concaveEdge(const Element& e) { return e.isEdge() && e.edge().cls == EdgeClass::Concave; }
bool convexInValleyEdge(const Element& e) { return e.isEdge() && e.edge().cls == EdgeClass::ConvexInValley; }
bool concaveOnHumpEdge(const Element& e) { return e.isEdge() && e.edge().cls == EdgeClass::ConcaveOnHump; }
bool concaveVertex(const Element& e) { return e.isVertex() && e.vertex().cls == VertexClass::Concave; }
bool concaveElement(const Element& e) { return concaveFace(e) || concaveEdge(e) || concaveVertex(e); }
bool anyFace(const Element& e) { return e.isFace(); }
bool anyEdge(const Element& e) { return e.isEdge(); }
bool anyVertex(const Element& e) { return e.isVertex(); }

using Property = bool (*)(const Element&);

// One element has property p and the other q (in either order).
bool onePairOf(const Element& x, const Element& y, Property p, Property q) { return (p(x) && q(y)) || (p(y) && q(x)); }
bool either(const Element& x, const Element& y, Property p) { return p(x) || p(y); }
bool both(const Element& x, const Element& y, Property p) { return p(x) && p(y); }
bool faceOrEdge(const Element& e) { return e.isFace() || e.isEdge(); }
bool concaveFaceOrEdge(const Element& e) { return concaveFace(e) || concaveEdge(e); }
bool planarFaceOrStraightEdge(const Element& e) { return planarFace(e) || straightEdge(e); }
bool valleyEdge(const Element& e) { return convexInValleyEdge(e) || concaveEdge(e); }
// Sec. 3.1/3.2: the elements a line contact can run along: a straight edge or a ruled face.
bool ruledElement(const Element& e) { return straightEdge(e) || ruledFace(e); }

// ---- App. A, one function per rule; each returns true when the rule forbids x-t-y. ----

// "no PC with a vertex can be a line or plane contact" (a vertex touches in a point).
bool vertexInLineOrPlaneContact(const Element& x, const Element& y, ContactType t) {
  return t != ContactType::Point && either(x, y, anyVertex);
}

// "no PC with two planar faces can be a point contact" (tangent planes touch in a region, not a point).
bool twoPlanarFacesInPointContact(const Element& x, const Element& y, ContactType t) {
  return t == ContactType::Point && both(x, y, planarFace);
}

// "no PC with a straight-line edge and a planar face can be a point or plane contact" (the edge lies
// on the plane along its length: a line contact).
bool straightEdgeAndPlanarFaceNotInLineContact(const Element& x, const Element& y, ContactType t) {
  return t != ContactType::Line && onePairOf(x, y, straightEdge, planarFace);
}

// "no PC with two edges can be a plane contact" (two curves meet in points or along a line).
bool twoEdgesInPlaneContact(const Element& x, const Element& y, ContactType t) {
  return t == ContactType::Plane && both(x, y, anyEdge);
}

// "no PC with a curved edge can be a line contact".
bool curvedEdgeInLineContact(const Element& x, const Element& y, ContactType t) {
  return t == ContactType::Line && either(x, y, curvedEdge);
}

// "no PC with a non-ruled face can be a line contact" (it contains no line segment to touch along).
bool nonRuledFaceInLineContact(const Element& x, const Element& y, ContactType t) {
  const auto nonRuledFace = [](const Element& e) { return e.isFace() && !ruledFace(e); };
  return t == ContactType::Line && either(x, y, nonRuledFace);
}

// "no PC can be formed between two concave surface elements" (each bends away from the other).
bool twoConcaveElements(const Element& x, const Element& y, ContactType) { return both(x, y, concaveElement); }

// "no PC can be formed between a convex-in-valley edge or concave edge and a face" (a face cannot
// reach into the valley without entering one of the edge's faces).
bool valleyEdgeAndFace(const Element& x, const Element& y, ContactType) {
  return onePairOf(x, y, valleyEdge, anyFace);
}

// "no PC can be formed between a concave vertex and a face or an edge" (same reason: the vertex sits
// at the bottom of valleys).
bool concaveVertexAndFaceOrEdge(const Element& x, const Element& y, ContactType) {
  return onePairOf(x, y, concaveVertex, faceOrEdge);
}

// "no PC can be formed between a concave-on-hump edge and a concave face/edge".
bool concaveOnHumpEdgeAndConcaveFaceOrEdge(const Element& x, const Element& y, ContactType) {
  return onePairOf(x, y, concaveOnHumpEdge, concaveFaceOrEdge);
}

// "no PC can be formed between a concave face and a planar face or a straight-line edge" (a concave
// face curves away from its tangent plane, into its own solid, so flat or straight elements cannot
// touch it without penetrating).
bool concaveFaceAndPlanarFaceOrStraightEdge(const Element& x, const Element& y, ContactType) {
  return onePairOf(x, y, concaveFace, planarFaceOrStraightEdge);
}

// ---- Sec. 3.1 type restrictions ----

// "A line contact can happen between two ruled surfaces or a straight line edge and a ruled surface",
// and (Sec. 3.2) between two straight edges (e-e-touch). Given App. A's rules this adds nothing for
// well-classified elements; it is kept so the filter states Sec. 3.1 directly.
bool lineContactWithoutTwoRuledElements(const Element& x, const Element& y, ContactType t) {
  return t == ContactType::Line && !both(x, y, ruledElement);
}

// "A plane contact can happen between two planar faces or between a planar face and a planar curved
// edge." This is what rules out, e.g., a cylinder face in plane contact with a planar face.
bool planeContactNotPlanarFaceWithPlanarFaceOrCurve(const Element& x, const Element& y, ContactType t) {
  const auto planarFaceOrPlanarCurve = [](const Element& e) { return planarFace(e) || planarCurvedEdge(e); };
  return t == ContactType::Plane && !onePairOf(x, y, planarFace, planarFaceOrPlanarCurve);
}

struct Rule {
  bool (*forbids)(const Element&, const Element&, ContactType);
  const char* statement;  // the paper's wording, for whyNot
  const char* source;
};

// In the paper's order: the first rule broken is the one reported.
constexpr Rule kRules[] = {
    {vertexInLineOrPlaneContact, "no PC with a vertex can be a line or plane contact", "App. A"},
    {twoPlanarFacesInPointContact, "no PC with two planar faces can be a point contact", "App. A"},
    {straightEdgeAndPlanarFaceNotInLineContact,
     "no PC with a straight-line edge and a planar face can be a point or plane contact", "App. A"},
    {twoEdgesInPlaneContact, "no PC with two edges can be a plane contact", "App. A"},
    {curvedEdgeInLineContact, "no PC with a curved edge can be a line contact", "App. A"},
    {nonRuledFaceInLineContact, "no PC with a non-ruled face can be a line contact", "App. A"},
    {twoConcaveElements, "no PC can be formed between two concave surface elements", "App. A"},
    {valleyEdgeAndFace, "no PC can be formed between a convex-in-valley edge or concave edge and a face",
     "App. A"},
    {concaveVertexAndFaceOrEdge, "no PC can be formed between a concave vertex and a face or an edge", "App. A"},
    {concaveOnHumpEdgeAndConcaveFaceOrEdge,
     "no PC can be formed between a concave-on-hump edge and a concave face/edge", "App. A"},
    {concaveFaceAndPlanarFaceOrStraightEdge,
     "no PC can be formed between a concave face and a planar face or a straight-line edge", "App. A"},
    {lineContactWithoutTwoRuledElements,
     "a line contact needs two ruled elements (straight edges or ruled faces)", "Sec. 3.1"},
    {planeContactNotPlanarFaceWithPlanarFaceOrCurve,
     "a plane contact can happen only between two planar faces or a planar face and a planar curved edge",
     "Sec. 3.1"},
};

}  // namespace

bool topologicallyPossible(const Object& a, ElementRef ea, const Object& b, ElementRef eb, ContactType t,
                           std::string* whyNot) {
  const Element x{a, ea}, y{b, eb};
  for (const Rule& rule : kRules) {
    if (!rule.forbids(x, y, t)) continue;
    if (whyNot)
      *whyNot = pcText({ea, eb, t}, a, b) + ": " + rule.statement + " (" + rule.source + ")";
    return false;
  }
  return true;
}

std::vector<ContactType> possibleTypes(const Object& a, ElementRef ea, const Object& b, ElementRef eb) {
  std::vector<ContactType> out;
  for (ContactType t : {ContactType::Point, ContactType::Line, ContactType::Plane})
    if (topologicallyPossible(a, ea, b, eb, t)) out.push_back(t);
  return out;
}

bool possibleContactFormation(const ContactFormation& cf, const Object& a, const Object& b, std::string* whyNot) {
  for (const auto& [pc, n] : cf.entries())
    if (!topologicallyPossible(a, pc.a, b, pc.b, pc.type, whyNot)) return false;
  return true;
}

}  // namespace catlas
