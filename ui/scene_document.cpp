#include "scene_document.h"

#include "contact/pose.h"

namespace catlas::ui {
namespace {

// Chordal error of the drawn meshes, relative to the object's size: fine enough to look smooth.
constexpr double kRelativeChordalTolerance = 1.5e-3;
constexpr int kMaxGridPerSide = 96;

ObjectTessellation drawMesh(const Object& o) {
  return tessellate(o, kRelativeChordalTolerance * std::max(o.size(), 1e-9), kMaxGridPerSide);
}

std::string faceDescription(const Face& f) {
  const char* surface = f.planar ? "planar" : f.ruled ? "ruled" : "curved";
  return "face " + f.name + ": " + surface + ", " + toString(f.shape);
}

std::string edgeDescription(const Object& o, const Edge& e) {
  std::string text = "edge " + e.name + ": " + (e.straight ? "straight" : "curved") + ", " + toString(e.cls);
  if (e.faces[0] >= 0 && e.faces[1] >= 0)
    text += ", between " + o.faces[e.faces[0]].name + " and " + o.faces[e.faces[1]].name;
  return text;
}

std::string vertexDescription(const Vertex& v) { return "vertex " + v.name + ": " + toString(v.cls); }

}  // namespace

std::shared_ptr<SceneDocument> SceneDocument::open(const std::string& path) {
  return std::make_shared<SceneDocument>(loadSceneFile(path));
}

SceneDocument::SceneDocument(Scene scene) : scene_(std::move(scene)) {
  model_ = std::make_unique<ContactModel>(scene_.a, scene_.b, scene_.tolerance);
  meshA_ = drawMesh(scene_.a);
  meshB_ = drawMesh(scene_.b);
}

GenerationParameters SceneDocument::generationParameters() const {
  GenerationParameters p;
  p.angularStep = scene_.steps.angular;
  p.parametricStep = scene_.steps.parametric;
  p.faceAngular = scene_.steps.faceAngular;
  p.faceParametric = scene_.steps.faceParametric;
  p.tolerance = scene_.tolerance;
  return p;
}

std::vector<SeedState> SceneDocument::sceneSeeds() const {
  std::vector<SeedState> seeds;
  for (const SeedSpec& spec : scene_.seeds) {
    SeedState s;
    s.cf = parseContactFormation(spec.cf, scene_.a, scene_.b);
    if (spec.pose) s.pose = poseFromVector(*spec.pose);
    seeds.push_back(std::move(s));
  }
  return seeds;
}

std::string describeElement(const Object& o, const ElementRef& ref) {
  switch (ref.kind) {
    case ElementKind::Face: return faceDescription(o.faces.at(ref.index));
    case ElementKind::Edge: return edgeDescription(o, o.edges.at(ref.index));
    case ElementKind::Vertex: return vertexDescription(o.vertices.at(ref.index));
  }
  return {};
}

}  // namespace catlas::ui
