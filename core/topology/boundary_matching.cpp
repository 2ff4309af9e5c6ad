#include "topology/boundary_matching.h"

#include <algorithm>
#include <cmath>

namespace catlas {
namespace {

constexpr Side kSides[4] = {Side::V0, Side::U1, Side::V1, Side::U0};

bool boxesNear(const SidePolyline& a, const SidePolyline& b, double pad) {
  for (int k = 0; k < 3; ++k)
    if (a.boxMin[k] > b.boxMax[k] + pad || b.boxMin[k] > a.boxMax[k] + pad) return false;
  return true;
}

double pointSegmentDistance(const Vec3& q, const Vec3& a, const Vec3& b, double& lambda) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  lambda = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + lambda * ab - q).norm();
}

Vec3 sideDerivative(const Patch& p, Side s, double t) {
  const Vec2 uv = p.sidePoint(s, t);
  Vec3 su, sv;
  p.firstDerivatives(uv.x(), uv.y(), su, sv);
  return (s == Side::V0 || s == Side::V1) ? su : sv;
}

}  // namespace

Vec2 inwardParameterDirection(Side side) {
  switch (side) {
    case Side::V0: return {0, 1};
    case Side::V1: return {0, -1};
    case Side::U0: return {1, 0};
    case Side::U1: return {-1, 0};
  }
  return {0, 0};
}

Vec3 counterClockwiseTangent(const Patch& patch, Side side, double t) {
  Vec3 d = sideDerivative(patch, side, t);
  if (side == Side::V1 || side == Side::U0) d = -d;
  const double n = d.norm();
  return n > 0 ? Vec3(d / n) : Vec3::Zero();
}

std::vector<SidePolyline> sampleSides(const std::vector<Patch>& patches, int samples) {
  std::vector<SidePolyline> out;
  for (int p = 0; p < int(patches.size()); ++p) {
    for (Side s : kSides) {
      SidePolyline sp;
      sp.patch = p;
      sp.side = s;
      sp.range = patches[p].sideRange(s);
      sp.boxMin = Vec3::Constant(1e300);
      sp.boxMax = Vec3::Constant(-1e300);
      for (int i = 0; i < samples; ++i) {
        const double t = sp.range.lo + sp.range.length() * i / (samples - 1);
        const Vec3 q = patches[p].point(patches[p].sidePoint(s, t));
        sp.t.push_back(t);
        sp.points.push_back(q);
        sp.boxMin = sp.boxMin.cwiseMin(q);
        sp.boxMax = sp.boxMax.cwiseMax(q);
        if (i > 0) {
          sp.length += (q - sp.points[i - 1]).norm();
          const double tm = 0.5 * (t + sp.t[i - 1]);
          const Vec3 mid = patches[p].point(patches[p].sidePoint(s, tm));
          sp.chordError = std::max(sp.chordError, (mid - 0.5 * (q + sp.points[i - 1])).norm());
        }
      }
      sp.chordError *= 1.5;  // midpoints under-estimate the worst deviation slightly
      out.push_back(std::move(sp));
    }
  }
  return out;
}

double projectOntoSide(const Patch& patch, const SidePolyline& side, const Vec3& q, double t) {
  // Gauss-Newton on |c(t) - q|^2, kept inside the side's range.
  for (int it = 0; it < 8; ++it) {
    const Vec3 c = patch.point(patch.sidePoint(side.side, t));
    const Vec3 d = sideDerivative(patch, side.side, t);
    const double dd = d.squaredNorm();
    if (dd <= 0) break;
    const double step = (c - q).dot(d) / dd;
    t = side.range.clamp(t - step);
    if (std::abs(step) < 1e-14 * std::max(1.0, side.range.length())) break;
  }
  return t;
}

double distanceToSide(const Patch& patch, const SidePolyline& side, const Vec3& q, double& tOut) {
  double best = 1e300;
  int bestSeg = 0;
  double bestLambda = 0;
  for (int i = 0; i + 1 < int(side.points.size()); ++i) {
    double lambda;
    const double d = pointSegmentDistance(q, side.points[i], side.points[i + 1], lambda);
    if (d < best) {
      best = d;
      bestSeg = i;
      bestLambda = lambda;
    }
  }
  tOut = projectOntoSide(patch, side, q, side.t[bestSeg] + bestLambda * (side.t[bestSeg + 1] - side.t[bestSeg]));
  return (patch.point(patch.sidePoint(side.side, tOut)) - q).norm();
}

