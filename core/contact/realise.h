#pragma once
// realise(CF, start): a pose where exactly that CF holds (oracle 2 of DESIGN). Every PC contributes
// conditions on the pose and its own contact parameters (pc_conditions.h); damped least squares
// (Levenberg-Marquardt) solves them all at once; analyse() then confirms that exactly the CF holds,
// without penetration. Several starts are tried when asked: one CF may have several separate regions.
#include <string>
#include <vector>

#include "contact/analyse.h"

namespace catlas {

struct RealiseOptions {
  int starts = 12;       // starts tried (the given pose first, then deterministic perturbations)
  int iterations = 150;  // Levenberg-Marquardt iterations per start
  unsigned seed = 1;     // for the perturbations: same seed, same answer
};

struct RealiseResult {
  bool ok = false;
  Pose pose = Pose::Identity();
  double residual = 0;   // of the best start, in units of the length scale
  Analysis analysis;     // analyse() at pose
  int startsTried = 0;
  std::string message;   // why not, when !ok
};

RealiseResult realise(const ContactModel& model, const ContactFormation& cf, const Pose& start,
                      const RealiseOptions& options = {});
// A sampled configuration of cf (an audit's or a settle's pose): kept as it is where cf holds there
// (a thin CF's region may be too thin for realise's least squares to stay in), else realised from it.
RealiseResult realiseKeepingHeldPose(const ContactModel& model, const ContactFormation& cf, const Pose& pose);

// Without a start: A placed above B in a set of orientations, each tried in turn.
RealiseResult realiseAnywhere(const ContactModel& model, const ContactFormation& cf, const RealiseOptions& options = {});

struct PCCondition;
// Solves the conditions from pose by Levenberg-Marquardt with minimum-norm steps (the pose moves as
// little as the conditions need); pose and the conditions' parameters are updated. Returns the final
// residual (length scale units).
double solveConditions(const ContactModel& model, std::vector<PCCondition>& conds, Pose& pose, int iterations,
                       bool translationOnly = false);

// The generic number of degrees of freedom of the CF's contact manifold: 6 minus the codimensions of
// its PCs (v-f 1, v-e 2, v-v 3, e-e 1, f-f / e-f point 1, plane 3; a point contact one more for each
// smooth edge in it, when neither element is a vertex; a line 4 minus the lines each element holds,
// plus 1 for two faces: 2 on a plane, 3 along a ruled face). An edge-edge touch (tangent, 3) is a
// configuration of the PC, not the PC, so only the rank at a pose (manifoldDof) sees it.
int contactDof(const ContactFormation& cf, const Object& a, const Object& b);

// A direction of A's motion: translation in units of the length scale, then a rotation vector (A
// turned about its own origin), as realise's least squares parametrise the pose.
using PoseTangent = Eigen::Matrix<double, 6, 1>;
// A basis of the tangent space of cf's configuration manifold at pose (the pose part of the null
// space of its conditions' Jacobian, pose twist and contact parameters); empty when cf fixes A.
std::vector<PoseTangent> manifoldTangents(const ContactModel& m, const ContactFormation& cf, const Pose& pose,
                                          const Analysis* hint = nullptr);
// pose moved by z (a PoseTangent, any length).
Pose moveAlong(const ContactModel& m, const Pose& pose, const PoseTangent& z);

// The dimension of cf's configuration manifold at pose, from the rank of its conditions' Jacobian
// (pose twist and contact parameters; only the pose part of the null space counts). Unlike contactDof
// it sees dependent constraints: a box on two perpendicular planes keeps 1 DOF (6 - 3 - 3 + 1). Never
// below contactDof (dependent constraints only add freedom; at a parametrisation's pole the rank of the
// linearisation undercounts).
int manifoldDof(const ContactModel& m, const ContactFormation& cf, const Pose& pose, const Analysis* hint = nullptr);

}  // namespace catlas
