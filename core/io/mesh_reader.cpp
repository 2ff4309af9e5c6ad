#include "io/mesh_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/assimp_isolated.h"
#include "io/input_error.h"

namespace catlas {
namespace {

// The largest coordinate a mesh vertex may have, after scaling (see readMeshFile).
constexpr double kMaxCoordinate = 1e9;

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

[[noreturn]] void tooBig(const std::string& path, std::size_t count, bool atLeast, std::size_t limit) {
  std::ostringstream os;
  if (atLeast) os << "the mesh has more triangles than the limit of " << limit << " (counting stopped there)";
  else os << "the mesh has " << count << " triangles, more than the limit of " << limit;
  os << "; simplify it (decimate it, or merge its coplanar triangles) before importing";
  throw InputError({path, 0, "", ""}, os.str());
}

// A closed mesh has fewer vertices than corners of triangles, so more than 3 per allowed triangle is
// refused too: a header claiming 10^9 vertices must not make assimp reserve them.
[[noreturn]] void tooManyVertices(const std::string& path, std::size_t count, bool atLeast, std::size_t limit) {
  std::ostringstream os;
  if (atLeast) os << "the mesh has more than " << count << " vertices";
  else os << "the mesh has " << count << " vertices";
  os << ", more than 3 per triangle of the limit of " << limit << " triangles; simplify it before importing";
  throw InputError({path, 0, "", ""}, os.str());
}

// Counts faces (and vertices) without building anything, and throws as soon as a count is over the
// limit. Formats it cannot count cheaply (glTF) are bounded by file size instead.
void preScan(const std::string& path, const std::string& ext, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!in || ec) throw InputError({path, 0, "", ""}, "cannot open the file (missing, unreadable or not a file)");
  const std::size_t maxVertices = 3 * limit + 3;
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
    std::size_t count = 0, vertices = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.size() < 2 || !std::isspace(static_cast<unsigned char>(line[1]))) continue;
      if (line[0] == 'v' && ++vertices > maxVertices) tooManyVertices(path, maxVertices, true, limit);
      if (line[0] != 'f') continue;
      std::istringstream ls(line.substr(1));
      std::size_t corners = 0;
      for (std::string w; ls >> w;) ++corners;
      if (corners >= 3 && (count += corners - 2) > limit) tooBig(path, limit, true, limit);
    }
  } else if (ext == ".ply") {
    // "element vertex N" and "element face N" in the header (the same in ASCII and binary PLY). A header
    // must end with "end_header": assimp 5.2's PLY reader runs for minutes on one that does not (found
    // by fuzz_mesh: a 210-byte file), and on one whose "end_header" runs into the data ("end_header0 0",
    // a 193-byte file), so the line must be exactly that; a header without vertex and face elements is
    // no mesh either.
    bool ended = false, hasVertices = false, hasFaces = false;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("end_header", 0) == 0) {
        if (line.find_first_not_of(" \t\r", 10) != std::string::npos)
          throw InputError({path, 0, "", ""}, "not a PLY mesh: text after 'end_header' on its line");
        ended = true;
        break;
      }
      std::istringstream ls(line);
      std::string a, b;
      long long n = -1;
      if (!(ls >> a >> b >> n) || a != "element" || n < 0) continue;
      hasFaces |= b == "face";
      hasVertices |= b == "vertex";
      if (b == "face" && std::size_t(n) > limit) tooBig(path, std::size_t(n), false, limit);
      if (b == "vertex" && std::size_t(n) > maxVertices) tooManyVertices(path, std::size_t(n), false, limit);
    }
    if (!ended) throw InputError({path, 0, "", ""}, "not a PLY mesh: its header has no 'end_header' line");
    if (!hasVertices || !hasFaces)
      throw InputError({path, 0, "", ""}, "not a PLY mesh: its header declares no 'element vertex' or no 'element face'");
  } else if (ext == ".off") {
    // "nv nf ne" on the first line with numbers (after "OFF", possibly on the same line; # comments).
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("OFF", 0) == 0) line = line.substr(3);
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      std::istringstream ls(line);
      long long nv = -1, nf = -1;
      ls >> nv >> nf;
      if (nf > 0 && std::size_t(nf) > limit) tooBig(path, std::size_t(nf), false, limit);
      if (nv > 0 && std::size_t(nv) > maxVertices) tooManyVertices(path, std::size_t(nv), false, limit);
      break;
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
  // assimp runs in a child process (assimp_isolated.h): a crash or hang inside it is an InputError here.
  const AssimpTriangles read = readTrianglesWithAssimp(path, options.maxTriangles);
  if (read.triangles.size() > options.maxTriangles) tooBig(path, read.triangles.size(), false, options.maxTriangles);
  std::vector<Vec3> points;
  points.reserve(read.vertices.size());
  for (std::size_t i = 0; i < read.vertices.size(); ++i) {
    const auto& v = read.vertices[i];
    const Vec3 p = options.scale * Vec3(v[0], v[1], v[2]);
    if (!p.allFinite()) throw InputError(where, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    // Far beyond any object this tool can reason about (ε is relative to the object's size; a model
    // in metres or millimetres is well inside), and where squared distances would overflow.
    if (p.lpNorm<Eigen::Infinity>() > kMaxCoordinate)
      throw InputError(where, "vertex " + std::to_string(i) + " lies " + std::to_string(p.lpNorm<Eigen::Infinity>()) +
                                  " from the origin: more than the " + std::to_string(kMaxCoordinate) + " a mesh may span");
    points.push_back(p);
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(read.triangles.size());
  for (std::size_t f = 0; f < read.triangles.size(); ++f) {
    const auto& t = read.triangles[f];
    for (const uint32_t k : t)
      if (k >= points.size())
        throw InputError(where, "triangle " + std::to_string(f) + " uses vertex " + std::to_string(k) + ", but the mesh has only " +
                                    std::to_string(points.size()));
    triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
  }
  if (triangles.empty()) throw InputError(where, "the file holds no triangles (is it a mesh?)");
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // Far below the B-rep builder's join tolerance (1e-5), far above float rounding (1e-7 relative of a
  // coordinate, which the diagonal bounds).
  return weldVertices(points, triangles, 1e-7 * (hi - lo).norm() + 1e-300);
}

}  // namespace catlas
