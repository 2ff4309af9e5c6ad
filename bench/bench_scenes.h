#pragma once
// The scenes the benchmarks run on, loaded once per process: the model, the first seed's CF and the
// pose realise() finds for it from the scene's start pose.
#include <map>
#include <memory>
#include <string>

#include "contact/realise.h"
#include "io/scene_file.h"

namespace catlas::bench {

struct Loaded {
  Scene scene;
  std::unique_ptr<ContactModel> model;
  ContactFormation seed;
  Pose pose;
};

// 1-3: the paper's examples; 4: sphere on slab; 5: cube on slab.
inline std::string scenePath(int k) {
  static const char* kNames[] = {"", "example1", "example2", "example3", "sphere_on_slab", "cube_on_slab"};
  return std::string(CATLAS_SAMPLES_DIR) + "/" + kNames[k] + "/scene.yaml";
}

inline Loaded& scene(int k) {
  static std::map<int, Loaded> cache;
  auto it = cache.find(k);
  if (it != cache.end()) return it->second;
  Loaded& l = cache[k];
  l.scene = loadSceneFile(scenePath(k));
  l.model = std::make_unique<ContactModel>(l.scene.a, l.scene.b, l.scene.tolerance);
  l.seed = parseContactFormation(l.scene.seeds[0].cf, l.scene.a, l.scene.b);
  l.pose = realise(*l.model, l.seed, poseFromVector(*l.scene.seeds[0].pose)).pose;
  return l;
}

}  // namespace catlas::bench
