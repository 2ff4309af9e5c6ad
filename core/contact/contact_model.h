#pragma once
// Everything analyse() needs that does not depend on the pose, built once per scene: the tolerance,
// surface samples of both objects (B's in a hash grid), vertex stars, rulings, edge pieces per patch.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact/normal_cone.h"
#include "contact/pose.h"
#include "geometry/tessellation.h"
#include "topology/object.h"

namespace catlas {

// Contact tolerance: two points closer than epsilon are in contact, overlap deeper than epsilon is
// penetration. Set in one place, relative to the larger object's size (scene files may override).
constexpr double kDefaultRelativeTolerance = 2e-5;

struct SurfaceSample {
  Vec3 p;        // in the object's own frame
  Vec3 n;        // outward normal there
  int patch = -1;
  Vec2 uv;
  int i = 0, j = 0;  // grid indices on the patch
};

struct PatchGrid {
  int first = 0;  // index of the patch's first sample
  int nu = 0, nv = 0;
  Vec3 boxMin = Vec3::Zero(), boxMax = Vec3::Zero();  // of the samples, in the object's frame
  int at(int i, int j) const { return first + j * (nu + 1) + i; }
  // Grows [lo, hi] to hold the box's eight corners moved by the pose (a box of the moved box).
  void growPosedBox(const Pose& pose, Vec3& lo, Vec3& hi) const {
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? boxMax.x() : boxMin.x(), (c & 2) ? boxMax.y() : boxMin.y(), (c & 4) ? boxMax.z() : boxMin.z());
      const Vec3 q = pose * corner;
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    }
  }
};

// Up to kTileSide x kTileSide neighbouring samples of one patch's grid and the ball that holds them
// (object frame). findSeeds looks B's lookup grid up once per tile of A, not once per sample: the
// lookup's cell walk cost as much as the distances it found.
struct SampleTile {
  static constexpr int kTileSide = 4;
  Vec3 centre = Vec3::Zero();
  double radius = 0;
  int patch = -1;
  int first = 0, end = 0;  // the tile's samples are tileSamples[first, end), in index order
};

struct EdgePieceRef {
  int edge = -1, piece = -1;
};

// Not for concurrent use: evaluating the objects' formulas (muparser) keeps state in the objects. Each
// thread works on its own copy of the objects and builds its own model (Object is copyable).
class ContactModel {
 public:
  ContactModel(const Object& a, const Object& b, double relativeTolerance = kDefaultRelativeTolerance);
  ContactModel(const ContactModel&) = delete;
  ContactModel& operator=(const ContactModel&) = delete;

  const Object& a() const { return *a_; }
  const Object& b() const { return *b_; }
  double epsilon() const { return epsilon_; }
  double lengthScale() const { return length_; }
  double sampleSpacing() const { return spacing_; }
  double candidateRadius() const { return radius_; }
  // Both objects bound convex solids (isConvexSolid): they touch in one region at most.
  bool convexPair() const { return convexPair_; }

  const std::vector<SurfaceSample>& samples(bool ofA) const { return ofA ? samplesA_ : samplesB_; }
  const std::vector<PatchGrid>& grids(bool ofA) const { return ofA ? gridsA_ : gridsB_; }
  const std::vector<SampleTile>& tilesA() const { return tilesA_; }
  const std::vector<int>& tileSamplesA() const { return tileSamplesA_; }
  const std::vector<std::vector<Vec3>>& stars(bool ofA) const { return ofA ? starsA_ : starsB_; }
  const std::vector<std::vector<EdgePieceRef>>& patchEdges(bool ofA) const { return ofA ? patchEdgesA_ : patchEdgesB_; }
  // Per patch: 0 not ruled along an isoline, 1 the v-isolines (u fixed) are straight, 2 the u-isolines.
  const std::vector<int>& rulings(bool ofA) const { return ofA ? rulingsA_ : rulingsB_; }

  // Threads that may share this model (analyse() and the motions on it at once): `wanted` (0: all
  // cores) when every formula evaluates without muparser, whose parsers keep state; else 1.
  int usableThreads(int wanted) const;

  // Is the point (in the object's own frame) inside the solid? Ray parity on its tessellation; meant
  // for points far from the surface (when no surfaces are near, one solid may hold the other).
  bool insideSolid(bool ofA, const Vec3& p) const;
  // B's faces f and g meet in a valley edge (a concave crease), where B's solid is behind either face.
  bool valleyBetween(int f, int g) const;

