#pragma once
// CF-connectivity by a roadmap (Alg. 1's "same CF-connected region?" when the straight, traced and
// screw ways of cfConnected all fail): two trees of CF-compliant configurations, grown from both
// poses by projected steps towards random targets (RRT-Connect, Kuffner & LaValle 2000), each new
// configuration checked by analyse() as every compliant step is. Joined trees are a compliant path,
// so the two configurations are one region. A failure within the budget proves nothing: the two
// stay separate nodes, as Alg. 1 has them when no motion is found.
#include <atomic>
#include <cstdint>
#include <vector>

#include "contact/analyse.h"
#include "motion/compliant_motion.h"

namespace catlas {

struct RoadmapBudget {
  int steps = 3000;         // compliant steps tried over both trees (each at most one analyse() call;
                            // GenerationParameters::joinBudget)
  double localReach = 4;    // a local target lies this many steps from the tree node it is drawn for
  std::uint32_t seed = 1;   // the random targets (the same seed, the same roadmap)
};

// True when a compliant path from a to b was found; *path then runs from a's first step to b (the
// poses at most a step apart, each holding cf).
bool cfConnectedByRoadmap(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA,
                          const Pose& b, const Analysis& anB, const StepSize& step, const RoadmapBudget& budget,
                          const std::atomic<bool>* cancel = nullptr, std::vector<Pose>* path = nullptr);

}  // namespace catlas
