#pragma once
// Polyhedral objects from mesh files: a closed triangle mesh becomes a basic object whose faces are its
// planes (coplanar neighbouring triangles merged), each a few planar patches written as formulas with
// the numeric coordinates, so the B-rep builder derives edges, vertices and App. A classes exactly as for
// an object file, and `catlas import-mesh` can write the same object as YAML. See docs/object-format.md.
#include <cstddef>
#include <string>

#include "io/mesh_reader.h"
#include "topology/object.h"

namespace catlas {

struct MeshImportOptions {
  MeshReadOptions read;
  // The builder matches patch sides pairwise; past a few hundred patches that (and every contact query)
  // gets slow, so larger results are refused with a message rather than left to run for minutes.
  std::size_t maxPatches = 400;
};

// Faces are named f<role>0, f<role>1, ... in the order of their first triangle in the file.
Object loadMeshObject(const std::string& path, const std::string& role, const MeshImportOptions& options = {});

// The same object as object-file YAML (checked by building it first). summary, when given, receives a
// line such as "12 triangles -> 6 planar faces, 6 patches".
std::string meshObjectYaml(const std::string& path, const std::string& role, const MeshImportOptions& options = {},
                           std::string* summary = nullptr);

}  // namespace catlas
