#include "io/input_error.h"

namespace catlas {

std::string formatInputError(const InputLocation& where, const std::string& message) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    out += ": ";
  } else if (where.line > 0) {
    out += "line " + std::to_string(where.line) + ": ";
  }
  if (!where.element.empty()) out += where.element + ": ";
  if (!where.formula.empty()) out += "'" + where.formula + "': ";
  out += message;
  return out;
}

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(formatInputError(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace catlas
