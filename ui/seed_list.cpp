#include "seed_list.h"

namespace catlas::ui {

SeedEntry realiseSeed(const SceneDocument& doc, const SeedState& seed) {
  SeedEntry entry{seed, {}};
  // A sampled seed (Find seeds) is kept at its pose where its CF holds there: realise might leave a
  // thin CF's region.
  if (seed.sampled && seed.pose) {
    entry.realised.analysis = analyse(doc.model(), *seed.pose);
    if (!entry.realised.analysis.penetration && entry.realised.analysis.cf == seed.cf) {
      entry.realised.ok = true;
      entry.realised.pose = *seed.pose;
      return entry;
    }
  }
  entry.realised = seed.pose ? realise(doc.model(), seed.cf, *seed.pose) : realiseAnywhere(doc.model(), seed.cf);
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
