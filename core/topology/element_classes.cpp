#include "topology/element_classes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "geometry/differential.h"
#include "geometry/edge_curve.h"
#include "topology/boundary_matching.h"

namespace catlas {
namespace {

constexpr int kGrid = 9;  // interior samples per parameter direction

bool collinear(const std::vector<Vec3>& pts, double tol) {
  const Vec3 a = pts.front(), b = pts.back();
  const Vec3 d = b - a;
  if (d.norm() < tol) return false;
  const Vec3 u = d.normalized();
  for (const Vec3& p : pts)
    if (((p - a) - (p - a).dot(u) * u).norm() > tol) return false;
  return true;
}

// Least-squares plane through the points; true when every point is within tol of it.
bool coplanar(const std::vector<Vec3>& pts, double tol, Vec3* normal = nullptr, double* offset = nullptr) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : pts) c += p;
  c /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) cov += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Vec3 n = es.eigenvectors().col(0);
  for (const Vec3& p : pts)
    if (std::abs((p - c).dot(n)) > tol) return false;
  if (normal) *normal = n;
  if (offset) *offset = n.dot(c);
  return true;
}

double gridParam(const Interval& r, int i) { return r.lo + r.length() * (i + 0.5) / kGrid; }

}  // namespace

bool isolinesStraight(const Patch& p, bool alongV, double tol) {
  for (int i = 0; i < kGrid; ++i) {
    std::vector<Vec3> pts;
    for (int k = 0; k <= 16; ++k) {
      const double fixed = gridParam(alongV ? p.u() : p.v(), i);
      const Interval& run = alongV ? p.v() : p.u();
      const double t = run.lo + run.length() * k / 16.0;
      pts.push_back(alongV ? p.point(fixed, t) : p.point(t, fixed));
    }
    if (!collinear(pts, tol)) return false;
  }
  return true;
}

void classifyFaces(Object& obj, double tol) {
  const double L = std::max(obj.size(), 1e-12);
  const double kTol = 1e-6 / L;  // curvatures this small are zero
  for (Face& face : obj.faces) {
    std::vector<Vec3> pts;
    bool anyPos = false, anyNeg = false;
    bool ruled = true;
    for (int pi : face.patches) {
      const Patch& p = obj.patches[pi];
      for (int i = 0; i < kGrid; ++i)
        for (int k = 0; k < kGrid; ++k) {
          const double u = gridParam(p.u(), i), v = gridParam(p.v(), k);
          pts.push_back(p.point(u, v));
          const PrincipalCurvatures pc = principalCurvatures(p, u, v);
          if (!pc.valid) continue;
          anyPos |= pc.k2 > kTol;
          anyNeg |= pc.k1 < -kTol;
        }
      for (int i = 0; i <= 8; ++i)
        for (int k = 0; k <= 8; ++k)
          pts.push_back(p.point(p.u().lo + p.u().length() * i / 8, p.v().lo + p.v().length() * k / 8));
      ruled = ruled && (isolinesStraight(p, true, 10 * tol) || isolinesStraight(p, false, 10 * tol));
    }
    Vec3 n;
    double off;
    face.planar = !anyPos && !anyNeg && coplanar(pts, 10 * tol, &n, &off);
    if (face.planar) {
      const Patch& p = obj.patches[face.patches.front()];
      const Vec3 outward = p.normal(p.u().mid(), p.v().mid());
      if (n.dot(outward) < 0) n = -n, off = -off;
      face.planeNormal = n;
      face.planeOffset = off;
      face.planeDeviation = 0;
      for (const Vec3& q : pts) face.planeDeviation = std::max(face.planeDeviation, std::abs(n.dot(q) - off));
      face.shape = FaceShape::Flat;
      face.ruled = true;
      continue;
    }
    face.ruled = ruled;
    face.shape = anyPos && anyNeg ? FaceShape::ConvexConcave
                 : anyPos          ? FaceShape::Convex
                 : anyNeg          ? FaceShape::Concave
                                   : FaceShape::Flat;
  }
}

