#pragma once
// Reading a mesh file with assimp in a child process.
//
// Why: Debian's assimp 5.2 is uninstrumented third-party code whose readers trust the file. fuzz_mesh
// found, within minutes each, a PLY that hangs its reader, a PLY face that crashes its post-processing
// (SIGBUS), an assertion that calls abort(), and an OFF file that crashes the OFF reader itself (SIGSEGV).
// Each known case is refused before assimp sees it (mesh_reader.cpp's pre-scan), but the next one
// should not take the desktop tool, and the user's unsaved project, down with it. So assimp runs in a
// fork()ed child that only reads, checks the faces and writes vertices and triangles into a pipe; a
// crash, abort or hang of the child becomes an InputError naming the file. Everything after assimp
// (scaling, welding, the closed-solid check, the B-rep) runs in the caller's process as before.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace catlas {

struct AssimpTriangles {
  std::vector<std::array<float, 3>> vertices;      // every mesh's, node transforms applied, file units
  std::vector<std::array<uint32_t, 3>> triangles;  // indices into vertices
};

// Throws InputError naming path: assimp's own error, a face without indices or naming a missing vertex,
// more than maxTriangles, or the child crashing (with the signal) or running longer than timeout.
AssimpTriangles readTrianglesWithAssimp(const std::string& path, std::size_t maxTriangles,
                                        std::chrono::milliseconds timeout = std::chrono::seconds(30));

}  // namespace catlas
