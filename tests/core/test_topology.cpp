// Derived B-rep of the paper's three examples and the hand-checkable scenes (issue 2 "Done when").
#include <gtest/gtest.h>

#include "test_helpers.h"

namespace catlas {
namespace {

struct Counts {
  size_t faces, edges, vertices;
};

void expectCounts(const Object& o, Counts c) {
  EXPECT_EQ(o.faces.size(), c.faces) << o.sourceFile;
  EXPECT_EQ(o.edges.size(), c.edges) << o.sourceFile;
  EXPECT_EQ(o.vertices.size(), c.vertices) << o.sourceFile;
}

const Face& face(const Object& o, const std::string& n) { return o.faces.at(o.findElement(n)->index); }
const Edge& edge(const Object& o, const std::string& n) { return o.edges.at(o.findElement(n)->index); }
const Vertex& vertex(const Object& o, const std::string& n) { return o.vertices.at(o.findElement(n)->index); }

TEST(Topology, Example1) {
  const Scene s = test::loadSample("example1");
  expectCounts(s.a, {2, 1, 0});
  expectCounts(s.b, {3, 2, 0});
  EXPECT_TRUE(edge(s.a, "eA0").closed);
  EXPECT_EQ(face(s.b, "fB0").shape, FaceShape::Concave);
  EXPECT_EQ(face(s.b, "fB1").shape, FaceShape::Convex);
  EXPECT_EQ(face(s.b, "fB2").shape, FaceShape::Convex);
  EXPECT_EQ(face(s.a, "fA0").shape, FaceShape::Convex);
  EXPECT_EQ(face(s.a, "fA1").shape, FaceShape::Convex);
  EXPECT_EQ(edge(s.a, "eA0").cls, EdgeClass::Convex);
  EXPECT_EQ(edge(s.b, "eB0").cls, EdgeClass::Convex);
  EXPECT_EQ(edge(s.b, "eB1").cls, EdgeClass::Convex);
  EXPECT_FALSE(face(s.b, "fB0").ruled);
}

TEST(Topology, Example2AfterFix) {
  const Scene s = test::loadSample("example2");
  expectCounts(s.a, {3, 3, 2});
  expectCounts(s.b, {3, 2, 0});
  EXPECT_EQ(face(s.b, "fB0").shape, FaceShape::Concave);
  EXPECT_TRUE(face(s.b, "fB1").ruled);
  EXPECT_FALSE(face(s.b, "fB1").planar);
  EXPECT_TRUE(face(s.a, "fA1").planar);
  EXPECT_TRUE(face(s.a, "fA2").planar);
  EXPECT_TRUE(edge(s.a, "eA1").straight);
  EXPECT_FALSE(edge(s.a, "eA0").straight);
  EXPECT_FALSE(edge(s.a, "eA2").straight);
  EXPECT_EQ(vertex(s.a, "vA1").cls, VertexClass::Convex);
  EXPECT_EQ(vertex(s.a, "vA2").cls, VertexClass::Convex);
  EXPECT_EQ(vertex(s.a, "vA1").edges.size(), 3u);
  EXPECT_NEAR(vertex(s.a, "vA1").position.z(), 2.5, 1e-9);
}

TEST(Topology, Example2AsPrintedDoesNotClose) {
  try {
    loadObjectFile(std::string(CATLAS_SAMPLES_DIR) + "/fixtures/example2_object_b_as_printed.yaml", "B");
    FAIL() << "the open object was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fB1"), std::string::npos) << msg;       // the cylinder's open boundary...
    EXPECT_NE(msg.find("v=0"), std::string::npos) << msg;       // ...at z = 0
    EXPECT_NE(msg.find("fB2"), std::string::npos) << msg;       // and the paraboloid's rim
    EXPECT_GT(e.where().line, 0);
  }
}

TEST(Topology, Example3) {
  const Scene s = test::loadSample("example3");
  expectCounts(s.a, {4, 6, 4});
  expectCounts(s.b, {4, 6, 4});
  EXPECT_EQ(face(s.b, "fB0").patches.size(), 2u);
  // Fig. 25(c): concave vertex v0, convex-concave v1-v3, concave straight e0-e2, convex curved e3-e5.
  EXPECT_EQ(vertex(s.b, "vB0").cls, VertexClass::Concave);
  for (const char* v : {"vB1", "vB2", "vB3"}) EXPECT_EQ(vertex(s.b, v).cls, VertexClass::ConvexConcave) << v;
  for (const char* e : {"eB0", "eB1", "eB2"}) {
    EXPECT_TRUE(edge(s.b, e).straight) << e;
    EXPECT_EQ(edge(s.b, e).cls, EdgeClass::Concave) << e;
  }
  for (const char* e : {"eB3", "eB4", "eB5"}) {
    EXPECT_FALSE(edge(s.b, e).straight) << e;
    EXPECT_EQ(edge(s.b, e).cls, EdgeClass::Convex) << e;
  }
  // Object A is convex everywhere.
  for (const Vertex& v : s.a.vertices) EXPECT_EQ(v.cls, VertexClass::Convex) << v.name;
  for (const Edge& e : s.a.edges) EXPECT_EQ(e.cls, EdgeClass::Convex) << e.name;
  EXPECT_EQ(face(s.a, "fA0").shape, FaceShape::Convex);
  EXPECT_EQ(face(s.b, "fB0").shape, FaceShape::Convex);
  for (const char* f : {"fB1", "fB2", "fB3"}) EXPECT_TRUE(face(s.b, f).planar) << f;
}

