#pragma once
// A basic curved object (Def. 2.1) as a B-rep: faces made of parametric patches, and the edges and
// vertices derived from how the patches meet (brep_builder.h). Element names follow the paper: fA0,
// eB1, vA2 (A = moving object, B = fixed). The App. A classes of every element are stored here.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/patch.h"

namespace catlas {

enum class ElementKind { Face = 0, Edge = 1, Vertex = 2 };

struct ElementRef {
  ElementKind kind = ElementKind::Face;
  int index = -1;
  bool operator==(const ElementRef&) const = default;
  auto operator<=>(const ElementRef&) const = default;
};

// App. A: face curvature classes; "flat" is a planar face (it is both and neither).
enum class FaceShape { Flat, Convex, Concave, ConvexConcave };
// App. A: edge classes (convex curve / line + hump, concave curve / line + valley, and the two mixes).
enum class EdgeClass { Convex, Concave, ConvexInValley, ConcaveOnHump };
enum class VertexClass { Convex, Concave, ConvexConcave };

const char* toString(FaceShape s);
const char* toString(EdgeClass c);
const char* toString(VertexClass c);

// A stretch [t.lo, t.hi] of one side of one patch.
struct SideSpan {
  int patch = -1;
  Side side = Side::V0;
  Interval t;
};

// Where two patch sides coincide: a seam, a smooth join inside a face, or (between faces) an edge.
struct SideJoin {
  SideSpan a, b;
  bool smooth = false;   // normals continuous across the join
  bool reversed = false; // b runs against a
  int edge = -1;         // index of the edge this join belongs to, or -1
};

struct Face {
  std::string name;
  int sourceLine = 0;
  std::vector<int> patches;
  bool planar = false;
  bool ruled = false;
  FaceShape shape = FaceShape::Flat;
  Vec3 planeNormal = Vec3::Zero();  // outward, when planar
  double planeOffset = 0;           // n . x = offset, when planar
  // The largest |n . x - offset| over the points the planarity test took (0 for an exact plane; up to
  // the test's tolerance for a face flat within it): a point farther than this plus a tolerance from
  // the plane lies farther than the tolerance from the face.
  double planeDeviation = 0;
  std::vector<int> edges;           // bounding elements (Def. 2.2)
  std::vector<int> vertices;
};

// One piece of an edge: a span of a patch side, run forwards or backwards.
struct EdgePiece {
  SideSpan span;
  bool reversed = false;
  int join = -1;  // the SideJoin this piece comes from (its other side is on the edge's other face)
  // The piece's points at t = span.t.lo + span.t.length() * i / kCoarse, i = 0..kCoarse: projection
  // starts search them (filled by buildObject; empty means evaluate them on the spot).
  static constexpr int kCoarse = 32;
  std::vector<Vec3> coarse;
  double coarseT(int i) const { return span.t.lo + span.t.length() * i / kCoarse; }
  // The cached point i, or the same point evaluated on p (the span's patch) when there is no cache.
  Vec3 coarsePoint(const Patch& p, int i) const { return coarse.empty() ? p.point(p.sidePoint(span.side, coarseT(i))) : coarse[i]; }
};

struct Edge {
  std::string name;
  std::vector<EdgePiece> pieces;  // in order along the edge
  int faces[2] = {-1, -1};
  int vertices[2] = {-1, -1};     // start and end; -1 for a closed edge
  bool closed = false;
  bool straight = false;
  bool planarCurve = false;       // the edge lies in a plane (always, for the objects of Def. 2.1)
  bool hump = true;               // faces form a hump (false: a valley)
  bool convexCurve = true;        // curved edge bends toward the solid
  // Its two faces meet tangentially all along it (a G1 seam: a capsule's cylinder and hemisphere). Def.
  // 2.1 makes it an edge all the same, and a contact exactly on it a CF of its own; App. A's crease
  // classes (convex here) assume the faces' normals differ across it.
  bool smooth = false;
  EdgeClass cls = EdgeClass::Convex;
  double length = 0;
};

struct Vertex {
  std::string name;
  Vec3 position = Vec3::Zero();
  std::vector<int> edges;
  std::vector<int> faces;
  VertexClass cls = VertexClass::Convex;
  bool singularPoint = false;  // a cone-like apex rather than a meeting of edges
};

class Object {
 public:
  std::string role;        // "A" (moving) or "B" (fixed): the letter in element names
  std::string sourceFile;  // as given by the user
  std::vector<Patch> patches;
  std::vector<int> patchFace;  // face index of each patch
  std::vector<Face> faces;
  std::vector<Edge> edges;
  std::vector<Vertex> vertices;
  std::vector<SideJoin> joins;
  Vec3 boxMin = Vec3::Zero(), boxMax = Vec3::Zero();

  double size() const { return (boxMax - boxMin).norm(); }  // bounding-box diagonal: the length scale
  std::string elementName(const ElementRef& r) const;
  std::optional<ElementRef> findElement(const std::string& name) const;
  int elementCount() const { return int(faces.size() + edges.size() + vertices.size()); }
  // Bounding elements (Def. 2.2): the edges and vertices of a face, the vertices of an edge.
  std::vector<ElementRef> boundingElements(const ElementRef& r) const;
  // Adjacent elements (Def. 2.3): bounding elements and the elements bounded by this one.
  std::vector<ElementRef> adjacentElements(const ElementRef& r) const;
  // Whether patch's u (first) and v (second) parameters close on a seam: the patch's u=min side
  // joined smoothly to its own u=max side all along (or v likewise), so they wrap, not clamp.
  // Read on every projection: found once from the joins (findSeams, when the object is built).
  const std::array<bool, 2>& seams(int patch) const { return patchSeams.at(size_t(patch)); }
  void findSeams();
  std::vector<std::array<bool, 2>> patchSeams;  // per patch
};

}  // namespace catlas
