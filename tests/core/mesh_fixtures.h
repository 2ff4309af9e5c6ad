#pragma once
// Small meshes written by the mesh-import tests into a temporary directory: a cube, an L-shaped prism,
// a tetrahedron, in the text formats assimp reads (ASCII STL, OBJ, OFF, PLY).
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <Eigen/Core>

namespace catlas::test {

using Point = std::array<double, 3>;
using Tri = std::array<int, 3>;

struct MeshData {
  std::vector<Point> points;
  std::vector<Tri> triangles;  // counter-clockwise seen from outside, unless a test scrambles them
};

// One directory per test process (ctest runs each test in its own); removed when the process's tests end.
inline std::filesystem::path meshDirPath() {
  return std::filesystem::temp_directory_path() / ("catlas_mesh_tests_" + std::to_string(::getpid()));
}

inline std::string meshDir() {
  std::filesystem::create_directories(meshDirPath());
  return meshDirPath().string();
}

inline std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = meshDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The box lo..hi, two triangles per side; cubeMesh() is the unit cube [-0.5, 0.5]^3.
inline MeshData boxMesh(const Point& lo, const Point& hi) {
  MeshData m;
  for (int i = 0; i < 8; ++i) m.points.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}
inline MeshData cubeMesh(double h = 0.5) { return boxMesh({-h, -h, -h}, {h, h, h}); }

// An L-shaped prism: the L (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) extruded over z in [0, 1]. Its caps are
// non-convex, and the vertical edge at (1, 1) is concave.
inline MeshData lPrismMesh() {
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  MeshData m;
  for (int z = 0; z < 2; ++z)
    for (const auto& p : xy) m.points.push_back({p[0], p[1], double(z)});
  for (int k = 1; k < 5; ++k) {
    m.triangles.push_back({6, 6 + k, 6 + k + 1});  // top, a fan from (0,0,1): the L is star-shaped from there
    m.triangles.push_back({0, k + 1, k});          // bottom
  }
  for (int k = 0; k < 6; ++k) {
    const int a = k, b = (k + 1) % 6;
    m.triangles.push_back({a, b, 6 + b});
    m.triangles.push_back({a, 6 + b, 6 + a});
  }
  return m;
}

// A square frame: [0,3]^2 with the square hole [1,2]^2, over z in [0, 1]. Its top and bottom faces have a
// hole (two boundary loops); the hole's four vertical edges are concave. Triangle orientation is left
// mixed on purpose (the importer orients).
inline MeshData frameMesh() {
  const double outer[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, inner[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  MeshData m;
  for (int z = 0; z < 2; ++z) {
    for (const auto& p : outer) m.points.push_back({p[0], p[1], double(z)});
    for (const auto& p : inner) m.points.push_back({p[0], p[1], double(z)});
  }
  auto quad = [&](int a, int b, int c, int d) { m.triangles.push_back({a, b, c}), m.triangles.push_back({a, c, d}); };
  for (int k = 0; k < 4; ++k) {
    const int a = k, b = (k + 1) % 4, c = 4 + (k + 1) % 4, d = 4 + k;
    quad(a, b, c, d);               // bottom ring
    quad(8 + a, 8 + b, 8 + c, 8 + d);  // top ring
    quad(a, b, 8 + b, 8 + a);       // outer wall
    quad(d, c, 8 + c, 8 + d);       // hole wall
  }
  return m;
}

// A prism over a regular n-gon of radius 1 (a faceted cylinder), z in [0, 2]; caps fanned from their centres.
inline MeshData prismMesh(int n) {
  MeshData m;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < n; ++k) m.points.push_back({std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n), 2.0 * z});
  m.points.push_back({0, 0, 0});
  m.points.push_back({0, 0, 2});
  for (int k = 0; k < n; ++k) {
    const int a = k, b = (k + 1) % n;
    m.triangles.push_back({a, b, n + b});
    m.triangles.push_back({a, n + b, n + a});
    m.triangles.push_back({2 * n, b, a});
    m.triangles.push_back({2 * n + 1, n + a, n + b});
  }
  return m;
}

inline MeshData tetrahedronMesh() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

inline std::string asciiStl(const MeshData& m) {
  std::ostringstream os;
  os.precision(17);
  os << "solid test\n";
  for (const Tri& t : m.triangles) {
    os << "  facet normal 0 0 0\n    outer loop\n";
    for (int i : t) os << "      vertex " << m.points[i][0] << " " << m.points[i][1] << " " << m.points[i][2] << "\n";
    os << "    endloop\n  endfacet\n";
  }
  os << "endsolid test\n";
  return os.str();
}

inline std::string obj(const MeshData& m) {
  std::ostringstream os;
  os.precision(17);
  for (const Point& p : m.points) os << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Tri& t : m.triangles) os << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return os.str();
}

inline std::string off(const MeshData& m) {
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << m.points.size() << " " << m.triangles.size() << " 0\n";
  for (const Point& p : m.points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Tri& t : m.triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return os.str();
}

inline std::string ply(const MeshData& m) {
  std::ostringstream os;
  os.precision(17);
  os << "ply\nformat ascii 1.0\nelement vertex " << m.points.size()
     << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
     << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Point& p : m.points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const Tri& t : m.triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return os.str();
}

}  // namespace catlas::test
