#pragma once
// Seed states of a generation run: the scene's seeds and those the user adds, each realised once with
// core's realise() (from its start pose, else realiseAnywhere) so it can be shown and handed to the
// generator with an exact pose.
#include <vector>

#include "contact/realise.h"
#include "graph/generator.h"
#include "scene_document.h"

namespace catlas::ui {

struct SeedEntry {
  SeedState seed;
  RealiseResult realised;
};

SeedEntry realiseSeed(const SceneDocument& doc, const SeedState& seed);
// The seeds for generateGraph: realised ones with their exact pose, the others with their start.
std::vector<SeedState> generatorSeeds(const std::vector<SeedEntry>& entries);

}  // namespace catlas::ui
