// Mesh import (io/mesh_import.h): closed meshes become polyhedral basic objects with planar faces
// (coplanar triangles merged), straight edges and vertices derived by the B-rep builder; bad meshes are
// refused with a message naming the file, and over-limit meshes before anything big is allocated.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>

#include "contact/analyse.h"
#include "io/assimp_assert.h"
#include "io/assimp_isolated.h"
#include "io/mesh_import.h"
#include "mesh/triangle_mesh.h"
#include "mesh_fixtures.h"
#include "test_helpers.h"

namespace catlas {
namespace {

using test::MeshData;

// Removes the generated meshes after the last test of this process.
class MeshDirCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(test::meshDirPath(), ec);
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new MeshDirCleanup);

int countEdges(const Object& o, EdgeClass c) {
  int n = 0;
  for (const Edge& e : o.edges) n += e.cls == c;
  return n;
}

void expectCube(const Object& o) {
  ASSERT_EQ(o.faces.size(), 6u) << o.sourceFile;
  EXPECT_EQ(o.edges.size(), 12u);
  EXPECT_EQ(o.vertices.size(), 8u);
  for (const Face& f : o.faces) {
    EXPECT_TRUE(f.planar) << f.name;
    EXPECT_EQ(f.patches.size(), 1u) << f.name << ": the two triangles of a side are one quadrilateral patch";
    EXPECT_EQ(f.edges.size(), 4u) << f.name;
  }
  for (const Edge& e : o.edges) {
    EXPECT_TRUE(e.straight) << e.name;
    EXPECT_EQ(e.cls, EdgeClass::Convex) << e.name;
    EXPECT_NEAR(e.length, 1.0, 1e-9) << e.name;
  }
  for (const Vertex& v : o.vertices) EXPECT_EQ(v.cls, VertexClass::Convex) << v.name;
}

TEST(MeshImport, CubeFromAsciiStl) {
  const Object o = loadMeshObject(test::writeText("cube.stl", test::asciiStl(test::cubeMesh())), "A");
  expectCube(o);
  EXPECT_EQ(o.faces.front().name, "fA0");
  EXPECT_EQ(o.edges.front().name, "eA0");
}

TEST(MeshImport, CubeFromObjWithMixedTriangleOrientation) {
  MeshData m = test::cubeMesh();
  for (size_t t = 0; t < m.triangles.size(); t += 3) std::swap(m.triangles[t][1], m.triangles[t][2]);
  expectCube(loadMeshObject(test::writeText("cube.obj", test::obj(m)), "B"));
}

TEST(MeshImport, SubdividedCubeSidesStillGiveOnePatchEach) {
  // Each side a 3 x 3 grid of squares (18 triangles): collinear boundary vertices are dropped and the
  // side becomes one quadrilateral; the neighbours' sides meet it in part, which the builder accepts.
  MeshData m;
  const int n = 3;
  auto id = [&](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) m.points.push_back({double(i) / n, double(j) / n, double(k) / n});
  auto quad = [&](int a, int b, int c, int d) { m.triangles.push_back({a, b, c}), m.triangles.push_back({a, c, d}); };
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      quad(id(a, b, 0), id(a, b + 1, 0), id(a + 1, b + 1, 0), id(a + 1, b, 0));
      quad(id(a, b, n), id(a + 1, b, n), id(a + 1, b + 1, n), id(a, b + 1, n));
      quad(id(a, 0, b), id(a + 1, 0, b), id(a + 1, 0, b + 1), id(a, 0, b + 1));
      quad(id(a, n, b), id(a, n, b + 1), id(a + 1, n, b + 1), id(a + 1, n, b));
      quad(id(0, a, b), id(0, a, b + 1), id(0, a + 1, b + 1), id(0, a + 1, b));
      quad(id(n, a, b), id(n, a + 1, b), id(n, a + 1, b + 1), id(n, a, b + 1));
    }
  expectCube(loadMeshObject(test::writeText("grid_cube.off", test::off(m)), "A"));
}

