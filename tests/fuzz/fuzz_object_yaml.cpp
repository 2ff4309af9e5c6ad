// libFuzzer target: the object-file loader (YAML, formulas, B-rep builder) on arbitrary text.
#include "fuzz_common.h"
#include "io/object_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = catlas::fuzz::asText(data, size);
  catlas::fuzz::expectOnlyInputErrors("object_yaml", [&] {
    catlas::Object obj = catlas::loadObjectText(text, "A", "fuzz.yaml");
    (void)obj;
  });
  return 0;
}
