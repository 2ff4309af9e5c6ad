#pragma once
// Derives the B-rep of a basic curved object from its faces' patches alone (Def. 2.1-2.3): seams,
// poles and smooth joins inside a face are no elements; sides shared by two faces become edges; edge
// ends (and singular apexes) become vertices. Orients every patch outward and checks the solid closes.
// Every failure is an InputError naming the file, line, face and boundary concerned.
#include <optional>
#include <string>
#include <vector>

#include "topology/object.h"

namespace catlas {

struct FaceSpec {
  std::string name;
  int line = 0;
  std::vector<Patch> patches;
  std::vector<int> patchLines;
};

// Names the user gives to derived elements (otherwise eA0, eA1, ... in derivation order).
struct EdgeNameHint {
  std::string name;
  std::string faces[2];
  std::optional<Vec3> near;
  int line = 0;
};
struct VertexNameHint {
  std::string name;
  std::optional<Vec3> at;
  int line = 0;
};

enum class OrientationMode { Automatic, AsGiven };

struct ObjectSpec {
  std::string role;  // "A" or "B"
  std::string file;
  std::vector<FaceSpec> faces;
  std::vector<EdgeNameHint> edgeNames;
  std::vector<VertexNameHint> vertexNames;
  OrientationMode orientation = OrientationMode::Automatic;
};

// Relative tolerance for sides that coincide (the paper's Example 1 constants are 5 digits long).
constexpr double kJoinTolerance = 1e-5;

Object buildObject(ObjectSpec spec);

}  // namespace catlas