TEST(MeshImport, LShapedPrismHasOneConcaveEdge) {
  const Object o = loadMeshObject(test::writeText("l_prism.obj", test::obj(test::lPrismMesh())), "A");
  EXPECT_EQ(o.faces.size(), 8u);
  EXPECT_EQ(o.edges.size(), 18u);
  EXPECT_EQ(o.vertices.size(), 12u);
  EXPECT_EQ(countEdges(o, EdgeClass::Concave), 1);
  EXPECT_EQ(countEdges(o, EdgeClass::Convex), 17);
  for (const Edge& e : o.edges) {
    EXPECT_TRUE(e.straight) << e.name;
    if (e.cls != EdgeClass::Concave) continue;
    const Vertex& v0 = o.vertices[e.vertices[0]];
    EXPECT_NEAR(v0.position.x(), 1, 1e-9);
    EXPECT_NEAR(v0.position.y(), 1, 1e-9);
  }
  int convexConcave = 0;
  for (const Vertex& v : o.vertices) convexConcave += v.cls == VertexClass::ConvexConcave;
  EXPECT_EQ(convexConcave, 2) << "the two ends of the concave edge";
  for (const Face& f : o.faces) {
    EXPECT_TRUE(f.planar) << f.name;
    EXPECT_LE(f.patches.size(), 2u) << f.name << ": an L is two quadrilaterals";
  }
}

TEST(MeshImport, FrameWithAHoleKeepsItsRingFacesWhole) {
  const Object o = loadMeshObject(test::writeText("frame.obj", test::obj(test::frameMesh())), "A");
  EXPECT_EQ(o.faces.size(), 10u);
  EXPECT_EQ(o.edges.size(), 24u);
  EXPECT_EQ(o.vertices.size(), 16u);
  EXPECT_EQ(countEdges(o, EdgeClass::Concave), 4);
  EXPECT_EQ(countEdges(o, EdgeClass::Convex), 20);
  int rings = 0;
  for (const Face& f : o.faces) {
    EXPECT_TRUE(f.planar) << f.name;
    if (f.edges.size() != 8) continue;
    ++rings;
    EXPECT_EQ(f.patches.size(), 4u) << f.name << ": four trapezoids";
  }
  EXPECT_EQ(rings, 2) << "top and bottom are faces with a hole, bounded by 8 edges each";
}

TEST(MeshImport, TetrahedronFromPly) {
  const Object o = loadMeshObject(test::writeText("tetra.ply", test::ply(test::tetrahedronMesh())), "A");
  EXPECT_EQ(o.faces.size(), 4u);
  EXPECT_EQ(o.edges.size(), 6u);
  EXPECT_EQ(o.vertices.size(), 4u);
  for (const Face& f : o.faces) EXPECT_EQ(f.patches.size(), 1u);
  EXPECT_EQ(countEdges(o, EdgeClass::Convex), 6);
}

TEST(MeshImport, GltfNodeTransformIsApplied) {
  // tests/fixtures/tetra_translated.gltf: the tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1) in a buffer
  // embedded as base64, placed by its node one unit up.
  const Object o = loadMeshObject(std::string(CATLAS_FIXTURES_DIR) + "/tetra_translated.gltf", "A");
  EXPECT_EQ(o.faces.size(), 4u);
  EXPECT_EQ(o.edges.size(), 6u);
  ASSERT_EQ(o.vertices.size(), 4u);
  double top = 0;
  for (const Vertex& v : o.vertices) top = std::max(top, v.position.z());
  EXPECT_NEAR(top, 2, 1e-9);
}

TEST(MeshImport, CubeFromBinaryStl) {
  const MeshData m = test::cubeMesh();
  std::string bytes(80, ' ');
  const std::uint32_t n = std::uint32_t(m.triangles.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    float f[12] = {};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = float(m.points[t[k]][c]);
    bytes.append(reinterpret_cast<const char*>(f), sizeof f);
    bytes.append(2, '\0');
  }
  expectCube(loadMeshObject(test::writeText("cube_binary.stl", bytes), "A"));
}

TEST(MeshImport, ScaleMultipliesCoordinates) {
  MeshImportOptions opt;
  opt.read.scale = 0.01;
  const Object o = loadMeshObject(test::writeText("cube100.stl", test::asciiStl(test::cubeMesh(50))), "A", opt);
  expectCube(o);
}

TEST(MeshImport, YamlRoundTripGivesTheSameObject) {
  const std::string path = test::writeText("l_prism_rt.stl", test::asciiStl(test::lPrismMesh()));
  std::string summary;
  const std::string yaml = meshObjectYaml(path, "B", {}, &summary);
  EXPECT_NE(summary.find("20 triangles -> 8 planar faces, 10 patches; 18 edges, 12 vertices"), std::string::npos) << summary;
  const Object direct = loadMeshObject(path, "B");
  const Object fromYaml = loadObjectText(yaml, "B", "l_prism.yaml");
  ASSERT_EQ(fromYaml.faces.size(), direct.faces.size()) << yaml;
  EXPECT_EQ(fromYaml.edges.size(), direct.edges.size());
  EXPECT_EQ(fromYaml.vertices.size(), direct.vertices.size());
  for (size_t f = 0; f < direct.faces.size(); ++f) {
    EXPECT_EQ(fromYaml.faces[f].name, direct.faces[f].name);
    EXPECT_NEAR((fromYaml.faces[f].planeNormal - direct.faces[f].planeNormal).norm(), 0, 1e-12);
  }
}

