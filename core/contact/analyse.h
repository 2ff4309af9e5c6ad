#pragma once
#include <cstdint>
// analyse(pose): the contact formation that holds at a pose of A in B's frame (oracle 1 of DESIGN).
// Candidates come from surface samples near each other; every answer comes from the exact elements:
// the stationary points of the signed gap between element pairs (pair_solver.h), kept when the contact
// normal suits both elements (normal_cone.h), attributed to the lowest-dimensional elements that hold
// them (Def. 3.1), typed P / L / PL by the region's extent, and counted once per separate region.
#include <array>
#include <vector>

#include "contact/contact_formation.h"
#include "contact/contact_model.h"
#include "contact/pose.h"

namespace catlas {

// The mean of the points (zero for none): a region's centre.
inline Vec3 centroid(const std::vector<Vec3>& points) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : points) c += p;
  return points.empty() ? c : Vec3(c / double(points.size()));
}

struct ContactRegion {
  PrincipalContact pc;
  bool cross = false;              // edge-edge: the tangents cross (else they touch)
  std::vector<Vec3> points;        // B frame: the point (P), the segment's ends (L), an outline (PL)
  Vec3 normal = Vec3::UnitZ();     // contact normal from B towards A
  double gap = 0;                  // signed gap at the region's closest point
  // Where on the elements (feature parameters), for compliant motions: patch / edge piece and x.
  int featureA = -1, featureB = -1;
  std::array<double, 2> xa{}, xb{};
  // The point stands for a curve of contact: one region along which the gap is least everywhere (a
  // sphere seated on a round rim, a torus lying flat), so any point of it would do.
  bool alongCurve = false;
  // The mean of the points (B frame); zero when there are none.
  Vec3 centre() const { return centroid(points); }
};

struct Analysis {
  bool penetration = false;
  double depth = 0;                // an overlap deeper than eps (analyse), the deepest (analyseDeepest); 0 when none
  ContactFormation cf;
  std::vector<ContactRegion> regions;  // one per PC occurrence, in CF order
};

// A pure function of the pose: each thread remembers its recent answers by the pose's exact bits, so
// searches that revisit a configuration (the hypotheses of one state that share their first change
// retrace the same keep motion and pivot rotations) do not recompute it. The memo holds at most
// kAnalyseMemoSize answers per thread and starts afresh when full.
Analysis analyse(const ContactModel& model, const Pose& pose);
constexpr size_t kAnalyseMemoSize = 1 << 16;
// analyse() for a reader of the depth (classify, verify's messages, the GUI): where A penetrates B,
// analyse() stops at the first overlap deeper than eps (the verdict is all a search needs), this one
// searches every candidate for the deepest. The same answer otherwise; not memoised.
Analysis analyseDeepest(const ContactModel& model, const Pose& pose);
// analyse() computations on the calling thread so far (memo hits not counted, as in
// ContactModel::analyseCalls): the cost of one search on a thread that others share the model with.
std::uint64_t analyseCallsOnThisThread();
// Forgets this thread's memo (benchmarks that time analyse() itself on one pose over and over).
void clearAnalyseMemo();

}  // namespace catlas
