#include "contact/analyse.h"

#include <algorithm>
#include <array>
#include <compare>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <unordered_map>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <span>

#include "contact/appendix_a.h"
#include "contact/pair_solver.h"
#include "contact/projection.h"

namespace catlas {
namespace {

// Two edges whose tangents' angle has a sine below this touch as parallel ones do (tangentEdgesNormal).
// Tilting a contact normal by 1e-3 moves a point 0.02 along the edge (about the length over which two
// such curved edges stay within eps of each other in the examples) by 2e-5, below any scene's eps.
constexpr double kTangentEdgesSine = 1e-3;

// A region's normal is one of a valley's face normals when their cosine is above 1 minus this (an
// angle of 1.4e-3): regions read within eps take the face's own normal, so they match exactly.
constexpr double kValleyNormalMatch = 1e-6;

// Two rulings (straight edges or ruled faces' straight lines) whose angle has a sine below this may lie
// within eps of each other all along their common stretch though not parallel: the peg turned by
// 4e-3 rad on the hole's wall, whose side then dips 0.3 eps below the wall at its two ends. Such a
// pair reads as a line contact when the line through their stationary point stays within eps up to
// where an element ends (endsAtElementEnds), as a tilted straight edge on a plane does; the bound
// only keeps the line walk for pairs that can hold one (within eps over a stretch L long, rulings of
// curvature radius L or more are within about 0.01 rad).
constexpr double kNearlyParallelRulingsSine = 0.05;

// ---------- candidates: A samples with a B sample near them, grouped into connected patches ----------

struct NearPair {
  int sa = -1, sb = -1;
  double dist = 1e300;
};

// One (A patch, B patch) pair's candidates on A's sample grid: per grid cell the nearest B sample.
struct CellGroup {
  int nu = 0, nv = 0;
  std::vector<NearPair> best;               // (nu + 1) x (nv + 1), sa < 0 where no pair
  std::vector<std::pair<int, int>> cells;   // the occupied cells
  size_t index(int i, int j) const { return size_t(j) * (nu + 1) + i; }
  bool occupied(int i, int j) const { return i >= 0 && j >= 0 && i <= nu && j <= nv && best[index(i, j)].sa >= 0; }
};

struct Seed {
  int sa, sb;
};

// How far q is behind one face of a valley edge of B (a concave crease) that is its nearest point of
// B's surface (0 when in front of both): the solid there is behind either face, so q is inside.
// A face of A lying in the floor's plane and reaching across the crease into the wall has its
// samples in the floor's plane: nearest the crease, level with the floor and behind the wall, which
// the faces' own sides do not decide (each foot is on its face's boundary), nor the stationary
// points of the coplanar elements (the prism flush on the corner's floor, turned by 0.014 into the
// wall, read {(eA3-L-eB4,1),(fA0-PL-fB2,1),(vA0-P-eB4,1)} 0.007 deep in it).
double behindAValley(const ContactModel& m, const Vec3& q, const std::vector<std::pair<int, Projection>>& feet, const Projection& nearest) {
  const Object& B = m.b();
  const double hair = 1e-9 * B.size();
  double behind = 0;
  for (size_t i = 0; i < feet.size(); ++i)
    for (size_t j = i + 1; j < feet.size(); ++j) {
      const auto& [fi, pi] = feet[i];
      const auto& [fj, pj] = feet[j];
      if (!pi.onBoundary || !pj.onBoundary || pi.distance > nearest.distance + hair || pj.distance > nearest.distance + hair ||
          (pi.foot - pj.foot).norm() > m.epsilon())
        continue;
      if (!m.valleyBetween(fi, fj)) continue;
      for (const Projection* pr : {&pi, &pj})
        behind = std::max(behind, -(q - pr->foot).dot(B.patches[size_t(pr->patch)].normal(pr->uv.x(), pr->uv.y())));
    }
  return behind;
}

// A samples that look deeper than eps inside B by their nearest B sample's tangent plane; confirmed
// on the exact face when the nearest point is inside the face (where the plane's side is the solid's),
// or behind a face of a valley edge it is nearest (behindAValley).
// With firstBeyondEps it stops at the first confirmed depth beyond eps: analyse() wants only the
// verdict (half the poses a search analyses penetrate), analyseDeepest() the deepest.
double sampledDepth(const ContactModel& m, const Pose& pose, std::span<const NearPair> suspects, bool firstBeyondEps) {
  double depth = 0;
  const auto& SA = m.samples(true);
  const auto& SB = m.samples(false);
  const double r = m.candidateRadius();
  for (const NearPair& np : suspects) {
    const Vec3 q = pose * SA[np.sa].p;
    // The nearest point of B's surface over every face with samples near q: its side is the solid's
    // only when it lies inside that face (near an edge or vertex the stationary points decide).
    std::map<int, const SurfaceSample*> faces;
    m.forSamplesNearB(q, [&](const ContactModel::CellEntry& e) {
      if ((e.p - q).norm() <= r) faces.try_emplace(m.b().patchFace[e.patch], &SB[e.sample]);  // no node unless new
    });
    Projection best;
    std::vector<std::pair<int, Projection>> feet;
    for (const auto& [face, smp] : faces) {
      const Projection pr = projectToFace(m.b(), face, q, smp->patch, &smp->uv);
      feet.emplace_back(face, pr);
      if (pr.distance < best.distance) best = pr;
    }
    if (best.patch < 0) continue;
    if (best.onBoundary) {
      depth = std::max(depth, behindAValley(m, q, feet, best));
    } else {
      depth = std::max(depth, -(q - best.foot).dot(m.b().patches[best.patch].normal(best.uv.x(), best.uv.y())));
    }
    if (firstBeyondEps && depth > m.epsilon()) break;
  }
  return depth;
}

// With earlyDepth set, the suspects are confirmed tile by tile, and the search stops (no seeds) at the
// first depth beyond eps, which it stores there: analyse() wants only the verdict of a penetrating
// pose, and the rest of the broad phase would only find seeds it never solves.
std::vector<Seed> findSeeds(const ContactModel& m, const Pose& pose, std::vector<NearPair>& suspects, double* earlyDepth = nullptr) {
  const auto& SA = m.samples(true);
  const auto& SB = m.samples(false);
  const double r = m.candidateRadius();
  // Broad phase: which B patches each A patch's (posed) box comes within r of.
  const auto& GA = m.grids(true);
  const auto& GB = m.grids(false);
  std::vector<std::vector<char>> near(GA.size(), std::vector<char>(GB.size(), 0));
  std::vector<char> anyNear(GA.size(), 0);
  for (size_t pa = 0; pa < GA.size(); ++pa) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    GA[pa].growPosedBox(pose, lo, hi);
    for (size_t pb = 0; pb < GB.size(); ++pb) {
      const bool apart = ((lo.array() - r) > GB[pb].boxMax.array()).any() || ((hi.array() + r) < GB[pb].boxMin.array()).any();
      near[pa][pb] = !apart;
      anyNear[pa] |= !apart;
    }
  }
  // Nearest B sample per (A sample, B patch), within r. B's lookup entries within r of a tile of A
  // samples are gathered once per tile (every entry within r of one of its samples lies within r plus
  // the tile's radius of its centre), then each sample's distances are taken to the gathered ones.
  // Only each patch's nearest is kept (ties to the lower sample index, so the result does not depend
  // on the order anything is visited in); the patch filters apply afterwards.
  std::map<std::pair<int, int>, CellGroup> groups;  // (patchA, patchB) -> A grid cells with their nearest pair
  std::vector<NearPair> bestPerPatch(GB.size());   // dist holds the squared distance while searching
  std::vector<int> touched;
  // The gathered entries, and their coordinates apart, so each sample's distances to all of them
  // vectorise; an entry within r (a hair over) by those is measured again as before and kept.
  std::vector<ContactModel::CellEntry> gathered;
  std::vector<double> gx, gy, gz;
  std::vector<int> hit;
  const double r2 = r * r, r2Loose = r2 * (1 + 1e-9);
  const std::vector<int>& tileOrder = m.tileSamplesA();
  size_t confirmed = 0;  // suspects[0, confirmed) are known to lie within eps (earlyDepth only)
  for (const SampleTile& tile : m.tilesA()) {
    if (!anyNear[tile.patch]) continue;
    const std::vector<char>& nearB = near[tile.patch];
    const Vec3 centre = pose * tile.centre;
    const double reach = r + tile.radius, reach2 = reach * reach * (1 + 1e-9);
    gathered.clear(), gx.clear(), gy.clear(), gz.clear();
    m.forSamplesNearB(centre, reach, [&](const ContactModel::CellEntry& e) {
      if (!nearB[e.patch] || (e.p - centre).squaredNorm() > reach2) return;
      gathered.push_back(e), gx.push_back(e.p.x()), gy.push_back(e.p.y()), gz.push_back(e.p.z());
    });
    if (gathered.empty()) continue;
    const size_t count = gathered.size();
    hit.resize(count);
    for (int k = tile.first; k < tile.end; ++k) {
      const int i = tileOrder[size_t(k)];
      const Vec3 q = pose * SA[i].p;
      const double qx = q.x(), qy = q.y(), qz = q.z();
      size_t hits = 0;  // branch-free: about half the gathered entries are within r
      for (size_t e = 0; e < count; ++e) {
        const double dx = gx[e] - qx, dy = gy[e] - qy, dz = gz[e] - qz;
        hit[hits] = int(e);
        hits += dx * dx + dy * dy + dz * dz <= r2Loose;
      }
      touched.clear();
      for (size_t h = 0; h < hits; ++h) {
        const int n = hit[h];
        const ContactModel::CellEntry& e = gathered[size_t(n)];
        const double d2 = (e.p - q).squaredNorm();
        if (d2 > r2) continue;
        NearPair& best = bestPerPatch[e.patch];
        if (best.sa != i) best = {i, e.sample, d2}, touched.push_back(e.patch);
        else if (d2 < best.dist || (d2 == best.dist && e.sample < best.sb)) best.sb = e.sample, best.dist = d2;
      }
      int nearest = -1;
      double nd = 1e300;
      for (int pb : touched) {
        const NearPair& best = bestPerPatch[pb];
        if (best.dist < nd || (best.dist == nd && best.sb < nearest)) nd = best.dist, nearest = best.sb;
        NearPair np = best;
        np.dist = std::sqrt(np.dist);
        CellGroup& g = groups[{SA[i].patch, pb}];
        if (g.best.empty()) g.nu = GA[SA[i].patch].nu, g.nv = GA[SA[i].patch].nv, g.best.resize(size_t(g.nu + 1) * (g.nv + 1));
        NearPair& slot = g.best[g.index(SA[i].i, SA[i].j)];
        if (slot.sa < 0) g.cells.push_back({SA[i].i, SA[i].j});
        if (np.dist < slot.dist) slot = np;
      }
      // The nearest B sample's tangent plane estimates the signed distance; deep ones are suspects.
      // Where a valley's other face has a sample as near (its crease: both faces' boundary samples
      // at one point), behind either one's (behindAValley).
      auto behindIts = [&](int sb) { return (q - SB[sb].p).dot(SB[sb].n) < -m.epsilon(); };
      int behind = nearest >= 0 && behindIts(nearest) ? nearest : -1;
      for (int pb : touched) {
        if (behind >= 0) break;
        const NearPair& best = bestPerPatch[pb];
        if (best.sb != nearest && best.dist <= nd * (1 + 1e-9) && behindIts(best.sb) &&
            m.valleyBetween(m.b().patchFace[SB[nearest].patch], m.b().patchFace[SB[best.sb].patch]))
          behind = best.sb;
      }
      if (behind >= 0) suspects.push_back({i, behind, std::sqrt(nd)});
    }
    if (earlyDepth && suspects.size() > confirmed) {
      const std::span<const NearPair> fresh(suspects.data() + confirmed, suspects.size() - confirmed);
      confirmed = suspects.size();
      if (const double d = sampledDepth(m, pose, fresh, true); d > m.epsilon()) {
        *earlyDepth = d;
        return {};
      }
    }
  }
  std::vector<Seed> seeds;
  for (auto& [key, g] : groups) {
    std::sort(g.cells.begin(), g.cells.end());  // components in the A grid's (i, j) order
    std::vector<char> seen(g.best.size(), 0);
    for (const auto& cell : g.cells) {
      if (seen[g.index(cell.first, cell.second)]) continue;
      // Flood fill one connected component of the A grid.
      std::vector<std::pair<int, int>> comp{cell}, stack{cell};
      seen[g.index(cell.first, cell.second)] = 1;
      while (!stack.empty()) {
        const auto c = stack.back();
        stack.pop_back();
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj) {
            const int ni = c.first + di, nj = c.second + dj;
            if (!g.occupied(ni, nj) || seen[g.index(ni, nj)]) continue;
            seen[g.index(ni, nj)] = 1;
            comp.push_back({ni, nj}), stack.push_back({ni, nj});
          }
      }
      // Seeds: the closest pair, and local minima of the distance over the component (a few).
      std::vector<NearPair> minima;
      for (const auto& c : comp) {
        const NearPair& here = g.best[g.index(c.first, c.second)];
        bool isMin = true;
        for (int di = -1; di <= 1 && isMin; ++di)
          for (int dj = -1; dj <= 1 && isMin; ++dj) {
            const int ni = c.first + di, nj = c.second + dj;
            if ((di || dj) && g.occupied(ni, nj) && g.best[g.index(ni, nj)].dist < here.dist) isMin = false;
          }
        if (isMin) minima.push_back(here);
      }
      std::sort(minima.begin(), minima.end(), [](const NearPair& x, const NearPair& y) { return x.dist < y.dist; });
            // Local minima closer together than r are one start.
      std::vector<const NearPair*> picked;
      for (const NearPair& mn : minima) {
        bool close = false;
        for (const NearPair* p : picked) close |= (SA[p->sa].p - SA[mn.sa].p).norm() < 2 * r;
        if (!close) picked.push_back(&mn);
        if (picked.size() == 4) break;
      }
      for (const NearPair* p : picked) seeds.push_back({p->sa, p->sb});
    }
  }
  return seeds;
}

// ---------- the elements near a seed point, with starting parameters ----------

