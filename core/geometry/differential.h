#pragma once
// Differential geometry of a patch at a point: fundamental forms and principal curvatures.
// Sign convention used throughout Contact Atlas: a curvature is POSITIVE where the surface bends away
// from its outward normal (a convex sphere has kappa = +1/r), negative where it bends toward it (the
// inside of a bowl). App. A's convex / concave face classes read directly off these signs.
#include "geometry/patch.h"

namespace catlas {

struct PrincipalCurvatures {
  double k1 = 0, k2 = 0;  // k1 <= k2
  Vec3 d1, d2;            // unit principal directions in 3D (tangent to the surface)
  bool valid = false;     // false at singular points (first fundamental form degenerate)
};

PrincipalCurvatures principalCurvatures(const SurfaceJet& jet, const Vec3& outwardNormal);
PrincipalCurvatures principalCurvatures(const Patch& patch, double u, double v);

// Normal curvature in the tangent direction w (3D), same sign convention.
double normalCurvature(const SurfaceJet& jet, const Vec3& outwardNormal, double du, double dv);

}  // namespace catlas
