#include "seed_list.h"

namespace catlas::ui {

SeedEntry realiseSeed(const SceneDocument& doc, const SeedState& seed) {
  SeedEntry entry{seed, {}};
  // A sampled seed (Find seeds) is kept at its pose where its CF holds there, as generate keeps it.
  if (!seed.pose) entry.realised = realiseAnywhere(doc.model(), seed.cf);
  else if (seed.sampled) entry.realised = realiseKeepingHeldPose(doc.model(), seed.cf, *seed.pose);
  else entry.realised = realise(doc.model(), seed.cf, *seed.pose);
  return entry;
}

std::vector<SeedState> generatorSeeds(const std::vector<SeedEntry>& entries) {
  std::vector<SeedState> seeds;
  for (const SeedEntry& e : entries) {
    SeedState s = e.seed;
    if (e.realised.ok) s.pose = e.realised.pose;
    seeds.push_back(std::move(s));
  }
  return seeds;
}

}  // namespace catlas::ui
