#include "orbit_camera.h"

#include <QtMath>
#include <algorithm>
#include <cmath>

namespace catlas::ui {

void OrbitCamera::fit(const QVector3D& center, float radius, float aspect) {
  target_ = center;
  radius_ = std::max(radius, 1e-6f);
  const float halfFovY = qDegreesToRadians(kFovDegrees / 2);
  const float halfFovX = std::atan(std::tan(halfFovY) * std::max(aspect, 0.05f));
  distance_ = 1.08f * radius_ / std::sin(std::min(halfFovX, halfFovY));
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
  yawDegrees_ -= 0.4f * dxPixels;
  pitchDegrees_ = std::clamp(pitchDegrees_ + 0.4f * dyPixels, -89.f, 89.f);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, const QSize& viewport) {
  const float unitsPerPixel = viewHeightAtTarget() / std::max(viewport.height(), 1);
  const QMatrix4x4 v = view();
  const QVector3D right(v(0, 0), v(0, 1), v(0, 2));
  const QVector3D up(v(1, 0), v(1, 1), v(1, 2));
  target_ += (-dxPixels * right + dyPixels * up) * unitsPerPixel;
}

void OrbitCamera::dragAxes(const QSize& viewport, QVector3D& right, QVector3D& up, QVector3D& forward,
                           float& unitsPerPixel) const {
  const QMatrix4x4 v = view();
  right = QVector3D(v(0, 0), v(0, 1), v(0, 2));
  up = QVector3D(v(1, 0), v(1, 1), v(1, 2));
  forward = -QVector3D(v(2, 0), v(2, 1), v(2, 2));  // the view looks down its -z
  unitsPerPixel = viewHeightAtTarget() / float(std::max(viewport.height(), 1));
}

void OrbitCamera::zoom(float wheelSteps) {
  distance_ = std::clamp(distance_ * std::pow(0.85f, wheelSteps), radius_ * 0.05f, radius_ * 200.f);
}

QVector3D OrbitCamera::eye() const {
  const float yaw = qDegreesToRadians(yawDegrees_), pitch = qDegreesToRadians(pitchDegrees_);
  const QVector3D dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  return target_ + distance_ * dir;
}

QMatrix4x4 OrbitCamera::view() const {
  QMatrix4x4 m;
  m.lookAt(eye(), target_, QVector3D(0, 0, 1));
  return m;
}

QMatrix4x4 OrbitCamera::projection(float aspect) const {
  const float nearPlane = std::max(distance_ - 3 * radius_, distance_ * 0.01f);
  const float farPlane = distance_ + 3 * radius_;
  QMatrix4x4 m;
  m.perspective(kFovDegrees, aspect, nearPlane, farPlane);
  return m;
}

QMatrix4x4 OrbitCamera::rotationOnly() const {
  QMatrix4x4 m = view();
  m.setColumn(3, QVector4D(0, 0, 0, 1));
  return m;
}

float OrbitCamera::viewHeightAtTarget() const {
  return 2 * distance_ * std::tan(qDegreesToRadians(kFovDegrees / 2));
}

}  // namespace catlas::ui
