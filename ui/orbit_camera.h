#pragma once
// The 3D view's camera: orbits a target point (B's frame, z up), pans in the view plane, zooms by
// distance, fits a bounding sphere. Pure view maths; no scene geometry.
#include <QMatrix4x4>
#include <QSize>
#include <QVector3D>

namespace catlas::ui {

class OrbitCamera {
 public:
  // Frames the sphere in a viewport of this aspect (width / height), whichever side is narrower.
  void fit(const QVector3D& center, float radius, float aspect);
  void orbit(float dxPixels, float dyPixels);
  void pan(float dxPixels, float dyPixels, const QSize& viewport);
  void zoom(float wheelSteps);

  QMatrix4x4 view() const;
  QMatrix4x4 projection(float aspect) const;
  QVector3D eye() const;
  QMatrix4x4 rotationOnly() const;  // the view's rotation, for the axes frame
  // The view's right, up and forward axes and the length of one pixel at the target (moving A by hand).
  void dragAxes(const QSize& viewport, QVector3D& right, QVector3D& up, QVector3D& forward, float& unitsPerPixel) const;

 private:
  float viewHeightAtTarget() const;
  QVector3D target_{0, 0, 0};
  float radius_ = 1;
  float distance_ = 4;
  float yawDegrees_ = -60;
  float pitchDegrees_ = 25;
  static constexpr float kFovDegrees = 35;
};

}  // namespace catlas::ui
