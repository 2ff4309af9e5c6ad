#include "contact/pair_solver.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace catlas {
namespace {

using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using VecP = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;
using MatP = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 4>;

struct Problem {
  const Feature& a;
  const Feature& b;
  int da, db;
  bool distanceOnly = false;  // phase 1: closest points (minimise |r|^2), phase 2: stationary gap

  void split(const VecX& x, double* xa, double* xb) const {
    for (int i = 0; i < da; ++i) xa[i] = x[i];
    for (int j = 0; j < db; ++j) xb[j] = x[da + j];
  }

  // v's component along d. At a pole one parameter derivative vanishes (its direction is noise):
  // it then sets no condition, and the other derivative (or the other element) fixes the point.
  static double along(const Vec3& v, const Vec3& d, const Vec3& other) {
    const double n = d.norm();
    return n > 1e-7 * other.norm() && n > 1e-300 ? v.dot(d) / n : 0.0;
  }

  // Parametrisation-free where a face is involved (the paper's surfaces have poles, where per-parameter
  // conditions degenerate): the gap vector's part tangent to the face, and opposite normals.
  VecX residual(const VecX& x) const {
    FeatureEval ea, eb;
    evalBoth(x, ea, eb);
    const Vec3 r = ea.p - eb.p;
    VecX F(rows());
    int k = 0;
    auto put3 = [&](const Vec3& v) { F[k++] = v.x(), F[k++] = v.y(), F[k++] = v.z(); };
    if (distanceOnly) {
      put3(r);
    } else if (db == 2) {
      const Vec3& n = eb.n;
      put3(r - r.dot(n) * n);
      if (da == 2) put3(ea.n + n);
      if (da == 1) F[k++] = along(n, ea.d[0], Vec3::Zero());
    } else if (da == 2) {
      const Vec3& n = ea.n;
      put3(r - r.dot(n) * n);
      if (db == 1) F[k++] = along(n, eb.d[0], Vec3::Zero());
    } else {
      for (int i = 0; i < da; ++i) F[k++] = along(r, ea.d[i], ea.d[1 - i]);
      for (int j = 0; j < db; ++j) F[k++] = along(r, eb.d[j], eb.d[1 - j]);
    }
    return F;
  }

  // Both elements at x: points and first derivatives, and the normals outside the closest-point phase.
  // In that phase each accepted step's residual evaluates both at the new x, and the next Jacobian
  // needs them at the same x again: the last evaluation is kept and handed on (the same numbers).
  void evalBoth(const VecX& x, FeatureEval& ea, FeatureEval& eb) const {
    if (distanceOnly && last.valid && last.x.size() == x.size() && (last.x.array() == x.array()).all()) {
      ea = last.a, eb = last.b;
      return;
    }
    double xa[2] = {0, 0}, xb[2] = {0, 0};
    split(x, xa, xb);
    ea = a.eval(xa, !distanceOnly), eb = b.eval(xb, !distanceOnly);
    if (distanceOnly) last = {x, ea, eb, true};
  }
  struct Evaluated {
    VecX x;
    FeatureEval a, b;
    bool valid = false;
  };
  mutable Evaluated last = {};
  mutable int iterations = 0;  // of every phase so far (PairSolution::iterations)

  int rows() const {
    if (distanceOnly) return 3;
    if (db == 2) return 3 + (da == 2 ? 3 : da);
    if (da == 2) return 3 + db;
    return da + db;
  }