struct ElementStart {
  Feature f;
  std::array<double, 2> x{};
};

std::vector<ElementStart> elementsNear(const ContactModel& m, bool ofA, const SurfaceSample& s, const Pose& pose) {
  const Object& o = ofA ? m.a() : m.b();
  const Vec3 q = s.p;  // object frame
  const double R = 2 * m.candidateRadius();
  std::vector<ElementStart> out;
  out.push_back({Feature::face(o, s.patch, pose), {s.uv.x(), s.uv.y()}});
  std::set<int> vertices;
  for (const EdgePieceRef& ref : m.patchEdges(ofA)[s.patch]) {
    const SideSpan& span = o.edges[ref.edge].pieces[ref.piece].span;
    const Patch& p = o.patches[span.patch];
    const EdgePiece& piece = o.edges[ref.edge].pieces[ref.piece];
    double bestT = span.t.mid(), bd = 1e300;
    for (int i = 0; i <= EdgePiece::kCoarse; ++i) {
      const double t = piece.coarseT(i);
      const double d = (piece.coarsePoint(p, i) - q).norm();
      if (d < bd) bd = d, bestT = t;
    }
    if (bd > R) continue;
    out.push_back({Feature::edgePiece(o, ref.edge, ref.piece, pose), {bestT, 0}});
    for (int v : o.edges[ref.edge].vertices)
      if (v >= 0 && (o.vertices[v].position - q).norm() < R) vertices.insert(v);
  }
  for (int v : o.faces[o.patchFace[s.patch]].vertices)
    if ((o.vertices[v].position - q).norm() < R) vertices.insert(v);
  for (int v : vertices) out.push_back({Feature::vertex(o, v, pose), {0, 0}});
  return out;
}

// One pair solve's inputs besides the pose: the two features (element and patch or piece) and the
// starts, bit for bit.
struct SolveKey {
  ElementRef a, b;
  int featureA = 0, featureB = 0;
  std::array<std::uint64_t, 4> starts{};
  auto operator<=>(const SolveKey&) const = default;

  static int featureOf(const Feature& f) {
    return f.element().kind == ElementKind::Face ? f.patch() : f.element().kind == ElementKind::Edge ? f.piece() : 0;
  }
  static SolveKey of(const ElementStart& ea, const ElementStart& eb) {
    SolveKey k{ea.f.element(), eb.f.element(), featureOf(ea.f), featureOf(eb.f), {}};
    const double xs[4] = {ea.x[0], ea.x[1], eb.x[0], eb.x[1]};
    for (int i = 0; i < 4; ++i) std::memcpy(&k.starts[size_t(i)], &xs[i], sizeof(double));
    return k;
  }
};

// ---------- a solved element pair and its region ----------

struct Candidate {
  Feature fa, fb;
  PairSolution sol;
  ContactType type = ContactType::Point;
  bool cross = false;
  std::vector<Vec3> points;
  int regionDim = 0;  // 0 point, 1 line, 2 plane
  bool dropped = false;
  bool movedToBounding = false;  // its element pair's solution lay on a bounding element (Def. 3.1)
  bool alongCurve = false;       // stands for a curve of contact (joinPointsAlongOneCurvedRegion)
  bool skewLine = false;         // a line of two nearly parallel rulings (kNearlyParallelRulingsSine)
};

// CATLAS_DEBUG_ANALYSE=1 prints every element pair's solution; read once (getenv scans the whole
// environment, and this is asked for every pair of every call).
bool debugAnalyse() {
  static const bool on = std::getenv("CATLAS_DEBUG_ANALYSE") != nullptr;
  return on;
}

int dimOf(const ElementRef& e) { return e.kind == ElementKind::Face ? 2 : e.kind == ElementKind::Edge ? 1 : 0; }

struct Analyser {
  const ContactModel& m;
  const Pose& pose;
  Pose inv;
  double eps;
  double L;
  bool deepest;  // on penetration, search on for the deepest overlap (else stop at the first beyond eps)

  Analyser(const ContactModel& model, const Pose& p, bool deepestOverlap)
      : m(model), pose(p), inv(p.inverse()), eps(model.epsilon()), L(model.lengthScale()), deepest(deepestOverlap) {}

  // Distance from q (B frame) to element e of A or B, and whether its nearest point is interior.
  Projection project(bool ofA, const ElementRef& e, const Vec3& qB) const {
    const Object& o = ofA ? m.a() : m.b();
    const Vec3 q = ofA ? Vec3(inv * qB) : qB;
    if (e.kind == ElementKind::Face) return projectToFace(o, e.index, q);
    if (e.kind == ElementKind::Edge) return projectToEdge(o, e.index, q);
    Projection pr;
    pr.foot = o.vertices[e.index].position;
    pr.distance = (pr.foot - q).norm();
    return pr;
  }

  // A point farther than tol from a planar face's plane (with the face's own deviation from it, and
  // a hair for rounding) is farther than tol from the face: no projection needed. Most samples
  // sampledOverlap tries for two planar faces touching at a point or along a line are such.
  static bool farFromPlane(const Face& f, const Vec3& q, double tol, double size) {
    return f.planar && std::abs(f.planeNormal.dot(q) - f.planeOffset) > tol + 2 * f.planeDeviation + 1e-12 * size;
  }

  // On element e within tol (the closure counts: a point on its boundary is on it).
  // A face's own vertices count directly: where a face's parametrisation collapses to a corner (a
  // quarter disc in polar coordinates), projecting onto the corner need not converge.
  bool onElement(bool ofA, const ElementRef& e, const Vec3& qB, double tol) const {
    const Object& o = ofA ? m.a() : m.b();
    const Vec3 q = ofA ? Vec3(inv * qB) : qB;
    if (e.kind == ElementKind::Face && farFromPlane(o.faces[e.index], q, tol, o.size())) return false;
    if (project(ofA, e, qB).distance <= tol) return true;
    if (e.kind != ElementKind::Face) return false;
    auto atVertex = [&](const ElementRef& v) {
      return v.kind == ElementKind::Vertex && (o.vertices[v.index].position - q).norm() <= tol;
    };
    for (const ElementRef& b : o.boundingElements(e)) {
      if (atVertex(b)) return true;
      for (const ElementRef& v : o.boundingElements(b))
        if (atVertex(v)) return true;
    }
    // The projection can stall at a pole of the parametrisation: start it again from each patch's middle.
    for (int patch : o.faces[e.index].patches) {
      const Vec2 mid(o.patches[patch].u().mid(), o.patches[patch].v().mid());
      if (projectToFace(o, e.index, q, patch, &mid).distance <= tol) return true;
    }
    return false;
  }

  // Overlap witnesses that are none (the candidates skipped when their gap is below -eps):
  //  - a pair of vertices or edges whose normal is the direction between their points: the sense is
  //    B's outward reference, so A's corner 0.36 below B's vertex on their common edge line reads as
  //    0.36 deep (Example 3's octant slid up the notch's edge, where nothing overlaps). Where a vertex
  //    or edge does enter B, a face of one crosses the other, and that pair, with the face's normal,
  //    measures it (or the sampled depth does);
  //  - a solution pinned on a bounding element of either element (a face's edge or corner, an edge's
  //    end; onBoundaryOf): by Def. 3.1 the point is that element's, whose own pair measures any overlap
  //    there. Its gap along this pair's normal is no depth: a face's corner lying on B's edge, 1.26
  //    below B's vertex on A's edge, reads as 1.26 deep (the same octant, higher up).
  bool onBoundaryOf(const ElementRef& ea, const ElementRef& eb, const PairSolution& sol) const {
    auto onBounding = [&](bool ofA, const ElementRef& e, const Vec3& q) {
      for (const ElementRef& b : (ofA ? m.a() : m.b()).boundingElements(e))
        if (onElement(ofA, b, q, eps)) return true;
      return false;
    };
    return onBounding(true, ea, sol.pa) || onBounding(false, eb, sol.pb);
  }

  // Two edges touching with (nearly) parallel tangents: their common normal, the cross product of the
  // tangents, is no contact normal there; it points anywhere (Example 1's lens rim tangent to the
  // dish's rim: 3e-6 apart, it pointed outside both edges' cones, and the touch read as the two caps
  // touching B's rim at one point). Any direction normal to the tangent and in both cones is one: the
  // cones' bounding normals and their bisectors are tried, and *n gets the first both cones admit.
  // Only where the points coincide within eps, so that the normal decides no gap's sign, and away
  // from both edges' end vertices: a point there is the vertex's (Def. 3.1), whose own pair decides
  // (Example 3's arc eA4 ending at vA2 beside B's vertex vB3 read as eA4-P-eB3 without this). A closed
  // edge's seam is no end: it has no vertex, and its parameter wraps round there (samples/cylinder_rims).
  bool tangentEdgesNormal(const Feature& fa, const Feature& fb, const PairSolution& sol, const LocalCone& ca,
                          const LocalCone& cb, Vec3& n) const {
    if (fa.element().kind != ElementKind::Edge || fb.element().kind != ElementKind::Edge) return false;
    if ((sol.pa - sol.pb).norm() > eps || onBoundaryOf(fa.element(), fb.element(), sol)) return false;
    const Vec3 ta = fa.eval(sol.xa.data(), false).d[0].normalized(), tb = fb.eval(sol.xb.data(), false).d[0].normalized();
    if (ta.cross(tb).norm() > kTangentEdgesSine) return false;
    std::vector<Vec3> tries(cb.faceNormals);
    for (const Vec3& na : ca.faceNormals) tries.push_back(-na);
    const size_t bounding = tries.size();
    for (size_t i = 0; i < bounding; ++i)
      for (size_t j = i + 1; j < bounding; ++j)
        if ((tries[i] + tries[j]).norm() > 1e-9) tries.push_back((tries[i] + tries[j]).normalized());
    for (const Vec3& d : tries)
      if (conesCompatible(ca, cb, d, 1e-6)) {
        n = d;
        return true;
      }
    return false;
  }

  // The end of a line contact at parameter t along dir from c0, found within eps of both elements, so
  // up to eps past the end of one (a cube's edge on a slab read 0.500284 for its end at 0.5): pulled
  // back to where the elements end, the parameter of each one's nearest point (an edge's end vertex, a
  // face's side). A pull of more than 2 eps would be a projection gone astray, not the end: ignored.
  double exactEnd(const ElementRef& ea, const ElementRef& eb, const Vec3& c0, const Vec3& dir, double t) const {
    const Vec3 q = c0 + t * dir;
    double end = t;
    for (const bool ofA : {true, false}) {
      const ElementRef& e = ofA ? ea : eb;
      if (e.kind == ElementKind::Vertex) continue;
      const Vec3 foot = project(ofA, e, q).foot;
      const double te = ((ofA ? Vec3(pose * foot) : foot) - c0).dot(dir);
      if (te < end && te >= t - 2 * eps) end = te;
    }
    return std::max(0.0, end);
  }

  // Follows the line through c along d while it stays on both elements and within eps: true when the
  // contact runs all the way to the elements' ends (a line contact) and is longer than shortest
  // (1e-3 L unless given), with the segment's ends.
  bool followLine(const Candidate& c, const Vec3& d, Vec3& end0, Vec3& end1, double shortest = -1) const {
    const Vec3 c0 = 0.5 * (c.sol.pa + c.sol.pb);
    const double step = 0.01 * L;
    const ElementRef ea = c.fa.element(), eb = c.fb.element();
    auto onBoth = [&](const Vec3& q) { return onElement(true, ea, q, eps) && onElement(false, eb, q, eps); };
    Vec3 ends[2];
    for (int sgn = 0; sgn < 2; ++sgn) {
      const Vec3 dir = sgn ? Vec3(-d) : d;
      double t = 0;
      for (;;) {
        const double tn = t + step;
        const Vec3 q = c0 + tn * dir;
        if (!onBoth(q)) {
          // Off an element: a genuine end if the elements are still within eps up to here.
          double lo = t, hi = tn;
          for (int it = 0; it < 40; ++it) {
            const double mid = 0.5 * (lo + hi);
            (onBoth(c0 + mid * dir) ? lo : hi) = mid;
          }
          ends[sgn] = c0 + exactEnd(ea, eb, c0, dir, lo) * dir;
          break;
        }
        t = tn;
        if (t > 2 * L) return false;
      }
    }
    end0 = ends[0], end1 = ends[1];
    return (end1 - end0).norm() > (shortest < 0 ? 1e-3 * L : shortest);
  }

  // The ends of c's line region along d: followed to the elements' ends (followLine), and where the
  // rulings are only nearly parallel, ending where an element ends. A straight edge's pair with a
  // planar face reaches a line only with the edge in the plane (the pair solve's tangent to 1e-6,
  // or two of its points within eps): the stretch is the edge lying on the face, a line however
  // short, once longer than a point region's tolerance (withinRegion's). The prism's edge in the
  // drum's disc, over its rim by 0.0066 (just under 1e-3 L), read as its vertex on the disc and its
  // crossing of the rim, two PCs of one region. Elsewhere a stretch within eps but shorter than
  // 1e-3 L is a point's.
  bool lineRegion(const Candidate& c, const Vec3& d, bool parallel, Vec3& e0, Vec3& e1) const {
    const double shortest = edgeAndPlanarFace(c.fa.element(), c.fb.element()) ? pointTolerance() : -1;
    return followLine(c, d, e0, e1, shortest) && (parallel || endsAtElementEnds(c, e0, e1));
  }

  // A straight line in the plane of a planar face, tangent to the face's curved rim from outside (a
  // straight edge beside a disc, in its plane): within eps of the face over 2 sqrt(2 r eps), 0.034
  // for the unit disc, yet it meets the face only at the tangent point, which is the rim's (its own
  // pair's point contact). No line of the face: the stretch's quarter points lie off the face
  // (beyond a tenth of eps) against a curved bounding edge. A chord across the disc cutting deeper
  // than a third of eps has them inside: a line.
  bool besideACurvedRim(const Candidate& c, const Vec3& e0, const Vec3& e1) const {
    for (const bool ofA : {true, false}) {
      const ElementRef e = ofA ? c.fa.element() : c.fb.element();
      const Object& o = ofA ? m.a() : m.b();
      if (e.kind != ElementKind::Face || !o.faces[e.index].planar) continue;
      const std::vector<ElementRef> bounds = o.boundingElements(e);
      auto offAgainstCurvedRim = [&](const Vec3& q) {
        const bool againstCurvedRim = std::any_of(bounds.begin(), bounds.end(), [&](const ElementRef& b) {
          return b.kind == ElementKind::Edge && !o.edges[b.index].straight && onElement(ofA, b, q, 2 * eps);
        });
        return againstCurvedRim && project(ofA, e, q).distance > 0.1 * eps;
      };
      if (offAgainstCurvedRim(e0 + 0.25 * (e1 - e0)) && offAgainstCurvedRim(e0 + 0.75 * (e1 - e0))) return true;
    }
    return false;
  }

