#pragma once
// Draws a contact state with OpenGL 3.3 core shaders (resources/shaders): B fixed, A at its pose, both
// shaded and semi-transparent with solid edges, the picked element highlighted, the contacts on top.
#include <QMatrix4x4>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QSize>
#include <memory>
#include <optional>
#include <vector>

#include "gl_object_mesh.h"
#include "topology/object.h"

namespace catlas::ui {

struct RenderFrame {
  QMatrix4x4 view, projection;
  QMatrix4x4 poseA;        // A's frame to B's frame (the world)
  QSize viewportPixels;    // device pixels
  float devicePixelRatio = 1;
};

struct PickedElement {
  bool ofA = false;
  ElementRef ref;
  QVector3D vertexPosition;  // in the object's frame, when ref is a vertex
};

// The shown contacts in B's frame: dots for point contacts and segment ends, segment pairs for line
// contacts and plane-contact outlines.
struct ContactMarks {
  std::vector<QVector3D> dots;
  std::vector<QVector3D> segments;
};

class GlSceneRenderer {
 public:
  // Needs the widget's context current; false (and *error) when a shader does not compile.
  bool initialize(QOpenGLFunctions_3_3_Core* gl, QString* error);
  void setObjects(const ObjectTessellation& a, const Object& objectA, const ObjectTessellation& b, const Object& objectB);
  void setContacts(const ContactMarks& marks);
  void setPicked(const std::optional<PickedElement>& picked);
  void render(const RenderFrame& frame);
  bool hasObjects() const { return a_ && b_; }

 private:
  bool buildProgram(QOpenGLShaderProgram& p, const QString& name, bool withGeometry, QString* error);
  void drawEdges(const RenderFrame& f);
  void drawFaces(const RenderFrame& f);
  void drawPicked(const RenderFrame& f);
  void drawContacts(const RenderFrame& f);
  void useLineProgram(const RenderFrame& f, const QMatrix4x4& model, const QVector4D& color, float widthPixels);
  void usePointProgram(const RenderFrame& f, const QMatrix4x4& model, const QVector4D& color, float sizePixels);
  QMatrix4x4 modelOf(bool ofA, const RenderFrame& f) const { return ofA ? f.poseA : QMatrix4x4(); }

  QOpenGLFunctions_3_3_Core* gl_ = nullptr;
  QOpenGLShaderProgram meshProgram_, lineProgram_, pointProgram_;
  std::unique_ptr<GlObjectMesh> a_, b_;
  GlDynamicPoints contactDots_, contactSegments_, pickedDot_;
  std::optional<PickedElement> picked_;
};

}  // namespace catlas::ui