  // The residual's Jacobian from the elements' second derivatives (one jet per element instead of two
  // residuals per unknown); false where an element has no normal derivative (a pole), and the caller
  // differences instead. Term by term the derivative of residual() above:
  //   d(r - (r.n) n) = dr - (dr.n) n - (r.dn) n - (r.n) dn,   d(v.u) with u = d/|d|: dv.u + v.(I - uu^T) dd/|d|.
  bool jacobian(const VecX& x, MatX& J) const {
    double xa[2] = {0, 0}, xb[2] = {0, 0};
    split(x, xa, xb);
    const int m = da + db;
    if (distanceOnly) {
      // d(pa - pb): first derivatives only, which exist at poles too (one of them is zero there).
      FeatureEval ea, eb;
      evalBoth(x, ea, eb);
      J.resize(3, m);
      for (int k = 0; k < m; ++k) J.col(k) = k < da ? ea.d[k] : Vec3(-eb.d[k - da]);
      return true;
    }
    FeatureJet ja, jb;
    if (!a.jet(xa, ja) || !b.jet(xb, jb)) return false;
    J.setZero(rows(), m);
    const Vec3 r = ja.p - jb.p;
    auto dr = [&](int k) -> Vec3 { return k < da ? ja.d[k] : Vec3(-jb.d[k - da]); };
    int row = 0;
    auto put3 = [&](int k, const Vec3& v) { J(row, k) = v.x(), J(row + 1, k) = v.y(), J(row + 2, k) = v.z(); };
    // d(v.u)/dx_k for u the unit tangent of a 1-parameter element whose parameter is column c.
    auto alongDerivative = [&](const FeatureJet& e, int c, const Vec3& v, int k, const Vec3& dv) {
      const double len = e.d[0].norm();
      if (!(len > 1e-300)) return 0.0;
      const Vec3 u = e.d[0] / len;
      double g = dv.dot(u);
      if (k == c) g += v.dot(e.dd[0][0] - u.dot(e.dd[0][0]) * u) / len;
      return g;
    };
    if (db == 2 || da == 2) {
      const bool onB = db == 2;  // the face whose normal the gap is measured along (B's when both)
      const FeatureJet& face = onB ? jb : ja;
      const int off = onB ? da : 0;
      auto dnOf = [&](int k) { return k >= off && k < off + 2 ? face.dn[k - off] : Vec3::Zero(); };
      const Vec3& n = face.n;
      for (int k = 0; k < m; ++k) {
        const Vec3 drk = dr(k), dnk = dnOf(k);
        put3(k, drk - drk.dot(n) * n - r.dot(dnk) * n - r.dot(n) * dnk);
      }
      row = 3;
      if (da == 2 && db == 2) {
        for (int k = 0; k < m; ++k) put3(k, k < 2 ? ja.dn[k] : jb.dn[k - 2]);
      } else if ((onB ? da : db) == 1) {
        const FeatureJet& edge = onB ? ja : jb;
        const int c = onB ? 0 : da;
        for (int k = 0; k < m; ++k) J(row, k) = alongDerivative(edge, c, n, k, dnOf(k));
      }
      return true;
    }
    for (int i = 0; i < da; ++i, ++row)
      for (int k = 0; k < m; ++k) J(row, k) = alongDerivative(ja, 0, r, k, dr(k));
    for (int j = 0; j < db; ++j, ++row)
      for (int k = 0; k < m; ++k) J(row, k) = alongDerivative(jb, da, r, k, dr(k));
    return true;
  }

  // Is parameter k held at a side of its box, with the descent direction -g pointing out of it? The
  // step then leaves it there (clamp() would put it back): solving for it anyway wastes the step on a
  // move that clamping undoes, and the solver crawled along the side (tens of iterations per pair).
  bool heldAtSide(const VecX& x, int k, double gk) const {
    const Feature& f = k < da ? a : b;
    const int i = k < da ? k : k - da;
    if (f.periodic(i)) return false;
    const Interval r = f.range(i);
    const double e = 1e-12 * std::max(r.length(), 1e-300);
    return (x[k] <= r.lo + e && gk > 0) || (x[k] >= r.hi - e && gk < 0);
  }

  double rangeOf(int k) const { return k < da ? a.range(k).length() : b.range(k - da).length(); }

  void clamp(VecX& x) const {
    double xa[2] = {0, 0}, xb[2] = {0, 0};
    split(x, xa, xb);
    a.clamp(xa);
    b.clamp(xb);
    for (int i = 0; i < da; ++i) x[i] = xa[i];
    for (int j = 0; j < db; ++j) x[da + j] = xb[j];
  }
};

}  // namespace

