#pragma once
// Scene files (YAML): object A (moving) and B (fixed), seed contact formations and the generation
// steps (paper: angular pi/24, parametric 1/25). See docs/object-format.md.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "topology/object.h"

namespace catlas {

struct SeedSpec {
  std::string cf;                            // canonical text, e.g. {(fA0-P-fB0,1),(fA1-P-fB0,1)}
  std::optional<std::array<double, 6>> pose;  // start pose for realise: tx ty tz rx ry rz
  int line = 0;
};

struct StepSettings {
  double angular = 3.14159265358979323846 / 24;  // radians
  double parametric = 1.0 / 25;                   // fraction of a parameter range
  std::map<std::string, double> faceParametric;   // per-face overrides
  std::map<std::string, double> faceAngular;
};

struct Scene {
  std::string name;
  std::string file;
  Object a, b;
  std::vector<SeedSpec> seeds;
  StepSettings steps;
  double tolerance = 2e-5;  // contact tolerance relative to the larger object's size (contact_model.h)
};

Scene loadSceneFile(const std::string& path);
Scene loadSceneText(const std::string& text, const std::string& displayName, const std::string& baseDir);

// True when the YAML file at path is a scene (it names objects A and B) rather than an object.
bool isSceneFile(const std::string& path);

}  // namespace catlas
