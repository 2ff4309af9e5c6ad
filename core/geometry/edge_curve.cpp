#include "geometry/edge_curve.h"

#include <algorithm>
#include <cmath>

namespace catlas {

EdgeCurve::EdgeCurve(const Object& object, int edge) : object_(&object), pieces_(object.edges.at(edge).pieces) {}

int EdgeCurve::pieceOf(double s, double& local) const {
  const int n = int(pieces_.size());
  int k = std::clamp(int(std::floor(s)), 0, n - 1);
  local = std::clamp(s - k, 0.0, 1.0);
  return k;
}

void EdgeCurve::locate(double s, int& patch, Vec2& uv) const {
  double local;
  const EdgePiece& piece = pieces_[pieceOf(s, local)];
  if (piece.reversed) local = 1.0 - local;
  const double t = piece.span.t.lo + local * piece.span.t.length();
  patch = piece.span.patch;
  uv = object_->patches[patch].sidePoint(piece.span.side, t);
}

Vec3 EdgeCurve::point(double s) const {
  int patch;
  Vec2 uv;
  locate(s, patch, uv);
  return object_->patches[patch].point(uv);
}

CurveJet EdgeCurve::jet(double s) const {
  double local;
  const EdgePiece& piece = pieces_[pieceOf(s, local)];
  const double sign = piece.reversed ? -1.0 : 1.0;
  if (piece.reversed) local = 1.0 - local;
  const double dt = piece.span.t.length();
  const double t = piece.span.t.lo + local * dt;
  const Patch& p = object_->patches[piece.span.patch];
  const Vec2 uv = p.sidePoint(piece.span.side, t);
  const SurfaceJet j = p.jet(uv.x(), uv.y());
  const bool alongU = piece.span.side == Side::V0 || piece.span.side == Side::V1;
  CurveJet c;
  c.p = j.p;
  c.d1 = sign * dt * (alongU ? j.su : j.sv);
  c.d2 = dt * dt * (alongU ? j.suu : j.svv);
  return c;
}

}  // namespace catlas
