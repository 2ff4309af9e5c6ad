#include "contact/normal_cone.h"

#include <Eigen/Dense>
#include <cmath>

#include "topology/boundary_matching.h"

namespace catlas {

Vec3 LocalCone::mean() const {
  Vec3 m = Vec3::Zero();
  // At a convex vertex the surface around it falls away from the outward side, so minus the star's
  // sum points out. At a concave vertex (a notch's corner) the star rises towards the outside, so that
  // sign would point into the solid: its faces' normals, summed, point out of it there.
  if (kind == Kind::Vertex) {
    if (!star.empty()) {
      for (const Vec3& s : star) m -= s;
      if (m.norm() > 1e-12) return m.normalized();
    }
  }
  for (const Vec3& n : faceNormals) m += n;
  return m.norm() > 1e-12 ? Vec3(m.normalized()) : Vec3::UnitZ();
}

bool LocalCone::contains(const Vec3& d, double tol) const {
  switch (kind) {
    case Kind::Face:
      return d.dot(faceNormals[0]) > 1 - tol;
    case Kind::Hump: {
      // d must be normal to the edge and a non-negative mix of the two face normals.
      if (std::abs(d.dot(tangent)) > std::sqrt(tol)) return false;
      Eigen::Matrix<double, 3, 2> M;
      M.col(0) = faceNormals[0];
      M.col(1) = faceNormals[1];
      const Eigen::Vector2d w = M.colPivHouseholderQr().solve(d);
      return w.minCoeff() >= -std::sqrt(tol) && (M * w - d).norm() < std::sqrt(tol);
    }
    case Kind::Vertex:
      for (const Vec3& s : star)
        if (s.dot(d) > std::sqrt(tol)) return false;
      return true;
    case Kind::Valley:
    case Kind::ConcaveVertex:
      return false;
  }
  return false;
}

bool conesCompatible(const LocalCone& a, const LocalCone& b, const Vec3& n, double tol) {
  const bool aHollow = a.hollow(), bHollow = b.hollow();
  if (aHollow && bHollow) return false;
  if (aHollow) {  // b must fit into a's hollow: b's cone holds the reverse of each of a's face normals
    for (const Vec3& m : a.faceNormals)
      if (!b.contains(-m, tol)) return false;
    return true;
  }
  if (bHollow) {
    for (const Vec3& m : b.faceNormals)
      if (!a.contains(-m, tol)) return false;
    return true;
  }
  return a.contains(-n, tol) && b.contains(n, tol);
}

Vec2 partnerUV(const Object& o, const SideJoin& j, double ta) {
  const Patch& pa = o.patches[j.a.patch];
  const Patch& pb = o.patches[j.b.patch];
  const Vec3 q = pa.point(pa.sidePoint(j.a.side, ta));
  double f = j.a.t.length() > 0 ? (ta - j.a.t.lo) / j.a.t.length() : 0.0;
  if (j.reversed) f = 1 - f;
  double tb = j.b.t.lo + f * j.b.t.length();
  const Interval rb = pb.sideRange(j.b.side);
  for (int it = 0; it < 12; ++it) {
    const Vec2 uv = pb.sidePoint(j.b.side, tb);
    Vec3 su, sv;
    pb.firstDerivatives(uv.x(), uv.y(), su, sv);
    const Vec3 d = (j.b.side == Side::V0 || j.b.side == Side::V1) ? su : sv;
    const double step = (pb.point(uv) - q).dot(d) / std::max(d.squaredNorm(), 1e-300);
    tb = rb.clamp(tb - step);
    if (std::abs(step) < 1e-14) break;
  }
  return pb.sidePoint(j.b.side, tb);
}

namespace {

// Parameter points just inside a patch next to the point at uv (a corner or a pole), as directions.
void starFromPatch(const Patch& p, const Vec3& v, double tol, std::vector<Vec3>& star) {
  const double du = 1e-3 * p.u().length(), dv = 1e-3 * p.v().length();
  auto add = [&](double u, double w) {
    const Vec3 q = p.point(u, w) - v;
    if (q.norm() > 1e-12) star.push_back(q.normalized());
  };
  const double us[2] = {p.u().lo, p.u().hi}, vs[2] = {p.v().lo, p.v().hi};
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      if ((p.point(us[i], vs[k]) - v).norm() > tol) continue;
      const double su = i == 0 ? 1 : -1, sv = k == 0 ? 1 : -1;
      for (int a = 0; a <= 8; ++a) {
        const double th = M_PI / 2 * a / 8;
        add(us[i] + su * du * std::cos(th), vs[k] + sv * dv * std::sin(th));
      }
    }
  // Poles: a whole side collapsed onto v.
  for (int s = 0; s < 4; ++s) {
    const Side side = Side(s);
    const Interval r = p.sideRange(side);
    if ((p.point(p.sidePoint(side, r.lo)) - v).norm() > tol || (p.point(p.sidePoint(side, r.mid())) - v).norm() > tol) continue;
    const Vec2 in = inwardParameterDirection(side);
    for (int a = 0; a <= 16; ++a) {
      const Vec2 uv = p.sidePoint(side, r.lo + r.length() * a / 16) + Vec2(in.x() * du, in.y() * dv);
      add(uv.x(), uv.y());
    }
  }
}

}  // namespace

