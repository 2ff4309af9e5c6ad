#pragma once
// Object files (YAML): a list of named faces, each one or more parametric patches. See
// docs/object-format.md. Loading builds the derived B-rep (topology/brep_builder.h).
#include <string>

#include "topology/object.h"

namespace YAML { class Node; }

namespace catlas {

// Reads and builds an object; role is "A" or "B" (the letter of derived element names).
// Throws InputError naming file, line, face and formula on any problem.
Object loadObjectFile(const std::string& path, const std::string& role);
Object loadObjectText(const std::string& text, const std::string& role, const std::string& displayName);
// From an already parsed YAML node (a scene may hold its objects inline).
Object objectFromNode(const YAML::Node& node, const std::string& role, const std::string& file);

// Reads a whole file; throws InputError "cannot open" when it is missing or unreadable.
std::string readTextFile(const std::string& path);

}  // namespace catlas
