#pragma once
// The 3D state view: both objects (core's tessellation) shaded and semi-transparent with solid edges,
// the contacts of the shown state highlighted and labelled with their PCs, orbit (left drag), pan
// (middle or shift+left drag), zoom (wheel), fit (F), an axes frame, and click-picking of elements.
// Moving A by hand (seed picking): Ctrl+left drag moves A in the view plane, Ctrl+Shift+left drag turns
// it about its centre, Ctrl+wheel moves it along the view; the view proposes the pose (poseDragRequested)
// and the window decides where A goes.
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>
#include <memory>
#include <optional>

#include "contact/analyse.h"
#include "element_picker.h"
#include "gl_scene_renderer.h"
#include "orbit_camera.h"
#include "pose_drag.h"
#include "scene_document.h"

namespace catlas::ui {

class StateView3D : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  explicit StateView3D(QWidget* parent = nullptr);
  ~StateView3D() override;

  void setDocument(std::shared_ptr<const SceneDocument> doc);
  // Shows A at pose with the contacts of analysis (analyse() at that pose); title goes top-left.
  void showState(const Pose& pose, const Analysis& analysis, const QString& title);
  QString currentCfText() const;
  const Pose& currentPose() const { return pose_; }
  const Analysis& currentAnalysis() const { return analysis_; }
  QString lastPickDescription() const { return lastPick_; }
  QString graphicsError() const { return glError_; }
  // Picks the element under a widget position (as a click does) and reports it.
  std::optional<PickHit> pickAt(const QPointF& widgetPosition);
  // The last element picked on A and on B (each click on an object replaces that object's pick).
  std::optional<ElementRef> pickedOnA() const { return pickedA_; }
  std::optional<ElementRef> pickedOnB() const { return pickedB_; }

 public Q_SLOTS:
  void fitView();

 Q_SIGNALS:
  void elementPicked(const QString& description);
  void poseDragRequested(const Pose& proposed);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  void uploadPendingGeometry();
  RenderFrame currentFrame() const;
  std::optional<QPointF> projectToWidget(const Vec3& pointB) const;
  PickRay rayThrough(const QPointF& widgetPosition) const;
  void paintOverlay(QPainter& painter);
  void paintContactLabels(QPainter& painter);
  void paintAxesFrame(QPainter& painter);
  void paintTitle(QPainter& painter);
  void releaseGl();
  DragFrame dragFrame() const;
  Vec3 centreOfA() const;  // of A's bounding box, in B's frame at the shown pose

  std::shared_ptr<const SceneDocument> doc_;
  Pose pose_ = Pose::Identity();
  Analysis analysis_;
  QString title_, lastPick_, glError_;
  OrbitCamera camera_;
  std::unique_ptr<GlSceneRenderer> renderer_;
  std::optional<PickedElement> picked_;
  bool glReady_ = false, objectsDirty_ = false, contactsDirty_ = false, pickedDirty_ = false;
  QPointF pressPosition_, lastMousePosition_;
  bool dragged_ = false;
  std::optional<ElementRef> pickedA_, pickedB_;
  bool cameraFitted_ = true;  // refit on resize until the user moves the camera
};

}  // namespace catlas::ui
