#pragma once
// One element of an object (a face patch, one piece of an edge, a vertex) evaluated in B's frame under
// a pose: the point and its parameter derivatives the contact solvers need. A has the pose of the
// configuration, B the identity.
#include <array>

#include "contact/pose.h"
#include "topology/object.h"

namespace catlas {

struct FeatureEval {
  Vec3 p;
  std::array<Vec3, 2> d;  // derivatives with respect to the (up to two) parameters
  Vec3 n = Vec3::Zero();  // faces only: the outward unit normal there (as faceNormal gives it)
};

// eval() and the first derivatives of its quantities: what an analytic Jacobian of the pair conditions
// needs. dd[k][l] = d(d[k])/dx_l; dn[k] = dn/dx_k (faces only, zero elsewhere).
struct FeatureJet : FeatureEval {
  std::array<std::array<Vec3, 2>, 2> dd;
  std::array<Vec3, 2> dn;
};

class Feature {
 public:
  static Feature face(const Object& o, int patch, const Pose& pose);
  static Feature edgePiece(const Object& o, int edge, int piece, const Pose& pose);
  static Feature vertex(const Object& o, int vertex, const Pose& pose);

  int dim() const { return dim_; }
  ElementRef element() const { return element_; }
  int patch() const { return patch_; }
  int piece() const { return piece_; }  // edge features: which piece of the edge
  const Object& object() const { return *object_; }
  const Pose& pose() const { return pose_; }
  Interval range(int k) const { return range_[k]; }
  bool periodic(int k) const { return periodic_[k]; }  // a seam: the two sides across k are one

  Vec3 point(const double* x) const;
  // Point and derivatives (B frame); withNormal = false leaves n zero (closest-point searches need none).
  FeatureEval eval(const double* x, bool withNormal = true) const;
  // The same with second derivatives and the normal's derivatives; false where the normal has none of
  // its own (at a pole of a curved face, where s_u x s_v vanishes and the normal comes from a limit). A
  // planar face's normal is constant, so there it is the limit with zero derivatives.
  bool jet(const double* x, FeatureJet& j) const;
  Vec3 faceNormal(const double* x) const;   // outward normal of a face feature (B frame)
  // Edge features: the outward normal of the face whose side the edge piece runs along, at the edge's
  // point x (B frame). At a smooth edge (Edge::smooth) it is both faces' normal there.
  Vec3 sideFaceNormal(const double* x) const;
  // Patch and (u, v) of the feature point at x (for faces and edges); a vertex returns false.
  bool surfaceLocation(const double* x, int& patch, Vec2& uv) const;
  // Face features: is x on a side of the rectangle that collapses to a point (a pole)? across gets the
  // parameter that runs along that side (the angular one, for a surface of revolution). within: how
  // near the side counts, as a fraction of the other parameter's range.
  bool atPole(const double* x, int& across, double within = 1e-7) const;
  // Clamps x into the parameter box; returns true when it was already inside (with slack).
  bool clamp(double* x, double slack = 0) const;

 private:
  const Object* object_ = nullptr;
  Pose pose_ = Pose::Identity();
  int dim_ = 0;
  ElementRef element_;
  int patch_ = -1;
  int piece_ = -1;
  Side side_ = Side::V0;
  std::array<Interval, 2> range_{};
  std::array<bool, 2> periodic_{};  // the two sides across this parameter are one seam: wrap, not clamp
};

}  // namespace catlas
