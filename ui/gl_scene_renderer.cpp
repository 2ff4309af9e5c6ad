#include "gl_scene_renderer.h"

#include <QFile>

namespace catlas::ui {
namespace {

const QVector4D kFaceColorB(0.42f, 0.60f, 0.85f, 0.38f);
const QVector4D kFaceColorA(0.95f, 0.63f, 0.25f, 0.50f);
const QVector4D kEdgeColorB(0.08f, 0.18f, 0.38f, 1.f);
const QVector4D kEdgeColorA(0.42f, 0.22f, 0.04f, 1.f);
const QVector4D kPickedColor(0.15f, 0.75f, 0.30f, 0.70f);
const QVector4D kContactColor(0.86f, 0.08f, 0.10f, 1.f);

QString shaderSource(const QString& file, QString* error) {
  QFile f(QStringLiteral(":/shaders/") + file);
  if (!f.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("missing shader resource %1").arg(file);
    return {};
  }
  return QString::fromUtf8(f.readAll());
}

bool addStage(QOpenGLShaderProgram& p, QOpenGLShader::ShaderTypeBit type, const QString& file, QString* error) {
  const QString source = shaderSource(file, error);
  if (source.isEmpty()) return false;
  if (p.addShaderFromSourceCode(type, source)) return true;
  *error = QStringLiteral("%1: %2").arg(file, p.log());
  return false;
}

}  // namespace

bool GlSceneRenderer::initialize(QOpenGLFunctions_3_3_Core* gl, QString* error) {
  gl_ = gl;
  return buildProgram(meshProgram_, QStringLiteral("mesh"), false, error) &&
         buildProgram(lineProgram_, QStringLiteral("line"), true, error) &&
         buildProgram(pointProgram_, QStringLiteral("point"), false, error);
}

bool GlSceneRenderer::buildProgram(QOpenGLShaderProgram& p, const QString& name, bool withGeometry, QString* error) {
  if (!addStage(p, QOpenGLShader::Vertex, name + QStringLiteral(".vert"), error)) return false;
  if (withGeometry && !addStage(p, QOpenGLShader::Geometry, name + QStringLiteral(".geom"), error)) return false;
  if (!addStage(p, QOpenGLShader::Fragment, name + QStringLiteral(".frag"), error)) return false;
  if (p.link()) return true;
  *error = QStringLiteral("%1 program: %2").arg(name, p.log());
  return false;
}

void GlSceneRenderer::setObjects(const ObjectTessellation& a, const Object& objectA, const ObjectTessellation& b,
                                 const Object& objectB) {
  a_ = std::make_unique<GlObjectMesh>();
  a_->upload(a, int(objectA.faces.size()), int(objectA.edges.size()));
  b_ = std::make_unique<GlObjectMesh>();
  b_->upload(b, int(objectB.faces.size()), int(objectB.edges.size()));
  picked_.reset();
}

void GlSceneRenderer::setContacts(const ContactMarks& marks) {
  contactDots_.upload(marks.dots);
  contactSegments_.upload(marks.segments);
}

void GlSceneRenderer::setPicked(const std::optional<PickedElement>& picked) {
  picked_ = picked;
  if (picked_ && picked_->ref.kind == ElementKind::Vertex) pickedDot_.upload({picked_->vertexPosition});
}

void GlSceneRenderer::render(const RenderFrame& f) {
  gl_->glViewport(0, 0, f.viewportPixels.width(), f.viewportPixels.height());
  gl_->glClearColor(0.965f, 0.965f, 0.955f, 1.f);
  gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!hasObjects()) return;
  gl_->glEnable(GL_DEPTH_TEST);
  gl_->glDepthFunc(GL_LEQUAL);
  gl_->glDisable(GL_CULL_FACE);
  gl_->glEnable(GL_PROGRAM_POINT_SIZE);
  drawEdges(f);
  drawFaces(f);
  drawPicked(f);
  drawContacts(f);
  gl_->glBindVertexArray(0);
  gl_->glUseProgram(0);
}

