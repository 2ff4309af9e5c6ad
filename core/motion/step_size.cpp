#include "motion/step_size.h"

#include <algorithm>
#include <cmath>

#include "motion/compliant_motion.h"

namespace catlas {
namespace {

constexpr const char* kNames[6] = {"tx", "ty", "tz", "rx", "ry", "rz"};

Vec3 centroid(const Analysis& a, const Vec3& fallback) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (const ContactRegion& r : a.regions) {
    if (r.points.empty()) continue;
    sum += r.centre();  // each region counts once, however many outline points it has
    ++n;
  }
  return n ? Vec3(sum / n) : fallback;
}

// Task frame: z the mean contact normal (B towards A); when the normals cancel (A wedged between
// opposite faces) the first region's. x, y complete it along the contact plane, x as close to one of
// B's axes as possible so the table reads in the scene's own directions.
Eigen::Matrix3d taskAxes(const Analysis& a) {
  Vec3 n = Vec3::Zero();
  for (const ContactRegion& r : a.regions) n += r.normal;
  if (n.norm() < 1e-6) n = a.regions.front().normal;
  n.normalize();
  Vec3 e = Vec3::UnitX();
  if (std::abs(n.x()) > std::abs(n.y()) && std::abs(n.x()) > std::abs(n.z())) e = Vec3::UnitY();
  const Vec3 x = (e - e.dot(n) * n).normalized();
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = n.cross(x);
  m.col(2) = n;
  return m;
}

struct Walk {
  double travelled = 0;
  RangeStop stop = RangeStop::Bound;
};

// Moves A from pose along one signed dimension in compliant steps, doubling the step after a success
// and halving it after a failure, so the bound is found to `finest` in a few dozen steps.
Walk walk(const ContactModel& m, const ContactFormation& cf, const Pose& start, const Analysis& startAnalysis,
          const Vec3& axis, bool angular, double bound, double finest, double largest, int* calls) {
  Walk w;
  Pose pose = start;
  Analysis here = startAnalysis;
  double step = largest / 4;
  while (w.travelled < bound - finest) {  // within the resolution of the bound: reached it
    const double s = std::min(step, bound - w.travelled);
    Twist t;
    if (angular) {
      t.rotation = s * axis;
      t.pivot = centroid(here, pose.translation());  // the contact centroid where A is now
    } else {
      t.translation = s * axis;
    }
    const StepResult r = compliantStep(m, cf, applyTwist(pose, t), &here);
    ++*calls;
    double progress = 0;
    if (r.ok) {
      if (angular) {
        const Eigen::AngleAxisd turn(r.pose.linear() * pose.linear().transpose());
        progress = turn.angle() * turn.axis().dot(axis);  // the turn's share about this axis
      } else {
        progress = (r.pose.translation() - pose.translation()).dot(axis);
      }
      // The CF's conditions undid (most of) the commanded motion: not a direction the CF leaves free.
      if (progress >= 0.5 * s) {
        w.travelled += progress;
        pose = r.pose;
        here = r.analysis;
        step = std::min(2 * step, largest);
        continue;
      }
    }
    const RangeStop why = !r.ok ? (r.analysis.penetration ? RangeStop::Penetration : RangeStop::CfChanged)
                                : RangeStop::Constrained;
    if (step <= finest) {
      w.stop = why;
      return w;
    }
    step = std::max(step / 2, finest);
  }
  w.stop = RangeStop::Bound;
  return w;
}

}  // namespace

std::string toString(RangeStop s) {
  switch (s) {
    case RangeStop::CfChanged: return "CF changes";
    case RangeStop::Penetration: return "penetration";
    case RangeStop::Constrained: return "constrained";
    case RangeStop::Bound: return "bound";
  }
  return {};
}

void proposeSteps(StepSizeMeasurement& out, double lengthPerParametric) {
  // Sec. 4.6 wants each step below the smallest non-zero extent of a CF region along its dimension.
  // Half of it: a grid of spacing h hits every interval longer than h whatever its phase, and the
  // factor two also covers the measured width's own error (a few `resolution`s). Never above the
  // paper's defaults (pi/24, 1/25): the measurement lowers steps where the geometry needs it only.
  const GenerationParameters paper;
  out.smallestAngular = out.smallestLength = 0;
  for (const DimensionRange& r : out.ranges) {
    if (!r.free()) continue;
    double& smallest = r.angular ? out.smallestAngular : out.smallestLength;
    smallest = smallest == 0 ? r.width() : std::min(smallest, r.width());
  }
  out.proposedAngular = out.smallestAngular > 0 ? std::min(paper.angularStep, out.smallestAngular / 2) : paper.angularStep;
  out.proposedParametric = out.smallestLength > 0
                               ? std::min(paper.parametricStep, out.smallestLength / 2 / lengthPerParametric)
                               : paper.parametricStep;
}

StepSizeMeasurement measureStepSizes(const ContactModel& m, const ContactFormation& cf, const Pose& pose,
                                     const StepSizeOptions& o) {
  StepSizeMeasurement out;
  const Analysis start = analyse(m, pose);
  out.analyseCalls = 1;
  if (cf.empty() || start.penetration || !(start.cf == cf) || start.regions.empty()) {
    out.message = "the CF does not hold at the pose (measure from a state of the graph or a realised seed)";
    return out;
  }
  out.origin = centroid(start, pose.translation());
  out.axes = taskAxes(start);
  const double sizeA = m.a().size();
  const double translationBound = sizeA + m.b().size();  // further than any contact region reaches
  for (int d = 0; d < 6; ++d) {
    DimensionRange& r = out.ranges[size_t(d)];
    r.name = kNames[d];
    r.angular = d >= 3;
    const Vec3 axis = out.axes.col(d % 3);
    const double bound = r.angular ? M_PI : translationBound;
    const double finest = r.angular ? o.resolution : o.resolution * sizeA;
    const double largest = r.angular ? o.largestStep : o.largestStep * sizeA;
    const Walk up = walk(m, cf, pose, start, axis, r.angular, bound, finest, largest, &out.analyseCalls);
    const Walk down = walk(m, cf, pose, start, -axis, r.angular, bound, finest, largest, &out.analyseCalls);
    r.positive = up.travelled, r.stopPositive = up.stop;
    r.negative = down.travelled, r.stopNegative = down.stop;
  }
  GenerationParameters unit;  // the generator's length of parametric step 1 (no per-face overrides)
  unit.parametricStep = 1;
  proposeSteps(out, stepSizeFor(m, unit).length);
  out.ok = true;
  return out;
}

}  // namespace catlas
