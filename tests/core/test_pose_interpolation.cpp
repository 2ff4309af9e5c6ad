// poseBetween, on which every straight step of a motion is built: its rotations stay rotations.
#include <gtest/gtest.h>

#include "contact/pose.h"
#include "motion/compliant_motion.h"

namespace catlas {
namespace {

double offOrthonormal(const Pose& p) {
  return (p.linear().transpose() * p.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

TEST(PoseInterpolation, RepeatedStraightStepsKeepTheRotationOrthonormal) {
  // A start 2e-9 off orthonormal (as composed motion steps leave them, at worst), stepped towards a
  // goal 20 times, each step from the last: unit quaternions were not enforced, and this grew to 5e-5.
  Pose p = poseFromVector({0.1, 0.2, 0.3, 0.5, -1.0, 2.0});
  Eigen::Matrix3d S;
  S << 1, 0.3, 0, 0.3, -0.5, 0.2, 0, 0.2, 0.7;
  p.linear() = p.linear() * (Eigen::Matrix3d::Identity() + 1e-9 * S);
  const Pose goal = poseFromVector({1, -2, 0.5, -2.0, 0.3, 0.8});
  for (int k = 0; k < 20; ++k) p = poseBetween(p, goal, 0.05);
  EXPECT_LT(offOrthonormal(p), 1e-12);
  EXPECT_LT(offOrthonormal(stepToward(p, goal, StepSize{})), 1e-12);
}

}  // namespace
}  // namespace catlas
