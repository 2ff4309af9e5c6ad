// Tessellation: the chordal error bound holds against the exact patches; triangles carry their face.
#include <gtest/gtest.h>

#include "geometry/edge_curve.h"
#include "geometry/tessellation.h"
#include "test_helpers.h"

namespace catlas {
namespace {

// Largest distance from triangle edge midpoints and centroids to the exact surface point at the same
// parameters (an upper bound of the chordal error for these smooth patches).
double worstChordalError(const Object& o, const ObjectTessellation& t) {
  double worst = 0;
  for (const FaceMesh& m : t.faces)
    for (const Eigen::Vector3i& tri : m.triangles) {
      const Patch& p = o.patches[m.vertexPatch[tri[0]]];
      if (m.vertexPatch[tri[1]] != m.vertexPatch[tri[0]]) continue;
      const Vec2 c = (m.vertexUV[tri[0]] + m.vertexUV[tri[1]] + m.vertexUV[tri[2]]) / 3;
      const Vec3 mc = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3;
      worst = std::max(worst, (p.point(c) - mc).norm());
      for (int k = 0; k < 3; ++k) {
        const int a = tri[k], b = tri[(k + 1) % 3];
        worst = std::max(worst, (p.point((m.vertexUV[a] + m.vertexUV[b]) / 2) - (m.vertices[a] + m.vertices[b]) / 2).norm());
      }
    }
  return worst;
}

TEST(Tessellation, ChordalErrorBoundHoldsOnAllSamples) {
  for (const char* sample : {"example1", "example2", "example3", "cylinder_on_slab", "sphere_in_corner"}) {
    const Scene s = test::loadSample(sample);
    for (const Object* o : {&s.a, &s.b}) {
      const double tol = 1e-3 * o->size();
      const ObjectTessellation t = tessellate(*o, tol);
      EXPECT_LE(worstChordalError(*o, t), tol) << sample << " " << o->role;
      EXPECT_EQ(t.faces.size(), o->faces.size());
      EXPECT_EQ(t.edges.size(), o->edges.size());
      for (const EdgePolyline& e : t.edges) {
        const EdgeCurve c(*o, e.edge);
        for (size_t i = 1; i < e.points.size(); ++i)
          EXPECT_LE((c.point(0.5 * (e.s[i] + e.s[i - 1])) - 0.5 * (e.points[i] + e.points[i - 1])).norm(), tol)
              << sample << " " << o->edges[e.edge].name;
      }
    }
  }
}

TEST(Tessellation, PlanarFacesNeedFewTrianglesAndWindOutward) {
  const Scene s = test::loadSample("cube_on_slab");
  const ObjectTessellation t = tessellate(s.a, 1e-3);
  EXPECT_EQ(t.triangleCount(), 12u);
  for (const FaceMesh& m : t.faces)
    for (const Eigen::Vector3i& tri : m.triangles) {
      const Vec3 n = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
      EXPECT_GT(n.normalized().dot(s.a.faces[m.face].planeNormal), 0.999);
    }
}

TEST(Tessellation, FinerToleranceGivesMoreTriangles) {
  const Scene s = test::loadSample("sphere_on_slab");
  EXPECT_GT(tessellate(s.a, 1e-4).triangleCount(), 4 * tessellate(s.a, 1e-2).triangleCount());
}

}  // namespace
}  // namespace catlas
