#include "geometry/tessellation.h"

#include <algorithm>
#include <cmath>

#include "geometry/edge_curve.h"

namespace catlas {
namespace {

// Largest second-derivative norms over a sample grid, padded for what the grid misses.
void secondDerivativeBounds(const Patch& p, double& muu, double& muv, double& mvv) {
  muu = muv = mvv = 0;
  const int n = 9;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const double u = p.u().lo + p.u().length() * i / (n - 1), v = p.v().lo + p.v().length() * k / (n - 1);
      const SurfaceJet j = p.jet(u, v);
      muu = std::max(muu, j.suu.norm());
      muv = std::max(muv, j.suv.norm());
      mvv = std::max(mvv, j.svv.norm());
    }
  muu *= 1.25, muv *= 1.25, mvv *= 1.25;
}

int cellsFor(double m, double len, double tol, int maxPerSide) {
  // m * (len / n)^2 / 8 <= tol / 3
  const double n = len * std::sqrt(std::max(m, 1e-300) * 3.0 / (8.0 * tol));
  return std::clamp(int(std::ceil(n)), 1, maxPerSide);
}

}  // namespace

size_t ObjectTessellation::triangleCount() const {
  size_t n = 0;
  for (const FaceMesh& f : faces) n += f.triangles.size();
  return n;
}

ObjectTessellation tessellate(const Object& obj, double tol, int maxPerSide) {
  ObjectTessellation out;
  out.chordalTolerance = tol;
  for (int f = 0; f < int(obj.faces.size()); ++f) {
    FaceMesh mesh;
    mesh.face = f;
    for (int pi : obj.faces[f].patches) {
      const Patch& p = obj.patches[pi];
      double muu, muv, mvv;
      secondDerivativeBounds(p, muu, muv, mvv);
      int nu = cellsFor(muu, p.u().length(), tol, maxPerSide), nv = cellsFor(mvv, p.v().length(), tol, maxPerSide);
      // The mixed term: refine both directions until it fits too.
      while (2 * muv * (p.u().length() / nu) * (p.v().length() / nv) / 8 > tol / 3 && (nu < maxPerSide || nv < maxPerSide)) {
        if (nu < maxPerSide) ++nu;
        if (nv < maxPerSide) ++nv;
      }
      const int base = int(mesh.vertices.size());
      for (int k = 0; k <= nv; ++k)
        for (int i = 0; i <= nu; ++i) {
          const double u = p.u().lo + p.u().length() * i / nu, v = p.v().lo + p.v().length() * k / nv;
          mesh.vertices.push_back(p.point(u, v));
          mesh.normals.push_back(p.normal(u, v));
          mesh.vertexPatch.push_back(pi);
          mesh.vertexUV.emplace_back(u, v);
        }
      auto id = [&](int i, int k) { return base + k * (nu + 1) + i; };
      for (int k = 0; k < nv; ++k)
        for (int i = 0; i < nu; ++i) {
          // Counter-clockwise in (u, v), so the winding agrees with the outward normal.
          Eigen::Vector3i t1(id(i, k), id(i + 1, k), id(i + 1, k + 1)), t2(id(i, k), id(i + 1, k + 1), id(i, k + 1));
          if (p.flipped()) std::swap(t1[1], t1[2]), std::swap(t2[1], t2[2]);
          // Skip triangles collapsed at a pole.
          for (const Eigen::Vector3i& t : {t1, t2}) {
            const Vec3 e1 = mesh.vertices[t[1]] - mesh.vertices[t[0]], e2 = mesh.vertices[t[2]] - mesh.vertices[t[0]];
            if (e1.cross(e2).norm() > 1e-14 * std::max(1.0, obj.size() * obj.size())) mesh.triangles.push_back(t);
          }
        }
    }
    out.faces.push_back(std::move(mesh));
  }
  for (int e = 0; e < int(obj.edges.size()); ++e) {
    const EdgeCurve c(obj, e);
    EdgePolyline pl;
    pl.edge = e;
    // Chordal error of a curve segment of length h with curvature k is k h^2 / 8.
    double kmax = 0;
    for (int i = 0; i <= 16; ++i) {
      const CurveJet j = c.jet(c.length() * i / 16);
      const double d = j.d1.norm();
      if (d > 0) kmax = std::max(kmax, (j.d2 - j.d2.dot(j.d1) / (d * d) * j.d1).norm() / (d * d));
    }
    const double len = std::max(obj.edges[e].length, 1e-12);
    const int n = std::clamp(int(std::ceil(len * std::sqrt(1.25 * kmax / (8 * tol)))), 1, 4 * maxPerSide) * int(obj.edges[e].pieces.size());
    for (int i = 0; i <= n; ++i) {
      const double s = c.length() * i / n;
      pl.points.push_back(c.point(s));
      pl.s.push_back(s);
    }
    out.edges.push_back(std::move(pl));
  }
  return out;
}

}  // namespace catlas
