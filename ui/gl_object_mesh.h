#pragma once
// GPU buffers of one object's tessellation (from core's tessellate): the face triangles with their
// normals and the edge polylines as line segments, with the draw range of every face and edge so a
// picked element can be drawn again highlighted. Needs a current OpenGL 3.3 core context.
#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVertexArrayObject>
#include <QVector3D>
#include <vector>

#include "geometry/tessellation.h"

namespace catlas::ui {

struct DrawRange {
  int first = 0;
  int count = 0;
};

class GlObjectMesh {
 public:
  GlObjectMesh() = default;
  GlObjectMesh(const GlObjectMesh&) = delete;
  GlObjectMesh& operator=(const GlObjectMesh&) = delete;

  void upload(const ObjectTessellation& mesh, int faceCount, int edgeCount);
  void drawFaces(QOpenGLFunctions_3_3_Core& gl);
  void drawFace(QOpenGLFunctions_3_3_Core& gl, int face);
  void drawEdges(QOpenGLFunctions_3_3_Core& gl);
  void drawEdge(QOpenGLFunctions_3_3_Core& gl, int edge);

 private:
  void uploadFaces(const ObjectTessellation& mesh, int faceCount);
  void uploadEdges(const ObjectTessellation& mesh, int edgeCount);
  void drawTriangles(QOpenGLFunctions_3_3_Core& gl, const DrawRange& r);
  void drawSegments(QOpenGLFunctions_3_3_Core& gl, const DrawRange& r);

  QOpenGLVertexArrayObject faceVao_, edgeVao_;
  QOpenGLBuffer faceVertices_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer faceIndices_{QOpenGLBuffer::IndexBuffer};
  QOpenGLBuffer edgeVertices_{QOpenGLBuffer::VertexBuffer};
  std::vector<DrawRange> faceRanges_, edgeRanges_;
  DrawRange allFaces_, allEdges_;
};

// A small vertex buffer rewritten whenever the shown state changes (contact points, segments, dots).
class GlDynamicPoints {
 public:
  void upload(const std::vector<QVector3D>& points);
  void draw(QOpenGLFunctions_3_3_Core& gl, GLenum mode, int first = 0, int count = -1);
  int size() const { return size_; }

 private:
  QOpenGLVertexArrayObject vao_;
  QOpenGLBuffer buffer_{QOpenGLBuffer::VertexBuffer};
  int size_ = 0;
};

}  // namespace catlas::ui
