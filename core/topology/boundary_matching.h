#pragma once
// Which patch sides coincide with which: the raw material of the derived B-rep. Each side of every
// patch is sampled as a polyline; a side lies on another where its samples are within the join
// tolerance of that curve (refined on the exact formulas). Sides may match only partly (Example 3's
// lower f_B0 equator meets upper f_B0 on [0, 3pi/2] and f_B3 on the rest), so overlaps are spans.
#include <vector>

#include "topology/object.h"

namespace catlas {

struct SidePolyline {
  int patch = -1;
  Side side = Side::V0;
  Interval range;
  std::vector<double> t;
  std::vector<Vec3> points;
  Vec3 boxMin, boxMax;
  double chordError = 0;  // how far the polyline may stray from the exact curve
  double length = 0;
  bool degenerate = false;  // collapses to a point (a pole)
};

std::vector<SidePolyline> sampleSides(const std::vector<Patch>& patches, int samplesPerSide);

// Distance from q to the exact side curve; tOut receives the parameter of the nearest point.
double distanceToSide(const Patch& patch, const SidePolyline& side, const Vec3& q, double& tOut);
// Nearest parameter to q by Gauss-Newton from t (keeps to the branch t starts on).
double projectOntoSide(const Patch& patch, const SidePolyline& side, const Vec3& q, double t);

struct SideOverlap {
  SideSpan a, b;
  bool reversed = false;  // b's parameter runs against a's
};

std::vector<SideOverlap> findOverlaps(const std::vector<Patch>& patches, const std::vector<SidePolyline>& sides,
                                      double tolerance);

// Stretches of non-degenerate sides that no overlap covers: the solid is open there.
struct OpenSpan {
  int patch = -1;
  Side side = Side::V0;
  Interval t;
  Vec3 at;  // a point in the middle of the open stretch
};
std::vector<OpenSpan> uncoveredSpans(const std::vector<Patch>& patches, const std::vector<SidePolyline>& sides,
                                     const std::vector<SideOverlap>& overlaps, double tolerance);

// Unit vector along the side in the counter-clockwise sense of the patch rectangle (right-handed with
// s_u x s_v); two patches with the same outward orientation run a shared side in opposite senses.
Vec3 counterClockwiseTangent(const Patch& patch, Side side, double t);
// Parameter direction pointing from the side into the patch rectangle.
Vec2 inwardParameterDirection(Side side);

}  // namespace catlas
