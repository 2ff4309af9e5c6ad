// App. A's topological filter and the type restrictions of Sec. 3.1: one test per rule, each with a
// pair the rule forbids and a nearby pair it allows, on the samples' real elements where they have
// them and on hand-reclassified copies where no sample has the class.
#include <gtest/gtest.h>

#include <stdexcept>

#include "contact/appendix_a.h"
#include "test_helpers.h"

namespace catlas {
namespace {

constexpr ContactType P = ContactType::Point, L = ContactType::Line, PL = ContactType::Plane;

ElementRef ref(const Object& o, const std::string& name) {
  const auto r = o.findElement(name);
  if (!r) throw std::runtime_error("test setup: no element " + name + " in " + o.sourceFile);
  return *r;
}

bool possible(const Object& a, const std::string& ea, const Object& b, const std::string& eb, ContactType t,
              std::string* why = nullptr) {
  return topologicallyPossible(a, ref(a, ea), b, ref(b, eb), t, why);
}

// Expects ea-t-eb to be ruled out, with a reason that names the PC and contains `rule`.
void expectForbidden(const Object& a, const std::string& ea, const Object& b, const std::string& eb,
                     ContactType t, const std::string& rule) {
  std::string why;
  const std::string pc = ea + "-" + toString(t) + "-" + eb;
  EXPECT_FALSE(possible(a, ea, b, eb, t, &why)) << pc;
  EXPECT_EQ(why.rfind(pc + ": ", 0), 0u) << why;
  EXPECT_NE(why.find(rule), std::string::npos) << pc << " was ruled out by: " << why;
}

void expectAllowed(const Object& a, const std::string& ea, const Object& b, const std::string& eb, ContactType t) {
  std::string why;
  EXPECT_TRUE(possible(a, ea, b, eb, t, &why)) << ea << "-" << toString(t) << "-" << eb << ": " << why;
}

// One of B's objects used as the moving object: role and names switched to A, so the PCs read as the
// paper writes them. Lets two concave elements meet although every sample's A is convex.
Object asObjectA(Object o) {
  o.role = std::string(1, 'A');  // not = "A": GCC 12 warns falsely (-Wrestrict) on that here
  auto rename = [](std::string& n) { n[1] = 'A'; };
  for (Face& f : o.faces) rename(f.name);
  for (Edge& e : o.edges) rename(e.name);
  for (Vertex& v : o.vertices) rename(v.name);
  return o;
}

Edge& edgeOf(Object& o, const std::string& name) { return o.edges.at(ref(o, name).index); }

const std::string kVertex = "no PC with a vertex can be a line or plane contact";
const std::string kTwoPlanar = "no PC with two planar faces can be a point contact";
const std::string kStraightOnPlanar = "no PC with a straight-line edge and a planar face can be a point or plane";
const std::string kTwoEdges = "no PC with two edges can be a plane contact";
const std::string kCurvedEdge = "no PC with a curved edge can be a line contact";
const std::string kNonRuled = "no PC with a non-ruled face can be a line contact";
const std::string kTwoConcave = "no PC can be formed between two concave surface elements";
const std::string kValleyEdge = "between a convex-in-valley edge or concave edge and a face";
const std::string kConcaveVertex = "between a concave vertex and a face or an edge";
const std::string kConcaveOnHump = "between a concave-on-hump edge and a concave face/edge";
const std::string kConcaveFace = "between a concave face and a planar face or a straight-line edge";
const std::string kPlane = "a plane contact can happen only between two planar faces or a planar face and a planar";

TEST(AppendixA, VertexOnlyInPointContact) {
  const Scene cube = test::loadSample("cube_on_slab");
  expectForbidden(cube.a, "vA0", cube.b, "fB0", L, kVertex);
  expectForbidden(cube.a, "vA0", cube.b, "fB0", PL, kVertex);
  expectForbidden(cube.a, "eA0", cube.b, "vB0", L, kVertex);
  expectForbidden(cube.a, "vA0", cube.b, "vB0", PL, kVertex);
  expectAllowed(cube.a, "vA0", cube.b, "fB0", P);
  expectAllowed(cube.a, "vA0", cube.b, "vB0", P);
  expectAllowed(cube.a, "eA0", cube.b, "fB0", L);
}

TEST(AppendixA, TwoPlanarFacesNotInPointContact) {
  const Scene s = test::loadSample("example3");
  expectForbidden(s.a, "fA1", s.b, "fB2", P, kTwoPlanar);
  expectAllowed(s.a, "fA1", s.b, "fB2", PL);
  expectAllowed(s.a, "fA0", s.b, "fB2", P);  // the octant's sphere face on the notch's plane
}

TEST(AppendixA, StraightEdgeOnPlanarFaceOnlyInLineContact) {
  const Scene s = test::loadSample("example3");
  expectForbidden(s.a, "eA0", s.b, "fB1", P, kStraightOnPlanar);
  expectForbidden(s.a, "eA0", s.b, "fB1", PL, kStraightOnPlanar);
  expectAllowed(s.a, "eA0", s.b, "fB1", L);
  expectAllowed(s.a, "eA3", s.b, "fB1", P);  // a curved edge touches a plane in a point
}

TEST(AppendixA, TwoEdgesNotInPlaneContact) {
  const Scene cube = test::loadSample("cube_on_slab");
  expectForbidden(cube.a, "eA0", cube.b, "eB0", PL, kTwoEdges);
  expectAllowed(cube.a, "eA0", cube.b, "eB0", P);  // e-e-cross
  expectAllowed(cube.a, "eA0", cube.b, "eB0", L);  // e-e-touch of two straight edges
  const Scene e1 = test::loadSample("example1");
  expectForbidden(e1.a, "eA0", e1.b, "eB0", PL, kTwoEdges);  // two planar circles
  expectAllowed(e1.a, "eA0", e1.b, "eB0", P);
}

TEST(AppendixA, CurvedEdgeNotInLineContact) {
  const Scene cyl = test::loadSample("cylinder_on_slab");
  expectForbidden(cyl.a, "eA0", cyl.b, "eB0", L, kCurvedEdge);
  expectForbidden(cyl.a, "eA0", cyl.b, "fB0", L, kCurvedEdge);
  expectAllowed(cyl.a, "eA0", cyl.b, "eB0", P);
  expectAllowed(cyl.a, "eA0", cyl.b, "fB0", PL);  // the rim lying flat on the slab
  const Scene cube = test::loadSample("cube_on_slab");
  expectAllowed(cube.a, "eA0", cube.b, "eB0", L);
}

TEST(AppendixA, NonRuledFaceNotInLineContact) {
  const Scene s = test::loadSample("example2");
  ASSERT_FALSE(s.a.faces.at(ref(s.a, "fA0").index).ruled);
  expectForbidden(s.a, "fA0", s.b, "fB1", L, kNonRuled);
  expectAllowed(s.a, "fA0", s.b, "fB1", P);
  expectAllowed(s.a, "eA1", s.b, "fB1", L);  // straight edge along a ruling of the cylinder
  const Scene cyl = test::loadSample("cylinder_on_slab");
  expectAllowed(cyl.a, "fA0", cyl.b, "fB0", L);  // ruled, not planar
}

TEST(AppendixA, NoContactBetweenTwoConcaveElements) {
  const Scene e1 = test::loadSample("example1"), e2 = test::loadSample("example2");
  const Object dish = asObjectA(e1.b);  // fA0 is Example 1's concave dish face
  expectForbidden(dish, "fA0", e2.b, "fB0", P, kTwoConcave);
  expectAllowed(e1.a, "fA0", e2.b, "fB0", P);
  expectAllowed(dish, "fA1", e2.b, "fB0", P);  // the dish's convex face

  const Scene e3 = test::loadSample("example3"), corner = test::loadSample("sphere_in_corner");
  const Object notch = asObjectA(e3.b);  // eA0 concave straight edge, vA0 concave vertex
  expectForbidden(notch, "eA0", corner.b, "eB0", L, kTwoConcave);
  expectForbidden(notch, "eA0", corner.b, "eB0", P, kTwoConcave);
  expectAllowed(e3.a, "eA0", corner.b, "eB0", L);  // the octant's convex edge in the corner's valley
  expectForbidden(notch, "vA0", corner.b, "vB0", P, kTwoConcave);
  expectAllowed(e3.a, "vA0", corner.b, "vB0", P);
}

TEST(AppendixA, NoContactBetweenValleyEdgeAndFace) {
  const Scene s = test::loadSample("example3");
  ASSERT_EQ(s.b.edges.at(ref(s.b, "eB0").index).cls, EdgeClass::Concave);
  expectForbidden(s.a, "fA0", s.b, "eB0", P, kValleyEdge);
  expectForbidden(s.a, "fA1", s.b, "eB0", L, kValleyEdge);
  expectAllowed(s.a, "eA0", s.b, "eB0", L);  // an edge may lie in the valley
  expectAllowed(s.a, "fA0", s.b, "eB3", P);  // a convex edge touches a face

  Object valley = s.b;  // eB3 reclassified: a convex curve whose faces form a valley
  edgeOf(valley, "eB3").cls = EdgeClass::ConvexInValley;
  edgeOf(valley, "eB3").hump = false;
  expectForbidden(s.a, "fA0", valley, "eB3", P, kValleyEdge);
  expectAllowed(s.a, "eA3", valley, "eB3", P);
}

TEST(AppendixA, NoContactBetweenConcaveVertexAndFaceOrEdge) {
  const Scene s = test::loadSample("example3");
  ASSERT_EQ(s.b.vertices.at(ref(s.b, "vB0").index).cls, VertexClass::Concave);
  expectForbidden(s.a, "fA0", s.b, "vB0", P, kConcaveVertex);
  expectForbidden(s.a, "fA1", s.b, "vB0", P, kConcaveVertex);
  expectForbidden(s.a, "eA0", s.b, "vB0", P, kConcaveVertex);
  expectAllowed(s.a, "vA0", s.b, "vB0", P);  // the octant's corner in the notch's corner
  expectAllowed(s.a, "fA0", s.b, "vB1", P);  // a convex-concave vertex may touch a face
}

TEST(AppendixA, NoContactBetweenConcaveOnHumpEdgeAndConcaveFaceOrEdge) {
  const Scene e3 = test::loadSample("example3"), e1 = test::loadSample("example1");
  Object humped = e3.a;  // eA3 reclassified: a concave curve whose faces form a hump
  edgeOf(humped, "eA3").cls = EdgeClass::ConcaveOnHump;
  edgeOf(humped, "eA3").convexCurve = false;
  ASSERT_FALSE(edgeOf(humped, "eA3").straight);
  expectForbidden(humped, "eA3", e1.b, "fB0", P, kConcaveOnHump);  // the concave dish
  expectAllowed(humped, "eA3", e1.b, "fB1", P);                     // the convex sphere band
  expectForbidden(humped, "eA3", e3.b, "eB0", P, kConcaveOnHump);   // the notch's concave edge
  expectAllowed(humped, "eA3", e3.b, "eB3", P);                     // a convex edge
  expectAllowed(e3.a, "eA3", e3.b, "eB0", P);                       // unmodified: convex edge
}

TEST(AppendixA, NoContactBetweenConcaveFaceAndPlanarFaceOrStraightEdge) {
  const Scene s = test::loadSample("example2");  // fB0 is the concave dish
  expectForbidden(s.a, "fA1", s.b, "fB0", P, kConcaveFace);
  expectForbidden(s.a, "fA1", s.b, "fB0", PL, kConcaveFace);
  expectForbidden(s.a, "eA1", s.b, "fB0", P, kConcaveFace);
  expectAllowed(s.a, "fA0", s.b, "fB0", P);  // the seed's curved face
  expectAllowed(s.a, "eA0", s.b, "fB0", P);  // a curved edge
  expectAllowed(s.a, "fA1", s.b, "fB1", P);  // a plane on the convex cylinder
}

TEST(Section3_1, LineContactNeedsTwoRuledElements) {
  const Scene cyl = test::loadSample("cylinder_on_slab");
  expectAllowed(cyl.a, "fA0", cyl.b, "fB0", L);  // ruled face - planar face
  expectAllowed(cyl.a, "fA0", cyl.b, "eB0", L);  // ruled face - straight edge
  const Scene cube = test::loadSample("cube_on_slab");
  expectAllowed(cube.a, "eA0", cube.b, "eB0", L);  // straight edge - straight edge
  const Scene sphere = test::loadSample("sphere_on_slab");
  // A non-ruled element is a vertex, a curved edge or a non-ruled face; App. A names each case first.
  expectForbidden(sphere.a, "fA0", sphere.b, "fB0", L, kNonRuled);
  expectForbidden(cyl.a, "eA0", cyl.b, "eB0", L, kCurvedEdge);
  expectForbidden(cube.a, "vA0", cube.b, "eB0", L, kVertex);
}

TEST(Section3_1, PlaneContactOnlyOnPlanarFaceWithPlanarFaceOrPlanarCurve) {
  const Scene cyl = test::loadSample("cylinder_on_slab");
  expectForbidden(cyl.a, "fA0", cyl.b, "fB0", PL, kPlane);  // ruled but not planar
  expectAllowed(cyl.a, "fA1", cyl.b, "fB0", PL);            // the cylinder's flat end
  expectAllowed(cyl.a, "eA0", cyl.b, "fB0", PL);            // its rim, a planar circle
  const Scene e1 = test::loadSample("example1");
  expectForbidden(e1.a, "fA0", e1.b, "fB1", PL, kPlane);  // two curved faces
  const Scene e2 = test::loadSample("example2");
  expectForbidden(e2.a, "eA0", e2.b, "fB1", PL, kPlane);  // planar curve on a cylinder

  Object twisted = cyl.a;  // the rim reclassified as a space curve
  edgeOf(twisted, "eA0").planarCurve = false;
  expectForbidden(twisted, "eA0", cyl.b, "fB0", PL, kPlane);
  expectAllowed(twisted, "eA0", cyl.b, "fB0", P);
}

TEST(AppendixA, PossibleTypes) {
  const Scene cube = test::loadSample("cube_on_slab");
  auto types = [](const Object& a, const std::string& ea, const Object& b, const std::string& eb) {
    return possibleTypes(a, ref(a, ea), b, ref(b, eb));
  };
  using V = std::vector<ContactType>;
  // Planes are ruled surfaces, so Sec. 3.1 and App. A leave L between two planar faces possible; only
  // P is ruled out. (A line-shaped overlap of two coplanar faces lies on their boundaries, so the
  // contact analysis attributes it to edges: the hypothesis is rejected there, not here.)
  EXPECT_EQ(types(cube.a, "fA1", cube.b, "fB0"), (V{L, PL}));
  EXPECT_EQ(types(cube.a, "eA0", cube.b, "fB0"), V{L});
  EXPECT_EQ(types(cube.a, "eA0", cube.b, "eB0"), (V{P, L}));
  EXPECT_EQ(types(cube.a, "vA0", cube.b, "fB0"), V{P});
  const Scene cyl = test::loadSample("cylinder_on_slab");
  EXPECT_EQ(types(cyl.a, "eA0", cyl.b, "fB0"), (V{P, PL}));
  EXPECT_EQ(types(cyl.a, "fA0", cyl.b, "fB0"), (V{P, L}));
  const Scene e3 = test::loadSample("example3");
  EXPECT_EQ(types(e3.a, "fA0", e3.b, "vB0"), V{});
}

TEST(AppendixA, ContactFormations) {
  for (const char* name : {"example1", "example2", "example3", "cube_on_slab", "sphere_on_slab",
                           "cylinder_on_slab", "sphere_in_corner"}) {
    const Scene s = test::loadSample(name);
    for (const SeedSpec& seed : s.seeds) {
      std::string why;
      EXPECT_TRUE(possibleContactFormation(parseContactFormation(seed.cf, s.a, s.b), s.a, s.b, &why))
          << name << " " << seed.cf << ": " << why;
    }
  }
  const Scene e3 = test::loadSample("example3");
  const ContactFormation bad = parseContactFormation("{(fA1-PL-fB2,1),(fA0-P-vB0,1)}", e3.a, e3.b);
  std::string why;
  EXPECT_FALSE(possibleContactFormation(bad, e3.a, e3.b, &why));
  EXPECT_EQ(why.rfind("fA0-P-vB0: ", 0), 0u) << why;
  EXPECT_NE(why.find(kConcaveVertex), std::string::npos) << why;
  EXPECT_TRUE(possibleContactFormation(ContactFormation(), e3.a, e3.b));
}

}  // namespace
}  // namespace catlas
