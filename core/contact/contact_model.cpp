#include "contact/contact_model.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "topology/element_classes.h"

namespace catlas {
namespace {

constexpr int kSamplesAcross = 40;  // samples across the smaller object
constexpr int kMaxPerSide = 400;

// Longest isoline of the patch in each parameter direction, for the sample spacing.
void isolineLengths(const Patch& p, double& lu, double& lv) {
  lu = lv = 0;
  for (int a = 0; a <= 8; ++a) {
    double su = 0, sv = 0;
    Vec3 pu = p.point(p.u().lo, p.v().lo + p.v().length() * a / 8), pv = p.point(p.u().lo + p.u().length() * a / 8, p.v().lo);
    for (int k = 1; k <= 32; ++k) {
      const Vec3 qu = p.point(p.u().lo + p.u().length() * k / 32, p.v().lo + p.v().length() * a / 8);
      const Vec3 qv = p.point(p.u().lo + p.u().length() * a / 8, p.v().lo + p.v().length() * k / 32);
      su += (qu - pu).norm(), sv += (qv - pv).norm();
      pu = qu, pv = qv;
    }
    lu = std::max(lu, su), lv = std::max(lv, sv);
  }
}

// Returns the largest spacing actually used (patches longer than kMaxPerSide * h are sampled coarser).
double sampleObject(const Object& o, double h, std::vector<SurfaceSample>& out, std::vector<PatchGrid>& grids) {
  double used = h;
  for (int pi = 0; pi < int(o.patches.size()); ++pi) {
    const Patch& p = o.patches[pi];
    double lu, lv;
    isolineLengths(p, lu, lv);
    PatchGrid g;
    g.first = int(out.size());
    g.nu = std::clamp(int(std::ceil(lu / h)), 1, kMaxPerSide);
    g.nv = std::clamp(int(std::ceil(lv / h)), 1, kMaxPerSide);
    used = std::max({used, lu / g.nu, lv / g.nv});
    for (int j = 0; j <= g.nv; ++j)
      for (int i = 0; i <= g.nu; ++i) {
        SurfaceSample s;
        s.patch = pi;
        s.uv = Vec2(p.u().lo + p.u().length() * i / g.nu, p.v().lo + p.v().length() * j / g.nv);
        s.p = p.point(s.uv);
        s.n = p.normal(s.uv.x(), s.uv.y());
        s.i = i, s.j = j;
        out.push_back(s);
      }
    grids.push_back(g);
  }
  return used;
}

// Each patch's grid cut into tiles of kTileSide x kTileSide samples (fewer at the far sides).
void tileSamples(const std::vector<SurfaceSample>& samples, const std::vector<PatchGrid>& grids,
                 std::vector<SampleTile>& tiles, std::vector<int>& order) {
  constexpr int side = SampleTile::kTileSide;
  for (int pi = 0; pi < int(grids.size()); ++pi) {
    const PatchGrid& g = grids[size_t(pi)];
    for (int tj = 0; tj <= g.nv; tj += side)
      for (int ti = 0; ti <= g.nu; ti += side) {
        SampleTile t;
        t.patch = pi;
        t.first = int(order.size());
        Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
        for (int j = tj; j <= std::min(tj + side - 1, g.nv); ++j)
          for (int i = ti; i <= std::min(ti + side - 1, g.nu); ++i) {
            order.push_back(g.at(i, j));
            lo = lo.cwiseMin(samples[size_t(g.at(i, j))].p), hi = hi.cwiseMax(samples[size_t(g.at(i, j))].p);
          }
        t.end = int(order.size());  // pushed row by row: ascending sample indices
        t.centre = 0.5 * (lo + hi);
        for (int k = t.first; k < t.end; ++k) t.radius = std::max(t.radius, (samples[size_t(order[size_t(k)])].p - t.centre).norm());
        tiles.push_back(t);
      }
  }
}

std::vector<std::vector<EdgePieceRef>> edgesByPatch(const Object& o) {
  std::vector<std::vector<EdgePieceRef>> out(o.patches.size());
  for (int e = 0; e < int(o.edges.size()); ++e)
    for (int k = 0; k < int(o.edges[e].pieces.size()); ++k) {
      const SideJoin& j = o.joins[o.edges[e].pieces[k].join];
      out[j.a.patch].push_back({e, k});
      if (j.b.patch != j.a.patch) out[j.b.patch].push_back({e, k});
    }
  return out;
}

std::vector<int> rulingsOf(const Object& o) {
  std::vector<int> r(o.patches.size(), 0);
  const double tol = 1e-4 * std::max(o.size(), 1e-12);
  for (int p = 0; p < int(o.patches.size()); ++p) {
    if (!o.faces[o.patchFace[p]].ruled) continue;
    if (isolinesStraight(o.patches[p], true, tol)) r[p] = 1;
    else if (isolinesStraight(o.patches[p], false, tol)) r[p] = 2;
  }
  return r;
}

}  // namespace

// Which of B's samples the lookup grid holds. Near a pole (a disc's centre, a sphere's apex) a
// parametric grid crowds whole rows of samples into a few spacings: each of Example 3's quarter discs
// puts 224 samples within the candidate radius of its centre, where the corner contacts are, against
// ~15 on open surface, and every lookup there visited them all (672 for the three discs; now 48).
// Along each row (then, on patches whose rows were all kept, each column) a sample is dropped when
// its two neighbours in the kept sequence are still within `spacing` of each other, so kept
// neighbours stay within one spacing and every point of B keeps a lookup sample within one spacing
// of it, as the candidate radius assumes. Rows sampled at the nominal spacing lose nothing.
namespace {
std::vector<char> lookupSamples(const std::vector<SurfaceSample>& samples, const std::vector<PatchGrid>& grids,
                                double spacing) {
  std::vector<char> keep(samples.size(), 1);
  auto thin = [&](int count, auto at) {  // one line of the grid: at(k) is the k-th sample's index
    bool thinned = false;
    int last = at(0);
    for (int k = 1; k < count; ++k) {
      if ((samples[size_t(at(k + 1))].p - samples[size_t(last)].p).norm() <= spacing) {
        keep[size_t(at(k))] = 0, thinned = true;
      } else {
        last = at(k);
      }
    }
    return thinned;
  };
  for (const PatchGrid& g : grids) {
    bool rows = false;
    for (int j = 0; j <= g.nv; ++j) rows |= thin(g.nu, [&](int i) { return g.at(i, j); });
    if (!rows)
      for (int i = 0; i <= g.nu; ++i) thin(g.nv, [&](int j) { return g.at(i, j); });
  }
  return keep;
}
}  // namespace

void ContactModel::buildGridB(double spacingB) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const SurfaceSample& s : samplesB_) lo = lo.cwiseMin(s.p), hi = hi.cwiseMax(s.p);
  // Cells no smaller than the radius, and at most ~2M of them. (Cells of half the radius visit half as
  // many samples per lookup but cost more in row overhead than they save: measured slower.)
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(radius_));
  cellSize_ = std::max(radius_, std::cbrt(extent.prod() / 2e6));
  gridOrigin_ = lo;
  for (int k = 0; k < 3; ++k) gridDims_[k] = int(std::floor(extent[k] / cellSize_)) + 1;
  auto cellOf = [&](const Vec3& p) {
    int idx[3];
    for (int k = 0; k < 3; ++k) idx[k] = std::clamp(int(std::floor((p[k] - lo[k]) / cellSize_)), 0, gridDims_[k] - 1);
    return (idx[2] * gridDims_[1] + idx[1]) * gridDims_[0] + idx[0];
  };
  const int cells = gridDims_[0] * gridDims_[1] * gridDims_[2];
  const std::vector<char> keep = lookupSamples(samplesB_, gridsB_, spacingB);
  cellStart_.assign(cells + 1, 0);
  for (size_t s = 0; s < samplesB_.size(); ++s)
    if (keep[s]) ++cellStart_[cellOf(samplesB_[s].p) + 1];
  for (int c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  cellEntries_.resize(size_t(cellStart_[cells]));
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (int s = 0; s < int(samplesB_.size()); ++s)
    if (keep[size_t(s)]) cellEntries_[fill[cellOf(samplesB_[s].p)]++] = {samplesB_[s].p, samplesB_[s].patch, s};
  cellChunkStart_.assign(cells + 1, 0);
  chunks_.clear();
  for (int c = 0; c < cells; ++c) {
    cellChunkStart_[c] = int(chunks_.size());
    for (int begin = cellStart_[c]; begin < cellStart_[c + 1]; begin += kChunk) {
      Chunk ch{Vec3::Constant(1e300), Vec3::Constant(-1e300), std::min(begin + kChunk, cellStart_[c + 1])};
      for (int e = begin; e < ch.end; ++e) ch.lo = ch.lo.cwiseMin(cellEntries_[size_t(e)].p), ch.hi = ch.hi.cwiseMax(cellEntries_[size_t(e)].p);
      chunks_.push_back(ch);
    }
  }
  cellChunkStart_[cells] = int(chunks_.size());
}