void GlSceneRenderer::useLineProgram(const RenderFrame& f, const QMatrix4x4& model, const QVector4D& color,
                                     float widthPixels) {
  lineProgram_.bind();
  lineProgram_.setUniformValue("mvp", f.projection * f.view * model);
  lineProgram_.setUniformValue("color", color);
  lineProgram_.setUniformValue("viewport", QVector2D(f.viewportPixels.width(), f.viewportPixels.height()));
  lineProgram_.setUniformValue("lineWidth", widthPixels * f.devicePixelRatio);
}

void GlSceneRenderer::usePointProgram(const RenderFrame& f, const QMatrix4x4& model, const QVector4D& color,
                                      float sizePixels) {
  pointProgram_.bind();
  pointProgram_.setUniformValue("mvp", f.projection * f.view * model);
  pointProgram_.setUniformValue("color", color);
  pointProgram_.setUniformValue("pointSize", sizePixels * f.devicePixelRatio);
}

void GlSceneRenderer::drawEdges(const RenderFrame& f) {
  gl_->glDisable(GL_BLEND);
  gl_->glDepthMask(GL_TRUE);
  useLineProgram(f, modelOf(false, f), kEdgeColorB, 1.8f);
  b_->drawEdges(*gl_);
  useLineProgram(f, modelOf(true, f), kEdgeColorA, 1.8f);
  a_->drawEdges(*gl_);
}

void GlSceneRenderer::drawFaces(const RenderFrame& f) {
  gl_->glEnable(GL_BLEND);
  gl_->glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_->glDepthMask(GL_FALSE);
  meshProgram_.bind();
  for (bool ofA : {false, true}) {
    const QMatrix4x4 modelView = f.view * modelOf(ofA, f);
    meshProgram_.setUniformValue("mvp", f.projection * modelView);
    meshProgram_.setUniformValue("modelView", modelView);
    meshProgram_.setUniformValue("normalMatrix", modelView.normalMatrix());
    meshProgram_.setUniformValue("color", ofA ? kFaceColorA : kFaceColorB);
    (ofA ? a_ : b_)->drawFaces(*gl_);
  }
  gl_->glDepthMask(GL_TRUE);
}

void GlSceneRenderer::drawPicked(const RenderFrame& f) {
  if (!picked_) return;
  GlObjectMesh& mesh = picked_->ofA ? *a_ : *b_;
  const QMatrix4x4 model = modelOf(picked_->ofA, f);
  gl_->glDisable(GL_DEPTH_TEST);
  if (picked_->ref.kind == ElementKind::Face) {
    const QMatrix4x4 modelView = f.view * model;
    meshProgram_.bind();
    meshProgram_.setUniformValue("mvp", f.projection * modelView);
    meshProgram_.setUniformValue("modelView", modelView);
    meshProgram_.setUniformValue("normalMatrix", modelView.normalMatrix());
    meshProgram_.setUniformValue("color", QVector4D(kPickedColor.toVector3D(), 0.30f));
    mesh.drawFace(*gl_, picked_->ref.index);
  } else if (picked_->ref.kind == ElementKind::Edge) {
    useLineProgram(f, model, QVector4D(kPickedColor.toVector3D(), 1.f), 4.5f);
    mesh.drawEdge(*gl_, picked_->ref.index);
  } else {
    usePointProgram(f, model, QVector4D(kPickedColor.toVector3D(), 1.f), 13.f);
    pickedDot_.draw(*gl_, GL_POINTS);
  }
  gl_->glEnable(GL_DEPTH_TEST);
}

void GlSceneRenderer::drawContacts(const RenderFrame& f) {
  gl_->glDisable(GL_DEPTH_TEST);
  gl_->glDisable(GL_BLEND);
  useLineProgram(f, QMatrix4x4(), kContactColor, 4.f);
  contactSegments_.draw(*gl_, GL_LINES);
  usePointProgram(f, QMatrix4x4(), kContactColor, 11.f);
  contactDots_.draw(*gl_, GL_POINTS);
  gl_->glEnable(GL_DEPTH_TEST);
}

}  // namespace catlas::ui
