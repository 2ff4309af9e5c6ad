#include "geometry/differential.h"

#include <Eigen/Dense>
#include <cmath>

namespace catlas {

PrincipalCurvatures principalCurvatures(const SurfaceJet& j, const Vec3& n) {
  PrincipalCurvatures pc;
  const double E = j.su.dot(j.su), F = j.su.dot(j.sv), G = j.sv.dot(j.sv);
  const double det = E * G - F * F;
  // Degenerate (a pole, an apex): |s_u x s_v|^2 = det is negligible against the metric's scale. Testing
  // det against E * G instead would pass at a pole, where s_u is finite-difference noise (~1e-13) in a
  // random direction, and return curvatures of order 1e15.
  if (!(det > 1e-12 * std::max((E + G) * (E + G), 1e-300))) return pc;
  // Second fundamental form with the sign flipped so that convex bends are positive.
  const double L = -j.suu.dot(n), M = -j.suv.dot(n), N = -j.svv.dot(n);
  Eigen::Matrix2d I, II;
  I << E, F, F, G;
  II << L, M, M, N;
  // Generalised symmetric eigenproblem II x = k I x; I is positive definite here.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(II, I);
  if (es.info() != Eigen::Success) return pc;
  pc.k1 = es.eigenvalues()(0);
  pc.k2 = es.eigenvalues()(1);
  Eigen::Vector2d a = es.eigenvectors().col(0), b = es.eigenvectors().col(1);
  pc.d1 = (a(0) * j.su + a(1) * j.sv).normalized();
  pc.d2 = (b(0) * j.su + b(1) * j.sv).normalized();
  pc.valid = true;
  return pc;
}

PrincipalCurvatures principalCurvatures(const Patch& patch, double u, double v) {
  SurfaceJet j = patch.jet(u, v);
  return principalCurvatures(j, patch.normal(j, u, v));
}

double normalCurvature(const SurfaceJet& j, const Vec3& n, double du, double dv) {
  const Vec3 w = du * j.su + dv * j.sv;
  const double ww = w.squaredNorm();
  if (ww <= 0) return 0;
  const double II = -(du * du * j.suu.dot(n) + 2 * du * dv * j.suv.dot(n) + dv * dv * j.svv.dot(n));
  return II / ww;
}

}  // namespace catlas