ContactModel::ContactModel(const Object& a, const Object& b, double relTol) : a_(&a), b_(&b) {
  static std::atomic<std::uint64_t> models{0};
  serial_ = ++models;
  length_ = std::max({a.size(), b.size(), 1e-12});
  epsilon_ = relTol * length_;
  convexPair_ = isConvexSolid(a) && isConvexSolid(b);
  spacing_ = std::min(a.size(), b.size()) / kSamplesAcross;
  const double usedA = sampleObject(a, spacing_, samplesA_, gridsA_);
  const double usedB = sampleObject(b, spacing_, samplesB_, gridsB_);
  for (auto* pair : {&gridsA_, &gridsB_}) {
    const auto& smp = pair == &gridsA_ ? samplesA_ : samplesB_;
    for (PatchGrid& g : *pair) {
      g.boxMin = Vec3::Constant(1e300), g.boxMax = Vec3::Constant(-1e300);
      for (int k = g.first; k < g.first + (g.nu + 1) * (g.nv + 1); ++k)
        g.boxMin = g.boxMin.cwiseMin(smp[k].p), g.boxMax = g.boxMax.cwiseMax(smp[k].p);
    }
  }
  // Any contact point has an A sample and a B sample within one spacing each of it.
  radius_ = 1.5 * (usedA + usedB);
  tileSamples(samplesA_, gridsA_, tilesA_, tileSamplesA_);
  buildGridB(usedB);
  starsA_ = vertexStars(a);
  starsB_ = vertexStars(b);
  patchEdgesA_ = edgesByPatch(a);
  patchEdgesB_ = edgesByPatch(b);
  rulingsA_ = rulingsOf(a);
  rulingsB_ = rulingsOf(b);
  meshA_ = tessellate(a, 1e-3 * a.size(), 120);
  meshB_ = tessellate(b, 1e-3 * b.size(), 120);
}

