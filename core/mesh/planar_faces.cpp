#include "mesh/planar_faces.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <unordered_map>

namespace catlas {
namespace {

using Tri = std::array<int, 3>;  // mesh vertex indices, counter-clockwise seen from outside

// 2D coordinates in the face's plane, right-handed with the outward normal (so loops run positive).
struct PlaneFrame {
  Vec3 origin, e1, e2;
  PlaneFrame(const Vec3& o, const Vec3& n) : origin(o) {
    e1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    e2 = n.cross(e1);
  }
  Vec2 operator()(const Vec3& p) const { return {(p - origin).dot(e1), (p - origin).dot(e2)}; }
};

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The face's boundary as one loop of vertex indices, counter-clockwise; empty when it is not one simple
// loop (a hole, or two loops touching at a vertex).
std::vector<int> boundaryLoop(const TriangleMesh& mesh, const std::vector<int>& tris, const std::vector<int>& faceOf,
                              int face, const std::unordered_map<long long, std::array<int, 2>>& edgeTris) {
  std::map<int, int> next;
  int count = 0;
  for (int t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      const auto& two = edgeTris.at(edgeKey(a, b));
      const int other = two[0] == t ? two[1] : two[0];
      if (faceOf[other] == face) continue;
      if (next.count(a)) return {};  // two boundary edges leave a: not a simple loop
      next[a] = b;
      ++count;
    }
  std::vector<int> loop{next.begin()->first};
  for (int v = next.begin()->second; v != loop.front(); v = next.at(v)) {
    loop.push_back(v);
    if (int(loop.size()) > count) return {};
  }
  if (int(loop.size()) != count) return {};  // more than one loop: a face with a hole
  return loop;
}

// Drops loop vertices that lie on the straight line between their neighbours: the patches then span
// whole straight sides (the neighbouring face may still have the vertex: sides may match in part).
void dropCollinear(std::vector<int>& loop, const TriangleMesh& mesh, double tol) {
  for (bool changed = true; changed && loop.size() > 3;) {
    changed = false;
    for (size_t i = 0; i < loop.size() && loop.size() > 3; ++i) {
      const Vec3& a = mesh.vertices[loop[(i + loop.size() - 1) % loop.size()]];
      const Vec3& v = mesh.vertices[loop[i]];
      const Vec3& b = mesh.vertices[loop[(i + 1) % loop.size()]];
      const Vec3 d = (b - a).normalized();
      if ((v - a).dot(b - v) > 0 && ((v - a) - (v - a).dot(d) * d).norm() <= tol) {
        loop.erase(loop.begin() + long(i));
        changed = true;
      }
    }
  }
}

bool insideOrOn(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, double eps) {
  return cross2(b - a, p - a) >= -eps && cross2(c - b, p - b) >= -eps && cross2(a - c, p - c) >= -eps;
}

// Ear clipping of a counter-clockwise simple polygon; empty when no ear is found (numerically bad input).
// The search for the next ear starts alternately at the clipped vertex's two neighbours, so a convex
// polygon is cut into a strip of triangles (pairing into bands across it) rather than a fan: fan
// triangles all share one corner, and the builder compares every pair of patch sides whose bounding
// boxes touch, which for a fan is every pair.
std::vector<Tri> earClip(const std::vector<int>& loop, const std::vector<Vec2>& p, double eps) {
  std::vector<int> idx(loop.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = int(i);
  std::vector<Tri> out;
  size_t start = 0;
  while (idx.size() > 3) {
    bool clipped = false;
    const size_t m = idx.size();
    for (size_t k = 0; k < m && !clipped; ++k) {
      const size_t i = (start + k) % m;
      const int a = idx[(i + m - 1) % m], v = idx[i], b = idx[(i + 1) % m];
      if (cross2(p[v] - p[a], p[b] - p[v]) <= eps) continue;  // reflex or straight
      bool empty = true;
      for (int w : idx)
        if (w != a && w != v && w != b && insideOrOn(p[w], p[a], p[v], p[b], eps)) {
          empty = false;
          break;
        }
      if (!empty) continue;
      out.push_back({loop[a], loop[v], loop[b]});
      idx.erase(idx.begin() + long(i));
      clipped = true;
      start = out.size() % 2 ? (i + m - 2) % (m - 1) : i % (m - 1);  // at a, then at b, alternately
    }
    if (!clipped) return {};
  }
  if (cross2(p[idx[1]] - p[idx[0]], p[idx[2]] - p[idx[1]]) <= eps) return {};
  out.push_back({loop[idx[0]], loop[idx[1]], loop[idx[2]]});
  return out;
}

// Pairs triangles sharing a side into convex quadrilaterals (longest shared side first, greedily).
std::vector<PlanarPatch> pairIntoQuads(const std::vector<Tri>& tris, const TriangleMesh& mesh, const PlaneFrame& frame) {
  std::unordered_map<long long, std::vector<int>> byEdge;
  for (int t = 0; t < int(tris.size()); ++t)
    for (int k = 0; k < 3; ++k) byEdge[edgeKey(tris[t][k], tris[t][(k + 1) % 3])].push_back(t);
  auto convex = [&](const std::array<int, 4>& q) {
    for (int k = 0; k < 4; ++k) {
      const Vec2 a = frame(mesh.vertices[q[(k + 3) % 4]]), v = frame(mesh.vertices[q[k]]), b = frame(mesh.vertices[q[(k + 1) % 4]]);
      // sin of the turn at v above 0.01: no corner so nearly straight that the patch nearly folds there.
      if (cross2(v - a, b - v) <= 0.01 * (v - a).norm() * (b - v).norm()) return false;
    }
    return true;
  };
  std::vector<char> used(tris.size(), 0);
  std::vector<PlanarPatch> out;
  for (int t = 0; t < int(tris.size()); ++t) {
    if (used[t]) continue;
    used[t] = 1;
    std::array<int, 4> best{};
    double bestLength = -1;
    int bestMate = -1;
    for (int k = 0; k < 3; ++k) {
      const int a = tris[t][k], b = tris[t][(k + 1) % 3], c = tris[t][(k + 2) % 3];
      for (int s : byEdge[edgeKey(a, b)]) {
        if (used[s]) continue;
        int q = -1;
        for (int w : tris[s])
          if (w != a && w != b) q = w;
        const std::array<int, 4> quad{a, q, b, c};  // t runs a -> b, its mate b -> a beyond that side
        const double length = (mesh.vertices[a] - mesh.vertices[b]).norm();
        if (length > bestLength && convex(quad)) best = quad, bestLength = length, bestMate = s;
      }
    }
    PlanarPatch p;
    if (bestMate >= 0) {
      used[bestMate] = 1;
      for (int k = 0; k < 4; ++k) p.corners[k] = mesh.vertices[best[k]];
    } else {
      p.corners = {mesh.vertices[tris[t][0]], mesh.vertices[tris[t][1]], mesh.vertices[tris[t][2]], mesh.vertices[tris[t][0]]};
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

std::vector<PlanarFace> planarFaces(const TriangleMesh& mesh, const PlanarFaceOptions& options) {
  const int n = int(mesh.triangles.size());
  const double size = std::max(mesh.size(), 1e-300);
  const double planeTol = options.planeTolerance * size;
  std::unordered_map<long long, std::array<int, 2>> edgeTris;  // the mesh is closed: two per edge
  edgeTris.reserve(size_t(n) * 2);
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = edgeTris.try_emplace(edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]), std::array<int, 2>{t, -1});
      if (!fresh) it->second[1] = t;
    }
  std::vector<int> faceOf(n, -1);
  std::vector<PlanarFace> faces;
  for (int seed = 0; seed < n; ++seed) {
    if (faceOf[seed] >= 0) continue;
    const int f = int(faces.size());
    PlanarFace face;
    face.normal = mesh.normal(seed);
    const Vec3 origin = mesh.vertices[mesh.triangles[seed][0]];
    faceOf[seed] = f;
    std::deque<int> queue{seed};
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      face.triangles.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const auto& two = edgeTris.at(edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]));
        const int s = two[0] == t ? two[1] : two[0];
        if (s < 0 || faceOf[s] >= 0 || mesh.normal(s).dot(face.normal) < options.coplanarCos) continue;
        bool inPlane = true;  // against the seed's plane, so that slow bending never accumulates
        for (int w : mesh.triangles[s]) inPlane = inPlane && std::abs((mesh.vertices[w] - origin).dot(face.normal)) <= planeTol;
        if (!inPlane) continue;
        faceOf[s] = f;
        queue.push_back(s);
      }
    }
    std::sort(face.triangles.begin(), face.triangles.end());
    faces.push_back(std::move(face));
  }
  for (int f = 0; f < int(faces.size()); ++f) {
    PlanarFace& face = faces[f];
    const PlaneFrame frame(mesh.vertices[mesh.triangles[face.triangles.front()][0]], face.normal);
    std::vector<Tri> tris;
    std::vector<int> loop = boundaryLoop(mesh, face.triangles, faceOf, f, edgeTris);
    if (!loop.empty()) {
      dropCollinear(loop, mesh, 0.1 * planeTol);
      std::vector<Vec2> p;
      for (int v : loop) p.push_back(frame(mesh.vertices[v]));
      tris = earClip(loop, p, 1e-12 * size * size);
    }
    if (tris.empty())  // not one simple loop, or clipping failed: the mesh's own triangles
      for (int t : face.triangles) tris.push_back(mesh.triangles[t]);
    face.patches = pairIntoQuads(tris, mesh, frame);
  }
  return faces;
}

std::vector<int> cornerVertices(const TriangleMesh& mesh, const std::vector<PlanarFace>& faces) {
  std::vector<std::vector<int>> facesAt(mesh.vertices.size());
  for (int f = 0; f < int(faces.size()); ++f)
    for (int t : faces[f].triangles)
      for (int v : mesh.triangles[t])
        if (facesAt[v].empty() || facesAt[v].back() != f) facesAt[v].push_back(f);
  std::vector<int> out;
  for (int v = 0; v < int(mesh.vertices.size()); ++v) {
    std::sort(facesAt[v].begin(), facesAt[v].end());
    if (std::unique(facesAt[v].begin(), facesAt[v].end()) - facesAt[v].begin() >= 3) out.push_back(v);
  }
  return out;
}

}  // namespace catlas
