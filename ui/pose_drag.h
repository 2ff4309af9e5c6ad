#pragma once
// Moving A by hand in the 3D view (seed picking, issue "desktop tool" item 5): the pose A would have
// after a mouse drag, from the camera's axes. Pure view maths in B's frame; whether A then moves freely
// or is pulled back onto its current contacts is the window's choice (MainWindow::moveAByHand).
#include "contact/pose.h"
#include "geometry/patch.h"  // Vec3

namespace catlas::ui {

// The camera's axes in B's frame and the length one pixel spans at the camera's target.
struct DragFrame {
  Vec3 right = Vec3::UnitX();
  Vec3 up = Vec3::UnitZ();
  Vec3 forward = Vec3::UnitY();  // from the eye into the scene
  double unitsPerPixel = 1e-3;
};

// A follows the cursor in the view plane (dy > 0 is down the screen, as Qt's y).
Pose translatedByDrag(const Pose& pose, const DragFrame& frame, double dxPixels, double dyPixels);
// A moves along the view direction, `steps` wheel notches of `stepLength` each (positive: away).
Pose pushedAlongView(const Pose& pose, const DragFrame& frame, double steps, double stepLength);
// A turns about pivot (B's frame): a horizontal drag about the view's up axis, a vertical one about
// its right axis, half a degree per pixel, as a trackball does.
Pose rotatedByDrag(const Pose& pose, const Vec3& pivot, const DragFrame& frame, double dxPixels, double dyPixels);

}  // namespace catlas::ui