void expectRefused(const std::string& path, const std::string& words, const MeshImportOptions& opt = {}) {
  try {
    loadMeshObject(path, "A", opt);
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  }
}

TEST(MeshImport, OpenMeshIsRefusedNamingTheFileAndAnEdge) {
  MeshData m = test::cubeMesh();
  m.triangles.pop_back();  // a hole in the last side
  expectRefused(test::writeText("open_cube.stl", test::asciiStl(m)), "the mesh is not closed: the edge from (");
}

TEST(MeshImport, NonManifoldEdgeIsRefused) {
  MeshData m = test::cubeMesh();
  m.points.push_back({0, 0, 2});
  m.triangles.push_back({4, 5, 8});  // a fin on the top edge 4-5
  m.triangles.push_back({5, 4, 8});
  expectRefused(test::writeText("fin.obj", test::obj(m)), "is shared by 4 triangles");
}

TEST(MeshImport, TwoSeparateSolidsAreRefused) {
  MeshData m = test::cubeMesh();
  const MeshData t = test::tetrahedronMesh();
  for (const auto& p : t.points) m.points.push_back({p[0] + 3, p[1], p[2]});
  for (const auto& tr : t.triangles) m.triangles.push_back({tr[0] + 8, tr[1] + 8, tr[2] + 8});
  expectRefused(test::writeText("two.obj", test::obj(m)), "more than one separate piece");
}

TEST(MeshImport, OverTheTriangleLimitIsRefusedBeforeReading) {
  MeshImportOptions small;
  small.read.maxTriangles = 10;
  expectRefused(test::writeText("cube_limit.stl", test::asciiStl(test::cubeMesh())), "more triangles than the limit of 10", small);
  expectRefused(test::writeText("cube_limit.obj", test::obj(test::cubeMesh())), "more triangles than the limit of 10", small);
  expectRefused(test::writeText("cube_limit.off", test::off(test::cubeMesh())), "12 triangles, more than the limit of 10", small);
  expectRefused(test::writeText("cube_limit.ply", test::ply(test::cubeMesh())), "12 triangles, more than the limit of 10", small);
}

TEST(MeshImport, MillionTriangleBinaryStlIsRefusedQuickly) {
  // The robustness issue's 10^6-face mesh: a real 50 MB binary STL. The header's count refuses it.
  const std::string path = test::meshDir() + "/million.stl";
  {
    std::ofstream out(path, std::ios::binary);
    char header[80] = "binary STL";
    out.write(header, 80);
    const std::uint32_t n = 1000000;
    out.write(reinterpret_cast<const char*>(&n), 4);
    std::vector<char> facets(50ull * n, 0);
    out.write(facets.data(), std::streamsize(facets.size()));
  }
  const auto start = std::chrono::steady_clock::now();
  expectRefused(path, "the mesh has 1000000 triangles, more than the limit of 20000");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.5);
  std::filesystem::remove(path);
}

TEST(MeshImport, BigAsciiStlIsRefusedAtTheLimitWithoutReadingTheRest) {
  MeshData m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles.assign(30000, {0, 1, 2});
  expectRefused(test::writeText("big_ascii.stl", test::asciiStl(m)), "more triangles than the limit of 20000 (counting stopped there)");
}

TEST(MeshImport, FeaturesTooSmallForTheBuilderAreRefused) {
  // A 1000 x 1 x 0.1 plank: its 0.1 edges are 1e-4 of its size, below the builder's vertex tolerance.
  expectRefused(test::writeText("plank.stl", test::asciiStl(test::boxMesh({0, 0, 0}, {1000, 1, 0.1}))),
                "less than 1.5e-3 of the object's size");
}

