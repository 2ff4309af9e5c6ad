#pragma once
// Which element of A or B is under the mouse: a vertex or edge whose drawn image (core's edge
// polylines, vertex positions) is within a few pixels of the click, else the nearest face triangle of
// core's tessellation hit by the view ray. Lower-dimensional elements win, as in Def. 3.1.
#include <QPointF>
#include <functional>
#include <optional>

#include "contact/pose.h"
#include "scene_document.h"

namespace catlas::ui {

struct PickRay {
  Vec3 origin = Vec3::Zero();     // B frame
  Vec3 direction = Vec3::UnitZ();
};

struct PickHit {
  bool ofA = false;
  ElementRef ref;
};

// Projects a point of B's frame to widget pixels; nullopt when it is behind the camera.
using ScreenProjector = std::function<std::optional<QPointF>(const Vec3&)>;

std::optional<PickHit> pickElement(const SceneDocument& doc, const Pose& poseA, const PickRay& ray,
                                   const ScreenProjector& project, const QPointF& click);

}  // namespace catlas::ui
