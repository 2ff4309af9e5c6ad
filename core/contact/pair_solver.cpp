#include "contact/pair_solver.h"

#include <Eigen/Dense>
#include <cmath>

namespace catlas {
namespace {

using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;

struct Problem {
  const Feature& a;
  const Feature& b;
  int da, db;

  void split(const VecX& x, double* xa, double* xb) const {
    for (int i = 0; i < da; ++i) xa[i] = x[i];
    for (int j = 0; j < db; ++j) xb[j] = x[da + j];
  }

  static double along(const Vec3& v, const Vec3& d) {
    const double n = d.norm();
    return n > 1e-300 ? v.dot(d) / n : 0.0;
  }

  VecX residual(const VecX& x) const {
    double xa[2] = {0, 0}, xb[2] = {0, 0};
    split(x, xa, xb);
    const FeatureEval ea = a.eval(xa), eb = b.eval(xb);
    const Vec3 r = ea.p - eb.p;
    VecX F(da + db);
    int k = 0;
    if (db == 2) {
      const Vec3 n = b.faceNormal(xb);
      F[k++] = along(r, eb.d[0]);
      F[k++] = along(r, eb.d[1]);
      for (int i = 0; i < da; ++i) F[k++] = along(n, ea.d[i]);
    } else if (da == 2) {
      const Vec3 n = a.faceNormal(xa);
      F[k++] = along(r, ea.d[0]);
      F[k++] = along(r, ea.d[1]);
      for (int j = 0; j < db; ++j) F[k++] = along(n, eb.d[j]);
    } else {
      for (int i = 0; i < da; ++i) F[k++] = along(r, ea.d[i]);
      for (int j = 0; j < db; ++j) F[k++] = along(r, eb.d[j]);
    }
    return F;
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

PairSolution solvePair(const Feature& a, const Feature& b, const double* xa0, const double* xb0, const Vec3& refNormal,
                       double L) {
  Problem P{a, b, a.dim(), b.dim()};
  const int m = P.da + P.db;
  VecX x(m);
  for (int i = 0; i < P.da; ++i) x[i] = xa0[i];
  for (int j = 0; j < P.db; ++j) x[P.da + j] = xb0[j];
  P.clamp(x);
  PairSolution s;
  VecX F = m ? P.residual(x) : VecX();
  double cost = m ? F.squaredNorm() : 0;
  const double tolF = 1e-11 * std::max(1.0, L);
  double lambda = 1e-6;
  s.converged = m == 0 || std::sqrt(cost) < tolF;
  for (int it = 0; it < 60 && !s.converged; ++it) {
    MatX J(m, m);
    for (int k = 0; k < m; ++k) {
      const double h = 1e-7 * std::max(P.rangeOf(k), 1e-9);
      VecX xp = x;
      xp[k] += h;
      VecX xm = x;
      xm[k] -= h;
      J.col(k) = (P.residual(xp) - P.residual(xm)) / (2 * h);
    }
    const MatX JtJ = J.transpose() * J;
    const VecX g = J.transpose() * F;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      MatX A = JtJ;
      for (int k = 0; k < m; ++k) A(k, k) += lambda * (JtJ(k, k) + 1e-12);
      VecX step = -A.ldlt().solve(g);
      VecX xn = x + step;
      P.clamp(xn);
      const VecX Fn = P.residual(xn);
      const double cn = Fn.squaredNorm();
      if (cn < cost) {
        const double moved = (xn - x).norm();
        x = xn, F = Fn, cost = cn;
        lambda = std::max(lambda * 0.2, 1e-12);
        improved = true;
        if (std::sqrt(cost) < tolF || moved < 1e-15) s.converged = std::sqrt(cost) < 1e-7 * std::max(1.0, L);
      } else {
        lambda *= 10;
      }
    }
    if (!improved) {
      s.converged = std::sqrt(cost) < 1e-7 * std::max(1.0, L);
      break;
    }
  }
  s.residual = std::sqrt(cost);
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
  const FeatureEval ea = a.eval(xa), eb = b.eval(xb);
  s.pa = ea.p;
  s.pb = eb.p;
  const Vec3 r = s.pa - s.pb;
  if (P.db == 2) {
    s.normal = b.faceNormal(xb);
  } else if (P.da == 2) {
    s.normal = -a.faceNormal(xa);
  } else {
    Vec3 n = Vec3::Zero();
    if (P.da == 1 && P.db == 1) {
      const Vec3 c = ea.d[0].cross(eb.d[0]);
      if (c.norm() > 1e-6 * ea.d[0].norm() * eb.d[0].norm()) n = c.normalized();
    }
    if (n.isZero() && r.norm() > 1e-12 * std::max(1.0, L)) n = r.normalized();
    if (n.isZero()) n = refNormal;
    if (n.dot(refNormal) < 0) n = -n;
    s.normal = n;
  }
  s.gap = r.dot(s.normal);
  return s;
}

}  // namespace catlas
