#pragma once
// Step-size measurement (Sec. 4.6): the generation is sound and complete when each dimension's step
// is below the smallest non-zero extent of a CF's configuration region S_i along that dimension. The
// paper finds it by mating A and B "in the most limiting way" (usually in the narrowest concave region)
// and moving A along each dimension to see how far the CF holds. This does that from a state: along
// each of six task-frame dimensions (translations along the contact plane and the normal, rotations
// about the three axes through the contact centroid) A moves both ways in CF-compliant steps (move,
// project back onto the CF, analyse) until the CF changes, A penetrates, or a bound is reached.
#include <array>
#include <string>

#include "contact/analyse.h"
#include "graph/contact_graph.h"

namespace catlas {

enum class RangeStop {
  CfChanged,    // the CF no longer holds exactly (a contact appears, changes or is lost)
  Penetration,  // A would enter B
  Constrained,  // the CF's conditions undo the motion: this dimension is not free
  Bound,        // moved as far as the bound without a change (translations: the objects' size; rotations: pi)
};

struct DimensionRange {
  std::string name;   // "tx" (along the contact plane), "ty", "tz" (along the normal), "rx", "ry", "rz"
  bool angular = false;
  double negative = 0, positive = 0;  // how far A moved each way keeping the CF (>= 0; radians or length)
  RangeStop stopNegative = RangeStop::Bound, stopPositive = RangeStop::Bound;
  double width() const { return negative + positive; }
  // Non-zero: the dimension is free at this state (constrained both ways means the CF fixes it).
  bool free() const { return width() > 0; }
};

struct StepSizeMeasurement {
  bool ok = false;
  std::string message;          // why not, when !ok
  Vec3 origin = Vec3::Zero();   // the contact centroid (B frame)
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns x, y along the contact plane, z its normal
  std::array<DimensionRange, 6> ranges;
  // Proposed steps: half the smallest free range of their kind, never above the given (default:
  // the paper's pi/24 and 1/25) steps. parametricStep is in the generator's unit (a fraction of the
  // diagonal of B's smallest face, stepSizeFor) so it can be put into GenerationParameters as is.
  double proposedAngular = 0, proposedParametric = 0;
  double smallestAngular = 0, smallestLength = 0;  // the smallest free widths (0: none free)
  int analyseCalls = 0;
};

struct StepSizeOptions {
  double resolution = 2e-3;  // stop refining a bound at this fraction of A's size (rotations: of a radian)
  double largestStep = 0.05; // the longest single step, as a fraction of A's size (rotations: radians)
};

// From a pose where cf holds (the state's). Not ok when cf does not hold there.
StepSizeMeasurement measureStepSizes(const ContactModel& model, const ContactFormation& cf, const Pose& pose,
                                     const StepSizeOptions& options = {});

// Fills the smallest widths and the proposals from out.ranges; lengthPerParametric is the generator's
// length of parametric step 1 (stepSizeFor).
void proposeSteps(StepSizeMeasurement& out, double lengthPerParametric);

std::string toString(RangeStop s);

}  // namespace catlas
