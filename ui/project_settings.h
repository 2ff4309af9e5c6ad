#pragma once
// The authoring state of a project that the scene file does not hold: the seed states (the scene's
// and those added in the GUI, each with the pose it was realised at) and the generation settings
// (steps, per-face overrides, Alg. 2's loop bounds). A bundle keeps them as settings.json, so a
// reopened project generates exactly what it would have generated before it was saved.
#include <QByteArray>
#include <QString>
#include <vector>

#include "graph/generator.h"
#include "topology/object.h"
#include "seed_list.h"

namespace catlas::ui {

struct ProjectSettings {
  std::vector<SeedState> seeds;  // CF and start pose (the realised pose, when the seed was realised)
  GenerationParameters parameters;
};

// Needs the objects only (for the CFs' element names), not a contact model: writing is cheap.
QByteArray projectSettingsToJson(const std::vector<SeedEntry>& seeds, const GenerationParameters& p, const Object& a,
                                 const Object& b);
// Parses settings.json against the open scene (seed CFs name its elements); false with *error naming
// `file` and the problem. Parameters absent from the file keep the scene's values (`defaults`).
bool projectSettingsFromJson(const QByteArray& json, const QString& file, const Object& a, const Object& b,
                             const GenerationParameters& defaults, ProjectSettings& out, QString* error);

}  // namespace catlas::ui
