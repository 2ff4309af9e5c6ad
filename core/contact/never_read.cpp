#include "contact/never_read.h"

#include <map>

namespace catlas {
namespace {

bool planarFace(const Object& o, const ElementRef& e) { return e.kind == ElementKind::Face && o.faces[e.index].planar; }
bool straightEdge(const Object& o, const ElementRef& e) { return e.kind == ElementKind::Edge && o.edges[e.index].straight; }
bool straightConcaveEdge(const Object& o, const ElementRef& e) {
  return straightEdge(o, e) && o.edges[e.index].cls == EdgeClass::Concave;
}

std::optional<std::string> planarFacesInLine(const PrincipalContact& pc, const Object& a, const Object& b) {
  if (pc.type != ContactType::Line || !planarFace(a, pc.a) || !planarFace(b, pc.b)) return std::nullopt;
  return pcText(pc, a, b) +
         ": two planar faces meet along a line only at an edge of one of them, and analyse() reads that line as the edge's "
         "(Def. 3.1)";
}

std::optional<std::string> planarFaceOnARuledFace(const PrincipalContact& pc, const Object& a, const Object& b) {
  if (pc.type != ContactType::Point) return std::nullopt;
  const auto ruledCurved = [](const Object& o, const ElementRef& e) {
    return e.kind == ElementKind::Face && o.faces[e.index].ruled && !o.faces[e.index].planar;
  };
  if (!(planarFace(a, pc.a) && ruledCurved(b, pc.b)) && !(ruledCurved(a, pc.a) && planarFace(b, pc.b))) return std::nullopt;
  return pcText(pc, a, b) +
         ": a planar face touching a ruled face inside both lies in its tangent plane, which holds the ruling through the "
         "point; the contact is a line along it";
}

std::optional<std::string> straightEdgeCrossingAValley(const PrincipalContact& pc, const Object& a, const Object& b) {
  if (pc.type != ContactType::Point) return std::nullopt;
  const bool valley =
      (straightEdge(a, pc.a) && straightConcaveEdge(b, pc.b)) || (straightConcaveEdge(a, pc.a) && straightEdge(b, pc.b));
  if (!valley) return std::nullopt;
  return pcText(pc, a, b) +
         ": a straight edge meeting a straight concave edge at a point enters one of the concave edge's faces; "
         "along it, the contact is a line";
}

// Each vertex's PCs, counted with their multiplicities; the first vertex in more than one.
std::optional<std::string> vertexInTwoPcs(const ContactFormation& cf, const Object& a, const Object& b) {
  std::map<std::pair<bool, int>, int> uses;  // (of A, vertex index) -> PCs
  for (const auto& [pc, n] : cf.entries()) {
    if (pc.a.kind == ElementKind::Vertex) uses[{true, pc.a.index}] += n;
    if (pc.b.kind == ElementKind::Vertex) uses[{false, pc.b.index}] += n;
  }
  for (const auto& [vertex, count] : uses) {
    if (count < 2) continue;
    const std::string name =
        vertex.first ? a.elementName({ElementKind::Vertex, vertex.second}) : b.elementName({ElementKind::Vertex, vertex.second});
    return name + " is in " + std::to_string(count) +
           " PCs: a vertex touches the other object at one point, which lies inside one of its elements (Def. 3.1)";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> whyNoPoseReads(const ContactFormation& cf, const Object& a, const Object& b) {
  for (const auto& [pc, n] : cf.entries()) {
    if (auto why = planarFacesInLine(pc, a, b)) return why;
    if (auto why = straightEdgeCrossingAValley(pc, a, b)) return why;
    if (auto why = planarFaceOnARuledFace(pc, a, b)) return why;
  }
  return vertexInTwoPcs(cf, a, b);
}

}  // namespace catlas
