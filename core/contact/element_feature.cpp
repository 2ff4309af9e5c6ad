#include "contact/element_feature.h"

namespace catlas {

Feature Feature::face(const Object& o, int patch, const Pose& pose) {
  Feature f;
  f.object_ = &o;
  f.pose_ = pose;
  f.dim_ = 2;
  f.element_ = {ElementKind::Face, o.patchFace[patch]};
  f.patch_ = patch;
  f.range_ = {o.patches[patch].u(), o.patches[patch].v()};
  return f;
}

Feature Feature::edgePiece(const Object& o, int edge, int piece, const Pose& pose) {
  Feature f;
  f.object_ = &o;
  f.pose_ = pose;
  f.dim_ = 1;
  f.element_ = {ElementKind::Edge, edge};
  const EdgePiece& ep = o.edges[edge].pieces[piece];
  f.patch_ = ep.span.patch;
  f.piece_ = piece;
  f.side_ = ep.span.side;
  f.range_ = {ep.span.t, Interval{0, 0}};
  return f;
}

Feature Feature::vertex(const Object& o, int vertex, const Pose& pose) {
  Feature f;
  f.object_ = &o;
  f.pose_ = pose;
  f.dim_ = 0;
  f.element_ = {ElementKind::Vertex, vertex};
  return f;
}

bool Feature::surfaceLocation(const double* x, int& patch, Vec2& uv) const {
  if (dim_ == 0) return false;
  patch = patch_;
  const Patch& p = object_->patches[patch_];
  uv = dim_ == 2 ? Vec2(x[0], x[1]) : p.sidePoint(side_, x[0]);
  return true;
}

Vec3 Feature::point(const double* x) const {
  if (dim_ == 0) return pose_ * object_->vertices[element_.index].position;
  int patch;
  Vec2 uv;
  surfaceLocation(x, patch, uv);
  return pose_ * object_->patches[patch].point(uv);
}

FeatureEval Feature::eval(const double* x) const {
  FeatureEval e;
  if (dim_ == 0) {
    e.p = point(x);
    e.d[0] = e.d[1] = Vec3::Zero();
    return e;
  }
  int patch;
  Vec2 uv;
  surfaceLocation(x, patch, uv);
  const Patch& p = object_->patches[patch];
  Vec3 su, sv;
  p.firstDerivatives(uv.x(), uv.y(), su, sv);
  e.p = pose_ * p.point(uv);
  const Eigen::Matrix3d& R = pose_.linear();
  if (dim_ == 2) {
    e.d[0] = R * su;
    e.d[1] = R * sv;
  } else {
    e.d[0] = R * ((side_ == Side::V0 || side_ == Side::V1) ? su : sv);
    e.d[1] = Vec3::Zero();
  }
  return e;
}

Vec3 Feature::faceNormal(const double* x) const {
  return pose_.linear() * object_->patches[patch_].normal(x[0], x[1]);
}

bool Feature::clamp(double* x, double slack) const {
  bool inside = true;
  for (int k = 0; k < dim_; ++k) {
    const Interval& r = range_[k];
    const double s = slack * r.length();
    if (x[k] < r.lo - s || x[k] > r.hi + s) inside = false;
    x[k] = r.clamp(x[k]);
  }
  return inside;
}

}  // namespace catlas