namespace {

// Is the point at parameter t of side a on side b?
bool onSide(const std::vector<Patch>& patches, const SidePolyline& a, double t, const SidePolyline& b, double tol,
            double* tb = nullptr) {
  const Vec3 q = patches[a.patch].point(patches[a.patch].sidePoint(a.side, t));
  double tt;
  const double d = distanceToSide(patches[b.patch], b, q, tt);
  if (tb) *tb = tt;
  return d < tol;
}

// Overlap of a with b found from a's samples; false when a's samples see no run of two or more.
bool overlapFromSamples(const std::vector<Patch>& patches, const SidePolyline& a, const SidePolyline& b, double tol,
                        std::vector<SideOverlap>& out) {
  const int n = int(a.t.size());
  std::vector<char> on(n);
  for (int i = 0; i < n; ++i) {
    double lambda, best = 1e300;
    for (int k = 0; k + 1 < int(b.points.size()); ++k)
      best = std::min(best, pointSegmentDistance(a.points[i], b.points[k], b.points[k + 1], lambda));
    on[i] = best < tol + b.chordError && onSide(patches, a, a.t[i], b, tol);
  }
  bool found = false;
  for (int i = 0; i < n;) {
    if (!on[i]) { ++i; continue; }
    int j = i;
    while (j + 1 < n && on[j + 1]) ++j;
    if (j > i) {
      // Refine the ends of the run by bisection on the "on b" predicate.
      auto refine = [&](double inside, double outside) {
        for (int it = 0; it < 40; ++it) {
          const double m = 0.5 * (inside + outside);
          (onSide(patches, a, m, b, tol) ? inside : outside) = m;
        }
        return inside;
      };
      const double lo = i > 0 ? refine(a.t[i], a.t[i - 1]) : a.t[i];
      const double hi = j + 1 < n ? refine(a.t[j], a.t[j + 1]) : a.t[j];
      // Project the ends starting from their inner neighbours' matches: on a closed side (a circle)
      // the ends of a full run are one point with two parameters, and continuity picks the right one.
      auto endParameter = [&](double t, int neighbour) {
        double tn;
        onSide(patches, a, a.t[neighbour], b, 4 * tol, &tn);
        return projectOntoSide(patches[b.patch], b, patches[a.patch].point(patches[a.patch].sidePoint(a.side, t)), tn);
      };
      const double tbLo = endParameter(lo, i + 1 <= j ? i + 1 : i), tbHi = endParameter(hi, j - 1 >= i ? j - 1 : j);
      SideOverlap ov;
      ov.a = {a.patch, a.side, {lo, hi}};
      ov.reversed = tbHi < tbLo;
      ov.b = {b.patch, b.side, {std::min(tbLo, tbHi), std::max(tbLo, tbHi)}};
      out.push_back(ov);
      found = true;
    }
    i = j + 1;
  }
  return found;
}

}  // namespace

std::vector<SideOverlap> findOverlaps(const std::vector<Patch>& patches, const std::vector<SidePolyline>& sides,
                                      double tol) {
  std::vector<SideOverlap> out;
  for (int i = 0; i < int(sides.size()); ++i) {
    if (sides[i].degenerate) continue;
    for (int j = i + 1; j < int(sides.size()); ++j) {
      if (sides[j].degenerate) continue;
      if (!boxesNear(sides[i], sides[j], tol + sides[i].chordError + sides[j].chordError)) continue;
      std::vector<SideOverlap> found;
      if (!overlapFromSamples(patches, sides[i], sides[j], tol, found)) {
        if (overlapFromSamples(patches, sides[j], sides[i], tol, found))
          for (SideOverlap& ov : found) std::swap(ov.a, ov.b);
      }
      out.insert(out.end(), found.begin(), found.end());
    }
  }
  return out;
}

std::vector<OpenSpan> uncoveredSpans(const std::vector<Patch>& patches, const std::vector<SidePolyline>& sides,
                                     const std::vector<SideOverlap>& overlaps, double tol) {
  std::vector<OpenSpan> open;
  for (const SidePolyline& s : sides) {
    if (s.degenerate) continue;
    std::vector<Interval> cover;
    for (const SideOverlap& ov : overlaps) {
      if (ov.a.patch == s.patch && ov.a.side == s.side) cover.push_back(ov.a.t);
      if (ov.b.patch == s.patch && ov.b.side == s.side) cover.push_back(ov.b.t);
    }
    std::sort(cover.begin(), cover.end(), [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
    const Patch& p = patches[s.patch];
    auto gapMatters = [&](double lo, double hi) {
      const Vec3 a = p.point(p.sidePoint(s.side, lo)), b = p.point(p.sidePoint(s.side, hi));
      const Vec3 m = p.point(p.sidePoint(s.side, 0.5 * (lo + hi)));
      return (a - b).norm() + (a - m).norm() > 10 * tol;
    };
    double reached = s.range.lo;
    for (const Interval& c : cover) {
      if (c.lo > reached && gapMatters(reached, c.lo))
        open.push_back({s.patch, s.side, {reached, c.lo}, p.point(p.sidePoint(s.side, 0.5 * (reached + c.lo)))});
      reached = std::max(reached, c.hi);
    }
    if (reached < s.range.hi && gapMatters(reached, s.range.hi))
      open.push_back(
          {s.patch, s.side, {reached, s.range.hi}, p.point(p.sidePoint(s.side, 0.5 * (reached + s.range.hi)))});
  }
  return open;
}

}  // namespace catlas
