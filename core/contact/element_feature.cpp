#include "contact/element_feature.h"

#include <cmath>

namespace catlas {

Feature Feature::face(const Object& o, int patch, const Pose& pose) {
  Feature f;
  f.object_ = &o;
  f.pose_ = pose;
  f.dim_ = 2;
  f.element_ = {ElementKind::Face, o.patchFace[patch]};
  f.patch_ = patch;
  f.range_ = {o.patches[patch].u(), o.patches[patch].v()};
  // A seam: the patch's u=min side joined smoothly to its own u=max side (or v likewise), all along.
  f.periodic_ = o.seams(patch);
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
  // A closed edge of one piece runs once round its patch's side: its two ends are one point, a seam
  // like a face's, so a contact point sliding along it wraps round instead of stopping there.
  const Edge& e = o.edges[edge];
  if (e.closed && e.pieces.size() == 1 && ep.span.t.length() >= 0.999 * o.patches[ep.span.patch].sideRange(ep.span.side).length())
    f.periodic_[0] = true;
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

FeatureEval Feature::eval(const double* x, bool withNormal) const {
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
  Vec3 q, su, sv;
  p.pointAndFirstDerivatives(uv.x(), uv.y(), q, su, sv);
  e.p = pose_ * q;
  const Eigen::Matrix3d& R = pose_.linear();
  if (dim_ == 2) {
    e.d[0] = R * su;
    e.d[1] = R * sv;
    if (withNormal) e.n = R * p.normal(su, sv, uv.x(), uv.y());
  } else {
    e.d[0] = R * ((side_ == Side::V0 || side_ == Side::V1) ? su : sv);
    e.d[1] = Vec3::Zero();
  }
  return e;
}

bool Feature::jet(const double* x, FeatureJet& j) const {
  for (auto& row : j.dd) row = {Vec3::Zero(), Vec3::Zero()};
  j.dn = {Vec3::Zero(), Vec3::Zero()};
  j.n = Vec3::Zero();
  if (dim_ == 0) {
    j.p = point(x);
    j.d = {Vec3::Zero(), Vec3::Zero()};
    return true;
  }
  int patch;
  Vec2 uv;
  surfaceLocation(x, patch, uv);
  const Patch& p = object_->patches[patch];
  const SurfaceJet s = p.jet(uv.x(), uv.y());
  const Eigen::Matrix3d& R = pose_.linear();
  j.p = pose_ * s.p;
  if (dim_ == 1) {
    const bool alongU = side_ == Side::V0 || side_ == Side::V1;
    j.d = {R * (alongU ? s.su : s.sv), Vec3::Zero()};
    j.dd[0][0] = R * (alongU ? s.suu : s.svv);
    return true;
  }
  j.d = {R * s.su, R * s.sv};
  j.dd[0][0] = R * s.suu;
  j.dd[0][1] = j.dd[1][0] = R * s.suv;
  j.dd[1][1] = R * s.svv;
  // n = o c / |c| with c = s_u x s_v; dn = (I - n n^T) o dc / |c|. The same singularity test as
  // Patch::normal: where it takes the limit instead, there is no derivative to give.
  const Vec3 c = s.su.cross(s.sv);
  const double scale = std::max({s.su.norm(), s.sv.norm(), 1e-300});
  const double cn = c.norm();
  if (!(cn > 1e-9 * scale * scale)) {
    if (!object_->faces[element_.index].planar) return false;
    j.n = R * p.normal(s, uv.x(), uv.y());
    return true;
  }
  const Vec3 n = p.orientation() * c / cn;
  j.n = R * n;
  const Vec3 dc[2] = {s.suu.cross(s.sv) + s.su.cross(s.suv), s.suv.cross(s.sv) + s.su.cross(s.svv)};
  for (int k = 0; k < 2; ++k) {
    const Vec3 odc = p.orientation() * dc[k] / cn;
    j.dn[k] = R * (odc - n.dot(odc) * n);
  }
  return true;
}

Vec3 Feature::faceNormal(const double* x) const {
  return pose_.linear() * object_->patches[patch_].normal(x[0], x[1]);
}

Vec3 Feature::sideFaceNormal(const double* x) const {
  const Vec2 uv = object_->patches[patch_].sidePoint(side_, x[0]);
  return pose_.linear() * object_->patches[patch_].normal(uv.x(), uv.y());
}

bool Feature::atPole(const double* x, int& across, double within) const {
  if (dim_ != 2) return false;
  const Patch& p = object_->patches[patch_];
  const double tol = 1e-9 * std::max(object_->size(), 1e-12);
  for (int k = 0; k < 2; ++k) {
    const Interval& r = range_[k];
    const double e = within * r.length();
    for (double at : {r.lo, r.hi}) {
      if (std::abs(x[k] - at) > e) continue;
      if (p.sideIsAPoint(k, at, tol)) {
        across = 1 - k;
        return true;
      }
    }
  }
  return false;
}

bool Feature::clamp(double* x, double slack) const {
  bool inside = true;
  for (int k = 0; k < dim_; ++k) {
    const Interval& r = range_[k];
    const double s = slack * r.length();
    if (periodic_[k]) {
      x[k] = r.lo + std::fmod(std::fmod(x[k] - r.lo, r.length()) + r.length(), r.length());
      continue;
    }
    if (x[k] < r.lo - s || x[k] > r.hi + s) inside = false;
    x[k] = r.clamp(x[k]);
  }
  return inside;
}

}  // namespace catlas