namespace {

// Central differences of P's residual, steps of `relative` times each parameter's range.
void differencedJacobian(const Problem& P, const VecX& x, double relative, MatX& J) {
  J.resize(P.rows(), P.da + P.db);
  for (int k = 0; k < P.da + P.db; ++k) {
    const double h = relative * std::max(P.rangeOf(k), 1e-9);
    VecX xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    J.col(k) = (P.residual(xp) - P.residual(xm)) / (2 * h);
  }
}

constexpr double kMinStep = 1e-15;  // dampedStep's shortest step (below)

// One Levenberg-Marquardt iteration's damping: solves (H + lambda diag H) step = g with lambda growing
// tenfold until `accept(step)` takes the step (it forms the new point, and keeps it when its residual
// is lower), then shrinks lambda fivefold. False when twelve tries fail, or as soon as the step is
// shorter than minStep: a larger lambda only shortens it, and a step that short ends the search
// anyway (levenbergMarquardt's `moved`). Most closest-point searches end so, at a minimum whose
// residual is not zero, and used to spend twelve solves and residuals on it.
// Shared by both solvers below, which differ in how a step becomes a point (clamped parameters; the
// face's foot re-projected).
template <typename Mat, typename Vec, typename Accept>
bool dampedStep(const Mat& H, const Vec& g, double& lambda, double minStep, Accept&& accept) {
  for (int tries = 0; tries < 12; ++tries) {
    Mat A = H;
    for (int k = 0; k < H.rows(); ++k) A(k, k) += lambda * (H(k, k) + 1e-12);
    const Vec step = A.ldlt().solve(g);
    if (!(step.norm() >= minStep)) return false;
    if (accept(step)) {
      lambda = std::max(lambda * 0.2, 1e-12);
      return true;
    }
    lambda *= 10;
  }
  return false;
}

// A gap-phase search whose residual norm is above `stallFloor` and fell by less than 1 % over the last
// kStallWindow iterations is given up. Its root lies beyond a side of a parameter box, and the
// clamped steps crawl along that side toward a non-zero residual. On Example 2's generation, 44 % of
// gap-phase searches ran all 60 iterations, ending at residuals of 0.01-1, 0.1 % lower than 20
// iterations before.
// Ending them changes no verdict: at that pace the residual cannot fall to "converged" (1e-6 L) within
// the 60 iterations. The floor (1e-3 L) is the residual up to which the face-eliminated phase is tried.
// Of 57 000 searches that converged, 37 had first crawled like this for 20-40 iterations, to roots far
// from their starts (a pair's nearer starts reach those directly). Re-analysing the 11 500 poses of
// the kept graphs of Examples 1-3 gave every CF as before, in 0.42-0.58 of the time.
constexpr int kStallWindow = 10;
constexpr double kStallProgress = 1e-2;

// Levenberg-Marquardt on P's residual from x, inside the parameter boxes; returns the residual norm.
double levenbergMarquardt(const Problem& P, VecX& x, int iterations, double tolF, double stallFloor = 1e300) {
  const int m = P.da + P.db;
  VecX F = P.residual(x);
  double cost = F.squaredNorm(), lambda = 1e-6;
  std::array<double, kStallWindow> recent{};  // residual norms at the start of the last iterations
  for (int it = 0; it < iterations && std::sqrt(cost) >= tolF; ++it) {
    const double norm = std::sqrt(cost);
    double& windowAgo = recent[size_t(it % kStallWindow)];
    if (it >= kStallWindow && norm > stallFloor && norm > (1 - kStallProgress) * windowAgo) break;
    windowAgo = norm;
    ++P.iterations;
    MatX J(P.rows(), m);
    if (!P.jacobian(x, J)) differencedJacobian(P, x, 1e-7, J);
    const MatX JtJ = J.transpose() * J;
    VecX g = J.transpose() * F;
    // In the closest-point phase (a minimisation, where this is the usual active set of a
    // bound-constrained problem) parameters held at a side take no part in the step: their rows and
    // columns become the identity. Not in the gap phase, a root search, where a pole's side is no
    // boundary of the surface: holding the parameter there kept some pairs from converging.
    MatX H = JtJ;
    for (int k = 0; k < m && P.distanceOnly; ++k)
      if (P.heldAtSide(x, k, g[k])) {
        H.row(k).setZero(), H.col(k).setZero(), H(k, k) = 1, g[k] = 0;
      }
    double moved = 1;
    const bool improved = dampedStep(H, g, lambda, kMinStep, [&](const VecX& step) {
      VecX xn = x - step;
      P.clamp(xn);
      const VecX Fn = P.residual(xn);
      if (!(Fn.squaredNorm() < cost)) return false;
      moved = (xn - x).norm();
      x = xn, F = Fn, cost = Fn.squaredNorm();
      return true;
    });
    if (!improved) break;
    if (moved < 1e-15) return std::sqrt(cost);
  }
  return std::sqrt(cost);
}

// The foot of q on face f (closest point), from y: Gauss-Newton inside the face's box.
void footOnFace(const Feature& f, const Vec3& q, double* y) {
  double dist = (f.eval(y, false).p - q).norm();
  for (int it = 0; it < 12; ++it) {
    const FeatureEval e = f.eval(y, false);
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = e.d[0], J.col(1) = e.d[1];
    const Eigen::Matrix2d H = J.transpose() * J + 1e-14 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d step = H.ldlt().solve(J.transpose() * (e.p - q));
    double yn[2] = {y[0] - step[0], y[1] - step[1]};
    f.clamp(yn);
    const double dn = (f.eval(yn, false).p - q).norm();
    if (!(dn < dist)) return;
    const bool done = step.norm() < 1e-14 * (1 + std::abs(y[0]) + std::abs(y[1]));
    y[0] = yn[0], y[1] = yn[1], dist = dn;
    if (done) return;
  }
}

// Phase 3, for a pair with a face that phase 2 left unconverged: the face's parameters eliminated,
// set to the foot of the other element's point, and the other element's parameters solved for alone.
// Why: where the gap barely changes along the other element (a rim tipped by a milliradian onto a
// plane), the joint step moves the foot along a straight line while the true foot moves on a curve;
// its error outweighs the tiny gain in the tangency condition, so every step is refused and the
// solver stalls (the rim read as no contact). With the foot re-projected the step is a Newton step
// on the tangency condition alone. Returns the residual norm; x is changed only when it is lower.
double eliminatedFaceSolve(const Problem& P, VecX& x, int iterations, double tolF) {
  const bool faceIsB = P.db == 2;
  const Feature& face = faceIsB ? P.b : P.a;
  const Feature& other = faceIsB ? P.a : P.b;
  const int offFace = faceIsB ? P.da : 0, offFree = faceIsB ? 0 : P.da, nf = other.dim();
  if (nf == 0) return P.residual(x).norm();
  auto withFoot = [&](VecX y) {
    double yo[2] = {0, 0}, yf[2] = {y[offFace], y[offFace + 1]};
    for (int k = 0; k < nf; ++k) yo[k] = y[offFree + k];
    other.clamp(yo);
    for (int k = 0; k < nf; ++k) y[offFree + k] = yo[k];
    footOnFace(face, other.eval(yo, false).p, yf);
    y[offFace] = yf[0], y[offFace + 1] = yf[1];
    return y;
  };
  VecX y = withFoot(x);
  VecX F = P.residual(y);
  double cost = F.squaredNorm(), lambda = 1e-6;
  for (int it = 0; it < iterations && std::sqrt(cost) >= tolF; ++it) {
    ++P.iterations;
    MatX J(P.rows(), nf);
    for (int k = 0; k < nf; ++k) {
      const double h = 1e-7 * std::max(other.range(k).length(), 1e-9);
      VecX yp = y, ym = y;
      yp[offFree + k] += h, ym[offFree + k] -= h;
      J.col(k) = (P.residual(withFoot(yp)) - P.residual(withFoot(ym))) / (2 * h);
    }
    const MatP H = J.transpose() * J;
    const VecP g = J.transpose() * F;
    const bool improved = dampedStep(H, g, lambda, kMinStep, [&](const VecP& step) {
      VecX yn = y;
      for (int k = 0; k < nf; ++k) yn[offFree + k] -= step[k];
      yn = withFoot(yn);
      const VecX Fn = P.residual(yn);
      if (!(Fn.squaredNorm() < cost)) return false;
      y = yn, F = Fn, cost = Fn.squaredNorm();
      return true;
    });
    if (!improved) break;
  }
  const double before = P.residual(x).norm();
  if (std::sqrt(cost) < before) x = y;
  return std::min(std::sqrt(cost), before);
}

}  // namespace

