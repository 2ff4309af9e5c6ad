#include "io/yaml_util.h"

#include <fstream>
#include <sstream>

namespace catlas {

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", ""}, "YAML syntax error: " + e.msg);
  }
}

std::string scalarText(const YAML::Node& n, InputLocation where, const std::string& what) {
  if (!n || !n.IsScalar()) {
    if (n) where.line = lineOf(n);
    throw InputError(where, what + (n ? " must be a single value" : " is missing"));
  }
  return n.Scalar();
}

double numberOrFormula(const YAML::Node& n, const Constants& constants, InputLocation where, const std::string& what) {
  const std::string text = scalarText(n, where, what);
  where.line = lineOf(n);
  try {
    return evaluateConstant(text, constants);
  } catch (const std::invalid_argument& e) {
    where.formula = what + " = " + text;
    throw InputError(where, e.what());
  }
}

Vec3 readVec3(const YAML::Node& n, const Constants& constants, InputLocation where, const std::string& what) {
  if (!n || !n.IsSequence() || n.size() != 3) {
    if (n) where.line = lineOf(n);
    throw InputError(where, what + " must be a list of three numbers [x, y, z]");
  }
  return {numberOrFormula(n[0], constants, where, what + "[0]"), numberOrFormula(n[1], constants, where, what + "[1]"),
          numberOrFormula(n[2], constants, where, what + "[2]")};
}

void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed, const InputLocation& where) {
  if (!map.IsMap()) return;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok |= key == a;
      list += std::string(list.empty() ? "" : ", ") + a;
    }
    if (!ok) {
      InputLocation w = where;
      w.line = lineOf(kv.first);
      throw InputError(w, "unknown key '" + key + "' (expected one of: " + list + ")");
    }
  }
}

}  // namespace catlas
