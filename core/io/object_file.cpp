#include "io/object_file.h"

#include <fstream>
#include <sstream>

#include "io/yaml_util.h"
#include "topology/brep_builder.h"

namespace catlas {
namespace {

Constants readConstants(const YAML::Node& node, const std::string& file) {
  Constants c;
  if (!node) return c;
  if (!node.IsMap()) throw InputError({file, lineOf(node), "constants", ""}, "constants must be a map name: value");
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    c[name] = numberOrFormula(kv.second, c, {file, lineOf(kv.second), "constant " + name, ""}, name);
  }
  return c;
}

Interval readRange(const YAML::Node& n, const Constants& c, InputLocation where, const std::string& what) {
  if (!n || !n.IsSequence() || n.size() != 2) {
    if (n) where.line = lineOf(n);
    throw InputError(where, "range " + what + " must be a list [low, high]" + (n ? "" : " and is missing"));
  }
  Interval r{numberOrFormula(n[0], c, where, what + " low"), numberOrFormula(n[1], c, where, what + " high")};
  if (!(r.hi > r.lo)) {
    where.line = lineOf(n);
    std::ostringstream os;
    os << "range " << what << " [" << r.lo << ", " << r.hi << "] is " << (r.hi == r.lo ? "empty" : "reversed")
       << "; it must run from low to high";
    throw InputError(where, os.str());
  }
  return r;
}

Expression readFormula(const YAML::Node& patch, const char* key, const Constants& c, InputLocation where) {
  const YAML::Node n = patch[key];
  const std::string text = scalarText(n, where, std::string("formula ") + key);
  where.line = lineOf(n);
  where.formula = std::string(key) + " = " + text;
  try {
    return Expression(text, c);
  } catch (const std::invalid_argument& e) {
    throw InputError(where, std::string(e.what()) + " (formulas may use u, v, pi and the object's constants)");
  }
}

Patch readPatch(const YAML::Node& n, const Constants& c, InputLocation where) {
  checkKeys(n, {"name", "x", "y", "z", "u", "v", "flip", "patches"}, where);
  Expression x = readFormula(n, "x", c, where), y = readFormula(n, "y", c, where), z = readFormula(n, "z", c, where);
  Patch p(std::move(x), std::move(y), std::move(z), readRange(n["u"], c, where, "u"), readRange(n["v"], c, where, "v"));
  if (const YAML::Node f = n["flip"]) {
    bool flip = false;
    if (!f.IsScalar() || !YAML::convert<bool>::decode(f, flip)) {
      where.line = lineOf(f);
      throw InputError(where, "flip must be true or false");
    }
    p.setFlipped(flip);
  }
  return p;
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, "", ""}, "cannot open the file (missing or unreadable)");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

Object objectFromNode(const YAML::Node& root, const std::string& role, const std::string& file) {
  InputLocation top{file, lineOf(root), "object " + role, ""};
  if (!root.IsMap()) throw InputError(top, "an object must be a map with a 'faces' list");
  checkKeys(root, {"name", "description", "constants", "faces", "edges", "vertices", "orientation", "source"}, top);
  const Constants constants = readConstants(root["constants"], file);
  ObjectSpec spec;
  spec.role = role;
  spec.file = file;
  if (root["orientation"]) {
    const std::string o = root["orientation"].Scalar();
    if (o == "auto") spec.orientation = OrientationMode::Automatic;
    else if (o == "as-given") spec.orientation = OrientationMode::AsGiven;
    else throw InputError({file, lineOf(root["orientation"]), "orientation", ""}, "must be 'auto' or 'as-given'");
  }
  const YAML::Node faces = root["faces"];
  if (!faces || !faces.IsSequence() || faces.size() == 0) throw InputError(top, "'faces' must be a non-empty list");
  for (const YAML::Node& f : faces) {
    FaceSpec fs;
    fs.line = lineOf(f);
    fs.name = scalarText(f["name"], {file, fs.line, "face", ""}, "face name");
    if (fs.name.size() < 2 || fs.name[0] != 'f')
      throw InputError({file, fs.line, "face " + fs.name, ""}, "face names start with 'f' (like fA0)");
    InputLocation where{file, fs.line, "face " + fs.name, ""};
    if (f["patches"]) {
      if (!f["patches"].IsSequence() || f["patches"].size() == 0)
        throw InputError(where, "'patches' must be a non-empty list");
      // With a 'patches' list the formulas, ranges and flip belong to each patch, not to the face.
      checkKeys(f, {"name", "patches"}, where);
      int k = 0;
      for (const YAML::Node& p : f["patches"]) {
        InputLocation pw{file, lineOf(p), "face " + fs.name + " patch " + std::to_string(k++), ""};
        checkKeys(p, {"name", "x", "y", "z", "u", "v", "flip"}, pw);
        fs.patches.push_back(readPatch(p, constants, pw));
        fs.patchLines.push_back(lineOf(p));
      }
    } else {
      fs.patches.push_back(readPatch(f, constants, where));
      fs.patchLines.push_back(fs.line);
    }
    spec.faces.push_back(std::move(fs));
  }
  for (const YAML::Node& e : root["edges"]) {
    EdgeNameHint h;
    h.line = lineOf(e);
    InputLocation w{file, h.line, "edge", ""};
    h.name = scalarText(e["name"], w, "edge name");
    w.element = "edge " + h.name;
    checkKeys(e, {"name", "faces", "near"}, w);
    const YAML::Node fl = e["faces"];
    if (!fl || !fl.IsSequence() || fl.size() != 2) throw InputError(w, "'faces' must name the edge's two faces");
    h.faces[0] = fl[0].Scalar();
    h.faces[1] = fl[1].Scalar();
    if (e["near"]) h.near = readVec3(e["near"], constants, w, "near");
    spec.edgeNames.push_back(h);
  }
  for (const YAML::Node& v : root["vertices"]) {
    VertexNameHint h;
    h.line = lineOf(v);
    InputLocation w{file, h.line, "vertex", ""};
    h.name = scalarText(v["name"], w, "vertex name");
    w.element = "vertex " + h.name;
    checkKeys(v, {"name", "at"}, w);
    h.at = readVec3(v["at"], constants, w, "at");
    spec.vertexNames.push_back(h);
  }
  return buildObject(std::move(spec));
}

Object loadObjectText(const std::string& text, const std::string& role, const std::string& displayName) {
  const YAML::Node root = parseYaml(text, displayName);
  try {
    return objectFromNode(root, role, displayName);
  } catch (const YAML::Exception& e) {
    throw InputError({displayName, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", ""}, e.msg);
  }
}

Object loadObjectFile(const std::string& path, const std::string& role) {
  return loadObjectText(readTextFile(path), role, path);
}

}  // namespace catlas
