#pragma once
// Small helpers shared by the YAML loaders: line numbers, typed reads with clear errors.
#include <yaml-cpp/yaml.h>

#include <string>

#include "geometry/expression.h"
#include "geometry/patch.h"
#include "io/input_error.h"

namespace catlas {

inline int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// A YAML document parsed with its syntax errors turned into InputErrors with the line.
YAML::Node parseYaml(const std::string& text, const std::string& file);

std::string scalarText(const YAML::Node& n, InputLocation where, const std::string& what);
double numberOrFormula(const YAML::Node& n, const Constants& constants, InputLocation where, const std::string& what);
Vec3 readVec3(const YAML::Node& n, const Constants& constants, InputLocation where, const std::string& what);
// Rejects keys other than the allowed ones, so that a typo ("pathces") is not silently ignored.
void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed, const InputLocation& where);

}  // namespace catlas