PairJacobians pairJacobians(const Feature& a, const Feature& b, const double* xa, const double* xb, bool distanceOnly) {
  Problem P{a, b, a.dim(), b.dim(), distanceOnly};
  const int m = P.da + P.db;
  VecX x(m);
  for (int i = 0; i < P.da; ++i) x[i] = xa[i];
  for (int j = 0; j < P.db; ++j) x[P.da + j] = xb[j];
  PairJacobians out;
  MatX J(P.rows(), m);
  if (P.jacobian(x, J)) out.analytic = J;
  differencedJacobian(P, x, 1e-6, J);
  out.differenced = J;
  return out;
}

PairSolution solvePair(const Feature& a, const Feature& b, const double* xa0, const double* xb0, const Vec3& refNormal,
                       double L) {
  Problem P{a, b, a.dim(), b.dim()};
  const int m = P.da + P.db;
  VecX x(m);
  for (int i = 0; i < P.da; ++i) x[i] = xa0[i];
  for (int j = 0; j < P.db; ++j) x[P.da + j] = xb0[j];
  P.clamp(x);
  PairSolution s;
  const double tolF = 1e-11 * std::max(1.0, L);
  double cost = 0;
  if (m > 0) {
    // Phase 1: closest points, a minimisation, so it descends to the nearest local minimum of the
    // distance rather than to whichever stationary point is nearest (a maximum of the gap, say).
    P.distanceOnly = true;
    levenbergMarquardt(P, x, 40, tolF);
    // Phase 2: the stationary gap from there: the touching point, or the deepest point of an overlap.
    P.distanceOnly = false;
    const double stallFloor = 1e-3 * std::max(1.0, L);
    cost = levenbergMarquardt(P, x, 60, tolF, stallFloor);
    // A face's pole is no boundary of the surface, only of its rectangle: a solution pinned there may
    // lie just across it, at the other side of the angular parameter, or just off it at another angle
    // (the pole's angular parameter does nothing, so the solver cannot turn it). Try from there: the
    // other side, and the best of a ring of angles just off the pole.
    for (int side = 0; side < 2 && cost > 1e-6 * std::max(1.0, L); ++side) {
      const Feature& f = side == 0 ? a : b;
      const int off = side == 0 ? 0 : P.da;
      if (f.dim() != 2) continue;
      double y[2] = {x[off], x[off + 1]};
      int across = -1;
      if (!f.atPole(y, across)) continue;
      const Interval r = f.range(across);
      const int along = 1 - across;
      const Interval ra = f.range(along);
      const double offPole = y[along] <= ra.mid() ? ra.lo + 1e-3 * ra.length() : ra.hi - 1e-3 * ra.length();
      VecX turned = x;
      const double half = y[across] + 0.5 * r.length();
      turned[off + across] = half <= r.hi ? half : half - r.length();
      turned[off + along] = offPole;
      VecX ring = x, best = x;
      double bestF = 1e300;
      for (int k = 0; k < 16; ++k) {
        ring[off + across] = r.lo + r.length() * k / 16;
        ring[off + along] = offPole;
        const double fk = P.residual(ring).squaredNorm();
        if (fk < bestF) bestF = fk, best = ring;
      }
      for (VecX* start : {&turned, &best}) {
        const double c2 = levenbergMarquardt(P, *start, 60, tolF, stallFloor);
        if (c2 < cost) cost = c2, x = *start;
      }
    }
    // Only a near-miss stalls there (a residual of 1e-4 for a rim tipped by 1e-3); a large one is a
    // pair whose solution lies on a boundary, for which the extra phase only costs time.
    const bool stalled = cost >= 1e-6 * std::max(1.0, L) && cost < 1e-3 * std::max(1.0, L);
    if (stalled && (P.da == 2 || P.db == 2)) cost = eliminatedFaceSolve(P, x, 40, tolF);
  }
  cost = cost * cost;
  // Near a pole the parametrisation converges slowly; 1e-6 of the size is far inside any tolerance.
  s.converged = std::sqrt(cost) < 1e-6 * std::max(1.0, L);
  s.residual = std::sqrt(cost);
  s.iterations = P.iterations;
  double xa[2] = {0, 0}, xb[2] = {0, 0};
  P.split(x, xa, xb);
  s.xa = {xa[0], xa[1]};
  s.xb = {xb[0], xb[1]};
  // Inside: not pinned against a side of either box (a pinned solution belongs to a bounding element).
  auto pinned = [](const Feature& f, const double* y) {
    for (int k = 0; k < f.dim(); ++k) {
      const Interval r = f.range(k);
      const double eps = 1e-9 * std::max(r.length(), 1e-12);
      if (y[k] <= r.lo + eps || y[k] >= r.hi - eps) return true;
    }
    return false;
  };
  s.inside = !pinned(a, xa) && !pinned(b, xb);
  const FeatureEval ea = a.eval(xa), eb = b.eval(xb);  // a face's carries its normal (faceNormal's numbers)
  s.pa = ea.p;
  s.pb = eb.p;
  const Vec3 r = s.pa - s.pb;
  if (P.db == 2) {
    s.normal = eb.n;
  } else if (P.da == 2) {
    s.normal = -ea.n;
  } else {
    Vec3 n = Vec3::Zero();
    if (P.da == 1 && P.db == 1) {
      const Vec3 c = ea.d[0].cross(eb.d[0]);
      if (c.norm() > 1e-6 * ea.d[0].norm() * eb.d[0].norm()) n = c.normalized();
      // The common normal measures the gap only where the separation lies along it: closest points
      // inside both edges. Pinned at their ends, two nearly parallel edges far apart can be almost
      // level along it (Example 3: A's edge 0.214 above B's crease, tipped 4e-6, "gap" 1e-11).
      if (!n.isZero() && r.norm() - std::abs(r.dot(n)) > 1e-6 * std::max(1.0, L)) n = Vec3::Zero();
    }
    s.normalFromSeparation = n.isZero();
    if (n.isZero() && r.norm() > 1e-12 * std::max(1.0, L)) n = r.normalized();
    if (n.isZero()) n = refNormal;
    if (n.dot(refNormal) < 0) n = -n;
    s.normal = n;
  }
  s.gap = r.dot(s.normal);
  return s;
}

}  // namespace catlas
