#pragma once
// Reading a polyhedral mesh file (STL, OBJ, PLY, OFF, glTF / GLB) with assimp into one welded triangle
// mesh. The size limit is enforced twice: first by a cheap pre-scan of the file (the binary STL header,
// the PLY / OFF header counts, or counting OBJ / ASCII STL faces and stopping at the limit), so a huge
// file is refused in milliseconds and without assimp allocating it; then on what assimp actually read.
#include <cstddef>
#include <string>

#include "mesh/triangle_mesh.h"

namespace catlas {

struct MeshReadOptions {
  double scale = 1.0;              // multiplies every coordinate (e.g. 0.001 for a file in millimetres)
  std::size_t maxTriangles = 20000;
};

// True for the extensions read as meshes: .stl .obj .ply .off .gltf .glb (any case).
bool isMeshPath(const std::string& path);

// Reads, triangulates, bakes node transforms, scales and welds (tolerance 1e-7 of the bounding box
// diagonal). Throws InputError naming the file: unreadable, not a mesh, over the limit, no triangles.
TriangleMesh readMeshFile(const std::string& path, const MeshReadOptions& options);

}  // namespace catlas
