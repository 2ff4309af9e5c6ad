#include "mesh/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <unordered_map>

#include "io/input_error.h"

namespace catlas {
namespace {

std::string fmt(const Vec3& p) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

struct CellHash {
  size_t operator()(const std::array<long long, 3>& c) const {
    // Unsigned arithmetic: it wraps where the signed products of far cells would overflow.
    return size_t(c[0]) * 73856093u ^ size_t(c[1]) * 19349663u ^ size_t(c[2]) * 83492791u;
  }
};

// A triangle using an edge, and whether it runs the edge from the smaller index to the larger.
struct EdgeUse {
  int triangle;
  bool forward;
};

// The grid cell of one coordinate. Clamped so that an absurd coordinate (a fuzzer found 3e300) cannot
// overflow the integer; clamped points share the edge cell, where the distance test still decides.
long long gridCell(double x, double cell) {
  constexpr double kLimit = 4.0e18;  // below 2^63, with room for the neighbour offsets
  return (long long)std::clamp(std::floor(x / cell), -kLimit, kLimit);
}

}  // namespace

Vec3 TriangleMesh::boxMin() const {
  Vec3 m = Vec3::Constant(vertices.empty() ? 0.0 : 1e300);
  for (const Vec3& p : vertices) m = m.cwiseMin(p);
  return m;
}

Vec3 TriangleMesh::boxMax() const {
  Vec3 m = Vec3::Constant(vertices.empty() ? 0.0 : -1e300);
  for (const Vec3& p : vertices) m = m.cwiseMax(p);
  return m;
}

Vec3 TriangleMesh::normal(int t) const {
  const auto& tr = triangles[t];
  const Vec3 c = (vertices[tr[1]] - vertices[tr[0]]).cross(vertices[tr[2]] - vertices[tr[0]]);
  const double n = c.norm();
  return n > 0 ? Vec3(c / n) : Vec3::Zero();
}

TriangleMesh weldVertices(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
                          double tolerance) {
  TriangleMesh out;
  std::vector<int> map(points.size());
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
  const double cell = std::max(tolerance, 1e-300);
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const std::array<long long, 3> c{gridCell(p.x(), cell), gridCell(p.y(), cell), gridCell(p.z(), cell)};
    int found = -1;
    // A point within tolerance lies in this cell or one of its 26 neighbours.
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int w : it->second)
            if ((out.vertices[w] - p).norm() <= tolerance) {
              found = w;
              break;
            }
        }
    if (found < 0) {
      found = int(out.vertices.size());
      out.vertices.push_back(p);
      grid[c].push_back(found);
    }
    map[i] = found;
  }
  for (const auto& t : triangles) {
    const std::array<int, 3> w{map[t[0]], map[t[1]], map[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
      ++out.droppedDegenerate;
      continue;
    }
    out.triangles.push_back(w);
  }
  return out;
}

void checkClosedSolid(TriangleMesh& mesh, const std::string& file) {
  const InputLocation where{file, 0, "", ""};
  if (mesh.triangles.empty()) throw InputError(where, "the file holds no triangles");
  const double size = mesh.size();
  // Slivers have no reliable normal and would become patches with a singular side.
  for (int t = 0; t < int(mesh.triangles.size()); ++t) {
    const auto& tr = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tr[0]], b = mesh.vertices[tr[1]], c = mesh.vertices[tr[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    // |cross| = longest side * height: a height below 1e-9 of the object's size is no triangle.
    if ((b - a).cross(c - a).norm() <= 1e-9 * size * longest)
      throw InputError(where, "triangle " + std::to_string(t) + " " + fmt(a) + " " + fmt(b) + " " + fmt(c) +
                                  " has no area (its corners are in a line); repair the mesh");
  }
  std::unordered_map<long long, std::vector<EdgeUse>> uses;
  uses.reserve(mesh.triangles.size() * 2);
  for (int t = 0; t < int(mesh.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      uses[edgeKey(a, b)].push_back({t, a < b});
    }
  // Count the bad edges, and name the first one in triangle order (stable, unlike the map's order).
  int open = 0, fans = 0;
  long long firstOpen = -1, firstFan = -1;
  for (const auto& [key, list] : uses) open += list.size() == 1, fans += list.size() > 2;
  for (const auto& tr : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const long long key = edgeKey(tr[k], tr[(k + 1) % 3]);
      const size_t count = uses[key].size();
      if (count == 1 && firstOpen < 0) firstOpen = key;
      if (count > 2 && firstFan < 0) firstFan = key;
    }
  auto edgeText = [&](long long key) {
    return "from " + fmt(mesh.vertices[int(key >> 32)]) + " to " + fmt(mesh.vertices[int(key & 0xffffffff)]);
  };
  if (open > 0)
    throw InputError(where, "the mesh is not closed: the edge " + edgeText(firstOpen) + " belongs to one triangle only (open edges: " +
                                std::to_string(open) + "); an object must be a closed solid");
  if (fans > 0)
    throw InputError(where, "the mesh is not a manifold: the edge " + edgeText(firstFan) + " is shared by " +
                                std::to_string(uses[firstFan].size()) + " triangles (such edges: " + std::to_string(fans) + ")");
  // Orient by breadth-first search: neighbours must run their shared edge in opposite senses.
  const int n = int(mesh.triangles.size());
  std::vector<std::vector<int>> adjacent(n);
  for (const auto& [key, list] : uses) adjacent[list[0].triangle].push_back(list[1].triangle), adjacent[list[1].triangle].push_back(list[0].triangle);
  std::vector<int> flip(n, -1);
  flip[0] = 0;
  std::deque<int> queue{0};
  int reached = 1;
  auto runs = [&](int t, int a, int b) {  // does triangle t (with its flip) run a -> b?
    const auto& tr = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tr[k] == a && tr[(k + 1) % 3] == b) return flip[t] == 0;
    return flip[t] == 1;
  };
  while (!queue.empty()) {
    const int t = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      for (const EdgeUse& u : uses[edgeKey(a, b)]) {
        if (u.triangle == t) continue;
        if (flip[u.triangle] < 0) {
          flip[u.triangle] = 0;
          if (runs(u.triangle, a, b) == runs(t, a, b)) flip[u.triangle] = 1;
          queue.push_back(u.triangle);
          ++reached;
        } else if (runs(u.triangle, a, b) == runs(t, a, b)) {
          throw InputError(where, "the mesh cannot be oriented consistently (a one-sided surface?) at the edge " +
                                      edgeText(edgeKey(a, b)));
        }
      }
    }
  }
  if (reached < n)
    throw InputError(where, "the mesh has more than one separate piece (" + std::to_string(n - reached) + " of " +
                                std::to_string(n) + " triangles are not connected to the first); an object must be one solid");
  for (int t = 0; t < n; ++t)
    if (flip[t] == 1) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  // Outward: the enclosed signed volume must be positive.
  double volume = 0;
  for (const auto& tr : mesh.triangles)
    volume += mesh.vertices[tr[0]].dot(mesh.vertices[tr[1]].cross(mesh.vertices[tr[2]])) / 6.0;
  if (volume < 0)
    for (auto& tr : mesh.triangles) std::swap(tr[1], tr[2]);
}

}  // namespace catlas
