#pragma once
// From a closed, outward-oriented triangle mesh to planar faces: edge-connected triangles lying in one
// plane are one face (Def. 2.1's faces are smooth, and a plane is), and each face is cut into as few
// patches as is easy: its boundary polygon is re-triangulated without collinear vertices (ear clipping)
// and triangles sharing a side are paired into convex quadrilaterals. A face whose boundary is not one
// simple loop (a face with a hole) keeps the mesh's own triangles, paired the same way.
#include <array>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace catlas {

// A planar patch by its corners q00, q10, q11, q01 (counter-clockwise seen from outside): the bilinear
// s(u,v) = q00 + u (q10 - q00) + v (q01 - q00) + u v (q11 - q10 - q01 + q00) on [0,1]^2. A triangle
// p0 p1 p2 is the quadrilateral p0 p1 p2 p0: its side u = 0 collapses to a pole at p0.
struct PlanarPatch {
  std::array<Vec3, 4> corners;
  bool triangle() const { return corners[3] == corners[0]; }
};

struct PlanarFace {
  Vec3 normal;                      // outward
  std::vector<int> triangles;       // the mesh triangles it is made of
  std::vector<PlanarPatch> patches;
};

// Tolerances relative to the mesh's size (bounding-box diagonal). planeTolerance: how far a vertex may
// be from the face's plane; coplanarCos: how closely neighbouring normals must agree.
struct PlanarFaceOptions {
  double planeTolerance = 1e-6;
  double coplanarCos = 0.99996;  // 0.5 degrees
};

// Faces in a stable order: by their first triangle in the file.
std::vector<PlanarFace> planarFaces(const TriangleMesh& mesh, const PlanarFaceOptions& options = {});

// Mesh vertices where three or more faces meet: the B-rep's vertices (two planes meet in a line, so
// a boundary can only turn where a third face comes in).
std::vector<int> cornerVertices(const TriangleMesh& mesh, const std::vector<PlanarFace>& faces);

}  // namespace catlas
