#pragma once
// CF-compliant motion (Sec. 4.3): small steps, each a move of A followed by a projection back onto the
// CF's contact manifold (the nearest pose where its PCs' conditions hold), then checked by analyse():
// the CF still holds exactly, nothing else touches, nothing penetrates.
#include <optional>
#include <string>
#include <vector>

#include "contact/analyse.h"
#include "graph/contact_graph.h"

namespace catlas {

// One step's size: angular (radians) and translational (length), from the generation parameters.
struct StepSize {
  double angular = 0.1309;
  double length = 0.1;
};
StepSize stepSizeFor(const ContactModel& m, const GenerationParameters& p);

// A twist of A: translation, then rotation by a rotation vector about a pivot point (B frame).
struct Twist {
  Vec3 translation = Vec3::Zero();
  Vec3 rotation = Vec3::Zero();
  Vec3 pivot = Vec3::Zero();
};
Pose applyTwist(const Pose& p, const Twist& t);

// The nearest pose to `pose` where cf's conditions hold (hint: analyse() near there, for the contact
// parameters); nullopt when the conditions cannot be met from here.
// translationOnly: keep A's orientation, restore the contacts by moving A only (after a commanded turn).
std::optional<Pose> projectOntoCF(const ContactModel& m, const ContactFormation& cf, const Pose& pose, const Analysis* hint,
                                  bool translationOnly = false);

// Poses from a to b, b included, at most one step apart (screw-free: rotation and translation together).
std::vector<Pose> interpolate(const Pose& a, const Pose& b, const StepSize& step);
// The pose a fraction t of the way from a to b (translation linear, rotation by slerp).
Pose poseBetween(const Pose& a, const Pose& b, double t);
// The first pose of interpolate(a, b, step): one step from a towards b, or b itself when nearer.
Pose stepToward(const Pose& a, const Pose& b, const StepSize& step);
double stepDistance(const Pose& a, const Pose& b, const StepSize& step);  // in steps
// The pose a fraction t along the screw motion from a to b, exp(t log(b a^-1)) a. Unlike poseBetween
// it does not depend on the frame, and two poses related by a turn about an axis are joined by the
// turn itself: A's points go round the axis on circles instead of cutting across (a contact round a
// rotationally symmetric B stays near its circle).
Pose screwBetween(const Pose& a, const Pose& b, double t);
// One step from a along the screw to b (at most one step in angle and in A's origin's travel), or b.
Pose screwToward(const Pose& a, const Pose& b, const StepSize& step);

struct StepResult {
  bool ok = false;      // the step keeps cf (compliant)
  Pose pose;
  Analysis analysis;
};
// Move to `target`, project onto cf, analyse.
StepResult compliantStep(const ContactModel& m, const ContactFormation& cf, const Pose& target, const Analysis* hint);

// A configuration a keep motion ran into: CF_i's PCs and one or more new ones, no penetration
// (TransitionSettings::metContacts). motion: from C_i to it, every pose but the last holding CF_i.
struct MetContact {
  Analysis analysis;
  std::vector<Pose> motion;
  std::string kind;  // motion type (App. B names)
};

// Names the motion from how the contacts moved (App. B's types): slidingA (B's contact point moves,
// A's stays), slidingB, rotation, translation and their combinations.
std::string motionKind(const Analysis& start, const Analysis& end, const Pose& a, const Pose& b);

}  // namespace catlas
