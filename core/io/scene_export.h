#pragma once
// The 3D scene of one contact state out to other tools (Blender, MeshLab, a robot simulator): the
// tessellations of A, placed at the state's pose, and of B, as two named meshes ("A", "B") on two
// named nodes, each with its own material, written by assimp as glTF 2 (.gltf, or .glb binary) or
// Wavefront OBJ. A's pose is baked into its vertices (OBJ has no node transforms), so both formats
// place A identically, in B's frame.
#include <optional>
#include <string>

#include "contact/pose.h"
#include "geometry/tessellation.h"

namespace catlas {

enum class SceneExportFormat { Gltf, Glb, Obj };

// By the file's suffix (.gltf, .glb, .obj; any case); nullopt for another.
std::optional<SceneExportFormat> sceneExportFormatForPath(const std::string& path);

// Writes the scene; false with *error (naming the file and assimp's reason) when it cannot.
bool exportStateScene(const ObjectTessellation& a, const Pose& poseA, const ObjectTessellation& b,
                      const std::string& path, SceneExportFormat format, std::string* error);

}  // namespace catlas
