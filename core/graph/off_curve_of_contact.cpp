#include "graph/off_curve_of_contact.h"

#include <algorithm>

#include "contact/realise.h"
#include "motion/compliant_motion.h"

namespace catlas {

bool onCurveOfContact(const Analysis& an) {
  return std::any_of(an.regions.begin(), an.regions.end(), [](const ContactRegion& r) { return r.alongCurve; });
}

std::optional<HeldConfiguration> offCurveOfContact(const ContactModel& m, const Pose& pose, const Analysis& an) {
  if (!onCurveOfContact(an)) return std::nullopt;
  const std::vector<PoseTangent> tangents = manifoldTangents(m, an.cf, pose, &an);
  // Lengths near the settling walk's steps (PoseTangent units), the longest first: a torus tilted by
  // 0.02 rad already touches at one point, but so nearly flat its LN graph did not reach the slab's
  // sides (15 nodes against 26 from 0.1).
  for (double length : {0.1, 0.05, 0.02})
    for (const PoseTangent& t : tangents)
      for (double sense : {1.0, -1.0}) {
        if (t.norm() == 0) continue;
        const StepResult s = compliantStep(m, an.cf, moveAlong(m, pose, sense * length * t.normalized()), &an);
        if (s.ok && !onCurveOfContact(s.analysis))  // ok: the CF kept, nothing else touching or overlapping
          return HeldConfiguration{s.pose, s.analysis};
      }
  return std::nullopt;
}

}  // namespace catlas