TEST(MeshImport, FacetedCylinderCapsAreReCutAndTooFinePolygonsRefused) {
  // A 48-gon prism: each cap's 48 fan triangles (and the centre vertex) become 23 quadrilaterals.
  const Object o = loadMeshObject(test::writeText("prism48.obj", test::obj(test::prismMesh(48))), "A");
  EXPECT_EQ(o.faces.size(), 50u);
  EXPECT_EQ(o.edges.size(), 144u);
  EXPECT_EQ(o.vertices.size(), 96u);
  EXPECT_EQ(countEdges(o, EdgeClass::Convex), 144);
  int caps = 0;
  for (const Face& f : o.faces)
    if (f.edges.size() == 48) {
      ++caps;
      EXPECT_EQ(f.patches.size(), 23u) << f.name;
    }
  EXPECT_EQ(caps, 2);
  // A 128-gon's corners are too sharp for the builder's side matching (it would fail to orient the
  // faces); the importer says why instead.
  expectRefused(test::writeText("prism128.obj", test::obj(test::prismMesh(128))), "too sharp for the B-rep builder");
}

TEST(MeshImport, TooManyPatchesIsRefused) {
  MeshImportOptions opt;
  opt.maxPatches = 5;
  expectRefused(test::writeText("cube_patches.stl", test::asciiStl(test::cubeMesh())), "more than the limit of 5 patches", opt);
}

TEST(MeshImport, GarbageIsAnInputErrorNeverACrash) {
  std::string noise;
  for (int i = 0; i < 5000; ++i) noise += char((i * 7919 + 13) % 256);
  for (const char* name : {"noise.stl", "noise.obj", "noise.ply", "noise.off", "noise.glb", "noise.gltf"})
    EXPECT_THROW(loadMeshObject(test::writeText(name, noise), "A"), InputError) << name;
  EXPECT_THROW(loadMeshObject(test::writeText("empty.stl", ""), "A"), InputError);
  EXPECT_THROW(loadMeshObject(test::writeText("words.obj", "this is not\na mesh at all\n"), "A"), InputError);
  expectRefused(test::meshDir() + "/no_such_file.stl", "cannot open");
  expectRefused(test::meshDir(), "not a mesh file name");
}

