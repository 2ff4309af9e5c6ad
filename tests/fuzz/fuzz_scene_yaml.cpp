// libFuzzer target: the scene-file loader on arbitrary text. Relative object paths resolve against
// samples/, so mutated copies of the sample scenes reach the object loader through their references.
#include "fuzz_common.h"
#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = catlas::fuzz::asText(data, size);
  catlas::fuzz::expectOnlyInputErrors("scene_yaml", [&] {
    catlas::Scene scene = catlas::loadSceneText(text, "fuzz-scene.yaml", CATLAS_SAMPLES_DIR "/sphere_on_slab");
    (void)scene;
  });
  return 0;
}
