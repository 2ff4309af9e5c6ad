#pragma once
// Triangle meshes of every face, polylines of every edge, with a bounded chordal error. Triangles are
// tagged with their face, polyline points with their edge: the 3D view draws them and FCL's BVHs are
// built from them (the mesh only ever finds candidates; answers come from the exact patches).
#include <Eigen/Core>
#include <vector>

#include "topology/object.h"

namespace catlas {

struct FaceMesh {
  int face = -1;
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;          // exact outward normals at the vertices
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> vertexPatch;       // patch of each vertex
  std::vector<Vec2> vertexUV;         // its (u, v) on that patch
};

struct EdgePolyline {
  int edge = -1;
  std::vector<Vec3> points;
  std::vector<double> s;  // EdgeCurve parameter of each point
};

struct ObjectTessellation {
  std::vector<FaceMesh> faces;
  std::vector<EdgePolyline> edges;
  double chordalTolerance = 0;
  size_t triangleCount() const;
};

// Grid sizes per patch from the largest second derivatives: the bilinear interpolation error of a
// cell is at most (|s_uu| du^2 + 2|s_uv| du dv + |s_vv| dv^2) / 8.
ObjectTessellation tessellate(const Object& object, double chordalTolerance, int maxPerSide = 400);

}  // namespace catlas
