#include "io/scene_file.h"

#include <filesystem>

#include "io/mesh_import.h"
#include "io/object_file.h"
#include "io/yaml_util.h"

namespace catlas {
namespace {

Object readRole(const YAML::Node& root, const char* role, const std::string& file, const std::string& baseDir) {
  const YAML::Node n = root[role];
  if (!n) throw InputError({file, lineOf(root), "scene", ""}, std::string("the scene must name object ") + role);
  // A mesh is named by a path with a mesh extension, or by {mesh: PATH, scale: S, max_triangles: N}.
  const bool meshMap = n.IsMap() && n["mesh"];
  if (n.IsScalar() || meshMap) {
    InputLocation w{file, lineOf(n), std::string("object ") + role, ""};
    MeshImportOptions mesh;
    if (meshMap) {
      checkKeys(n, {"mesh", "scale", "max_triangles"}, w);
      if (n["scale"]) mesh.read.scale = numberOrFormula(n["scale"], {}, w, "scale");
      if (n["max_triangles"]) {
        const double m = numberOrFormula(n["max_triangles"], {}, w, "max_triangles");
        if (!(m >= 1 && m <= 1e9)) throw InputError({file, lineOf(n["max_triangles"]), w.element, ""}, "max_triangles must be a count from 1 up");
        mesh.read.maxTriangles = std::size_t(m);
      }
      if (!(mesh.read.scale > 0)) throw InputError({file, lineOf(n["scale"]), w.element, ""}, "scale must be positive");
    }
    std::filesystem::path p(meshMap ? scalarText(n["mesh"], w, "mesh") : n.Scalar());
    if (p.is_relative()) p = std::filesystem::path(baseDir) / p;
    if (meshMap && !isMeshPath(p.string()))
      throw InputError({file, lineOf(n["mesh"]), w.element, ""}, "a mesh must be a .stl, .obj, .ply, .off, .gltf or .glb file");
    try {
      if (meshMap || isMeshPath(p.string())) return loadMeshObject(p.string(), role, mesh);
      return loadObjectFile(p.string(), role);
    } catch (const InputError& e) {
      if (e.where().line == 0 && e.where().file == p.string())
        throw InputError({file, lineOf(n), std::string("object ") + role, ""}, e.what());
      throw;
    }
  }
  return objectFromNode(n, role, file);
}

void readSteps(const YAML::Node& n, StepSettings& s, const std::string& file) {
  if (!n) return;
  InputLocation w{file, lineOf(n), "steps", ""};
  checkKeys(n, {"angular", "parametric", "faces"}, w);
  const Constants none;
  if (n["angular"]) s.angular = numberOrFormula(n["angular"], none, w, "angular");
  if (n["parametric"]) s.parametric = numberOrFormula(n["parametric"], none, w, "parametric");
  for (const auto& kv : n["faces"]) {
    const std::string face = kv.first.Scalar();
    InputLocation fw{file, lineOf(kv.second), "steps for face " + face, ""};
    checkKeys(kv.second, {"angular", "parametric"}, fw);
    if (kv.second["parametric"]) s.faceParametric[face] = numberOrFormula(kv.second["parametric"], none, fw, "parametric");
    if (kv.second["angular"]) s.faceAngular[face] = numberOrFormula(kv.second["angular"], none, fw, "angular");
  }
  auto positive = [&](double x, const char* what) {
    if (!(x > 0)) throw InputError(w, std::string(what) + " step must be positive");
  };
  positive(s.angular, "angular");
  positive(s.parametric, "parametric");
  for (const auto& [face, x] : s.faceAngular)
    if (!(x > 0)) throw InputError({file, lineOf(n["faces"][face]), "steps for face " + face, ""}, "angular step must be positive");
  for (const auto& [face, x] : s.faceParametric)
    if (!(x > 0)) throw InputError({file, lineOf(n["faces"][face]), "steps for face " + face, ""}, "parametric step must be positive");
}

}  // namespace

Scene loadSceneText(const std::string& text, const std::string& file, const std::string& baseDir) {
  const YAML::Node root = parseYaml(text, file);
  try {
    InputLocation top{file, 1, "scene", ""};
    if (!root.IsMap()) throw InputError(top, "a scene must be a map naming objects A and B");
    checkKeys(root, {"name", "description", "A", "B", "seeds", "steps", "tolerance", "source"}, top);
    Scene s;
    s.file = file;
    s.name = root["name"] ? root["name"].Scalar() : std::filesystem::path(file).stem().string();
    s.a = readRole(root, "A", file, baseDir);
    s.b = readRole(root, "B", file, baseDir);
    readSteps(root["steps"], s.steps, file);
    if (root["tolerance"])
      s.tolerance = numberOrFormula(root["tolerance"], {}, {file, lineOf(root["tolerance"]), "tolerance", ""}, "tolerance");
    for (const YAML::Node& seed : root["seeds"]) {
      SeedSpec ss;
      ss.line = lineOf(seed);
      InputLocation w{file, ss.line, "seed " + std::to_string(s.seeds.size()), ""};
      if (seed.IsScalar()) {
        ss.cf = seed.Scalar();
      } else {
        checkKeys(seed, {"cf", "pose", "note"}, w);
        ss.cf = scalarText(seed["cf"], w, "cf");
        if (seed["pose"]) {
          const YAML::Node p = seed["pose"];
          if (!p.IsSequence() || p.size() != 6)
            throw InputError({file, lineOf(p), w.element, ""}, "pose must be [tx, ty, tz, rx, ry, rz]");
          std::array<double, 6> pose{};
          for (int i = 0; i < 6; ++i) pose[i] = numberOrFormula(p[i], {}, w, "pose");
          ss.pose = pose;
        }
      }
      s.seeds.push_back(ss);
    }
    return s;
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", ""}, e.msg);
  }
}

Scene loadSceneFile(const std::string& path) {
  return loadSceneText(readTextFile(path), path, std::filesystem::path(path).parent_path().string());
}

bool isSceneFile(const std::string& path) {
  const YAML::Node root = parseYaml(readTextFile(path), path);
  return root.IsMap() && root["A"] && root["B"];
}

}  // namespace catlas
