// A contact state's scene exported with assimp (glTF 2, binary glTF, OBJ) re-imports with assimp as
// two meshes named A and B with the tessellations' triangles, A at the state's pose.
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "io/scene_export.h"
#include "test_helpers.h"

namespace catlas {
namespace {

struct Counts {
  size_t vertices = 0, triangles = 0;
};

// What the file should hold: the distinct (point, normal) pairs the triangles use (grid points that
// coincide, as at a sphere's poles, are one vertex) and the triangles that do not collapse with them.
Counts counts(const ObjectTessellation& t, const Pose& pose) {
  std::map<std::array<float, 6>, int> index;  // as the file stores them: single precision
  Counts c;
  for (const FaceMesh& f : t.faces)
    for (const Eigen::Vector3i& tr : f.triangles) {
      std::set<int> corners;
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = pose * f.vertices[size_t(tr[k])], n = pose.linear() * f.normals[size_t(tr[k])];
        const std::array<float, 6> key{float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())};
        corners.insert(index.try_emplace(key, int(index.size())).first->second);
      }
      c.triangles += corners.size() == 3;
    }
  c.vertices = index.size();
  return c;
}

const aiMesh* meshNamed(const aiScene& s, const std::string& name) {
  for (unsigned i = 0; i < s.mNumMeshes; ++i)
    if (s.mMeshes[i]->mName.C_Str() == name) return s.mMeshes[i];
  return nullptr;
}

bool samePointSet(const aiMesh& m, const ObjectTessellation& t, const Pose& pose, double tol) {
  std::vector<Vec3> written, read;
  for (const FaceMesh& f : t.faces)
    for (const Eigen::Vector3i& tr : f.triangles)
      for (int k = 0; k < 3; ++k) written.push_back(pose * f.vertices[size_t(tr[k])]);
  for (unsigned i = 0; i < m.mNumVertices; ++i) read.emplace_back(m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z);
  auto covered = [tol](const std::vector<Vec3>& from, const std::vector<Vec3>& by) {
    for (const Vec3& p : from)
      if (std::none_of(by.begin(), by.end(), [&](const Vec3& q) { return (p - q).norm() < tol; })) return false;
    return true;
  };
  return covered(written, read) && covered(read, written);
}

double highestZ(const aiMesh& m) {
  double z = -1e300;
  for (unsigned i = 0; i < m.mNumVertices; ++i) z = std::max(z, double(m.mVertices[i].z));
  return z;
}

class SceneExport : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneExport, ReimportsAsTwoNamedMeshesWithTheTessellations) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ObjectTessellation a = tessellate(s.a, 0.01), b = tessellate(s.b, 0.01);
  const Pose pose = poseFromVector({0.25, -0.5, 1, 0.3, 0, 0});  // resting on the slab, turned
  const std::string path = (std::filesystem::temp_directory_path() / (std::string("catlas_export.") + GetParam())).string();
  std::string error;
  const auto format = sceneExportFormatForPath(path);
  ASSERT_TRUE(format);
  ASSERT_TRUE(exportStateScene(a, pose, b, path, *format, &error)) << error;

  Assimp::Importer importer;
  const aiScene* back = importer.ReadFile(path, 0);  // no post-processing: what the file holds
  ASSERT_NE(back, nullptr) << importer.GetErrorString();
  ASSERT_EQ(back->mNumMeshes, 2u);
  const aiMesh* ma = meshNamed(*back, "A");
  const aiMesh* mb = meshNamed(*back, "B");
  ASSERT_TRUE(ma && mb);
  const Counts ca = counts(a, pose), cb = counts(b, Pose::Identity());
  EXPECT_EQ(size_t(ma->mNumFaces), ca.triangles);
  EXPECT_EQ(size_t(mb->mNumFaces), cb.triangles);
  if (*format == SceneExportFormat::Obj) {
    // assimp's OBJ reader gives every triangle corner its own vertex.
    EXPECT_EQ(size_t(ma->mNumVertices), 3 * ca.triangles);
    EXPECT_EQ(size_t(mb->mNumVertices), 3 * cb.triangles);
  } else {
    // assimp's glTF writer joins vertices closer than its own epsilon (~1e-5 of the mesh's size): at
    // most as many as written, and the same point set (every written point has a read one nearby,
    // and the other way round).
    EXPECT_LE(size_t(ma->mNumVertices), ca.vertices);
    EXPECT_GT(size_t(ma->mNumVertices), ca.vertices * 9 / 10);
    EXPECT_EQ(size_t(mb->mNumVertices), cb.vertices);  // a box: nothing to join
    EXPECT_TRUE(samePointSet(*ma, a, pose, 1e-4));
  }
  EXPECT_TRUE(ma->HasNormals());
  // A (unit sphere) at z = 1 reaches z = 2 (to the chordal error); the slab's top is z = 0.
  EXPECT_NEAR(highestZ(*ma), 2.0, 0.02);
  EXPECT_NEAR(highestZ(*mb), 0.0, 1e-6);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Formats, SceneExport, ::testing::Values("gltf", "glb", "obj"));

TEST(SceneExportFormat, BySuffix) {
  EXPECT_EQ(sceneExportFormatForPath("x/state.GLTF"), SceneExportFormat::Gltf);
  EXPECT_EQ(sceneExportFormatForPath("state.glb"), SceneExportFormat::Glb);
  EXPECT_EQ(sceneExportFormatForPath("state.obj"), SceneExportFormat::Obj);
  EXPECT_FALSE(sceneExportFormatForPath("state.stl"));
  EXPECT_FALSE(sceneExportFormatForPath("state"));
}

TEST(SceneExportFormat, UnwritablePathIsAnError) {
  const Scene s = test::loadSample("sphere_on_slab");
  const ObjectTessellation a = tessellate(s.a, 0.05), b = tessellate(s.b, 0.05);
  std::string error;
  EXPECT_FALSE(exportStateScene(a, Pose::Identity(), b, "/no/such/dir/x.obj", SceneExportFormat::Obj, &error));
  EXPECT_NE(error.find("/no/such/dir/x.obj"), std::string::npos) << error;
}

}  // namespace
}  // namespace catlas
