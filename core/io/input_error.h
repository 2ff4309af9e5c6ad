#pragma once
// An error in user input (object, scene, CF text, pose): names the file, line, element and formula it
// concerns so the user can find it. The CLI maps it to exit code 2; the GUI shows it in a dialog.
#include <stdexcept>
#include <string>

namespace catlas {

struct InputLocation {
  std::string file;     // path as given by the user; empty for text typed on a command line
  int line = 0;         // 1-based; 0 when unknown
  std::string element;  // e.g. "face fA0", "patch 1 of face fB0", "seed 0"
  std::string formula;  // e.g. "z = 2 - 2*v^2"
};

class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& message);
  const InputLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  InputLocation where_;
  std::string message_;
};

// "file:line: element: formula: message", leaving out the parts that are unknown.
std::string formatInputError(const InputLocation& where, const std::string& message);

}  // namespace catlas
