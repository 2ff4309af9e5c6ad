#pragma once
// Nearest points on one element of an object (in the object's own frame): used to follow a contact
// region along a line or over a plane, and to test whether a point lies on an element.
#include "topology/object.h"

namespace catlas {

struct Projection {
  bool onBoundary = false;  // the nearest point is pinned on the element's boundary
  int patch = -1;
  Vec2 uv = Vec2::Zero();   // faces: patch parameters; edges: uv.x() is the piece parameter
  int piece = -1;           // edges
  double distance = 1e300;
  Vec3 foot = Vec3::Zero();
};

// Nearest point of a face (all its patches; the hint patch and uv first).
Projection projectToFace(const Object& o, int face, const Vec3& q, int hintPatch = -1, const Vec2* hintUV = nullptr);
// Nearest point of an edge (all its pieces).
Projection projectToEdge(const Object& o, int edge, const Vec3& q);

}  // namespace catlas