  // The line direction two ruled elements could share at the contact, or zero. *exactly says whether
  // their rulings are parallel (to 1e-9 in the cosine) or only nearly (kNearlyParallelRulingsSine).
  Vec3 lineDirection(const Candidate& c, bool* exactly = nullptr) const {
    if (exactly) *exactly = true;
    Vec3 dirs[2];
    bool planar[2] = {false, false};
    const Feature* fs[2] = {&c.fa, &c.fb};
    const double* xs[2] = {c.sol.xa.data(), c.sol.xb.data()};
    for (int k = 0; k < 2; ++k) {
      const Feature& f = *fs[k];
      const ElementRef e = f.element();
      const Object& o = f.object();
      dirs[k] = Vec3::Zero();
      if (e.kind == ElementKind::Edge) {
        if (!o.edges[e.index].straight) return Vec3::Zero();
        dirs[k] = f.eval(xs[k]).d[0].normalized();
      } else if (e.kind == ElementKind::Face) {
        if (o.faces[e.index].planar) {
          planar[k] = true;
          continue;
        }
        const int r = m.rulings(k == 0)[f.patch()];
        if (r == 0) return Vec3::Zero();
        dirs[k] = f.eval(xs[k]).d[r == 1 ? 1 : 0].normalized();
      } else {
        return Vec3::Zero();
      }
    }
    if (planar[0] && planar[1]) return Vec3::Zero();
    if (planar[0]) return dirs[1];
    if (planar[1]) return dirs[0];
    if (std::abs(dirs[0].dot(dirs[1])) > 1 - 1e-9) return dirs[0];
    if (!exactly || dirs[0].cross(dirs[1]).norm() >= kNearlyParallelRulingsSine) return Vec3::Zero();
    *exactly = false;
    return dirs[0];
  }

  // Both ends of a followed line lie where one of the two elements ends (on one of its bounding
  // elements within a few eps; followLine pulls an end back there): the line within eps all along the
  // elements' common stretch, not a stretch of a crossing pair's gap that stays below eps near the
  // point of contact and rises past it further on.
  bool endsAtElementEnds(const Candidate& c, const Vec3& end0, const Vec3& end1) const {
    auto atAnEnd = [&](const Vec3& q) {
      for (const bool ofA : {true, false}) {
        const ElementRef e = ofA ? c.fa.element() : c.fb.element();
        for (const ElementRef& b : (ofA ? m.a() : m.b()).boundingElements(e))
          if (onElement(ofA, b, q, 4 * eps)) return true;
      }
      return false;
    };
    return atAnEnd(end0) && atAnEnd(end1);
  }

  // The known points with their centroid and the points halfway from it to each, those of these
  // inner points that lie on both faces of c, when the known points span more than 20 eps every way
  // and some inner point does; none otherwise. A curved edge's points along the other face span
  // only its sagitta, and a sliver of overlap a few eps wide is the edge's reading within the
  // tolerance: Example 3's octant lying flush beside the notch's rim, its edge along the rim's arc,
  // spans 0.0014 (6.7 eps) at state 544 and 0.0024 (11.7 eps) at state 1143, and keeps reading as
  // the curved edge's plane contact.
  std::vector<Vec3> overlapBetween(const Candidate& c, const std::vector<Vec3>& known) const {
    if (known.size() < 3 || width(convexOutline(known, c.sol.normal), c.sol.normal) < 20 * eps) return {};
    const Vec3 centre = centroid(known);
    std::vector<Vec3> inner;
    auto onBoth = [&](const Vec3& q) { return onElement(true, c.fa.element(), q, eps) && onElement(false, c.fb.element(), q, eps); };
    if (onBoth(centre)) inner.push_back(centre);
    for (const Vec3& q : known)
      if (onBoth(0.5 * (centre + q))) inner.push_back(0.5 * (centre + q));
    if (inner.empty()) return {};
    inner.insert(inner.end(), known.begin(), known.end());
    return inner;
  }

  // A planar face's plane in B's frame (A's posed): n . x = off.
  struct FacePlane {
    Vec3 n;
    double off;
  };
  FacePlane planeOf(bool ofA, int f) const {
    const Face& F = (ofA ? m.a() : m.b()).faces[size_t(f)];
    if (!ofA) return {F.planeNormal, F.planeOffset};
    const Vec3 n = pose.linear() * F.planeNormal;
    return {n, F.planeOffset + n.dot(pose.translation())};
  }

  // The largest distance between two of the points.
  static double extentOf(const std::vector<Vec3>& points) {
    double extent = 0;
    for (const Vec3& p : points)
      for (const Vec3& q : points) extent = std::max(extent, (p - q).norm());
    return extent;
  }

  // Points of a planar face of one object that lie on a planar face of the other, as an outline.
  // Known points on both faces' boundaries (the regions of elements bounding the two faces) outline
  // an overlap too small for the faces' samples, used only when the samples outline none. They
  // count only when points between them lie on both faces too: a curved edge of one face lying in
  // the other's plane just outside it touches the other along the curve alone, an outline with area
  // but none inside. knownPoints() gives them, called only then (it walks every region found). No
  // sample lies in such an overlap to tell a tilted face from a flush one, so the faces' tilt across
  // its whole extent must stay within eps.
  template <class KnownPoints>
  std::vector<Vec3> planeOverlap(const Candidate& c, KnownPoints knownPoints) const {
    std::vector<Vec3> outline = sampledOverlap(c);
    if (outline.size() >= 3 && area(outline, c.sol.normal) >= 1e-6 * L * L) return outline;
    std::vector<Vec3> inside = overlapBetween(c, knownPoints());
    if (inside.empty()) return outline;
    inside.insert(inside.end(), outline.begin(), outline.end());
    const Vec3 nA = planeOf(true, c.fa.element().index).n;
    if (nA.cross(c.sol.normal).norm() * extentOf(inside) > eps) return outline;  // sol.normal: B's plane's normal
    return convexOutline(inside, c.sol.normal);
  }

  // The outline of the faces' samples that lie on the other face.
  std::vector<Vec3> sampledOverlap(const Candidate& c) const {
    std::vector<Vec3> inside;
    const ElementRef ea = c.fa.element(), eb = c.fb.element();
    // Only samples inside the other face's bounding box can lie on it.
    Vec3 loA = Vec3::Constant(1e300), hiA = Vec3::Constant(-1e300), loB = loA, hiB = hiA;
    std::vector<Vec3> fromA;
    for (const SurfaceSample& s : m.samples(true))
      if (m.a().patchFace[s.patch] == ea.index) {
        const Vec3 q = pose * s.p;
        fromA.push_back(q);
        loA = loA.cwiseMin(q), hiA = hiA.cwiseMax(q);
      }
    std::vector<Vec3> fromB;
    for (const SurfaceSample& s : m.samples(false))
      if (m.b().patchFace[s.patch] == eb.index) fromB.push_back(s.p), loB = loB.cwiseMin(s.p), hiB = hiB.cwiseMax(s.p);
    const Vec3 pad = Vec3::Constant(2 * m.candidateRadius());
    auto inBox = [&](const Vec3& q, const Vec3& lo, const Vec3& hi) {
      return (q.array() >= (lo - pad).array()).all() && (q.array() <= (hi + pad).array()).all();
    };
    // A few hundred points decide "has area" and outline it well enough.
    const size_t strideA = std::max<size_t>(1, fromA.size() / 200);
    for (size_t i = 0; i < fromA.size(); i += strideA)
      if (inBox(fromA[i], loB, hiB) && onElement(false, eb, fromA[i], eps)) inside.push_back(fromA[i]);
    std::vector<Vec3> nearB;
    for (const Vec3& q : fromB)
      if (inBox(q, loA, hiA)) nearB.push_back(q);
    const size_t strideNB = std::max<size_t>(1, nearB.size() / 200);
    for (size_t i = 0; i < nearB.size(); i += strideNB)
      if (onElement(true, ea, nearB[i], eps)) inside.push_back(nearB[i]);
    return convexOutline(inside, c.sol.normal);
  }

  // The outline of flush planar faces' overlap, its corners exact: each face's boundary points that
  // lie on the other face and the points where the boundaries cross; the outline found when they
  // outline none wider than eps (an overlap narrower than the boundary's sample spacing). The faces' interior
  // samples fall short of the overlap's corners by up to a sample spacing and stand up to eps past
  // its sides (the unit cube face down, turned by 0.785 and hanging over the slab's edge, covered
  // 0.977 of the overlap).
  std::vector<Vec3> withBoundaryCorners(const Candidate& c, const std::vector<Vec3>& outline) const {
    std::vector<Vec3> corners;
    boundaryPointsOn(true, c.fa.element(), c.fb.element(), corners);
    boundaryPointsOn(false, c.fb.element(), c.fa.element(), corners);
    std::vector<Vec3> hull = convexOutline(std::move(corners), c.sol.normal), exact;
    // A crossing found on both faces' boundaries comes twice, a hair apart.
    for (const Vec3& q : hull)
      if (exact.empty() || ((q - exact.back()).norm() > 1e-5 * L && (q - exact.front()).norm() > 1e-5 * L))
        exact.push_back(q);
    return exact.size() >= 3 && width(exact, c.sol.normal) > eps ? exact : outline;
  }

  // Appends the points of face's bounding edges (B frame) within eps of other's plane whose foot
  // there lies on other (of the other object, to a hair): samples along each edge piece, and between
  // a sample on it and the next off it, the crossing of other's boundary, by bisection.
  void boundaryPointsOn(bool ofA, const ElementRef& face, const ElementRef& other, std::vector<Vec3>& out) const {
    const Object& o = ofA ? m.a() : m.b();
    const FacePlane plane = planeOf(!ofA, other.index);
    const Vec3 n = plane.n;
    const double off = plane.off;
    Vec3 lo, hi;
    faceBox(!ofA, other.index, lo, hi);
    const Vec3 pad = Vec3::Constant(eps);
    auto isOn = [&](const Vec3& q) {
      const double d = n.dot(q) - off;
      const Vec3 foot = q - d * n;
      return std::abs(d) <= eps && (foot.array() >= (lo - pad).array()).all() &&
             (foot.array() <= (hi + pad).array()).all() && onElement(!ofA, other, foot, 1e-7 * L);
    };
    for (const ElementRef& e : o.boundingElements(face)) {
      if (e.kind != ElementKind::Edge) continue;
      const Edge& edge = o.edges[size_t(e.index)];
      const int steps = edge.straight ? 8 : 32;
      for (int k = 0; k < int(edge.pieces.size()); ++k) {
        const Feature piece = Feature::edgePiece(o, e.index, k, ofA ? pose : Pose::Identity());
        const Interval range = piece.range(0);
        double t0 = range.lo;
        bool on0 = isOn(piece.point(&t0));
        if (on0) out.push_back(piece.point(&t0));
        for (int i = 1; i <= steps; ++i) {
          const double t1 = range.lo + range.length() * i / steps;
          const Vec3 q1 = piece.point(&t1);
          const bool on1 = isOn(q1);
          if (on1) out.push_back(q1);
          if (on1 != on0) out.push_back(crossing(piece, on0 ? t0 : t1, on0 ? t1 : t0, isOn));
          t0 = t1, on0 = on1;
        }
      }
    }
  }

