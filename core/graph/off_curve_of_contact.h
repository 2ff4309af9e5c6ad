#pragma once
// A configuration whose contact is a curve (a torus lying flat on a plane, a sphere seated on a round
// rim: ContactRegion::alongCurve) is one of its CF's, but a singular one: the contact point it reports
// could be anywhere on the curve, so a keep motion aimed from it (Sec. 4.3) has no point to steer, and
// a flat torus slid to the plane's edge meets it along a chord, never at one point. A seed there grows
// nothing. offCurveOfContact moves it one compliant step off the curve, into the same CF.
#include <optional>

#include "contact/analyse.h"

namespace catlas {

struct HeldConfiguration {
  Pose pose;
  Analysis analysis;
};

// True when one of the analysis' regions stands for a curve of contact.
bool onCurveOfContact(const Analysis& an);

// The first compliant step from pose along a tangent of its CF's manifold (each basis direction both
// ways, the longest steps first) that keeps the CF and holds no curve of contact; nullopt when the pose holds
// none, or when no step leaves it.
std::optional<HeldConfiguration> offCurveOfContact(const ContactModel& m, const Pose& pose, const Analysis& an);

}  // namespace catlas
