#pragma once
// A closed triangle mesh: the polyhedral input before it becomes a B-rep (mesh_import.h). Vertices are
// welded (one index per point); checkClosedSolid() makes sure every edge has exactly two triangles, that
// the mesh is one piece and orientable, and orients it outward, so the later steps can trust normals.
#include <array>
#include <string>
#include <vector>

#include "geometry/patch.h"

namespace catlas {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  int droppedDegenerate = 0;  // triangles that collapsed to a segment or point when welded

  Vec3 boxMin() const;
  Vec3 boxMax() const;
  double size() const { return (boxMax() - boxMin()).norm(); }  // bounding-box diagonal
  Vec3 normal(int t) const;  // unit normal of triangle t (right-handed with its vertex order)
};

// Welds vertices closer than tolerance (a grid hash: near-linear time) and drops triangles that
// collapse. Indices of the result refer to the welded vertex list.
TriangleMesh weldVertices(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
                          double tolerance);

// Throws InputError naming file (and a bad edge's coordinates) unless the mesh bounds a solid: every edge
// in exactly two triangles, no sliver triangle, one connected piece, consistently orientable. Then
// re-orders triangle vertices so every normal points out of the solid.
void checkClosedSolid(TriangleMesh& mesh, const std::string& file);

// Undirected edge key of two vertex indices.
inline long long edgeKey(int a, int b) {
  return a < b ? (static_cast<long long>(a) << 32) | unsigned(b) : (static_cast<long long>(b) << 32) | unsigned(a);
}

}  // namespace catlas