  // The point of an edge piece where it leaves a region: between the parameter tOn (on it) and tOff
  // (off it), halved to a millionth of the step.
  template <class IsOn>
  static Vec3 crossing(const Feature& piece, double tOn, double tOff, IsOn isOn) {
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (tOn + tOff);
      (isOn(piece.point(&mid)) ? tOn : tOff) = mid;
    }
    return piece.point(&tOn);
  }

  // Visits samples along a planar curved edge (B frame), each piece from end to end, until visit
  // returns false; a closed edge of one piece ends where it starts, so that point once. False when
  // stopped early.
  template <class Visit>
  static bool forEachEdgeSample(const Feature& fe, Visit visit) {
    const Edge& edge = fe.object().edges[fe.element().index];
    for (int k = 0; k < int(edge.pieces.size()); ++k) {
      const Feature piece = Feature::edgePiece(fe.object(), fe.element().index, k, fe.pose());
      const int last = edge.closed && edge.pieces.size() == 1 ? 63 : 64;
      for (int i = 0; i <= last; ++i) {
        const double t = piece.range(0).lo + piece.range(0).length() * i / 64;
        if (!visit(piece.point(&t))) return false;
      }
    }
    return true;
  }

  // The points of a planar curved edge of one object on the planar face of the other, when the whole
  // edge lies in the face's plane (the paper's Fig. 7b); none otherwise. A planar curve that is no
  // line lies in a plane only if its own plane is that plane: tipped ever so little, it touches at
  // one point (a point contact), even where a stretch of it stays within eps of the plane. The first
  // sample off the plane ends the walk (the usual case: an edge touching at a point).
  // In the plane, the edge must pass inside the face (a sample whose nearest point of the face is not
  // pinned on its boundary): a disc inscribed in a square hole in the face's plane, its rim tangent
  // to the hole's sides, meets the face only at the tangent points, which are the rim's point
  // contacts with those sides' edges.
  std::vector<Vec3> edgeInPlane(const Candidate& c) const {
    const bool edgeOfA = c.fa.element().kind == ElementKind::Edge;
    const Feature& fe = edgeOfA ? c.fa : c.fb;
    const Feature& ff = edgeOfA ? c.fb : c.fa;
    const Vec3 n = ff.faceNormal(edgeOfA ? c.sol.xb.data() : c.sol.xa.data());
    const Vec3 p = edgeOfA ? c.sol.pb : c.sol.pa;
    std::vector<Vec3> on;
    bool inside = false;
    const bool inPlane = forEachEdgeSample(fe, [&](const Vec3& q) {
      if (std::abs((q - p).dot(n)) > eps) return false;
      if (onElement(!edgeOfA, ff.element(), q, eps)) {
        on.push_back(q);
        inside = inside || !project(!edgeOfA, ff.element(), q).onBoundary;
      }
      return true;
    });
    if (!inPlane || !inside) on.clear();
    return on;
  }

  static std::vector<Vec3> convexOutline(std::vector<Vec3> pts, const Vec3& n) {
    if (pts.size() < 3) return {};
    const Vec3 ex = n.unitOrthogonal(), ey = n.cross(ex);
    std::sort(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
      return a.dot(ex) < b.dot(ex) || (a.dot(ex) == b.dot(ex) && a.dot(ey) < b.dot(ey));
    });
    auto cross = [&](const Vec3& o, const Vec3& a, const Vec3& b) {
      return (a - o).dot(ex) * (b - o).dot(ey) - (a - o).dot(ey) * (b - o).dot(ex);
    };
    std::vector<Vec3> hull(2 * pts.size());
    size_t k = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
      hull[k++] = pts[i];
    }
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
      hull[k++] = pts[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    return hull;
  }

  // A convex outline's least width: over its sides, the farthest corner from the side's line.
  static double width(const std::vector<Vec3>& hull, const Vec3& n) {
    if (hull.size() < 3) return 0;
    double least = 1e300;
    for (size_t i = 0; i < hull.size(); ++i) {
      const Vec3 side = hull[(i + 1) % hull.size()] - hull[i];
      const Vec3 across = n.cross(side).normalized();
      double far = 0;
      for (const Vec3& q : hull) far = std::max(far, std::abs((q - hull[i]).dot(across)));
      least = std::min(least, far);
    }
    return least;
  }

  static double area(const std::vector<Vec3>& poly, const Vec3& n) {
    double a = 0;
    for (size_t i = 0; i + 2 < poly.size() + 1 && poly.size() >= 3; ++i) {
      if (i + 1 >= poly.size()) break;
      a += (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]).dot(n);
    }
    return 0.5 * std::abs(a);
  }

  // Two edges touching at the candidate's point cross there (e-e-cross) unless their tangents are
  // parallel (e-e-touch); any other pair is no edge-edge contact.
  static bool edgesCross(const Candidate& c) {
    if (c.fa.element().kind != ElementKind::Edge || c.fb.element().kind != ElementKind::Edge) return false;
    const Vec3 ta = c.fa.eval(c.sol.xa.data()).d[0].normalized(), tb = c.fb.eval(c.sol.xb.data()).d[0].normalized();
    return ta.cross(tb).norm() > 1e-6;
  }

  // P, L or PL, and the region; false when the stationary point stands for no region of its own.
  bool classify(Candidate& c) const {
    const ElementRef ea = c.fa.element(), eb = c.fb.element();
    const Object& A = m.a();
    const Object& B = m.b();
    const Vec3 mid = 0.5 * (c.sol.pa + c.sol.pb);
    c.points = {mid};
    c.type = ContactType::Point;
    c.regionDim = 0;
    c.cross = edgesCross(c);
    if (ea.kind == ElementKind::Vertex || eb.kind == ElementKind::Vertex) return true;
    const bool planarA = ea.kind == ElementKind::Face && A.faces[ea.index].planar;
    const bool planarB = eb.kind == ElementKind::Face && B.faces[eb.index].planar;
    if (planarA && planarB) {
      const std::vector<Vec3> outline = sampledOverlap(c);
      if (outline.size() < 3 || area(outline, c.sol.normal) < 1e-6 * L * L) return false;
      c.type = ContactType::Plane, c.regionDim = 2, c.points = withBoundaryCorners(c, outline);
      return true;
    }
    const bool curvedEdgeA = ea.kind == ElementKind::Edge && !A.edges[ea.index].straight;
    const bool curvedEdgeB = eb.kind == ElementKind::Edge && !B.edges[eb.index].straight;
    if ((curvedEdgeA && planarB) || (curvedEdgeB && planarA)) {
      const Object& eo = curvedEdgeA ? A : B;
      const int ei = curvedEdgeA ? ea.index : eb.index;
      if (eo.edges[ei].planarCurve) {
        const std::vector<Vec3> on = edgeInPlane(c);
        if (on.size() >= 2) {
          c.type = ContactType::Plane, c.regionDim = 2, c.points = on;
          return true;
        }
      }
      return true;
    }
    bool parallel = true;
    const Vec3 d = lineDirection(c, &parallel);
    if (!d.isZero()) {
      Vec3 e0, e1;
      if (lineRegion(c, d, parallel, e0, e1)) {
        if (besideACurvedRim(c, e0, e1)) return false;
        c.type = ContactType::Line, c.regionDim = 1, c.points = {e0, e1};
        c.skewLine = !parallel;
        return true;
      }
      // A straight edge and a plane meet in a line or not at all (App. A): the point is a vertex's.
      if ((ea.kind == ElementKind::Edge && planarB) || (eb.kind == ElementKind::Edge && planarA)) return false;
    }
    return true;
  }

  // A straight edge or a ruled face of one object lying within eps of a planar face or a straight
  // edge of the other all along a line, though tilted too much for their pair solve (which needs
  // the tangent in the plane to 1e-6): its ends read as their own point contacts. The cube's edge
  // tipped by 5e-5 along its length read as its two end vertices, the cylinder's bottom line as its
  // two rims' points. Two such point contacts of elements bounding one line element (a pointTolerance
  // or more apart) make the pair a line-contact candidate,
  // followed as an exact line contact is (followLine); when the line holds both points, they are
  // absorbed by it as at an exact line contact. A pair is tried again with other points where it
  // failed: the prism's bottom edge lying on the corner's top across the notch's mouth, from the
  // block's corner vB11 to the notch's far side, failed between its crossings of the mouth's two
  // rims (the line over the mouth is on no face) and was not tried between vB11 and the nearer rim.
  void addLinesWithinEps(std::vector<Candidate>& typed) const {
    const size_t n = typed.size();
    std::vector<Candidate> found;
    auto foundHolding = [&](const ElementRef& ea, const ElementRef& eb, const Vec3& q1, const Vec3& q2) {
      for (const Candidate& l : found)
        if (l.fa.element() == ea && l.fb.element() == eb && withinRegion(l, q1) && withinRegion(l, q2)) return true;
      return false;
    };
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        const Candidate& c1 = typed[i];
        const Candidate& c2 = typed[j];
        if (c1.regionDim != 0 || c2.regionDim != 0 || (c1.points[0] - c2.points[0]).norm() < pointTolerance()) continue;
        if (inOneLineRegion(typed, c1.points[0], c2.points[0])) continue;
        for (int lineOnA = 0; lineOnA < 2; ++lineOnA) {
          const Object& lo = lineOnA ? m.a() : m.b();
          const Object& po = lineOnA ? m.b() : m.a();
          const ElementRef l1 = lineOnA ? c1.fa.element() : c1.fb.element(), l2 = lineOnA ? c2.fa.element() : c2.fb.element();
          const ElementRef p1 = lineOnA ? c1.fb.element() : c1.fa.element(), p2 = lineOnA ? c2.fb.element() : c2.fa.element();
          for (const ElementRef& x : lineElementsHolding(lo, l1, l2))
            for (const ElementRef& y : supportsHolding(!lineOnA, p1, p2, c1.points[0], c2.points[0])) {
              const ElementRef ea = lineOnA ? x : y, eb = lineOnA ? y : x;
              if (hasRegion(typed, ea, eb) || foundHolding(ea, eb, c1.points[0], c2.points[0])) continue;
              Candidate line;
              if (lineWithinEps(ea, eb, c1.points[0], c2.points[0], line)) found.push_back(line);
            }
        }
      }
    typed.insert(typed.end(), found.begin(), found.end());  // after the loops: c1, c2 refer into typed
  }

  // Makes edge or face e of A (ofA) or B the candidate's element on that side, at its point nearest q
  // (B frame); false, leaving c as it was, when q is farther than eps from e.
  bool moveOnto(Candidate& c, bool ofA, const ElementRef& e, const Vec3& q) const {
    Feature f;
    std::array<double, 2> x{};
    Vec3 foot;
    if (!featureAt(ofA, e, q, f, x, foot)) return false;
    (ofA ? c.fa : c.fb) = f;
    (ofA ? c.sol.xa : c.sol.xb) = x;
    (ofA ? c.sol.pa : c.sol.pb) = foot;
    return true;
  }

  // A line region of a face lying all along one of the face's straight bounding edges is that
  // edge's (Def. 3.1, elements taken open: the face's interior touches nothing). The cube's edge
  // lying along the slab's edge, its bisector between the slab's two faces, read as the cube's face
  // along the slab's edge (fA0-L-eB0) and the cube's edge on the slab's side (eA0-L-fB4): both lie on
  // the edges' e-e-touch line, eA0-L-eB0, whose own pair solve stalls at an end vertex (the pair's
  // gap is the same all along) and never becomes a candidate.
  void lineOntoBoundingEdges(Candidate& c) const {
    if (c.regionDim != 1) return;
    const Vec3 mid = 0.5 * (c.points[0] + c.points[1]);
    for (const bool ofA : {true, false}) {
      const ElementRef e = ofA ? c.fa.element() : c.fb.element();
      if (e.kind != ElementKind::Face) continue;
      const Object& o = ofA ? m.a() : m.b();
      for (const ElementRef& b : o.boundingElements(e)) {
        if (b.kind != ElementKind::Edge || !o.edges[b.index].straight) continue;
        // Both ends on the edge, and its middle (moveOnto projects the middle and checks it within eps).
        if (!onElement(ofA, b, c.points[0], eps) || !onElement(ofA, b, c.points[1], eps)) continue;
        if (moveOnto(c, ofA, b, mid)) break;
      }
    }
    if (c.fa.element().kind == ElementKind::Edge && c.fb.element().kind == ElementKind::Edge) c.cross = false;
  }

  // A point contact on a bounding element of its element (a face's edge or corner, an edge's end
  // vertex, within eps) is that bounding element's (Def. 3.1: elements are taken open, so the face's
  // interior touches nothing there). With the cube's edge along the slab's edge, the cube's two edges
  // ending there crossed the slab's edge at the line contact's ends (eA1-P-eB0 beside eA0-L-eB0); as
  // the vertices', the line absorbs them. Example 3's octant edge through the notch's corner vertex
  // read as crossing an edge that ends there (eA5-P-eB5 at vB1); it is the edge on the vertex.
  void pointOntoBoundingElements(Candidate& c) const {
    if (c.regionDim != 0) return;
    for (const bool ofA : {true, false}) {
      const Object& o = ofA ? m.a() : m.b();
      const Pose& at = ofA ? pose : Pose::Identity();
      for (bool moved = true; moved;) {
        moved = false;
        const Vec3 q = ofA ? c.sol.pa : c.sol.pb;
        for (const ElementRef& b : o.boundingElements(ofA ? c.fa.element() : c.fb.element())) {
          if (b.kind == ElementKind::Vertex) {
            if ((at * o.vertices[b.index].position - q).norm() > eps) continue;
            (ofA ? c.fa : c.fb) = Feature::vertex(o, b.index, at);
          } else if (!moveOnto(c, ofA, b, q)) {
            continue;
          }
          moved = c.movedToBounding = true;
          break;
        }
      }
    }
    c.cross = edgesCross(c);
  }

  // Both points already in one line region found: that line is the contact of the two.
  bool inOneLineRegion(const std::vector<Candidate>& typed, const Vec3& q1, const Vec3& q2) const {
    for (const Candidate& t : typed)
      if (t.regionDim == 1 && withinRegion(t, q1) && withinRegion(t, q2)) return true;
    return false;
  }

  // Straight edges and ruled (not planar) faces of o whose closure holds both elements.
  std::vector<ElementRef> lineElementsHolding(const Object& o, const ElementRef& e1, const ElementRef& e2) const {
    std::vector<ElementRef> out;
    for (int k = 0; k < int(o.edges.size()); ++k)
      if (o.edges[k].straight && related(o, {ElementKind::Edge, k}, e1) && related(o, {ElementKind::Edge, k}, e2))
        out.push_back({ElementKind::Edge, k});
    for (int f = 0; f < int(o.faces.size()); ++f)
      if (o.faces[f].ruled && !o.faces[f].planar && related(o, {ElementKind::Face, f}, e1) && related(o, {ElementKind::Face, f}, e2))
        out.push_back({ElementKind::Face, f});
    return out;
  }

  // Elements of A (ofA) or B that a line of the other object through q1 (on e1) and q2 (on e2) can
  // lie along: planar faces whose closure holds e1 and e2, and straight edges beside both elements
  // (bounding them or bounded by them) within eps of both points. The cone lying along the slab's
  // edge eB1, tilted by 5e-5 about the normal across its ruling, read as its apex and its rim on the
  // edge, {(eA0-P-eB1,1),(vA0-P-eB1,1)}, and the cube's edge along it, its far end 1e-4 off, as its
  // two end vertices on the edge: two points of one straight edge hold the ruling or the edge
  // between them, CFs no configuration has.
  std::vector<ElementRef> supportsHolding(bool ofA, const ElementRef& e1, const ElementRef& e2, const Vec3& q1, const Vec3& q2) const {
    const Object& o = ofA ? m.a() : m.b();
    std::vector<ElementRef> out;
    for (int f : planarFacesHolding(o, e1))
      if (related(o, {ElementKind::Face, f}, e2)) out.push_back({ElementKind::Face, f});
    for (int k = 0; k < int(o.edges.size()); ++k) {
      const ElementRef edge{ElementKind::Edge, k};
      if (o.edges[k].straight && nested(o, edge, e1) && nested(o, edge, e2) && onElement(ofA, edge, q1, eps) && onElement(ofA, edge, q2, eps))
        out.push_back(edge);
    }
    return out;
  }

  static bool hasRegion(const std::vector<Candidate>& typed, const ElementRef& ea, const ElementRef& eb) {
    for (const Candidate& t : typed)
      if (t.regionDim > 0 && t.fa.element() == ea && t.fb.element() == eb) return true;
    return false;
  }

  // The feature of element e (A's posed, B's as is) at its point nearest q (B frame), with its
  // parameters; false when q is farther than eps from it.
  bool featureAt(bool ofA, const ElementRef& e, const Vec3& q, Feature& f, std::array<double, 2>& x, Vec3& foot) const {
    Projection pr;
    if (!featureNear(ofA, e, q, f, x, &pr) || pr.distance > eps) return false;
    foot = ofA ? Vec3(pose * pr.foot) : pr.foot;
    return true;
  }

  // The line contact of ea and eb through the middle of q1 and q2, when there is one holding both.
  bool lineWithinEps(const ElementRef& ea, const ElementRef& eb, const Vec3& q1, const Vec3& q2, Candidate& out) const {
    const Vec3 mid = 0.5 * (q1 + q2);
    Feature fa, fb;
    PairSolution sol;
    if (!featureAt(true, ea, mid, fa, sol.xa, sol.pa) || !featureAt(false, eb, mid, fb, sol.xb, sol.pb)) return false;
    if (ea.kind == ElementKind::Edge && eb.kind == ElementKind::Edge) {
      // Two straight edges along each other (e-e touch): a normal in both edges' cones, as their pair's.
      const LocalCone ca = coneAt(fa, sol.xa.data(), m.stars(true)), cb = coneAt(fb, sol.xb.data(), m.stars(false));
      if (!tangentEdgesNormal(fa, fb, sol, ca, cb, sol.normal)) return false;
    } else {
      sol.normal = eb.kind == ElementKind::Face ? fb.faceNormal(sol.xb.data()) : Vec3(-fa.faceNormal(sol.xa.data()));
    }
    sol.gap = (sol.pa - sol.pb).dot(sol.normal);
    sol.converged = sol.inside = true;
    // A line on a bounding edge of either element is that edge's (Def. 3.1), whose own pair reads it:
    // Example 2's straight edge eA1 along the wall fB1 is eA1-L-fB1, not a line of the faces beside it.
    if (onBoundaryOf(ea, eb, sol)) return false;
    out = Candidate{fa, fb, sol, ContactType::Line, false, {}, 1, false};
    // A ruling along a straight edge, tilted: nearly parallel, its line followed as classify does.
    bool parallel = true;
    const Vec3 d = lineDirection(out, &parallel);
    Vec3 e0, e1;
    if (d.isZero() || std::abs(d.dot((q2 - q1).normalized())) < 1 - 1e-6 || !lineRegion(out, d, parallel, e0, e1)) return false;
    out.points = {e0, e1};
    out.skewLine = !parallel;
    return withinRegion(out, q1) && withinRegion(out, q2);
  }

  // A planar face of A lying within eps of a planar face of B wherever the two overlap, though tilted
  // too much for their pair solve (which needs the normals opposite to 1e-6): its edges or vertices
  // then read as their own contacts (a cube tipped by 5e-5 read as two opposite edges' line contacts,
  // the cone's base disc as its rim's plane contact), while the region of contact, all of it within
  // eps, is the face's (Def. 3.1; the same tolerance that makes an edge's line contact of a face
  // tilted along it). Such a pair of faces becomes one plane-contact candidate; the edges' and
  // vertices' regions inside it are absorbed by it as at an exact plane contact.
  void addFacesWithinEps(std::vector<Candidate>& typed) const {
    std::set<std::pair<int, int>> tried;
    const size_t n = typed.size();
    std::vector<Candidate> found;
    for (size_t i = 0; i < n; ++i) {
      const Candidate& c = typed[i];
      for (int fa : planarFacesHolding(m.a(), c.fa.element()))
        for (int fb : planarFacesHolding(m.b(), c.fb.element())) {
          if (!tried.insert({fa, fb}).second || hasRegion(typed, {ElementKind::Face, fa}, {ElementKind::Face, fb})) continue;
          // One point contact alone is no sign of a face within eps: it takes a line or a second one.
          if (c.regionDim == 0 && countTouching(typed, fa, fb) < 2) continue;
          Candidate face;
          if (facesWithinEps(fa, fb, typed, face)) found.push_back(face);
        }
    }
    typed.insert(typed.end(), found.begin(), found.end());  // after the loop: c refers into typed
  }

  // The points of the regions whose elements bound faces fa (of A) and fb (of B), or are those faces.
  std::vector<Vec3> regionPointsWithin(const std::vector<Candidate>& typed, int fa, int fb) const {
    std::vector<Vec3> out;
    for (const Candidate& t : typed)
      if (related(m.a(), {ElementKind::Face, fa}, t.fa.element()) && related(m.b(), {ElementKind::Face, fb}, t.fb.element()))
        out.insert(out.end(), t.points.begin(), t.points.end());
    return out;
  }

  std::vector<int> planarFacesHolding(const Object& o, const ElementRef& e) const {
    std::vector<int> out;
    for (int f = 0; f < int(o.faces.size()); ++f)
      if (o.faces[f].planar && related(o, {ElementKind::Face, f}, e)) out.push_back(f);
    return out;
  }

  int countTouching(const std::vector<Candidate>& typed, int fa, int fb) const {
    int n = 0;
    for (const Candidate& t : typed)
      n += related(m.a(), {ElementKind::Face, fa}, t.fa.element()) && related(m.b(), {ElementKind::Face, fb}, t.fb.element());
    return n;
  }

  // The box of face f's samples in B's frame (A's posed).
  void faceBox(bool ofA, int f, Vec3& lo, Vec3& hi) const {
    lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int patch : (ofA ? m.a() : m.b()).faces[size_t(f)].patches)
      m.grids(ofA)[size_t(patch)].growPosedBox(ofA ? pose : Pose::Identity(), lo, hi);
  }

  // True, with the plane-contact candidate, when every sample of each face whose foot on the other's
  // plane lies on the other face is within eps of that plane, and the overlap has area. The first
  // sample found farther ends the test: a face tilted by more than a hair rejects at once. typed:
  // the regions found, whose points on the faces' bounding elements outline an overlap too small
  // for the samples (a disc lying over a slab's corner by 0.03 holds none of them, only the two
  // edges' lines).
  bool facesWithinEps(int fa, int fb, const std::vector<Candidate>& typed, Candidate& out) const {
    const FacePlane planeA = planeOf(true, fa), planeB = planeOf(false, fb);
    const Vec3 nA = planeA.n, nB = planeB.n;
    if (nA.dot(nB) > -0.5) return false;
    const double offA = planeA.off, offB = planeB.off;
    // Each face's box (B frame), padded: a foot outside the other's box is on no point of it, and
    // faces whose boxes are apart do not overlap (the usual case: opposite faces far apart, whose
    // samples would each cost a projection).
    Vec3 loA, hiA, loB, hiB;
    faceBox(true, fa, loA, hiA);
    faceBox(false, fb, loB, hiB);
    const Vec3 pad = Vec3::Constant(2 * m.candidateRadius());
    loA -= pad, hiA += pad, loB -= pad, hiB += pad;
    if (((loA.array() > hiB.array()) || (loB.array() > hiA.array())).any()) return false;
    auto inBox = [](const Vec3& q, const Vec3& lo, const Vec3& hi) {
      return (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all();
    };
    // Samples of one face (B frame) over the other face but farther than eps from its plane?
    auto farOver = [&](bool samplesOfA) {
      const int own = samplesOfA ? fa : fb;
      const Vec3& n = samplesOfA ? nB : nA;
      const double off = samplesOfA ? offB : offA;
      const Vec3& lo = samplesOfA ? loB : loA;
      const Vec3& hi = samplesOfA ? hiB : hiA;
      const ElementRef other{ElementKind::Face, samplesOfA ? fb : fa};
      for (const SurfaceSample& smp : m.samples(samplesOfA)) {
        if ((samplesOfA ? m.a() : m.b()).patchFace[smp.patch] != own) continue;
        const Vec3 q = samplesOfA ? Vec3(pose * smp.p) : smp.p;
        const double d = n.dot(q) - off;
        if (std::abs(d) <= eps || !inBox(q - d * n, lo, hi)) continue;
        if (onElement(!samplesOfA, other, q - d * n, eps)) return true;
      }
      return false;
    };
    if (farOver(true) || farOver(false)) return false;
    out = planeCandidate(fa, fb);
    const std::vector<Vec3> outline = planeOverlap(out, [&] { return regionPointsWithin(typed, fa, fb); });
    if (outline.size() < 3 || area(outline, nB) < 1e-6 * L * L) return false;
    placePlaneRegion(out, outline);
    return true;
  }

  // The plane contact of face fa of A with face fb of B, its normal B's plane's, not placed yet.
  Candidate planeCandidate(int fa, int fb) const {
    const int patchA = m.a().faces[size_t(fa)].patches.front(), patchB = m.b().faces[size_t(fb)].patches.front();
    Candidate out{Feature::face(m.a(), patchA, pose), Feature::face(m.b(), patchB, Pose::Identity()), {}, ContactType::Plane, false, {}, 2, false};
    out.sol.normal = m.b().faces[size_t(fb)].planeNormal;
    return out;
  }

  // A plane contact's outline (its corners made exact), and its centre's parameters and points on
  // each face, and the gap there.
  void placePlaneRegion(Candidate& out, const std::vector<Vec3>& outline) const {
    const int fa = out.fa.element().index, fb = out.fb.element().index;
    out.points = withBoundaryCorners(out, outline);
    const Vec3 centre = centroid(outline);
    const Projection onA = projectToFace(m.a(), fa, inv * centre), onB = projectToFace(m.b(), fb, centre);
    if (onA.patch >= 0) out.fa = Feature::face(m.a(), onA.patch, pose), out.sol.xa = {onA.uv.x(), onA.uv.y()};
    if (onB.patch >= 0) out.fb = Feature::face(m.b(), onB.patch, Pose::Identity()), out.sol.xb = {onB.uv.x(), onB.uv.y()};
    out.sol.pa = pose * onA.foot, out.sol.pb = onB.foot;
    out.sol.gap = (out.sol.pa - out.sol.pb).dot(out.sol.normal);
    out.sol.converged = out.sol.inside = true;
  }

  // One element an edge (of A, ea, or of B, eb) and the other a planar face.
  bool edgeAndPlanarFace(const ElementRef& ea, const ElementRef& eb) const {
    const auto planar = [](const Object& o, const ElementRef& e) { return e.kind == ElementKind::Face && o.faces[size_t(e.index)].planar; };
    return (ea.kind == ElementKind::Edge && planar(m.b(), eb)) || (eb.kind == ElementKind::Edge && planar(m.a(), ea));
  }

  // How far a point may lie from a region and be in it; a stretch shorter is a point's region.
  double pointTolerance() const { return std::max(10 * eps, 1e-6 * L); }

  // Is point q (B frame) within region r (its kind of set)?
  bool withinRegion(const Candidate& r, const Vec3& q) const {
    const double tol = pointTolerance();
    if (r.regionDim == 1) {
      const Vec3 a = r.points[0], b = r.points[1];
      const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      return (a + t * (b - a) - q).norm() <= tol;
    }
    if (r.regionDim == 2) {
      if (r.points.size() >= 3 && r.fa.element().kind == ElementKind::Face && r.fb.element().kind == ElementKind::Face)
        return onElement(true, r.fa.element(), q, tol) && onElement(false, r.fb.element(), q, tol);
      for (const Vec3& p : r.points)
        if ((p - q).norm() <= 2 * m.sampleSpacing()) return true;
      return false;
    }
    return (r.points[0] - q).norm() <= tol;
  }

  // Two point contacts of the same element pair in one region: A's element stays within eps of B's
  // all the way from one contact point to the other (the chord between them put back onto A's
  // element, at the 15 inner points of 16 equal steps). A curved edge or face lying almost
  // conformally along B (Example 2's elliptic edge along the dish's circles, where the gap varies by
  // 5e-5 over 0.6 against eps = 2.3e-4) has several stationary points of the gap within eps; the pair
  // touches in one region there, which counts once ("the same pair touching in two separate regions
  // counts twice"). Only where the chord runs close along A's element (within a quarter of its
  // length): across a rim's diameter every rim point is as near its middle, and the point put back
  // there is arbitrary.
  bool joinedWithinEps(const Candidate& x, const Candidate& y) const {
    const ElementRef ea = x.fa.element(), eb = x.fb.element();
    if (ea.kind == ElementKind::Vertex || eb.kind == ElementKind::Vertex) return false;
    std::array<Vec3, kChordSteps - 1> onA;
    if (!chordBackOnA(x, y.sol.pa, onA)) return false;
    for (const Vec3& q : onA)
      if (project(false, eb, q).distance > eps) return false;
    return true;
  }

  // Between the larger pair's contact x and the smaller pair's y, A's element (the chord between
  // them put back onto x's element of A) comes no farther from x's element of B than the higher of
  // the two, nor beyond eps: the higher one lies on the lower one's slope, not on a region of its
  // own. Two contacts with a rise of the gap between them (a lens's cap touching the dish and its
  // rim) are two, however small the rise.
  bool onOneSlope(const Candidate& x, const Candidate& y) const {
    const ElementRef ea = x.fa.element(), eb = x.fb.element();
    if (ea.kind == ElementKind::Vertex || eb.kind == ElementKind::Vertex) return false;
    std::array<Vec3, kChordSteps - 1> onA;
    if (!chordBackOnA(x, y.sol.pa, onA)) return false;
    const double top = std::max(x.sol.gap, y.sol.gap) + 1e-9 * L;  // a hair for the projections' rounding
    if (top > eps) return false;
    for (const Vec3& q : onA)
      if (signedGapTo(eb, q) > top) return false;
    return true;
  }

  // q's distance from B's element eb, negative inside B across a face (the face's outward normal):
  // contacts within eps may overlap B a little, and a slope rises from there.
  double signedGapTo(const ElementRef& eb, const Vec3& q) const {
    const Projection pr = project(false, eb, q);
    if (eb.kind != ElementKind::Face || pr.onBoundary || pr.patch < 0) return pr.distance;
    const bool inside = (q - pr.foot).dot(m.b().patches[size_t(pr.patch)].normal(pr.uv.x(), pr.uv.y())) < 0;
    return inside ? -pr.distance : pr.distance;
  }

  // Two line regions of the same pair that overlap are one: k becomes their union. Seeds along a
  // dome's disc lying against the slab's edge gave [3.0, 3.95], [4.03, 5.0] and [3.0, 5.0] of it,
  // and the widest, sorted last, was inside neither of the others: {(fA1-L-eB3,3)}.
  bool overlappingLinesJoined(Candidate& k, const Candidate& c) const {
    if (k.regionDim != 1 || c.regionDim != 1 || k.fa.element() != c.fa.element() || k.fb.element() != c.fb.element()) return false;
    if (k.points.size() < 2 || c.points.size() < 2 || (k.points[1] - k.points[0]).squaredNorm() <= 0) return false;
    const bool overlap = withinRegion(k, c.points[0]) || withinRegion(k, c.points[1]) || withinRegion(c, k.points[0]) || withinRegion(c, k.points[1]);
    if (!overlap) return false;
    extendLineOver(k, c);
    return true;
  }

  // k's segment stretched along itself over c's points (the two are one line region): to those points,
  // or with onKsLine to their feet on k's line (c lies beside it, within eps).
  static void extendLineOver(Candidate& k, const Candidate& c, bool onKsLine = false) {
    const Vec3 a = k.points[0], d = k.points[1] - k.points[0];
    Vec3 lo = k.points[0], hi = k.points[1];
    double tLo = 0, tHi = 1;
    for (const Vec3& q : c.points) {
      const double t = (q - a).dot(d) / d.squaredNorm();
      const Vec3 at = onKsLine ? Vec3(a + t * d) : q;
      if (t < tLo) tLo = t, lo = at;
      if (t > tHi) tHi = t, hi = at;
    }
    k.points[0] = lo, k.points[1] = hi;
    k.sol.gap = std::min(k.sol.gap, c.sol.gap);
  }

  // A line region of one pair going on past its face's end along that face's own bounding edge (of B,
  // or of A): the cylinder lying on the corner's top along y, its lowest ruling 0.005 past the
  // notch's rim eB2, lies on the top up to the notch and within eps of the rim beyond it. That is
  // one line in the top's closure (Def. 3.1: the largest elements holding all of it), not the top's
  // line and the rim's; 0.0001 past the rim it read so already. k takes c's stretch. Not where c is
  // in a valley (a crease presses on its other face too: valleyNormals).
  bool lineGoesOnAlongItsBoundary(Candidate& k, const Candidate& c) const {
    if (k.regionDim != 1 || c.regionDim != 1 || k.points.size() < 2 || c.points.size() < 2) return false;
    if ((k.points[1] - k.points[0]).squaredNorm() <= 0) return false;
    const bool sameA = k.fa.element() == c.fa.element(), sameB = k.fb.element() == c.fb.element();
    if (sameA == sameB) return false;  // the same pair (overlappingLinesJoined), or two contacts
    const bool inClosure = sameA ? related(m.b(), k.fb.element(), c.fb.element()) : related(m.a(), k.fa.element(), c.fa.element());
    if (!inClosure || !valleyNormals(c).empty()) return false;
    for (const Vec3& q : c.points)
      if (!onElement(true, k.fa.element(), q, eps) || !onElement(false, k.fb.element(), q, eps)) return false;
    // c's end nearer k's segment is joined to it within eps (joinedToRegion).
    const Vec3 near = (nearestOfRegion(k, c.points[0]) - c.points[0]).squaredNorm() <=
                              (nearestOfRegion(k, c.points[1]) - c.points[1]).squaredNorm()
                          ? c.points[0]
                          : c.points[1];
    if (!withinRegion(k, near) && !joinedToRegion(k, near)) return false;
    extendLineOver(k, c, true);
    return true;
  }

  bool samePairJoined(const Candidate& x, const Candidate& y) const {
    return x.fa.element() == y.fa.element() && x.fb.element() == y.fb.element() && joinedWithinEps(x, y);
  }

  // The inner points of the chord from x's contact point on A to q (B frame), cut in kChordSteps
  // equal steps and put back onto x's element of A; false where one lies farther than a quarter of
  // the chord's length from that element (the chord does not run along it).
  static constexpr int kChordSteps = 16;
  bool chordBackOnA(const Candidate& x, const Vec3& q, std::array<Vec3, kChordSteps - 1>& onA) const {
    return chordBackOn(x.fa.element(), x.sol.pa, q, onA);
  }
  // The same for the chord from `from` to `to` (B frame) and any element ea of A.
  bool chordBackOn(const ElementRef& ea, const Vec3& from, const Vec3& to, std::array<Vec3, kChordSteps - 1>& onA) const {
    const double alongA = 0.25 * (to - from).norm();
    for (int k = 1; k < kChordSteps; ++k) {
      const Vec3 chord = from + (to - from) * (double(k) / kChordSteps);
      const Projection back = project(true, ea, chord);
      if (back.distance > alongA) return false;
      onA[size_t(k - 1)] = pose * back.foot;
    }
    return true;
  }

  // A point within eps of a skew line's two elements, joined to the line by a band within eps
  // (joinedToRegion). Two skew rulings' closest points drift sideways along their stretch, so the
  // contacts at its ends (the peg's bottom rim on the wall, its side on the hole's mouth) lie beside
  // the straight line's ends, 0.015 away at a turn of 4e-3 rad, yet in the one region of contact.
  bool inSkewLinesBand(const Candidate& line, const Vec3& q) const {
    return onElement(true, line.fa.element(), q, eps) && onElement(false, line.fb.element(), q, eps) && joinedToRegion(line, q);
  }

  // small is big or lies in big's closure: a face's edges and, through them, its vertices (Def. 2.2).
  bool related(const Object& o, const ElementRef& big, const ElementRef& small) const {
    if (big == small) return true;
    for (const ElementRef& r : o.boundingElements(big))
      if (r == small || (r.kind != ElementKind::Vertex && related(o, r, small))) return true;
    return false;
  }

  // One element is the other or lies in its closure, either way round.
  bool nested(const Object& o, const ElementRef& x, const ElementRef& y) const { return related(o, x, y) || related(o, y, x); }

  bool possible(const Candidate& c) const {
    return topologicallyPossible(m.a(), c.fa.element(), m.b(), c.fb.element(), c.type);
  }

  // A vertex of A or of B is in the contact: a point, its vertex's (Def. 3.1).
  static bool atVertex(const Candidate& c) {
    return c.fa.element().kind == ElementKind::Vertex || c.fb.element().kind == ElementKind::Vertex;
  }

  // A pair App. A rules out can still come within eps: Example 2's straight edge eA1, ending at the
  // vertex vA1 that touches the concave bowl fB0 and nearly tangent to it, stays within eps of the
  // bowl for 0.05 beyond the vertex (a chord's half-length grows as the square root of its depth).
  // That stretch is the vertex's contact, however far it runs from the vertex; read as the edge's
  // own point contact it made a CF that no motion reaches and generate refuses as a seed. Such a
  // reading is dropped where a possible contact of related elements (each the other's bounding
  // element or the same) is there to hold it; alone it stays, the only word of a contact there.
  void dropRuledOutBesideTheirContacts(std::vector<Candidate>& kept) const {
    std::vector<bool> drop(kept.size(), false);
    for (size_t i = 0; i < kept.size(); ++i) {
      if (possible(kept[i])) continue;
      for (size_t j = 0; j < kept.size() && !drop[i]; ++j)
        drop[i] = j != i && possible(kept[j]) && relatedPairs(kept[j], kept[i]);
    }
    eraseFlagged(kept, drop);
  }

  // A stationary point of the gap that is no minimum of it, beside a contact of related elements
  // that it falls to within eps, is part of that contact's region and no contact of its own: a
  // contact is where the gap is least. The peg of samples/peg_in_hole leaning skew on the hole's
  // wall touches it with its bottom rim, and the mouth's rim touches its side; between them the
  // gap along its side is 2 d^2 higher in the middle (d the skew's offset), a saddle, which read as
  // a third contact (fA0-P-fB2) while it was within eps. Falling: along the chord to the other
  // contact, put back onto this one's element of A, the gap never rises above this one's and ends
  // lower (between two separate contacts it rises first). The lowest of such a chain stays.
  void dropSaddlesBesideTheirContacts(std::vector<Candidate>& kept) const {
    std::vector<bool> drop(kept.size(), false);
    for (size_t i = 0; i < kept.size(); ++i) {
      const Candidate& c = kept[i];
      if (c.regionDim != 0 || atVertex(c)) continue;
      for (size_t j = 0; j < kept.size() && !drop[i]; ++j)
        drop[i] = j != i && kept[j].sol.gap < c.sol.gap - 1e-3 * eps && relatedPairs(kept[j], c) && gapFallsTo(c, kept[j]);
    }
    eraseFlagged(kept, drop);
  }

  // A vertex's point contact beside a contact of related elements, joined to its region within eps,
  // is part of that region (Def. 3.1: one connected region, one PC). Example 2's
  // quarter ellipsoid with its planar face fA2 along a generator of the cylinder fB1: the line leaves
  // the face across the straight edge eA1, which runs 0.02 rad off the generator, and the pole vA1
  // at eA1's end, 0.26 farther, is 5e-6 from the cylinder, as is all of eA1 between. It read as a
  // second contact, vA1-P-fB1, beside fA2-L-fB1. The region may be a point of the edge the vertex
  // ends: Example 3's arc eA4 dipping 2.7e-6 into the notch face fB2 0.0037 from its end vA2, which
  // lies on fB2, read {(eA4-P-fB2,1),(vA2-P-fB2,1),...}. A point region of a vertex holds no other
  // vertex's contact, and a vertex in a valley (a crease of the notch) stays beside a point region
  // unless kept contacts of related elements have each of the valley's normals: it presses on each
  // of the valley's faces, and a point of the edge on one of them does not. Apart by more than eps
  // somewhere between, the vertex stays a contact of its own.
  void dropVerticesJoinedToTheirContacts(std::vector<Candidate>& kept) const {
    std::vector<bool> drop(kept.size(), false);
    for (size_t i = 0; i < kept.size(); ++i) {
      const Candidate& c = kept[i];
      if (c.regionDim != 0 || !atVertex(c)) continue;
      for (size_t j = 0; j < kept.size() && !drop[i]; ++j) {
        const Candidate& k = kept[j];
        const bool pointRegion = k.regionDim == 0;
        if (j == i || (pointRegion && atVertex(k)) || !relatedPairs(k, c)) continue;
        drop[i] = joinedToRegion(k, c.points[0]) && (!pointRegion || valleyHeldBesides(c, kept));
      }
    }
    eraseFlagged(kept, drop);
  }

  // The normals of the valley c's contact lies in (B's concave edge or vertex, else A's), from B to
  // A; none where it lies in no valley. A contact in a valley presses on each of its faces.
  std::vector<Vec3> valleyNormals(const Candidate& c) const {
    std::vector<Vec3> pressed;
    const LocalCone cb = coneAt(c.fb, c.sol.xb.data(), m.stars(false));
    if (cb.hollow()) pressed = cb.faceNormals;
    else if (const LocalCone ca = coneAt(c.fa, c.sol.xa.data(), m.stars(true)); ca.hollow())
      for (const Vec3& n : ca.faceNormals) pressed.push_back(-n);
    return pressed;
  }

  // Every normal of the valley c lies in is some kept contact's of elements related to c's.
  bool valleyHeldBesides(const Candidate& c, const std::vector<Candidate>& kept) const {
    for (const Vec3& n : valleyNormals(c)) {
      bool held = false;
      for (const Candidate& k : kept)
        held = held || (&k != &c && k.sol.normal.dot(n) > 1 - kValleyNormalMatch && relatedPairs(k, c));
      if (!held) return false;
    }
    return true;
  }

  // Two convex solids touch in one convex region (the points of A within eps of B are A's part of a
  // convex set), so several regions between them are one: a surface resting on a face near its edge
  // passes within eps over the edge as well, and read {(fA0-P-eB1,1),(fA0-P-fB0,1)}. The region
  // belongs to the pair of the largest elements (Def. 3.1), when one kept region's pair holds every
  // other's (the face and the edge bounding it); else the readings stay as they are.
  void oneRegionOfConvexObjects(std::vector<Candidate>& kept) const {
    if (!m.convexPair() || kept.size() < 2) return;
    for (const Candidate& k : kept) {
      bool holdsAll = true;
      for (const Candidate& c : kept)
        holdsAll = holdsAll && related(m.a(), k.fa.element(), c.fa.element()) && related(m.b(), k.fb.element(), c.fb.element());
      if (!holdsAll) continue;
      const Candidate one = k;
      kept = {one};
      return;
    }
  }

  // A point contact on a face comes within eps of the face's own edge or vertex when it lies near
  // them: an ellipsoid resting on the V-block's top 0.005 from its edge eB7 passes 1.6e-6 over the
  // edge and read {(fA0-P-eB7,1),(fA0-P-fB2,1)}, though it touches in one region. Two point contacts
  // are one where one pair lies in the other's closure on both objects (Def. 2.2) and the gap only
  // rises from one contact to the other (onOneSlope): the region is its lowest point's (the face's
  // here). The same holds the other way round: the lens's cap between its rim on the dish and the
  // dish's rim on the cap, 0.007 apart, has a stationary point of its gap 5e-8 up the slope between
  // them, which read as a third contact, fA0-P-fB0. Where the gap rises and falls again between two
  // contacts both stay, and so does a contact in a valley (a vertex in a crease presses on the
  // crease's other face too, which the face's contact does not).
  void onePointRegionOverItsBoundingElements(std::vector<Candidate>& kept) const {
    const auto point = [](const Candidate& c) { return c.regionDim == 0 && !c.alongCurve; };
    const auto holds = [&](const Candidate& big, const Candidate& small) {
      return !(big.fa.element() == small.fa.element() && big.fb.element() == small.fb.element()) &&
             related(m.a(), big.fa.element(), small.fa.element()) && related(m.b(), big.fb.element(), small.fb.element());
    };
    const double hair = 1e-9 * L;
    std::vector<bool> drop(kept.size(), false);
    for (size_t i = 0; i < kept.size(); ++i)
      for (size_t j = 0; j < kept.size(); ++j) {
        const Candidate &big = kept[i], &small = kept[j];
        if (i == j || drop[i] || drop[j] || !point(big) || !point(small) || !holds(big, small) || !onOneSlope(big, small)) continue;
        // The higher one goes, the smaller pair's when level; a contact in a valley stays.
        const bool smallHigher = small.sol.gap >= big.sol.gap - hair;
        const size_t higher = smallHigher ? j : i;
        if (valleyNormals(kept[higher]).empty()) drop[higher] = true;
      }
    eraseFlagged(kept, drop);
  }

  // Planar faces that are not flush meet along one line at most, where their planes cross: the
  // point and line contacts of the closure of a planar face F of A with the closure of a planar face
  // G of B lie on one line, or F lies in G's plane. Contacts of such a pair off one line are
  // therefore one of two readings within eps:
  // - F flush with G over an overlap too small for the plane contact's test of area (1e-6 L^2): the
  //   half cylinder's flat side lying on the V-block's top past its corner by a triangle of legs
  //   0.012 and 0.017 read {(eA5-L-fB3,1),(fA1-L-eB12,1),(fA1-L-eB2,1)}, the triangle's sides;
  //   the unit cube flush on the slab over its corner by a square of side 0.01 read four points,
  //   the square's corners. They outline one region of F and G, a plane contact (Def. 3.1), where
  //   it is wider than eps.
  // - F tilted past a line of contact by less than eps over its extent: F's edges beside the line,
  //   and F over G's other edges near it, stay within eps of G for a while. The unit cube face down
  //   at the slab's edge, turned by 0.33 and tilted by 0.001 about the edge, read
  //   {(eA5-L-fB0,1),(fA1-L-eB0,1)}, a bottom edge rising from the slab's edge across its top. The
  //   contact nearest both planes (its point farthest from G's plane, taken on F's, the nearest) is
  //   on the planes' line; the others, off that line and farther, are within eps only and go (also
  //   those over no point of G: a disc pivoting on the corner's rim eB6, tilted by 0.0022, came
  //   7e-5 below the top's plane at the notch's other rim eB2 and read that contact too).
  void oneLineBetweenPlanarFaces(std::vector<Candidate>& kept) const {
    std::map<std::pair<int, int>, std::vector<size_t>> byFaces;  // the point and line regions each face pair holds
    std::set<std::pair<int, int>> planes;
    for (size_t i = 0; i < kept.size(); ++i) {
      const Candidate& c = kept[i];
      if (c.regionDim == 2 && c.fa.element().kind == ElementKind::Face && c.fb.element().kind == ElementKind::Face)
        planes.insert({c.fa.element().index, c.fb.element().index});
      if (c.regionDim > 1 || c.alongCurve) continue;
      for (int fa : planarFacesHolding(m.a(), c.fa.element()))
        for (int fb : planarFacesHolding(m.b(), c.fb.element())) byFaces[{fa, fb}].push_back(i);
    }
    std::vector<bool> drop(kept.size(), false);
    std::vector<Candidate> joined;
    for (const auto& [faces, all] : byFaces) {
      if (all.size() < 2 || planes.count(faces)) continue;
      std::vector<size_t> members;
      for (size_t i : all)
        if (!drop[i]) members.push_back(i);
      if (members.size() < 2) continue;
      const int fa = faces.first, fb = faces.second;  // named: a lambda below uses them
      std::vector<Vec3> points;
      for (size_t i : members) points.insert(points.end(), kept[i].points.begin(), kept[i].points.end());
      if (!offOneLine(points)) continue;
      Candidate plane;
      if (flushOver(points, fa, fb, plane)) {
        for (size_t i : members) drop[i] = true;
        joined.push_back(plane);
        continue;
      }
      if (planeOf(true, fa).n.cross(planeOf(false, fb).n).norm() < 1e-9) continue;  // parallel planes: no line where they cross
      const size_t nearest = *std::min_element(members.begin(), members.end(), [&](size_t x, size_t y) {
        return offThePlanes(kept[x], fa, fb) < offThePlanes(kept[y], fa, fb);
      });
      for (size_t i : members)
        if (!onPlanesLine(kept[i], kept[nearest], fa, fb) && offThePlanes(kept[i], fa, fb) > offThePlanes(kept[nearest], fa, fb) + 1e-9 * L)
          drop[i] = true;
    }
    eraseFlagged(kept, drop);
    kept.insert(kept.end(), joined.begin(), joined.end());
  }

  // Some of the points lie farther than eps from the line through the two farthest apart.
  bool offOneLine(const std::vector<Vec3>& points) const {
    Vec3 a = points.front(), b = a;
    for (const Vec3& p : points)
      for (const Vec3& q : points)
        if ((p - q).squaredNorm() > (a - b).squaredNorm()) a = p, b = q;
    if ((a - b).norm() <= eps) return false;
    const Vec3 u = (b - a).normalized();
    for (const Vec3& q : points)
      if ((q - a).cross(u).norm() > eps) return true;
    return false;
  }

  // The points outline the plane contact of faces fa (of A) and fb (of B): the faces' planes within
  // a hundredth of eps of each other over the points' extent, and the outline wider than eps.
  bool flushOver(const std::vector<Vec3>& points, int fa, int fb, Candidate& plane) const {
    const Vec3 nA = planeOf(true, fa).n, nB = planeOf(false, fb).n;
    if (nA.dot(nB) > 0 || nA.cross(nB).norm() * extentOf(points) > 0.01 * eps) return false;
    const std::vector<Vec3> outline = convexOutline(points, nB);
    if (outline.size() < 3 || width(outline, nB) <= eps) return false;
    plane = planeCandidate(fa, fb);
    placePlaneRegion(plane, outline);
    return true;
  }

  // Every point of region c within eps of the line through the nearest region's farthest point along
  // the line where faces fa's and fb's planes cross.
  bool onPlanesLine(const Candidate& c, const Candidate& nearest, int fa, int fb) const {
    const Vec3 u = planeOf(true, fa).n.cross(planeOf(false, fb).n).normalized();
    Vec3 base = nearest.points.front();
    for (const Vec3& q : nearest.points)
      if (std::abs(gapOver(q, fa, fb)) > std::abs(gapOver(base, fa, fb))) base = q;
    for (const Vec3& q : c.points)
      if ((q - base).cross(u).norm() > eps) return false;
    return true;
  }

  // The farthest of a region's points from face fb's plane (of B), each taken on face fa's plane
  // (of A, posed).
  double offThePlanes(const Candidate& c, int fa, int fb) const {
    double farthest = 0;
    for (const Vec3& q : c.points) farthest = std::max(farthest, std::abs(gapOver(q, fa, fb)));
    return farthest;
  }

  // q's height over face fb's plane (of B), q taken on face fa's plane (of A, posed).
  double gapOver(const Vec3& q, int fa, int fb) const {
    const FacePlane onA = planeOf(true, fa), ofB = planeOf(false, fb);
    return ofB.n.dot(q - (onA.n.dot(q) - onA.off) * onA.n) - ofB.off;
  }

  // Point contacts of one element pair that lie on one curved region of contact are one PC (Def.
  // 3.1: one connected region), though the chord between them leaves it: a sphere seated in a round
  // hole touches its rim all round, a torus lying flat touches the plane along a circle. Their
  // stationary points of the gap are anywhere on that curve, and the candidate search picked several
  // (six on the rim, four on the torus: a count of the sampling, not of the geometry). Each group of
  // one pair's points, joined two by two along the valley of the gap (joinedAlongTheValley), keeps
  // its lowest. Vertices touch in a point and are left as they are.
  void joinPointsAlongOneCurvedRegion(std::vector<Candidate>& kept) const {
    std::vector<size_t> root(kept.size());
    for (size_t i = 0; i < kept.size(); ++i) root[i] = i;
    const auto find = [&](size_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    const auto curvedPoint = [](const Candidate& c) {
      return c.regionDim == 0 && !atVertex(c);
    };
    for (size_t i = 0; i < kept.size(); ++i)
      for (size_t j = i + 1; j < kept.size(); ++j) {
        const Candidate &x = kept[i], &y = kept[j];
        if (!curvedPoint(x) || !curvedPoint(y) || !(x.fa.element() == y.fa.element()) || !(x.fb.element() == y.fb.element()))
          continue;
        if (find(i) != find(j) && joinedAlongTheValley(x, y)) root[find(j)] = find(i);
      }
    std::vector<bool> drop(kept.size(), false);
    for (size_t i = 0; i < kept.size(); ++i) {
      const size_t r = find(i);
      if (r == i) continue;
      // The group's lowest point stands for it, at the group's root's place.
      if (kept[i].sol.gap < kept[r].sol.gap) std::swap(kept[i], kept[r]);
      kept[r].alongCurve = true;
      drop[i] = true;
    }
    eraseFlagged(kept, drop);
  }

  // A path within eps from x's contact point to y's: from each point of the chord between them (B
  // frame) the pair's gap is solved down to its valley (solvePair from the two elements' nearest
  // points), which must lie within eps. The valley's points must follow one another (no step longer
  // than three chord steps): between two separate contacts the solve slides down to one of them, or
  // stops at a gap above eps.
  bool joinedAlongTheValley(const Candidate& x, const Candidate& y) const {
    constexpr int kSteps = 16;
    const Vec3 from = x.sol.pa, to = y.sol.pa;
    const double step = (to - from).norm() / kSteps;
    Vec3 previous = from;
    for (int k = 1; k < kSteps; ++k) {
      Vec3 onA;
      if (!valleyNear(x, from + (to - from) * (double(k) / kSteps), onA) || (onA - previous).norm() > 3 * step + eps)
        return false;
      previous = onA;
    }
    return (to - previous).norm() <= 3 * step + eps;
  }

  // The stationary point of the gap of c's elements nearest q (B frame), solved from their points
  // nearest q; true, with its point on A, when it is within eps.
  bool valleyNear(const Candidate& c, const Vec3& q, Vec3& onA) const {
    Feature fa = c.fa, fb = c.fb;
    std::array<double, 2> xa{}, xb{};
    if (!featureNear(true, c.fa.element(), q, fa, xa) || !featureNear(false, c.fb.element(), q, fb, xb)) return false;
    const PairSolution sol = solvePair(fa, fb, xa.data(), xb.data(), c.sol.normal, L);
    onA = sol.pa;
    return sol.converged && std::abs(sol.gap) <= eps;
  }

  // The feature (patch or piece) of edge or face e of A (ofA) or B at its point nearest q (B frame),
  // and its parameters there; the projection itself in *projection when asked.
  bool featureNear(bool ofA, const ElementRef& e, const Vec3& q, Feature& f, std::array<double, 2>& x,
                   Projection* projection = nullptr) const {
    const Object& o = ofA ? m.a() : m.b();
    const Pose& at = ofA ? pose : Pose::Identity();
    const Projection pr = project(ofA, e, q);
    if (projection) *projection = pr;
    if (e.kind == ElementKind::Face && pr.patch >= 0)
      f = Feature::face(o, pr.patch, at);
    else if (e.kind == ElementKind::Edge && pr.piece >= 0)
      f = Feature::edgePiece(o, e.index, pr.piece, at);
    else
      return false;
    x = {pr.uv.x(), pr.uv.y()};
    return true;
  }

  // The chord from the point of k's region nearest q (B frame) to q, put back onto k's element of
  // A, stays within eps of k's element of B.
  bool joinedToRegion(const Candidate& k, const Vec3& q) const {
    std::array<Vec3, kChordSteps - 1> onA;
    if (!chordBackOn(k.fa.element(), nearestOfRegion(k, q), q, onA)) return false;
    for (const Vec3& p : onA)
      if (project(false, k.fb.element(), p).distance > eps) return false;
    return true;
  }

  // The point of a line region (its segment) or plane region (its polygon's boundary) nearest q.
  static Vec3 nearestOfRegion(const Candidate& r, const Vec3& q) {
    auto onSegment = [&](const Vec3& a, const Vec3& b) {
      const double len2 = (b - a).squaredNorm();
      const double t = len2 > 0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
      return Vec3(a + t * (b - a));
    };
    const std::vector<Vec3>& p = r.points;
    if (p.size() == 1) return p[0];
    Vec3 best = onSegment(p[0], p[1]);
    const size_t sides = p.size() == 2 ? 1 : p.size();
    for (size_t s = 1; s < sides; ++s) {
      const Vec3 x = onSegment(p[s], p[(s + 1) % p.size()]);
      if ((x - q).squaredNorm() < (best - q).squaredNorm()) best = x;
    }
    return best;
  }

  static void eraseFlagged(std::vector<Candidate>& kept, const std::vector<bool>& drop) {
    size_t n = 0;
    for (size_t i = 0; i < kept.size(); ++i)
      if (!drop[i]) kept[n++] = kept[i];
    kept.resize(n);
  }

  // Along the chord from c's contact point to k's (chordBackOnA), the gap of c's elements (signed
  // along c's normal, so an overlap within eps is lower) stays within eps and never above c's own.
  bool gapFallsTo(const Candidate& c, const Candidate& k) const {
    std::array<Vec3, kChordSteps - 1> onA;
    if (!chordBackOnA(c, k.sol.pa, onA)) return false;
    const double ceiling = std::min(eps, c.sol.gap + 1e-3 * eps);
    for (const Vec3& q : onA) {
      const Projection toB = project(false, c.fb.element(), q);
      const double gap = (q - toB.foot).dot(c.sol.normal) < 0 ? -toB.distance : toB.distance;
      if (gap > ceiling || gap < -eps) return false;
    }
    return true;
  }

  // A point contact c of an element that shares a vertex with line region k's element on that side
  // (A's, ofA), the point within a line region's tolerance of that vertex: the two are one region
  // round the vertex. The prism's triangular end face over the drum's disc by a corner 0.0029 across
  // read its edge eA4 lying on the disc from the corner vA1 and the other edge eA0's crossing of the
  // rim 1.2 eps from vA1 as two PCs, {(eA0-P-eB1,1),(eA4-L-fB2,1)}.
  bool besideALineAtItsVertex(bool ofA, const Candidate& k, const Candidate& c) const {
    if (k.regionDim != 1 || c.regionDim != 0) return false;
    const Object& o = ofA ? m.a() : m.b();
    const ElementRef line = ofA ? k.fa.element() : k.fb.element(), point = ofA ? c.fa.element() : c.fb.element();
    if (line.kind != ElementKind::Edge || point.kind != ElementKind::Edge) return false;
    const Pose& at = ofA ? pose : Pose::Identity();
    for (const ElementRef& v : o.boundingElements(line))
      if (v.kind == ElementKind::Vertex && related(o, point, v) &&
          (at * o.vertices[size_t(v.index)].position - c.points[0]).norm() <= pointTolerance())
        return true;
    return false;
  }

  // On both sides one element is the other or lies in its closure.
  bool relatedPairs(const Candidate& k, const Candidate& c) const {
    return nested(m.a(), k.fa.element(), c.fa.element()) && nested(m.b(), k.fb.element(), c.fb.element());
  }

  Analysis run() {
    Analysis out;
    std::vector<Candidate> cands;
    std::vector<NearPair> suspects;
    // Surfaces crossing at an angle: samples of A lie inside B though no stationary point is near.
    // Half the poses a search analyses penetrate; the verdict is known from the samples for a
    // quarter of them, and the pair solves below (half a call's cost) would only find how deep.
    double earlyDepth = 0;
    const std::vector<Seed> seeds = findSeeds(m, pose, suspects, deepest ? nullptr : &earlyDepth);
    const double crossingDepth = deepest ? sampledDepth(m, pose, suspects, false) : earlyDepth;
    if (!deepest && crossingDepth > eps) {
      out.penetration = true;
      out.depth = crossingDepth;
      return out;
    }
    if (seeds.empty()) {
      // No surfaces near each other: apart, or one solid wholly inside the other.
      const Vec3 a0 = pose * m.samples(true).front().p, b0 = m.samples(false).front().p;
      if (m.insideSolid(false, a0) || m.insideSolid(true, inv * b0)) {
        out.penetration = true;
        out.depth = m.candidateRadius();  // at least: no surface point is nearer than that
      }
      return out;
    }
    // Neighbouring seeds list the same element pairs from the same starts (a vertex has no start at
    // all): at Example 3's poses 95 of 262 solves per call were repeats. solvePair is pure, so each
    // is solved once and its solution handed to every seed that asks (the candidates stay as they were).
    std::map<SolveKey, PairSolution> solved;
    bool overlapFound = false;  // a candidate deeper than eps: penetration, whatever the others say
    for (const Seed& seed : seeds) {
      if (overlapFound && !deepest) break;
      const std::vector<ElementStart> as = elementsNear(m, true, m.samples(true)[seed.sa], pose);
      const std::vector<ElementStart> bs = elementsNear(m, false, m.samples(false)[seed.sb], Pose::Identity());
      for (const ElementStart& ea : as)
        for (const ElementStart& eb : bs) {
          if (overlapFound && !deepest) break;
          const auto [at, fresh] = solved.try_emplace(SolveKey::of(ea, eb));
          if (fresh) {
            const Vec3 ref = coneAt(eb.f, eb.x.data(), m.stars(false)).mean();
            at->second = solvePair(ea.f, eb.f, ea.x.data(), eb.x.data(), ref, L);
          }
          const PairSolution& sol = at->second;
          if (debugAnalyse())
            std::cerr << m.a().elementName(ea.f.element()) << "-" << m.b().elementName(eb.f.element()) << " conv " << sol.converged
                      << " gap " << sol.gap << " res " << sol.residual << " xa " << sol.xa[0] << "," << sol.xa[1] << " xb " << sol.xb[0] << "," << sol.xb[1] << " at " << sol.pb.transpose() << " from "
                      << ea.f.point(ea.x.data()).transpose() << " / " << eb.f.point(eb.x.data()).transpose() << "\n";
          if (!sol.converged || sol.gap > eps) continue;
          if (sol.gap < -eps && (sol.normalFromSeparation || (!sol.inside && onBoundaryOf(ea.f.element(), eb.f.element(), sol))))
            continue;
          if ((sol.pa - sol.pb).norm() > 2 * m.candidateRadius() + std::abs(sol.gap)) continue;
          const LocalCone ca = coneAt(ea.f, sol.xa.data(), m.stars(true)), cb = coneAt(eb.f, sol.xb.data(), m.stars(false));
          Vec3 normal = sol.normal;
          if (!conesCompatible(ca, cb, normal, 1e-6) && !tangentEdgesNormal(ea.f, eb.f, sol, ca, cb, normal)) continue;
          if (debugAnalyse())
            std::cerr << "candidate " << m.a().elementName(ea.f.element()) << "-" << m.b().elementName(eb.f.element()) << " gap " << sol.gap
                      << " inside " << sol.inside << " at " << sol.pa.transpose() << " / " << sol.pb.transpose() << "\n";
          cands.push_back({ea.f, eb.f, sol, ContactType::Point, false, {}, 0, false});
          cands.back().sol.normal = normal;
          overlapFound |= -sol.gap > eps;
        }
    }
    out.depth = crossingDepth;
    for (const Candidate& c : cands) out.depth = std::max(out.depth, -c.sol.gap);
    out.penetration = out.depth > eps;
    if (out.penetration) return out;
    out.depth = 0;
    // Classify each element pair's stationary points; a point inside a line or plane region already
    // found for the same pair is that region again (and costs nothing to skip).
    std::vector<Candidate> typed;
    for (Candidate& c : cands) {
      bool known = false;
      for (const Candidate& t : typed)
        if (t.regionDim > 0 && t.fa.element() == c.fa.element() && t.fb.element() == c.fb.element() &&
            withinRegion(t, 0.5 * (c.sol.pa + c.sol.pb)))
          known = true;
      if (!known && classify(c)) typed.push_back(c);
    }
    addLinesWithinEps(typed);
    addFacesWithinEps(typed);
    for (Candidate& c : typed) {
      lineOntoBoundingEdges(c);
      pointOntoBoundingElements(c);
    }
    // Larger regions first. A line or plane region belongs to the largest elements holding all of it;
    // a point to the smallest (Def. 3.1: a point on an edge belongs to the edge, not to its faces).
    std::stable_sort(typed.begin(), typed.end(), [](const Candidate& x, const Candidate& y) {
      if (x.regionDim != y.regionDim) return x.regionDim > y.regionDim;
      const int dx = dimOf(x.fa.element()) + dimOf(x.fb.element()), dy = dimOf(y.fa.element()) + dimOf(y.fb.element());
      if (dx != dy) return x.regionDim > 0 ? dx > dy : dx < dy;
      // A point moved onto its bounding elements is the bigger pair's solution, which only comes
      // near the contact point: that pair's own solution, where there is one, is exact.
      return !x.movedToBounding && y.movedToBounding;
    });
    std::vector<Candidate> kept;
    // Absorbed candidates absorb in turn: a point one of them holds is the same contact. Example 3's
    // octant corner vA2 in the notch's crease, at the end of its edge eA1 lying on fB2, is eA1's line
    // contact; the arc eA5 ending at vA2 comes within eps of fB1 just beside it, and that reading
    // was vA2-P-fB1's before the corner went to the crease (Def. 3.1), so it must go with it.
    std::vector<const Candidate*> absorbedOnes;
    auto absorbs = [&](const Candidate& k, const Candidate& c) {
      const bool relA = nested(m.a(), k.fa.element(), c.fa.element()) || besideALineAtItsVertex(true, k, c);
      const bool relB = nested(m.b(), k.fb.element(), c.fb.element()) || besideALineAtItsVertex(false, k, c);
      if (!relA || !relB) return false;
      if (c.regionDim == 0) return withinRegion(k, c.points[0]) || (k.skewLine && inSkewLinesBand(k, c.points[0]));
      for (const Vec3& p : c.points)
        if (!withinRegion(k, p)) return false;
      return true;
    };
    // A contact in a valley of B (or of A) presses on each of the valley's faces. A larger region holding
    // it stands for it only when, together with the other regions holding it, it has each of those
    // normals: the octant's three faces flush in the notch hold its edges in the notch's creases, but
    // a disc flat on the notch's floor with its rim against the wall at the crease also touches the
    // wall, and read as the floor's plane contact alone that contact was lost.
    for (const Candidate& c : typed) {
      bool absorbed = false;
      // absorbs(kept[i], c), asked once each (it projects points): -1 not asked yet.
      std::vector<signed char> said(kept.size(), -1);
      auto keptAbsorbs = [&](size_t i) {
        if (said[i] < 0) said[i] = absorbs(kept[i], c) ? 1 : 0;
        return said[i] == 1;
      };
      // Asked only of a candidate a larger region would absorb: is it in a valley whose normals the
      // larger regions holding it do not all have?
      std::optional<bool> valleyLeftOver;
      auto leftOver = [&] {
        if (valleyLeftOver) return *valleyLeftOver;
        valleyLeftOver = false;
        for (const Vec3& n : valleyNormals(c)) {
          bool held = false;  // the normal test first
          for (size_t i = 0; i < said.size() && !held; ++i)
            held = kept[i].regionDim > c.regionDim && kept[i].sol.normal.dot(n) > 1 - kValleyNormalMatch && keptAbsorbs(i);
          if (!held) valleyLeftOver = true;
        }
        return *valleyLeftOver;
      };
      for (size_t i = 0; i < said.size(); ++i) {
        Candidate& k = kept[i];
        if (keptAbsorbs(i) && !(k.regionDim > c.regionDim && leftOver())) {
          absorbed = true;
          break;
        }
        if (overlappingLinesJoined(k, c) || lineGoesOnAlongItsBoundary(k, c)) {
          absorbed = true;
          break;
        }
        // Farther apart than one point's tolerance, but one region of the same pair all the same.
        if (c.regionDim == 0 && k.regionDim == 0 && samePairJoined(k, c)) {
          if (c.sol.gap < k.sol.gap) k = c;  // the region at its closest point
          absorbed = true;
          break;
        }
      }
      for (size_t i = 0; !absorbed && i < absorbedOnes.size(); ++i)
        absorbed = absorbs(*absorbedOnes[i], c) && !(absorbedOnes[i]->regionDim > c.regionDim && leftOver());
      if (absorbed)
        absorbedOnes.push_back(&c);
      else
        kept.push_back(c);
    }
    // A union can overlap a region kept before it.
    for (size_t i = 0; i < kept.size(); ++i)
      for (size_t j = i + 1; j < kept.size();)
        if (overlappingLinesJoined(kept[i], kept[j])) kept.erase(kept.begin() + long(j)), j = i + 1;
        else ++j;
    dropRuledOutBesideTheirContacts(kept);
    dropSaddlesBesideTheirContacts(kept);
    dropVerticesJoinedToTheirContacts(kept);
    joinPointsAlongOneCurvedRegion(kept);
    onePointRegionOverItsBoundingElements(kept);
    oneLineBetweenPlanarFaces(kept);
    oneRegionOfConvexObjects(kept);
    for (const Candidate& c : kept) {
      ContactRegion r;
      r.pc = {c.fa.element(), c.fb.element(), c.type};
      r.cross = c.cross;
      r.points = c.points;
      r.normal = c.sol.normal;
      r.gap = c.sol.gap;
      r.featureA = c.fa.element().kind == ElementKind::Face ? c.fa.patch() : c.fa.piece();
      r.featureB = c.fb.element().kind == ElementKind::Face ? c.fb.patch() : c.fb.piece();
      r.xa = c.sol.xa;
      r.xb = c.sol.xb;
      r.alongCurve = c.alongCurve;
      out.cf.add(r.pc);
      out.regions.push_back(r);
    }
    // Regions in the CF's order, so equal CFs list their regions alike.
    std::stable_sort(out.regions.begin(), out.regions.end(),
                     [](const ContactRegion& x, const ContactRegion& y) { return x.pc < y.pc; });
    return out;
  }
};

}  // namespace