namespace {

// One point of a join seen from both faces: the point, both parameters and both outward normals.
struct JoinProbe {
  Vec3 c, na, nb;
  Vec2 ua, ub;
};

JoinProbe probeJoin(const Object& obj, const SideJoin& j, double ta) {
  const Patch& pa = obj.patches[j.a.patch];
  const Patch& pb = obj.patches[j.b.patch];
  JoinProbe pr;
  pr.ua = pa.sidePoint(j.a.side, ta);
  pr.c = pa.point(pr.ua);
  // The matching parameter on b: nearest sample, then Gauss-Newton along the side.
  const Interval rb = pb.sideRange(j.b.side);
  double tb = j.b.t.mid(), best = 1e300;
  for (int i = 0; i <= 64; ++i) {
    const double t = j.b.t.lo + j.b.t.length() * i / 64.0;
    const double d = (pb.point(pb.sidePoint(j.b.side, t)) - pr.c).norm();
    if (d < best) best = d, tb = t;
  }
  for (int it = 0; it < 20; ++it) {
    const Vec2 ub = pb.sidePoint(j.b.side, tb);
    Vec3 su, sv;
    pb.firstDerivatives(ub.x(), ub.y(), su, sv);
    const Vec3 d = (j.b.side == Side::V0 || j.b.side == Side::V1) ? su : sv;
    tb = rb.clamp(tb - (pb.point(ub) - pr.c).dot(d) / std::max(d.squaredNorm(), 1e-300));
  }
  pr.ub = pb.sidePoint(j.b.side, tb);
  pr.na = pa.normal(pr.ua.x(), pr.ua.y());
  pr.nb = pb.normal(pr.ub.x(), pr.ub.y());
  return pr;
}

// Negative at a hump, positive in a valley: how each face leaves the edge against the other face's
// tangent plane, a small parameter step into each face. Works for creases and for G1 joins alike.
double humpMeasure(const Object& obj, const SideJoin& j, const JoinProbe& pr, double step) {
  auto into = [&](const Patch& p, const Vec2& uv, Side s) {
    const Vec2 d = inwardParameterDirection(s);
    const double len = (d.x() != 0) ? p.u().length() : p.v().length();
    return p.point(uv + step * len * d);
  };
  const Vec3 qa = into(obj.patches[j.a.patch], pr.ua, j.a.side), qb = into(obj.patches[j.b.patch], pr.ub, j.b.side);
  return pr.nb.dot((qa - pr.c).normalized()) + pr.na.dot((qb - pr.c).normalized());
}

// Curvature vector of the side curve at ta (zero for a straight side).
Vec3 sideCurvatureVector(const Patch& p, Side side, const Vec2& uv) {
  const SurfaceJet jet = p.jet(uv.x(), uv.y());
  const bool alongU = side == Side::V0 || side == Side::V1;
  const Vec3 d1 = alongU ? jet.su : jet.sv, d2 = alongU ? jet.suu : jet.svv;
  const Vec3 T = d1.normalized();
  return (d2 - d2.dot(T) * T) / d1.squaredNorm();
}

}  // namespace

void classifyEdges(Object& obj, double tol) {
  for (Edge& e : obj.edges) {
    const EdgeCurve curve(obj, int(&e - obj.edges.data()));
    std::vector<Vec3> pts;
    const int n = 32 * int(e.pieces.size());
    for (int i = 0; i <= n; ++i) pts.push_back(curve.point(curve.length() * i / n));
    e.length = 0;
    for (int i = 1; i <= n; ++i) e.length += (pts[i] - pts[i - 1]).norm();
    e.straight = !e.closed && collinear(pts, 10 * tol);
    e.planarCurve = e.straight || coplanar(pts, 10 * tol);
    double hump = 0, bend = 0;
    bool tangent = true;  // every piece's join smooth (the builder's test: normals within 2 degrees)
    for (const EdgePiece& piece : e.pieces) {
      const SideJoin& j = obj.joins[piece.join];
      tangent = tangent && j.smooth;
      for (int k = 1; k <= 3; ++k) {
        const JoinProbe pr = probeJoin(obj, j, j.a.t.lo + j.a.t.length() * k / 4.0);
        hump += humpMeasure(obj, j, pr, 1e-3);
        // A concave curve bends toward every contact direction the edge offers (all of its normal cone,
        // spanned by the two face normals): then a face touching it meets its neighbours first. Where the
        // curvature vector bends toward one face normal and away from the other (a dish rim: concave seen
        // from inside the dish, convex from outside) the edge is convex for some approaches, and App. A
        // must not rule those out, so it counts as convex.
        if (!e.straight) {
          const Vec3 k = sideCurvatureVector(obj.patches[j.a.patch], j.a.side, pr.ua);
          bend += std::min(k.dot(pr.na), k.dot(pr.nb)) > 0 ? 1.0 : -1.0;
        }
      }
    }
    e.hump = hump < 0;
    e.smooth = tangent;
    e.convexCurve = e.straight || bend <= 0;
    if (e.straight) e.cls = e.hump ? EdgeClass::Convex : EdgeClass::Concave;
    else if (e.convexCurve) e.cls = e.hump ? EdgeClass::Convex : EdgeClass::ConvexInValley;
    else e.cls = e.hump ? EdgeClass::ConcaveOnHump : EdgeClass::Concave;
  }
}

void classifyVertices(Object& obj) {
  for (Vertex& v : obj.vertices) {
    if (v.edges.empty()) {
      const FaceShape s = v.faces.empty() ? FaceShape::Convex : obj.faces[v.faces.front()].shape;
      v.cls = s == FaceShape::Concave ? VertexClass::Concave
              : s == FaceShape::ConvexConcave ? VertexClass::ConvexConcave : VertexClass::Convex;
      continue;
    }
    bool anyHump = false, anyValley = false;
    for (int e : v.edges) (obj.edges[e].hump ? anyHump : anyValley) = true;
    v.cls = anyHump && anyValley ? VertexClass::ConvexConcave : anyHump ? VertexClass::Convex : VertexClass::Concave;
  }
}

bool isConvexSolid(const Object& obj) {
  for (const Face& f : obj.faces)
    if (f.shape != FaceShape::Flat && f.shape != FaceShape::Convex) return false;
  for (const Edge& e : obj.edges)
    if (!e.hump) return false;
  for (const Vertex& v : obj.vertices)
    if (v.cls != VertexClass::Convex) return false;
  return !obj.faces.empty();
}

}  // namespace catlas
