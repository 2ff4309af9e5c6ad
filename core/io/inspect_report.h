#pragma once
// The `catlas inspect` report: every element of an object with its App. A class, as JSON or text.
#include <nlohmann/json.hpp>
#include <string>

#include "topology/object.h"

namespace catlas {

nlohmann::json inspectJson(const Object& object, const std::string& name);
std::string inspectText(const Object& object, const std::string& name);

}  // namespace catlas
