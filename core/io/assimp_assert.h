#pragma once
// Assimp's internal assertions, made exceptions.
//
// Why: Debian builds assimp 5.2 with its assertions on, and an assertion that fails calls abort(). A
// malformed mesh reaches some of them: fuzz_mesh found a 447-byte PLY that makes TriangulateProcess
// assert "numOut != pMesh->mNumFaces" and kill the whole program (the GUI, with the user's unsaved work).
// Assimp 5.2 has no hook to change that (setAiAssertHandler came in 5.3), but assimp calls its
// `Assimp::aiAssertViolation` through the dynamic symbol table, so a definition in our program takes its
// place (assimp_assert.cpp). Ours throws AssimpAssertion, which the mesh reader's child process
// (assimp_isolated.cpp) and exportState catch and report as an error naming the file.
#include <stdexcept>
#include <string>

namespace Assimp {
// assimp's name and signature (its ai_assert.h declares it only in debug builds of assimp).
void aiAssertViolation(const char* failedExpression, const char* file, int line);
}  // namespace Assimp

namespace catlas {

class AssimpAssertion : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// True when assimp's assertions reach assimp_assert.cpp (the program was linked so that they do).
// Tests check it; nothing else needs it.
bool assimpAssertionsAreExceptions();

}  // namespace catlas
