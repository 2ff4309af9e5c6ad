#pragma once
// One opened scene: the objects (core's Scene), the ContactModel built once for it, and the
// tessellations the 3D view draws and picks on. Shared (std::shared_ptr<const SceneDocument>) with the
// generation worker, so the model outlives any run that uses it. Not copyable or movable: the model
// points into the scene's objects.
#include <memory>
#include <string>
#include <vector>

#include "contact/analyse.h"
#include "contact/contact_model.h"
#include "geometry/tessellation.h"
#include "graph/generator.h"
#include "io/scene_file.h"

namespace catlas::ui {

class SceneDocument {
 public:
  // Loads the scene file and builds model and meshes; throws InputError (or another std::exception).
  static std::shared_ptr<SceneDocument> open(const std::string& path);

  explicit SceneDocument(Scene scene);
  SceneDocument(const SceneDocument&) = delete;
  SceneDocument& operator=(const SceneDocument&) = delete;

  const Scene& scene() const { return scene_; }
  const Object& a() const { return scene_.a; }
  const Object& b() const { return scene_.b; }
  const Object& object(bool ofA) const { return ofA ? scene_.a : scene_.b; }
  const ContactModel& model() const { return *model_; }
  const ObjectTessellation& mesh(bool ofA) const { return ofA ? meshA_ : meshB_; }

  std::string cfText(const ContactFormation& cf) const { return cf.text(scene_.a, scene_.b); }
  Analysis analyseAt(const Pose& pose) const { return analyseDeepest(*model_, pose); }  // shown with its depth
  GenerationParameters generationParameters() const;
  // The scene file's seeds, parsed (a malformed seed CF throws InputError).
  std::vector<SeedState> sceneSeeds() const;

 private:
  Scene scene_;
  std::unique_ptr<ContactModel> model_;
  ObjectTessellation meshA_, meshB_;
};

// "face fA0: curved, Convex" — an element's name, kind and App. A class, for the status bar and docks.
std::string describeElement(const Object& object, const ElementRef& ref);

}  // namespace catlas::ui
