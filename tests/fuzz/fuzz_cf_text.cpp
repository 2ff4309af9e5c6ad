// libFuzzer target: the CF text parser, against Example 1's objects. A text that parses must print to
// a canonical form that parses back to the same CF (round trip).
#include "contact/contact_formation.h"
#include "fuzz_common.h"
#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const catlas::Scene scene = catlas::loadSceneFile(CATLAS_SAMPLES_DIR "/example1/scene.yaml");
  const std::string text = catlas::fuzz::asText(data, size);
  catlas::fuzz::expectOnlyInputErrors("cf_text", [&] {
    const catlas::ContactFormation cf = catlas::parseContactFormation(text, scene.a, scene.b);
    const std::string canonical = cf.text(scene.a, scene.b);
    if (!(catlas::parseContactFormation(canonical, scene.a, scene.b) == cf)) {
      std::fprintf(stderr, "CF round trip failed: '%s' -> '%s'\n", text.c_str(), canonical.c_str());
      std::abort();
    }
  });
  return 0;
}
