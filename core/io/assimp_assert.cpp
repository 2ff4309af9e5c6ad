#include "assimp_assert.h"

#include <assimp/defs.h>

#include <dlfcn.h>

namespace Assimp {

// Replaces libassimp's own definition (which prints and aborts); see assimp_assert.h. The signature must
// be exactly assimp's: void Assimp::aiAssertViolation(const char*, const char*, int).
void aiAssertViolation(const char* failedExpression, const char* file, int line) {
  throw catlas::AssimpAssertion(std::string("assimp's internal check failed (") + failedExpression + " at " + file + ":" +
                                std::to_string(line) + "); the file is malformed in a way assimp does not report itself");
}

}  // namespace Assimp

namespace catlas {

bool assimpAssertionsAreExceptions() {
  void* symbol = dlsym(RTLD_DEFAULT, "_ZN6Assimp17aiAssertViolationEPKcS1_i");
  return symbol == reinterpret_cast<void*>(&Assimp::aiAssertViolation);
}

}  // namespace catlas