TEST(Topology, HandCheckableScenes) {
  expectCounts(test::loadSample("sphere_on_slab").a, {1, 0, 0});
  expectCounts(test::loadSample("sphere_on_slab").b, {6, 12, 8});
  const Scene cyl = test::loadSample("cylinder_on_slab");
  expectCounts(cyl.a, {3, 2, 0});
  EXPECT_TRUE(cyl.a.faces[0].ruled);
  EXPECT_EQ(cyl.a.faces[0].shape, FaceShape::Convex);
  const Scene cube = test::loadSample("cube_on_slab");
  expectCounts(cube.a, {6, 12, 8});
  for (const Edge& e : cube.a.edges) EXPECT_EQ(e.cls, EdgeClass::Convex);
  for (const Vertex& v : cube.a.vertices) EXPECT_EQ(v.edges.size(), 3u);
  const Scene corner = test::loadSample("sphere_in_corner");
  // Nine faces; the corner vertex at the origin is concave.
  EXPECT_EQ(corner.b.faces.size(), 9u);
  int concave = 0;
  for (const Vertex& v : corner.b.vertices)
    if (v.position.norm() < 1e-9) {
      EXPECT_EQ(v.cls, VertexClass::Concave);
      ++concave;
    }
  EXPECT_EQ(concave, 1);
}

// Edges whose faces meet tangentially (a G1 seam) are smooth: the capsule's two circles between its
// cylinder and hemispheres. A crease is not, even where its faces' normals come close to each other
// (the lens rim, the cylinder's rims, the cube's edges, the dish rims of Examples 1 and 2).
TEST(Topology, ACapsulesSeamsAreSmoothEdges) {
  const Scene capsule = test::loadSample("capsule_on_slab");
  expectCounts(capsule.a, {3, 2, 0});
  EXPECT_TRUE(edge(capsule.a, "eA0").smooth);
  EXPECT_TRUE(edge(capsule.a, "eA1").smooth);
  for (const char* sample : {"cylinder_on_slab", "cube_on_slab", "example1", "example2", "example3", "cone_on_slab"}) {
    const Scene s = test::loadSample(sample);
    for (const Object* o : {&s.a, &s.b})
      for (const Edge& e : o->edges) EXPECT_FALSE(e.smooth) << sample << " " << e.name;
  }
}

TEST(Topology, OutwardOrientation) {
  // Normals point out of the solid: on the sphere, along the position vector.
  const Scene s = test::loadSample("sphere_on_slab");
  const Patch& p = s.a.patches[0];
  const Vec3 q = p.point(0.3, 1.1);
  EXPECT_GT(p.normal(0.3, 1.1).dot(q), 0.999);
  // The slab's top face points up.
  EXPECT_NEAR(s.b.faces[0].planeNormal.z(), 1.0, 1e-12);
}

TEST(Topology, APlanarFaceRecordsHowFarItStrays) {
  // analyse() skips projecting a point onto a planar face when the point is farther from its plane
  // than eps plus this deviation: for an exact plane the deviation must be rounding only.
  for (const char* sample : {"example3", "cube_on_slab", "peg_in_hole"}) {
    const Scene s = test::loadSample(sample);
    for (const Object* o : {&s.a, &s.b})
      for (const Face& f : o->faces) {
        if (!f.planar) {
          EXPECT_EQ(f.planeDeviation, 0) << sample << " " << f.name;
          continue;
        }
        EXPECT_LT(f.planeDeviation, 1e-12 * o->size()) << sample << " " << f.name;
        for (int pi : f.patches) {
          const Patch& p = o->patches[pi];
          const Vec3 q = p.point(p.u().lo + 0.3 * p.u().length(), p.v().lo + 0.7 * p.v().length());
          EXPECT_NEAR(f.planeNormal.dot(q), f.planeOffset, 1e-12 * o->size()) << sample << " " << f.name;
        }
      }
  }
}

TEST(Topology, AdjacencyOfExample3) {
  const Scene s = test::loadSample("example3");
  const ElementRef e0 = *s.b.findElement("eB0");
  std::vector<std::string> names;
  for (const ElementRef& r : s.b.adjacentElements(e0)) names.push_back(s.b.elementName(r));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"fB1", "fB3", "vB0", "vB1"}));
  const ElementRef f0 = *s.b.findElement("fB0");
  EXPECT_EQ(s.b.faces[f0.index].edges.size(), 3u);
  EXPECT_EQ(s.b.faces[f0.index].vertices.size(), 3u);
}

// Projection starts search cached points (a patch's 9 x 9 grid, an edge piece's 33 points); they must
// be the points the formulas give there.
TEST(Topology, CachedCoarsePointsAreTheFormulasPoints) {
  const Scene s = test::loadSample("example3");
  for (const Object* o : {&s.a, &s.b}) {
    for (const Patch& p : o->patches)
      for (int i = 0; i <= Patch::kCoarse; ++i)
        for (int k = 0; k <= Patch::kCoarse; ++k)
          EXPECT_EQ(p.coarsePoint(i, k), p.point(p.u().lo + p.u().length() * i / Patch::kCoarse, p.v().lo + p.v().length() * k / Patch::kCoarse));
    for (const Edge& e : o->edges)
      for (const EdgePiece& piece : e.pieces) {
        ASSERT_EQ(piece.coarse.size(), size_t(EdgePiece::kCoarse + 1)) << e.name;
        const Patch& p = o->patches[piece.span.patch];
        for (int i = 0; i <= EdgePiece::kCoarse; ++i)
          EXPECT_EQ(piece.coarse[i], p.point(p.sidePoint(piece.span.side, piece.span.t.lo + piece.span.t.length() * i / EdgePiece::kCoarse)))
              << e.name;
      }
  }
}

}  // namespace
}  // namespace catlas
