#pragma once
// The local contact problem between one element of A and one of B: the configuration where their
// signed gap is stationary (closest points when apart, deepest points when overlapping). Unknowns are
// the elements' parameters; the conditions are
//   B a face:      r = p_A - p_B parallel to n_B, and A's tangents normal to n_B;
//   A a face:      r parallel to n_A, and B's tangents normal to n_A;
//   neither:       r normal to both elements' tangents (closest points of curves and points).
// Solved by Levenberg-Marquardt inside the parameter boxes, with analytic Jacobians (from the elements'
// second derivatives; finite differences at a pole, where a face's normal has no derivative).
#include <Eigen/Core>
#include <array>

#include "contact/element_feature.h"

namespace catlas {

struct PairSolution {
  bool converged = false;
  bool inside = false;            // parameters inside both domains (not pinned on a boundary)
  std::array<double, 2> xa{}, xb{};
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();    // contact normal, pointing from B towards A
  double gap = 0;                 // signed: > 0 apart, < 0 overlapping
  // Neither element is a face and the normal is the direction between the points (not two edges'
  // common normal): its sense, and so the gap's sign, comes from refNormal alone.
  bool normalFromSeparation = false;
  double residual = 0;
  int iterations = 0;  // Levenberg-Marquardt iterations over all phases (for tests and profiling)
};

// refNormal: an outward direction of B's element, orienting the normal when neither element is a face.
PairSolution solvePair(const Feature& a, const Feature& b, const double* xa0, const double* xb0, const Vec3& refNormal,
                       double lengthScale);

// For tests: the pair conditions' Jacobian at (xa, xb), analytic (empty where there is none) and by
// central differences; distanceOnly picks the closest-point residual (phase 1) instead of the gap's.
struct PairJacobians {
  Eigen::MatrixXd analytic, differenced;
};
PairJacobians pairJacobians(const Feature& a, const Feature& b, const double* xa, const double* xb, bool distanceOnly);

}  // namespace catlas
