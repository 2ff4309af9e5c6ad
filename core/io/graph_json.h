#pragma once
// Graph files: JSON (docs/graph-format.md; read back by verify and audit), GraphML and DOT exports.
#include <nlohmann/json.hpp>
#include <string>

#include "graph/contact_graph.h"

namespace catlas {

nlohmann::json graphToJson(const ContactGraph& g, const std::string& sceneName, const Object& a, const Object& b);
// Throws InputError (naming the file and the element) on a malformed graph or unknown element names.
ContactGraph graphFromJson(const nlohmann::json& j, const Object& a, const Object& b, const std::string& file);
ContactGraph loadGraphFile(const std::string& path, const Object& a, const Object& b);

std::string graphToGraphML(const ContactGraph& g, const Object& a, const Object& b);
std::string graphToDot(const ContactGraph& g, const Object& a, const Object& b);

// Writes text atomically: a temporary file beside the target, then a rename.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace catlas
