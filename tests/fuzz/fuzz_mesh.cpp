// libFuzzer target: mesh import (assimp reading, the size pre-scan, welding, the closed-solid check,
// planar faces, the B-rep builder). The first byte picks the format (the extension assimp and the
// pre-scan dispatch on); the rest is written to a file in /dev/shm, as users hand over files.
#include <unistd.h>

#include <fstream>

#include "fuzz_common.h"
#include "io/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off", ".gltf"};
  const std::string path = "/dev/shm/catlas-fuzz-" + std::to_string(getpid()) + kExtensions[data[0] % 5];
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  catlas::MeshImportOptions options;
  options.read.maxTriangles = 2000;  // the limit itself is tested; keep each input fast
  options.maxPatches = 100;
  catlas::fuzz::expectOnlyInputErrors("mesh", [&] {
    catlas::Object obj = catlas::loadMeshObject(path, "A", options);
    (void)obj;
  });
  return 0;
}
