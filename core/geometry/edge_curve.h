#pragma once
// An edge as a curve: a chain of patch-side spans, evaluated through the patches' formulas.
// The curve parameter s runs over [0, pieces]: piece k covers [k, k+1], mapped linearly onto its span.
#include <vector>

#include "topology/object.h"

namespace catlas {

struct CurveJet {
  Vec3 p, d1, d2;  // point, first and second derivative with respect to s
};

class EdgeCurve {
 public:
  EdgeCurve(const Object& object, int edge);
  double length() const { return double(pieces_.size()); }  // parameter length, not arc length
  Vec3 point(double s) const;
  CurveJet jet(double s) const;
  // (patch, u, v) of the point at s.
  void locate(double s, int& patch, Vec2& uv) const;

 private:
  int pieceOf(double s, double& local) const;
  const Object* object_;
  std::vector<EdgePiece> pieces_;
};

}  // namespace catlas