TEST(MeshImport, CorruptIndicesAndLyingHeadersAreInputErrors) {
  MeshData m = test::tetrahedronMesh();
  m.triangles.back()[2] = 99;  // no such vertex
  for (const auto& [name, text] : {std::pair{"bad_index.obj", test::obj(m)}, {"bad_index.ply", test::ply(m)}})
    EXPECT_THROW(loadMeshObject(test::writeText(name, text), "A"), InputError) << name;
  // assimp's OFF reader clamps a bad index to the last vertex (and logs it), which here rebuilds the
  // tetrahedron: no error, and no reading outside the arrays either.
  EXPECT_EQ(loadMeshObject(test::writeText("bad_index.off", test::off(m)), "A").faces.size(), 4u);
  // Headers promising far more than the file holds are refused from the header, before assimp reserves.
  expectRefused(test::writeText("liar.off", "OFF\n4000000000 4 0\n0 0 0\n"), "4000000000 vertices");
  // fuzz_mesh: assimp's PLY reader hangs when "end_header" runs into the data; and no vertex element.
  expectRefused(test::writeText("header_runs_on.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                      "element face 1\nproperty list uchar int vertex_indices\n"
                                                      "end_header0 0\n0 1 0\n"),
                "text after 'end_header'");
  expectRefused(test::writeText("no_vertices.ply", "ply\nformat ascii 1.0\nelement face 1\n"
                                                   "property list uchar int vertex_indices\nend_header\n3 0 1 2\n"),
                "no 'element vertex'");
  // fuzz_mesh: a face line "8 0 3 2" that ends early leaves assimp's PLY reader with a face of no
  // indices, on which its post-processing crashed (SIGBUS): refused from the raw faces.
  expectRefused(test::writeText("empty_face.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                                  "property float y\nproperty float z\nelement face 3\n"
                                                  "property list uchar int vertex_indices\nend_header\n"
                                                  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n8 0 3 2\n\xd1\xdf?1 2 3\n"),
                "has no vertex indices");
  expectRefused(test::writeText("liar.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                                            "element face 4\nproperty list uchar int vertex_indices\nend_header\n"),
                "4000000000 vertices");
}


// A fuzz_mesh regression input (tests/fuzz/regressions/mesh/), whole: its first byte picks the format
// (fuzz_mesh.cpp). Empty when the file is missing.
std::string meshRegressionInput(const std::string& name) {
  std::ifstream in(std::string(CATLAS_SAMPLES_DIR) + "/../tests/fuzz/regressions/mesh/" + name, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// fuzz_mesh found this PLY (its first byte picks the format): a face list that made assimp's
// TriangulateProcess fail its own assertion, which in Debian's assimp calls abort(). The raw-face check
// now refuses it before post-processing; io/assimp_assert.cpp stays as the net for any other assertion:
// the symbol assimp calls (through the dynamic symbol table) is ours, and it throws.
TEST(MeshImport, AnAssertionInsideAssimpIsAnInputErrorNotAnAbort) {
  ASSERT_TRUE(assimpAssertionsAreExceptions()) << "this program calls libassimp's aborting aiAssertViolation";
  EXPECT_THROW(Assimp::aiAssertViolation("numOut != pMesh->mNumFaces", "TriangulateProcess.cpp", 238), AssimpAssertion);
  const std::string bytes = meshRegressionInput("ply-triangulate-assert-abort");
  ASSERT_FALSE(bytes.empty()) << "the regression input is missing";
  ASSERT_EQ(bytes[0], '\x02');  // .ply
  expectRefused(test::writeText("triangulate_assert.ply", bytes.substr(1)), "has no vertex indices");
}

// fuzz_mesh found an OFF file that crashes assimp's OFF reader itself (SIGSEGV, Release too). assimp
// runs in a child process (io/assimp_isolated.h): the crash is an InputError naming the file and the
// signal, and this process goes on. A reader that never returns (here: a FIFO nobody writes, which
// blocks the open) is killed at the timeout.
TEST(MeshImport, ACrashOrHangInsideAssimpIsAnInputError) {
  const std::string bytes = meshRegressionInput("off-reader-segv");
  ASSERT_FALSE(bytes.empty()) << "the regression input is missing";
  ASSERT_EQ(bytes[0], '\x03');  // .off
  expectRefused(test::writeText("segv.off", bytes.substr(1)), "assimp crashed reading it (signal 11");
  const std::string fifo = test::meshDir() + "/blocked.off";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  try {
    readTrianglesWithAssimp(fifo, 100, std::chrono::milliseconds(300));
    FAIL() << "a FIFO was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did not finish reading it"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_EQ(loadMeshObject(test::writeText("after.stl", test::asciiStl(test::cubeMesh())), "A").faces.size(), 6u);
}

// fuzz_mesh found a PLY with a coordinate of 3e300: finite, but its weld-grid cell overflowed a long
// long. Such a mesh is refused by size; the weld grid itself clamps (a mesh of merely large numbers, far
// apart in cells, still welds).
TEST(MeshImport, AbsurdCoordinatesAreRefusedAndHugeOnesStillWeld) {
  MeshData m = test::tetrahedronMesh();
  m.points[3] = {0, 0, 3e30};  // a float in the PLY; 3e300 would read as infinity
  expectRefused(test::writeText("absurd.ply", test::ply(m)), "more than the");
  const std::vector<Vec3> points{{0, 0, 0}, {1e300, 0, 0}, {0, 1, 0}, {1e300, 0, 0}};
  EXPECT_EQ(weldVertices(points, {{0, 1, 2}, {0, 3, 2}}, 1e-9).vertices.size(), 3u);
}

TEST(MeshImport, SceneWithAMeshCubeOnASlabGivesOnePlaneContact) {
  const Scene s = test::loadSample("mesh_cube_on_slab");
  expectCube(s.a);
  EXPECT_TRUE(s.a.faces[1].planar);
  EXPECT_NEAR(s.a.faces[1].planeNormal.z(), -1, 1e-12) << "fA1 is the bottom";
  const ContactModel model(s.a, s.b, s.tolerance);
  const Pose pose = poseFromVector({1, 2, 0.5, 0, 0, 0.7});
  const Analysis at = analyse(model, pose);
  EXPECT_FALSE(at.penetration);
  EXPECT_EQ(at.cf.text(s.a, s.b), "{(fA1-PL-fB0,1)}");
  Pose lower = pose;
  lower.translation().z() -= 1e-3;
  EXPECT_TRUE(analyse(model, lower).penetration);
}

TEST(MeshImport, PolyhedralPairCubeOnAMeshSlab) {
  // Both objects from meshes: the contacts of a face, an edge and a vertex of the cube on the slab's top.
  const std::string dir = test::meshDir();
  test::writeText("pair_cube.stl", test::asciiStl(test::cubeMesh()));
  test::writeText("pair_slab.obj", test::obj(test::boxMesh({-5, -5, -1}, {5, 5, 0})));
  const Scene s = loadSceneText("A: pair_cube.stl\nB: pair_slab.obj\n", "pair.yaml", dir);
  const ContactModel model(s.a, s.b, s.tolerance);
  auto faceWithNormal = [](const Object& o, const Vec3& n) {
    for (const Face& f : o.faces)
      if ((f.planeNormal - n).norm() < 1e-9) return f.name;
    return std::string("none");
  };
  const std::string bottom = faceWithNormal(s.a, -Vec3::UnitZ()), top = faceWithNormal(s.b, Vec3::UnitZ());
  EXPECT_EQ(analyse(model, poseFromVector({1, 2, 0.5, 0, 0, 0.7})).cf.text(s.a, s.b), "{(" + bottom + "-PL-" + top + ",1)}");
  const Analysis edgeDown = analyse(model, poseFromVector({0, 0, std::sqrt(0.5), M_PI / 4, 0, 0}));
  ASSERT_EQ(edgeDown.regions.size(), 1u) << edgeDown.cf.text(s.a, s.b);
  EXPECT_EQ(edgeDown.regions[0].pc.a.kind, ElementKind::Edge);
  EXPECT_EQ(edgeDown.regions[0].pc.type, ContactType::Line) << edgeDown.cf.text(s.a, s.b);
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(std::acos(1 / std::sqrt(3.0)), Vec3(1, -1, 0).normalized()).toRotationMatrix();
  p.translation() = Vec3(0.2, 0.1, std::sqrt(3.0) / 2);
  const Analysis vertexDown = analyse(model, p);
  ASSERT_EQ(vertexDown.regions.size(), 1u) << vertexDown.cf.text(s.a, s.b);
  EXPECT_EQ(vertexDown.regions[0].pc.a.kind, ElementKind::Vertex);
  EXPECT_EQ(vertexDown.regions[0].pc.type, ContactType::Point) << vertexDown.cf.text(s.a, s.b);
}

TEST(MeshImport, SceneMeshMapWithScaleAndErrorsNameTheScene) {
  const std::string dir = test::meshDir();
  test::writeText("cube_mm.obj", test::obj(test::cubeMesh(500)));
  test::writeText("cube.stl", test::asciiStl(test::cubeMesh()));
  const Scene s = loadSceneText("A: {mesh: cube_mm.obj, scale: 0.001}\nB: cube_mm.obj\n", "mm.yaml", dir);
  expectCube(s.a);
  EXPECT_NEAR(s.b.size(), 1000 * std::sqrt(3.0), 1e-9);
  try {
    loadSceneText("A: cube.stl\nB: {mesh: missing.stl}\n", "bad.yaml", dir);
    FAIL() << "a missing mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2: object B:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing.stl: cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadSceneText("A: {mesh: cube_mm.obj, scael: 2}\nB: cube_mm.obj\n", "typo.yaml", dir), InputError);
}


// Runs the CLI with stderr merged into the output.
std::pair<int, std::string> runCli(const std::string& args) {
  FILE* pipe = popen((std::string("'") + CATLAS_CLI + "' " + args + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  for (size_t n; pipe && (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(MeshImport, CliImportMeshWritesAnObjectFileAndInspectReadsMeshes) {
  const std::string mesh = test::writeText("cli_l.off", test::off(test::lPrismMesh()));
  const std::string yaml = test::meshDir() + "/cli_l.yaml";
  auto [code, out] = runCli("import-mesh '" + mesh + "' --out '" + yaml + "' --role B");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("20 triangles -> 8 planar faces"), std::string::npos) << out;
  const Object o = loadObjectFile(yaml, "B");
  EXPECT_EQ(o.faces.size(), 8u);
  EXPECT_EQ(o.faces.front().name, "fB0");
  EXPECT_EQ(countEdges(o, EdgeClass::Concave), 1);
  std::tie(code, out) = runCli("inspect '" + mesh + "'");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("(8 faces, 18 edges, 12 vertices)"), std::string::npos) << out;
  EXPECT_NE(out.find("straight, concave"), std::string::npos) << out;
  MeshData open = test::tetrahedronMesh();
  open.triangles.pop_back();
  const std::string bad = test::writeText("cli_open.obj", test::obj(open));
  std::tie(code, out) = runCli("inspect '" + bad + "'");
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("catlas: error: " + bad + ": the mesh is not closed"), std::string::npos) << out;
  std::tie(code, out) = runCli("import-mesh '" + bad + "' --out '" + test::meshDir() + "/never.yaml'");
  EXPECT_EQ(code, 2) << out;
  EXPECT_FALSE(std::filesystem::exists(test::meshDir() + "/never.yaml"));
}

}  // namespace
}  // namespace catlas