int ContactModel::usableThreads(int wanted) const {
  for (const Object* o : {a_, b_})
    for (const Patch& p : o->patches)
      if (!p.exactDerivatives()) return 1;
  return std::max(1, wanted > 0 ? wanted : int(std::thread::hardware_concurrency()));
}

bool ContactModel::valleyBetween(int f, int g) const {
  for (const Edge& e : b().edges)
    if (!e.hump && ((e.faces[0] == f && e.faces[1] == g) || (e.faces[0] == g && e.faces[1] == f))) return true;
  return false;
}

bool ContactModel::insideSolid(bool ofA, const Vec3& p) const {
  // An odd number of crossings along a fixed, generic direction: inside.
  const Vec3 dir = Vec3(0.5773502691896258, 0.5773502691896258 + 1e-3, 0.5773502691896258 - 2e-3).normalized();
  int crossings = 0;
  for (const FaceMesh& m : (ofA ? meshA_ : meshB_).faces)
    for (const Eigen::Vector3i& t : m.triangles) {
      // Moller-Trumbore.
      const Vec3 e1 = m.vertices[t[1]] - m.vertices[t[0]], e2 = m.vertices[t[2]] - m.vertices[t[0]];
      const Vec3 h = dir.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-300) continue;
      const Vec3 s = p - m.vertices[t[0]];
      const double u = s.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Vec3 q = s.cross(e1);
      const double v = dir.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      if (e2.dot(q) / det > 0) ++crossings;
    }
  return crossings % 2 == 1;
}

}  // namespace catlas