  // B samples whose grid cell meets the ball of the candidate radius about p (B frame): every sample
  // within that radius and some beyond it, which callers filter by distance. f gets the sample's
  // position, patch and index from a copy stored in cell order, so the broad phase streams through
  // contiguous memory instead of gathering whole samples (its inner loop).
  struct CellEntry {
    Vec3 p;
    int patch, sample;
  };
  template <typename F>
  void forSamplesNearB(const Vec3& p, F&& f) const {
    forSamplesNearB(p, radius_, f);
  }
  // The same for a ball of any radius (a tile's reach).
  template <typename F>
  void forSamplesNearB(const Vec3& p, double radius, F&& f) const;

  // analyse() computations, and the calls answered from its per-thread memo instead (analyse.h).
  mutable std::atomic<std::uint64_t> analyseCalls{0};
  mutable std::atomic<std::uint64_t> analyseMemoHits{0};
  // Distinct for every model ever built (the memo's key: a later model may reuse this one's address).
  std::uint64_t serial() const { return serial_; }

 private:
  void buildGridB(double spacingB);
  const Object* a_;
  const Object* b_;
  std::uint64_t serial_;
  double length_ = 1, epsilon_ = 1e-5, spacing_ = 0.1, radius_ = 0.2;
  bool convexPair_ = false;
  std::vector<SurfaceSample> samplesA_, samplesB_;
  std::vector<PatchGrid> gridsA_, gridsB_;
  std::vector<SampleTile> tilesA_;
  std::vector<int> tileSamplesA_;
  std::vector<std::vector<Vec3>> starsA_, starsB_;
  std::vector<std::vector<EdgePieceRef>> patchEdgesA_, patchEdgesB_;
  std::vector<int> rulingsA_, rulingsB_;
  // B's lookup samples (all but those crowded at poles: lookupSamples in the .cpp) in a dense grid of
  // cells (at least the candidate radius) over B's box, compressed rows:
  // cellStart_ indexes cellEntries_, so a lookup is a few contiguous runs and no hashing.
  Vec3 gridOrigin_ = Vec3::Zero();
  double cellSize_ = 1;
  int gridDims_[3] = {1, 1, 1};
  std::vector<int> cellStart_;
  std::vector<CellEntry> cellEntries_;  // B's samples, cell by cell
  // Each cell's entries in runs of up to kChunk (in the cell's order) with their bounding box: a lookup
  // skips a run whose box is beyond the radius. Cells are no smaller than the radius, so without this
  // about three in four entries a lookup visits lie beyond it (Examples 1 and 3, measured); skipping
  // whole runs keeps the order the entries are visited in, which callers' first-found ties rely on.
  struct Chunk {
    Vec3 lo, hi;
    int end;  // one past its last entry; it begins where the one before ends (or at its cell's start)
  };
  static constexpr int kChunk = 4;
  std::vector<int> cellChunkStart_;  // per cell, its first chunk in chunks_
  std::vector<Chunk> chunks_;
  ObjectTessellation meshA_, meshB_;
};

template <typename F>
void ContactModel::forSamplesNearB(const Vec3& p, double radius, F&& f) const {
  // The cells meeting the ball of the candidate radius about p (in cell units below), row by row: each
  // row's cells along x are one contiguous run of chunks, each skipped whole when its box is beyond.
  const Vec3 c = (p - gridOrigin_) / cellSize_;
  const double rc = radius / cellSize_;
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    if (!(c[k] > -rc && c[k] < gridDims_[k] + rc)) return;  // also rejects NaN
    lo[k] = std::max(int(std::floor(c[k] - rc)), 0);
    hi[k] = std::min(int(std::floor(c[k] + rc)), gridDims_[k] - 1);
  }
  auto gapTo = [](double x, int cell) { return std::max({cell - x, x - (cell + 1), 0.0}); };
  for (int z = lo[2]; z <= hi[2]; ++z) {
    const double dz = gapTo(c[2], z);
    for (int y = lo[1]; y <= hi[1]; ++y) {
      const double dy = gapTo(c[1], y), rest = rc * rc - dy * dy - dz * dz;
      if (rest < 0) continue;
      const double dx = std::sqrt(rest);
      const int x0 = std::max(int(std::floor(c[0] - dx)), lo[0]), x1 = std::min(int(std::floor(c[0] + dx)), hi[0]);
      if (x0 > x1) continue;
      const int row = (z * gridDims_[1] + y) * gridDims_[0];
      int s = cellStart_[row + x0];
      for (int k = cellChunkStart_[row + x0], end = cellChunkStart_[row + x1 + 1]; k < end; ++k) {
        const Chunk& ch = chunks_[size_t(k)];
        const double gap2 = (ch.lo - p).cwiseMax(p - ch.hi).cwiseMax(0.0).squaredNorm();
        if (gap2 > radius * radius * (1 + 1e-12)) {  // a hair over: callers compare norms, not squares
          s = ch.end;
          continue;
        }
        for (; s < ch.end; ++s) f(cellEntries_[size_t(s)]);
      }
    }
  }
}

}  // namespace catlas
