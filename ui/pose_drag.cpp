#include "pose_drag.h"

#include <cmath>

namespace catlas::ui {
namespace {
constexpr double kRadiansPerPixel = 0.5 * M_PI / 180;
}

Pose translatedByDrag(const Pose& pose, const DragFrame& frame, double dxPixels, double dyPixels) {
  Pose moved = pose;
  moved.translation() += frame.unitsPerPixel * (dxPixels * frame.right - dyPixels * frame.up);
  return moved;
}

Pose pushedAlongView(const Pose& pose, const DragFrame& frame, double steps, double stepLength) {
  Pose moved = pose;
  moved.translation() += steps * stepLength * frame.forward;
  return moved;
}

Pose rotatedByDrag(const Pose& pose, const Vec3& pivot, const DragFrame& frame, double dxPixels, double dyPixels) {
  const Eigen::AngleAxisd yaw(dxPixels * kRadiansPerPixel, frame.up.normalized());
  const Eigen::AngleAxisd pitch(dyPixels * kRadiansPerPixel, frame.right.normalized());
  const Eigen::Matrix3d turn = (pitch * yaw).toRotationMatrix();
  Pose moved = pose;
  moved.linear() = turn * pose.linear();
  moved.translation() = pivot + turn * (pose.translation() - pivot);
  return moved;
}

}  // namespace catlas::ui
