// libFuzzer target: the graph JSON reader (what verify, audit and the GUI open), against the objects
// of the sphere-on-slab sample. JSON syntax errors are handled by nlohmann (no exception); everything
// after that is graphFromJson's to reject with an InputError.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "io/graph_json.h"
#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const catlas::Scene scene = catlas::loadSceneFile(CATLAS_SAMPLES_DIR "/sphere_on_slab/scene.yaml");
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  catlas::fuzz::expectOnlyInputErrors("graph_json", [&] {
    catlas::ContactGraph g = catlas::graphFromJson(j, scene.a, scene.b, "fuzz.graph.json");
    (void)g;
  });
  return 0;
}
