#include "contact/projection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace catlas {
namespace {

// A parameter across a seam wraps round (a point just short of u = 2 pi is reached from u = 0, not
// pinned there on a boundary that is none); any other is clamped to its range.
double wrapOrClamp(const Interval& r, bool seam, double x) {
  if (!seam || (x >= r.lo && x <= r.hi)) return r.clamp(x);
  const double len = r.length();
  double t = std::fmod(x - r.lo, len);
  if (t < 0) t += len;
  return r.lo + t;
}

Projection projectToPatch(const Patch& p, const std::array<bool, 2>& seams, const Vec3& q, Vec2 uv) {
  for (int it = 0; it < 30; ++it) {
    Vec3 at, su, sv;
    p.pointAndFirstDerivatives(uv.x(), uv.y(), at, su, sv);  // one pass of the formulas
    const Vec3 r = at - q;
    Eigen::Matrix2d A;
    A << su.dot(su), su.dot(sv), su.dot(sv), sv.dot(sv);
    const Eigen::Vector2d g(su.dot(r), sv.dot(r));
    A(0, 0) += 1e-12 + 1e-9 * A(0, 0);
    A(1, 1) += 1e-12 + 1e-9 * A(1, 1);
    const Eigen::Vector2d step = -A.ldlt().solve(g);
    const Vec2 next(wrapOrClamp(p.u(), seams[0], uv.x() + step.x()), wrapOrClamp(p.v(), seams[1], uv.y() + step.y()));
    const double moved = (next - uv).norm();  // a wrap round the seam counts as a move: one more pass
    uv = next;
    if (moved < 1e-14 * (p.u().length() + p.v().length())) break;
  }
  Projection pr;
  pr.uv = uv;
  pr.foot = p.point(uv);
  pr.distance = (pr.foot - q).norm();
  const double eu = 1e-9 * p.u().length(), ev = 1e-9 * p.v().length();
  pr.onBoundary = (!seams[0] && (uv.x() <= p.u().lo + eu || uv.x() >= p.u().hi - eu)) ||
                  (!seams[1] && (uv.y() <= p.v().lo + ev || uv.y() >= p.v().hi - ev));
  return pr;
}

// A start for Newton: the best of a coarse grid.
Vec2 coarseStart(const Patch& p, const Vec3& q) {
  Vec2 best(p.u().mid(), p.v().mid());
  double bd = 1e300;
  for (int i = 0; i <= Patch::kCoarse; ++i)
    for (int k = 0; k <= Patch::kCoarse; ++k) {
      const double d = (p.coarsePoint(i, k) - q).squaredNorm();
      if (d < bd) bd = d, best = p.coarseUV(i, k);
    }
  return best;
}

// Newton stalls at a pole: the parameter along the collapsed side moves nothing there, so a point
// beside the pole on the far side of the start's angle stays pinned to the pole (a disc's points
// within 0.06 of its centre projected onto the centre). Newton again from the nearest of a ring of
// points just off the pole finds it (one run, not one per ring point: where the foot is the pole,
// at a quarter disc's corner, every retry is in vain, and Example 3's plane contacts meet many).
Projection offThePole(const Patch& p, const std::array<bool, 2>& seams, const Vec3& q, Projection pr) {
  for (int k = 0; k < 2; ++k) {
    const Interval& r = k == 0 ? p.u() : p.v();
    const double x = k == 0 ? pr.uv.x() : pr.uv.y(), e = 1e-9 * r.length();
    const double at = x <= r.lo + e ? r.lo : r.hi;
    const Vec3 corner = k == 0 ? p.point(at, p.v().lo) : p.point(p.u().lo, at);
    if (std::abs(x - at) > e || !p.sideIsAPoint(k, at, 1e-9 * std::max(1.0, corner.norm()))) continue;
    const Interval& around = k == 0 ? p.v() : p.u();
    const double off = at == r.lo ? r.lo + 0.05 * r.length() : r.hi - 0.05 * r.length();
    constexpr int kRing = 8;
    Vec2 start = Vec2::Zero();
    double nearest = 1e300;
    for (int i = 0; i < kRing; ++i) {
      const double t = around.lo + around.length() * (i + 0.5) / kRing;
      const Vec2 uv = k == 0 ? Vec2(off, t) : Vec2(t, off);
      const double d = (p.point(uv) - q).squaredNorm();
      if (d < nearest) nearest = d, start = uv;
    }
    const Projection again = projectToPatch(p, seams, q, start);
    if (again.distance < pr.distance - 1e-15) pr = again;
  }
  return pr;
}

}  // namespace

Projection projectToFace(const Object& o, int face, const Vec3& q, int hintPatch, const Vec2* hintUV) {
  Projection best;
  for (int pi : o.faces[face].patches) {
    const Patch& p = o.patches[pi];
    const std::array<bool, 2>& seams = o.seams(pi);
    Projection pr = projectToPatch(p, seams, q, (pi == hintPatch && hintUV) ? *hintUV : coarseStart(p, q));
    if (pr.onBoundary && pi == hintPatch && hintUV) {
      // A hint can lead into a local minimum on the boundary: retry from the coarse grid.
      const Projection again = projectToPatch(p, seams, q, coarseStart(p, q));
      if (again.distance < pr.distance) pr = again;
    }
    if (pr.onBoundary) pr = offThePole(p, seams, q, pr);
    pr.patch = pi;
    if (pr.distance < best.distance - 1e-15 || (!pr.onBoundary && best.onBoundary && pr.distance <= best.distance + 1e-12))
      best = pr;
  }
  return best;
}

Projection projectToEdge(const Object& o, int edge, const Vec3& q) {
  Projection best;
  const Edge& e = o.edges[edge];
  for (int k = 0; k < int(e.pieces.size()); ++k) {
    const SideSpan& s = e.pieces[k].span;
    const Patch& p = o.patches[s.patch];
    double t = s.t.mid(), bd = 1e300;
    const EdgePiece& piece = e.pieces[k];
    for (int i = 0; i <= EdgePiece::kCoarse; ++i) {
      const double ti = piece.coarseT(i);
      const double d = (piece.coarsePoint(p, i) - q).squaredNorm();
      if (d < bd) bd = d, t = ti;
    }
    for (int it = 0; it < 30; ++it) {
      const Vec2 uv = p.sidePoint(s.side, t);
      Vec3 at, su, sv;
      p.pointAndFirstDerivatives(uv.x(), uv.y(), at, su, sv);
      const Vec3 d = (s.side == Side::V0 || s.side == Side::V1) ? su : sv;
      const double step = (at - q).dot(d) / std::max(d.squaredNorm(), 1e-300);
      t = s.t.clamp(t - step);
      if (std::abs(step) < 1e-14 * s.t.length()) break;
    }
    Projection pr;
    pr.patch = s.patch;
    pr.piece = k;
    pr.uv = Vec2(t, 0);
    pr.foot = p.point(p.sidePoint(s.side, t));
    pr.distance = (pr.foot - q).norm();
    const double et = 1e-9 * s.t.length();
    pr.onBoundary = t <= s.t.lo + et || t >= s.t.hi - et;
    if (pr.distance < best.distance) best = pr;
  }
  return best;
}

}  // namespace catlas
