#pragma once
// Which contact normals an element admits at a point: its (outward) normal cone. A face admits its
// normal; a convex (hump) edge the arc between its two faces' normals; a vertex every direction that
// supports the solid near it (all nearby surface points behind the plane). A valley edge or a concave
// vertex admits no single normal: whatever touches it must oppose each of its faces' normals (DESIGN).
#include <vector>

#include "contact/element_feature.h"

namespace catlas {

struct LocalCone {
  enum class Kind { Face, Hump, Valley, Vertex, ConcaveVertex } kind = Kind::Face;
  std::vector<Vec3> faceNormals;  // B frame: the face's normal, an edge's two, a vertex's faces'
  std::vector<Vec3> star;         // vertex: unit directions from the vertex to nearby surface points
  Vec3 tangent = Vec3::Zero();    // edge: unit tangent
  Vec3 mean() const;              // a representative outward direction
  // A valley edge or concave vertex: what touches it presses on each of its faces.
  bool hollow() const { return kind == Kind::Valley || kind == Kind::ConcaveVertex; }
  bool contains(const Vec3& d, double tol) const;
};

// Unit directions from each vertex to nearby points of its faces, in the object's own frame;
// computed once per object.
std::vector<std::vector<Vec3>> vertexStars(const Object& o);

LocalCone coneAt(const Feature& f, const double* x, const std::vector<std::vector<Vec3>>& stars);

// Can element a (of A) touch element b (of B) with contact normal n (from B to A) at this point?
bool conesCompatible(const LocalCone& a, const LocalCone& b, const Vec3& n, double tol);

// The (u, v) on the join's other patch matching parameter ta on its first side.
Vec2 partnerUV(const Object& o, const SideJoin& j, double ta);

}  // namespace catlas
