#include "element_picker.h"

#include <QLineF>
#include <cmath>
#include <limits>

namespace catlas::ui {
namespace {

constexpr double kVertexPixels = 8;
constexpr double kEdgePixels = 5;

struct Candidate {
  PickHit hit;
  double score = std::numeric_limits<double>::infinity();  // ray parameter or pixel distance
};

// Möller–Trumbore: the ray parameter of the hit, or nullopt.
std::optional<double> rayTriangle(const PickRay& r, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0, h = r.direction.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const Vec3 s = r.origin - p0;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = s.cross(e1);
  const double v = r.direction.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = e2.dot(q) / det;
  return t > 0 ? std::optional<double>(t) : std::nullopt;
}

PickRay toObjectFrame(const PickRay& r, const Pose& objectPose) {
  const Pose inv = objectPose.inverse();
  return {inv * r.origin, inv.linear() * r.direction};
}

void nearestFace(const SceneDocument& doc, bool ofA, const Pose& pose, const PickRay& ray, Candidate& best) {
  const PickRay local = toObjectFrame(ray, pose);
  for (const FaceMesh& f : doc.mesh(ofA).faces)
    for (const Eigen::Vector3i& t : f.triangles) {
      const auto hit = rayTriangle(local, f.vertices[size_t(t[0])], f.vertices[size_t(t[1])], f.vertices[size_t(t[2])]);
      if (hit && *hit < best.score) best = {{ofA, {ElementKind::Face, f.face}}, *hit};
    }
}

void nearestVertex(const SceneDocument& doc, bool ofA, const Pose& pose, const ScreenProjector& project,
                   const QPointF& click, Candidate& best) {
  const auto& vertices = doc.object(ofA).vertices;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const auto screen = project(pose * vertices[i].position);
    if (!screen) continue;
    const double d = QLineF(*screen, click).length();
    if (d <= kVertexPixels && d < best.score) best = {{ofA, {ElementKind::Vertex, int(i)}}, d};
  }
}

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return QLineF(p, a + t * ab).length();
}

void nearestEdge(const SceneDocument& doc, bool ofA, const Pose& pose, const ScreenProjector& project,
                 const QPointF& click, Candidate& best) {
  for (const EdgePolyline& e : doc.mesh(ofA).edges) {
    std::optional<QPointF> previous;
    for (const Vec3& p : e.points) {
      const auto screen = project(pose * p);
      if (screen && previous) {
        const double d = distanceToSegment(click, *previous, *screen);
        if (d <= kEdgePixels && d < best.score) best = {{ofA, {ElementKind::Edge, e.edge}}, d};
      }
      previous = screen;
    }
  }
}

}  // namespace

std::optional<PickHit> pickElement(const SceneDocument& doc, const Pose& poseA, const PickRay& ray,
                                   const ScreenProjector& project, const QPointF& click) {
  const Pose identity = Pose::Identity();
  Candidate vertex, edge, face;
  for (bool ofA : {true, false}) {
    const Pose& pose = ofA ? poseA : identity;
    nearestVertex(doc, ofA, pose, project, click, vertex);
    nearestEdge(doc, ofA, pose, project, click, edge);
    nearestFace(doc, ofA, pose, ray, face);
  }
  for (const Candidate* c : {&vertex, &edge, &face})
    if (std::isfinite(c->score)) return c->hit;
  return std::nullopt;
}

}  // namespace catlas::ui