namespace {

// The memo's key: the model's serial and the bits of the pose's 3x4 part.
struct PoseKey {
  std::uint64_t model;
  std::array<std::uint64_t, 12> bits;
  bool operator==(const PoseKey&) const = default;
};

struct PoseKeyHash {
  size_t operator()(const PoseKey& k) const {
    std::uint64_t h = k.model * 0x9E3779B97F4A7C15ull;
    for (std::uint64_t b : k.bits) h = (h ^ b) * 0x100000001B3ull + (h >> 29);
    return size_t(h);
  }
};

PoseKey keyOf(const ContactModel& model, const Pose& pose) {
  PoseKey k{model.serial(), {}};
  const auto& mat = pose.matrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) std::memcpy(&k.bits[size_t(r * 4 + c)], &mat(r, c), sizeof(double));
  return k;
}

std::unordered_map<PoseKey, Analysis, PoseKeyHash>& threadMemo() {
  thread_local std::unordered_map<PoseKey, Analysis, PoseKeyHash> memo;
  return memo;
}

}  // namespace

void clearAnalyseMemo() { threadMemo().clear(); }

namespace {
thread_local std::uint64_t callsOnThisThread = 0;
}  // namespace

std::uint64_t analyseCallsOnThisThread() { return callsOnThisThread; }

Analysis analyse(const ContactModel& model, const Pose& pose) {
  auto& memo = threadMemo();
  const PoseKey key = keyOf(model, pose);
  if (const auto it = memo.find(key); it != memo.end()) {
    model.analyseMemoHits.fetch_add(1, std::memory_order_relaxed);
    return it->second;
  }
  model.analyseCalls.fetch_add(1, std::memory_order_relaxed);
  ++callsOnThisThread;
  Analyser an(model, pose, false);
  Analysis out = an.run();
  if (memo.size() >= kAnalyseMemoSize) memo.clear();
  memo.emplace(key, out);
  return out;
}

Analysis analyseDeepest(const ContactModel& model, const Pose& pose) {
  model.analyseCalls.fetch_add(1, std::memory_order_relaxed);
  ++callsOnThisThread;
  return Analyser(model, pose, true).run();
}

}  // namespace catlas
