#pragma once
// Automatic seeds (Sec. 4): Algorithm 1 grows an LN graph from a seed by changing and removing PCs,
// never by adding one, so a seed must be a locally most constrained CF, or the CFs above it are never
// reached. Random first contacts rarely are one: a sphere dropped into a V-groove first touches one
// wall, and touching both at once is a set of measure zero among first contacts. Settling finds them:
// A moves in contact, along random directions of its CF's manifold, until a further contact joins (a
// CF of fewer degrees of freedom), and again from there, until no direction tried adds one.
#include <functional>
#include <random>

#include "contact/analyse.h"

namespace catlas {

struct SettleOptions {
  int directions = 8;         // failed directions in a row before a CF counts as settled
  int stepsPerDirection = 40;  // compliant steps along one direction before it counts as failed
  double step = 0.04;          // one step's length: in units of the length scale, and radians
  int totalSteps = 400;        // all steps of one settle together (a bound on its cost)
  // Called with every contact configuration the settle reaches (the audit collects their CFs).
  std::function<void(const Pose&, const Analysis&)> visit;
};

struct Settled {
  Pose pose;
  Analysis analysis;  // analyse(pose): no penetration, a CF at least as constrained as the start's
};

// From a contact pose (an: its analysis, no penetration, a non-empty CF). Deterministic for one rng state.
Settled settle(const ContactModel& m, const Pose& pose, const Analysis& an, std::mt19937& rng, const SettleOptions& options = {});

// Is b's CF more constrained than a's: fewer generic degrees of freedom, or as many and more PCs.
bool moreConstrained(const ContactModel& m, const ContactFormation& b, const ContactFormation& a);

}  // namespace catlas
