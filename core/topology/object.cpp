#include "topology/object.h"

#include <algorithm>

namespace catlas {

const char* toString(FaceShape s) {
  switch (s) {
    case FaceShape::Flat: return "flat";
    case FaceShape::Convex: return "convex";
    case FaceShape::Concave: return "concave";
    case FaceShape::ConvexConcave: return "convex-concave";
  }
  return "?";
}

const char* toString(EdgeClass c) {
  switch (c) {
    case EdgeClass::Convex: return "convex";
    case EdgeClass::Concave: return "concave";
    case EdgeClass::ConvexInValley: return "convex-in-valley";
    case EdgeClass::ConcaveOnHump: return "concave-on-hump";
  }
  return "?";
}

const char* toString(VertexClass c) {
  switch (c) {
    case VertexClass::Convex: return "convex";
    case VertexClass::Concave: return "concave";
    case VertexClass::ConvexConcave: return "convex-concave";
  }
  return "?";
}

std::string Object::elementName(const ElementRef& r) const {
  switch (r.kind) {
    case ElementKind::Face: return faces.at(r.index).name;
    case ElementKind::Edge: return edges.at(r.index).name;
    case ElementKind::Vertex: return vertices.at(r.index).name;
  }
  return "?";
}

std::optional<ElementRef> Object::findElement(const std::string& name) const {
  for (int i = 0; i < int(faces.size()); ++i)
    if (faces[i].name == name) return ElementRef{ElementKind::Face, i};
  for (int i = 0; i < int(edges.size()); ++i)
    if (edges[i].name == name) return ElementRef{ElementKind::Edge, i};
  for (int i = 0; i < int(vertices.size()); ++i)
    if (vertices[i].name == name) return ElementRef{ElementKind::Vertex, i};
  return std::nullopt;
}

std::vector<ElementRef> Object::boundingElements(const ElementRef& r) const {
  std::vector<ElementRef> out;
  if (r.kind == ElementKind::Face) {
    for (int e : faces.at(r.index).edges) out.push_back({ElementKind::Edge, e});
    for (int v : faces.at(r.index).vertices) out.push_back({ElementKind::Vertex, v});
  } else if (r.kind == ElementKind::Edge) {
    const Edge& e = edges.at(r.index);
    for (int v : e.vertices)
      if (v >= 0) out.push_back({ElementKind::Vertex, v});
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<ElementRef> Object::adjacentElements(const ElementRef& r) const {
  std::vector<ElementRef> out = boundingElements(r);
  if (r.kind == ElementKind::Edge) {
    for (int f : edges.at(r.index).faces) out.push_back({ElementKind::Face, f});
  } else if (r.kind == ElementKind::Vertex) {
    for (int e : vertices.at(r.index).edges) out.push_back({ElementKind::Edge, e});
    for (int f : vertices.at(r.index).faces) out.push_back({ElementKind::Face, f});
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void Object::findSeams() {
  patchSeams.assign(patches.size(), {false, false});
  for (const SideJoin& j : joins) {
    if (j.a.patch != j.b.patch || !j.smooth) continue;
    const bool uSeam = (j.a.side == Side::U0 && j.b.side == Side::U1) || (j.a.side == Side::U1 && j.b.side == Side::U0);
    const bool vSeam = (j.a.side == Side::V0 && j.b.side == Side::V1) || (j.a.side == Side::V1 && j.b.side == Side::V0);
    if (j.a.t.length() < 0.999 * patches[size_t(j.a.patch)].sideRange(j.a.side).length()) continue;
    std::array<bool, 2>& s = patchSeams[size_t(j.a.patch)];
    s[0] = s[0] || uSeam;
    s[1] = s[1] || vSeam;
  }
}

}  // namespace catlas
