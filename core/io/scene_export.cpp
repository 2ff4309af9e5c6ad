#include "io/scene_export.h"

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <array>
#include <cctype>
#include <map>
#include <vector>
#include <memory>

namespace catlas {
namespace {

// One aiMesh of all an object's faces. Grid points that coincide in the file's single precision (a
// sphere's pole row, a seam) with the same normal become one vertex, triangles that collapse with them are dropped and points no
// triangle uses are left out: the file holds a clean mesh, and glTF readers (which merge such points
// themselves) read back what was written. A crease keeps its two normals (two vertices).
aiMesh* objectMesh(const ObjectTessellation& t, const Pose& pose, const char* name, unsigned material) {
  std::map<std::array<float, 6>, unsigned> index;  // (position, normal) as the file stores them -> vertex
  std::vector<Vec3> points, normals;
  std::vector<std::array<unsigned, 3>> triangles;
  for (const FaceMesh& f : t.faces) {
    auto vertex = [&](int i) {
      const Vec3 p = pose * f.vertices[size_t(i)], n = pose.linear() * f.normals[size_t(i)];
      const std::array<float, 6> key{float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())};
      const auto [it, added] = index.try_emplace(key, unsigned(points.size()));
      if (added) points.push_back(p), normals.push_back(n);
      return it->second;
    };
    for (const Eigen::Vector3i& tr : f.triangles) {
      const std::array<unsigned, 3> v{vertex(tr[0]), vertex(tr[1]), vertex(tr[2])};
      if (v[0] != v[1] && v[1] != v[2] && v[0] != v[2]) triangles.push_back(v);
    }
  }
  auto* mesh = new aiMesh;  // owned by the aiScene, which deletes it (and its arrays) with delete / delete[]
  mesh->mName = name;
  mesh->mMaterialIndex = material;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = unsigned(points.size());
  mesh->mVertices = new aiVector3D[points.size()];
  mesh->mNormals = new aiVector3D[points.size()];
  for (size_t i = 0; i < points.size(); ++i) {
    mesh->mVertices[i] = aiVector3D(ai_real(points[i].x()), ai_real(points[i].y()), ai_real(points[i].z()));
    mesh->mNormals[i] = aiVector3D(ai_real(normals[i].x()), ai_real(normals[i].y()), ai_real(normals[i].z()));
  }
  mesh->mNumFaces = unsigned(triangles.size());
  mesh->mFaces = new aiFace[triangles.size()];
  for (size_t i = 0; i < triangles.size(); ++i) {
    mesh->mFaces[i].mNumIndices = 3;
    mesh->mFaces[i].mIndices = new unsigned[3]{triangles[i][0], triangles[i][1], triangles[i][2]};
  }
  return mesh;
}

aiMaterial* material(const char* name, float r, float g, float b) {
  auto* m = new aiMaterial;
  const aiString n(name);
  m->AddProperty(&n, AI_MATKEY_NAME);
  const aiColor4D colour(r, g, b, 1.0f);
  m->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  m->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);  // glTF 2's PBR base colour
  return m;
}

const char* formatId(SceneExportFormat f) {
  switch (f) {
    case SceneExportFormat::Gltf: return "gltf2";
    case SceneExportFormat::Glb: return "glb2";  // assimp's "glb" is glTF 1
    case SceneExportFormat::Obj: return "obj";
  }
  return "";
}

}  // namespace

std::optional<SceneExportFormat> sceneExportFormatForPath(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == "gltf") return SceneExportFormat::Gltf;
  if (ext == "glb") return SceneExportFormat::Glb;
  if (ext == "obj") return SceneExportFormat::Obj;
  return std::nullopt;
}

bool exportStateScene(const ObjectTessellation& a, const Pose& poseA, const ObjectTessellation& b,
                      const std::string& path, SceneExportFormat format, std::string* error) {
  aiScene scene;  // its destructor frees everything below
  scene.mNumMeshes = 2;
  scene.mMeshes = new aiMesh*[2]{objectMesh(a, poseA, "A", 0), objectMesh(b, Pose::Identity(), "B", 1)};
  scene.mNumMaterials = 2;
  // The GUI's colours: A orange, B blue.
  scene.mMaterials = new aiMaterial*[2]{material("A", 0.95f, 0.55f, 0.15f), material("B", 0.30f, 0.50f, 0.85f)};
  scene.mRootNode = new aiNode("contact state");
  scene.mRootNode->mNumChildren = 2;
  scene.mRootNode->mChildren = new aiNode*[2];
  for (unsigned i = 0; i < 2; ++i) {
    auto* node = new aiNode(i == 0 ? "A" : "B");
    node->mParent = scene.mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    scene.mRootNode->mChildren[i] = node;
  }
  Assimp::Exporter exporter;
  aiReturn written = aiReturn_FAILURE;
  try {
    written = exporter.Export(&scene, formatId(format), path);
  } catch (const std::exception& e) {  // AssimpAssertion (assimp_assert.h) or assimp's own exceptions
    *error = path + ": cannot export: " + e.what();
    return false;
  }
  if (written != aiReturn_SUCCESS) {
    *error = path + ": cannot export: " + exporter.GetErrorString();
    return false;
  }
  return true;
}

}  // namespace catlas
