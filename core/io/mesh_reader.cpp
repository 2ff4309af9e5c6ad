#include "io/mesh_reader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.h"

namespace catlas {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

[[noreturn]] void tooBig(const std::string& path, std::size_t count, bool atLeast, std::size_t limit) {
  std::ostringstream os;
  os << "the mesh has " << (atLeast ? "more than " : "") << count << " triangles, more than the limit of " << limit
     << "; simplify it (decimate it, or merge its coplanar triangles) before importing";
  throw InputError({path, 0, "", ""}, os.str());
}

// Counts faces without building anything, and throws as soon as the count is over the limit.
// Formats it cannot count cheaply (glTF) are bounded by file size instead.
void preScan(const std::string& path, const std::string& ext, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, "", ""}, "cannot open the file (missing or unreadable)");
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError({path, 0, "", ""}, "cannot open the file (missing, unreadable or not a file)");
  if (ext == ".stl") {
    char header[84] = {};
    in.read(header, 84);
    std::uint32_t n = 0;
    std::memcpy(&n, header + 80, 4);
    if (in.gcount() == 84 && bytes == 84 + 50ull * n) {  // binary STL: the count is in the header
      if (n > limit) tooBig(path, n, false, limit);
      return;
    }
    in.clear();
    in.seekg(0);
    std::size_t count = 0;
    for (std::string word; in >> word;)
      if (word == "facet" && ++count > limit) tooBig(path, limit, true, limit);
  } else if (ext == ".obj") {
    std::size_t count = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.size() < 2 || line[0] != 'f' || !std::isspace(static_cast<unsigned char>(line[1]))) continue;
      std::istringstream ls(line.substr(1));
      std::size_t corners = 0;
      for (std::string w; ls >> w;) ++corners;
      if (corners >= 3 && (count += corners - 2) > limit) tooBig(path, limit, true, limit);
    }
  } else if (ext == ".ply" || ext == ".off") {
    // PLY: "element face N" in the header; OFF: "nv nf ne" on the first line with numbers.
    for (std::string line; std::getline(in, line);) {
      std::istringstream ls(line);
      std::string a, b;
      long long n = -1;
      if (ext == ".ply") {
        if (line.rfind("end_header", 0) == 0) break;
        if (ls >> a >> b >> n && a == "element" && b == "face") {
          if (n > 0 && std::size_t(n) > limit) tooBig(path, std::size_t(n), false, limit);
          break;
        }
      } else {
        if (line.rfind("OFF", 0) == 0) line = line.substr(3), ls = std::istringstream(line);
        long long nv = -1;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t\r")] == '#') continue;
        if (ls >> nv >> n && n > 0 && std::size_t(n) > limit) tooBig(path, std::size_t(n), false, limit);
        break;
      }
    }
  } else if (bytes > 1000ull * limit + (1u << 20)) {
    std::ostringstream os;
    os << "the file is " << bytes / (1 << 20) << " MB, too large for a mesh of at most " << limit << " triangles";
    throw InputError({path, 0, "", ""}, os.str());
  }
}

}  // namespace

bool isMeshPath(const std::string& path) {
  const std::string e = lowerExtension(path);
  return e == ".stl" || e == ".obj" || e == ".ply" || e == ".off" || e == ".gltf" || e == ".glb";
}

TriangleMesh readMeshFile(const std::string& path, const MeshReadOptions& options) {
  const InputLocation where{path, 0, "", ""};
  if (!isMeshPath(path))
    throw InputError(where, "not a mesh file name (expected .stl, .obj, .ply, .off, .gltf or .glb)");
  if (!(options.scale > 0) || !std::isfinite(options.scale)) throw InputError(where, "scale must be a positive number");
  preScan(path, lowerExtension(path), options.maxTriangles);
  Assimp::Importer importer;
  // Only triangles are wanted: points and lines are dropped, polygons triangulated, the node hierarchy
  // (glTF, OBJ groups) flattened into world coordinates.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (!scene) throw InputError(where, std::string("cannot read the mesh: ") + importer.GetErrorString());
  std::size_t total = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) total += scene->mMeshes[m]->mNumFaces;
  if (total > options.maxTriangles) tooBig(path, total, false, options.maxTriangles);
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = int(points.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      const Vec3 p = options.scale * Vec3(v.x, v.y, v.z);
      if (!p.allFinite()) throw InputError(where, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
      points.push_back(p);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  if (triangles.empty()) throw InputError(where, "the file holds no triangles (is it a mesh?)");
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // Far below the B-rep builder's join tolerance (1e-5), far above float rounding (1e-7 relative of a
  // coordinate, which the diagonal bounds).
  return weldVertices(points, triangles, 1e-7 * (hi - lo).norm() + 1e-300);
}

}  // namespace catlas
