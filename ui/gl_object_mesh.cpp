#include "gl_object_mesh.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>

namespace catlas::ui {
namespace {

QVector3D toQt(const Vec3& v) { return QVector3D(float(v.x()), float(v.y()), float(v.z())); }

void appendVertex(std::vector<float>& data, const Vec3& p, const Vec3& n) {
  data.insert(data.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
}

}  // namespace

void GlObjectMesh::upload(const ObjectTessellation& mesh, int faceCount, int edgeCount) {
  uploadFaces(mesh, faceCount);
  uploadEdges(mesh, edgeCount);
}

void GlObjectMesh::uploadFaces(const ObjectTessellation& mesh, int faceCount) {
  std::vector<float> vertices;
  std::vector<unsigned> indices;
  faceRanges_.assign(size_t(faceCount), {});
  for (const FaceMesh& f : mesh.faces) {
    const unsigned base = unsigned(vertices.size() / 6);
    for (size_t i = 0; i < f.vertices.size(); ++i) appendVertex(vertices, f.vertices[i], f.normals[i]);
    DrawRange range{int(indices.size()), int(f.triangles.size() * 3)};
    for (const Eigen::Vector3i& t : f.triangles)
      for (int k = 0; k < 3; ++k) indices.push_back(base + unsigned(t[k]));
    if (f.face >= 0 && f.face < faceCount) faceRanges_[size_t(f.face)] = range;
  }
  allFaces_ = {0, int(indices.size())};
  if (!faceVao_.isCreated()) faceVao_.create();
  QOpenGLVertexArrayObject::Binder bind(&faceVao_);
  if (!faceVertices_.isCreated()) faceVertices_.create();
  faceVertices_.bind();
  faceVertices_.allocate(vertices.data(), int(vertices.size() * sizeof(float)));
  if (!faceIndices_.isCreated()) faceIndices_.create();
  faceIndices_.bind();
  faceIndices_.allocate(indices.data(), int(indices.size() * sizeof(unsigned)));
  auto* gl = QOpenGLContext::currentContext()->functions();
  gl->glEnableVertexAttribArray(0);
  gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl->glEnableVertexAttribArray(1);
  gl->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
}

void GlObjectMesh::uploadEdges(const ObjectTessellation& mesh, int edgeCount) {
  std::vector<QVector3D> segments;
  edgeRanges_.assign(size_t(edgeCount), {});
  for (const EdgePolyline& e : mesh.edges) {
    DrawRange range{int(segments.size()), 0};
    for (size_t i = 1; i < e.points.size(); ++i) {
      segments.push_back(toQt(e.points[i - 1]));
      segments.push_back(toQt(e.points[i]));
    }
    range.count = int(segments.size()) - range.first;
    if (e.edge >= 0 && e.edge < edgeCount) edgeRanges_[size_t(e.edge)] = range;
  }
  allEdges_ = {0, int(segments.size())};
  if (!edgeVao_.isCreated()) edgeVao_.create();
  QOpenGLVertexArrayObject::Binder bind(&edgeVao_);
  if (!edgeVertices_.isCreated()) edgeVertices_.create();
  edgeVertices_.bind();
  edgeVertices_.allocate(segments.data(), int(segments.size() * sizeof(QVector3D)));
  auto* gl = QOpenGLContext::currentContext()->functions();
  gl->glEnableVertexAttribArray(0);
  gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(QVector3D), nullptr);
}

void GlObjectMesh::drawFaces(QOpenGLFunctions_3_3_Core& gl) { drawTriangles(gl, allFaces_); }

void GlObjectMesh::drawFace(QOpenGLFunctions_3_3_Core& gl, int face) {
  if (face >= 0 && face < int(faceRanges_.size())) drawTriangles(gl, faceRanges_[size_t(face)]);
}

void GlObjectMesh::drawEdges(QOpenGLFunctions_3_3_Core& gl) { drawSegments(gl, allEdges_); }

void GlObjectMesh::drawEdge(QOpenGLFunctions_3_3_Core& gl, int edge) {
  if (edge >= 0 && edge < int(edgeRanges_.size())) drawSegments(gl, edgeRanges_[size_t(edge)]);
}

void GlObjectMesh::drawTriangles(QOpenGLFunctions_3_3_Core& gl, const DrawRange& r) {
  if (r.count <= 0) return;
  QOpenGLVertexArrayObject::Binder bind(&faceVao_);
  gl.glDrawElements(GL_TRIANGLES, r.count, GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(r.first) * sizeof(unsigned)));
}

void GlObjectMesh::drawSegments(QOpenGLFunctions_3_3_Core& gl, const DrawRange& r) {
  if (r.count <= 0) return;
  QOpenGLVertexArrayObject::Binder bind(&edgeVao_);
  gl.glDrawArrays(GL_LINES, r.first, r.count);
}

void GlDynamicPoints::upload(const std::vector<QVector3D>& points) {
  if (!vao_.isCreated()) vao_.create();
  QOpenGLVertexArrayObject::Binder bind(&vao_);
  if (!buffer_.isCreated()) buffer_.create();
  buffer_.bind();
  buffer_.allocate(points.data(), int(points.size() * sizeof(QVector3D)));
  auto* gl = QOpenGLContext::currentContext()->functions();
  gl->glEnableVertexAttribArray(0);
  gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(QVector3D), nullptr);
  size_ = int(points.size());
}

void GlDynamicPoints::draw(QOpenGLFunctions_3_3_Core& gl, GLenum mode, int first, int count) {
  if (count < 0) count = size_ - first;
  if (count <= 0 || !vao_.isCreated()) return;
  QOpenGLVertexArrayObject::Binder bind(&vao_);
  gl.glDrawArrays(mode, first, count);
}

}  // namespace catlas::ui