std::vector<std::vector<Vec3>> vertexStars(const Object& o) {
  std::vector<std::vector<Vec3>> stars(o.vertices.size());
  const double tol = 1e-4 * std::max(o.size(), 1e-12);
  for (int v = 0; v < int(o.vertices.size()); ++v)
    for (int f : o.vertices[v].faces)
      for (int p : o.faces[f].patches) starFromPatch(o.patches[p], o.vertices[v].position, tol, stars[v]);
  return stars;
}

LocalCone coneAt(const Feature& f, const double* x, const std::vector<std::vector<Vec3>>& stars) {
  LocalCone c;
  const Object& o = f.object();
  const Eigen::Matrix3d& R = f.pose().linear();
  const ElementRef e = f.element();
  if (e.kind == ElementKind::Face) {
    c.kind = LocalCone::Kind::Face;
    c.faceNormals.push_back(f.faceNormal(x));
    return c;
  }
  if (e.kind == ElementKind::Vertex) {
    const Vertex& vx = o.vertices[e.index];
    c.kind = vx.cls == VertexClass::Concave ? LocalCone::Kind::ConcaveVertex : LocalCone::Kind::Vertex;
    for (const Vec3& s : stars[e.index]) c.star.push_back(R * s);
    // The faces' normals at the vertex, from the star's patches (their limits at the corner).
    for (int fi : vx.faces) {
      const Patch& p = o.patches[o.faces[fi].patches.front()];
      double best = 1e300;
      Vec2 bestUV(p.u().mid(), p.v().mid());
      for (int i = 0; i <= Patch::kCoarse; ++i)
        for (int k = 0; k <= Patch::kCoarse; ++k) {
          const double d = (p.coarsePoint(i, k) - vx.position).norm();
          if (d < best) best = d, bestUV = p.coarseUV(i, k);
        }
      // Step slightly inside to stay clear of a singular corner.
      const Vec2 mid(p.u().mid(), p.v().mid());
      const Vec2 uv = bestUV + 1e-4 * (mid - bestUV);
      c.faceNormals.push_back(R * p.normal(uv.x(), uv.y()));
    }
    return c;
  }
  // An edge: its two faces' normals at the point.
  const Edge& edge = o.edges[e.index];
  int patch;
  Vec2 uv;
  f.surfaceLocation(x, patch, uv);
  const SideJoin* join = &o.joins[edge.pieces[f.piece()].join];
  c.kind = edge.hump ? LocalCone::Kind::Hump : LocalCone::Kind::Valley;
  c.faceNormals.push_back(R * o.patches[patch].normal(uv.x(), uv.y()));
  const Vec2 ub = partnerUV(o, *join, x[0]);
  c.faceNormals.push_back(R * o.patches[join->b.patch].normal(ub.x(), ub.y()));
  c.tangent = f.eval(x).d[0].normalized();
  return c;
}

}  // namespace catlas
