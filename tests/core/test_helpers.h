#pragma once
#include <string>

#include "io/input_error.h"
#include "io/object_file.h"
#include "io/scene_file.h"

namespace catlas::test {

inline std::string samplePath(const std::string& rel) { return std::string(CATLAS_SAMPLES_DIR) + "/" + rel; }
inline Scene loadSample(const std::string& dir) { return loadSceneFile(samplePath(dir + "/scene.yaml")); }

}  // namespace catlas::test
