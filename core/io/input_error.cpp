#include "io/input_error.h"

namespace catlas {

namespace {

// A hostile or generated file can hold a formula of megabytes; an error message quoting it whole is
// unreadable (and muparser repeats the formula inside its own message). Keep the head, say the length.
std::string abbreviated(const std::string& text, size_t most) {
  if (text.size() <= most) return text;
  std::string head = text.substr(0, most);
  return head.append("... (").append(std::to_string(text.size())).append(" characters)");
}

}  // namespace

std::string formatInputError(const InputLocation& where, const std::string& message) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) out.append(":").append(std::to_string(where.line));
    out += ": ";
  } else if (where.line > 0) {
    out.append("line ").append(std::to_string(where.line)).append(": ");
  }
  // Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "'" + std::string + "': ".
  if (!where.element.empty()) out.append(abbreviated(where.element, 200)).append(": ");
  if (!where.formula.empty()) out.append("'").append(abbreviated(where.formula, 200)).append("': ");
  out.append(abbreviated(message, 600));
  return out;
}

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(formatInputError(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace catlas
