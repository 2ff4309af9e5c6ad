#include "topology/brep_builder.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <sstream>

#include "io/input_error.h"
#include "topology/boundary_matching.h"
#include "topology/element_classes.h"

namespace catlas {
namespace {

constexpr int kSideSamples = 129;
constexpr double kSmoothCos = 0.99939;  // normals within 2 degrees: a smooth (G1) join

std::string fmt(const Vec3& p) {
  std::ostringstream os;
  os.precision(5);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

struct Builder {
  ObjectSpec spec;
  Object obj;
  std::vector<int> patchLine;
  double tol = 0;
  std::vector<SidePolyline> sides;
  std::vector<SideOverlap> overlaps;

  InputLocation where(int patch) const {
    const int f = obj.patchFace[patch];
    int k = 0;
    for (int p = 0; p < patch; ++p)
      if (obj.patchFace[p] == f) ++k;
    std::string el = "face " + obj.faces[f].name;
    if (obj.faces[f].patches.size() > 1) el += " patch " + std::to_string(k);
    return {spec.file, patchLine[patch], el, ""};
  }

  void flatten() {
    obj.role = spec.role;
    obj.sourceFile = spec.file;
    for (FaceSpec& fs : spec.faces) {
      Face f;
      f.name = fs.name;
      f.sourceLine = fs.line;
      const int fi = int(obj.faces.size());
      for (size_t k = 0; k < fs.patches.size(); ++k) {
        f.patches.push_back(int(obj.patches.size()));
        obj.patches.push_back(std::move(fs.patches[k]));
        obj.patchFace.push_back(fi);
        patchLine.push_back(k < fs.patchLines.size() ? fs.patchLines[k] : fs.line);
      }
      obj.faces.push_back(f);
    }
    if (obj.faces.empty()) throw InputError({spec.file, 0, "object " + spec.role, ""}, "the object has no faces");
  }

  // Every formula must give finite values on its whole rectangle (no division by zero, no sqrt(-1)).
  void checkFiniteAndMeasure() {
    obj.boxMin = Vec3::Constant(1e300);
    obj.boxMax = Vec3::Constant(-1e300);
    const int n = 17;
    for (int p = 0; p < int(obj.patches.size()); ++p) {
      const Patch& patch = obj.patches[p];
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
          const double u = patch.u().lo + patch.u().length() * i / (n - 1);
          const double v = patch.v().lo + patch.v().length() * k / (n - 1);
          const Vec3 q = patch.point(u, v);
          for (int c = 0; c < 3; ++c) {
            if (std::isfinite(q[c])) continue;
            const Expression& e = c == 0 ? patch.x() : (c == 1 ? patch.y() : patch.z());
            InputLocation w = where(p);
            w.formula = std::string(1, char('x' + c)) + " = " + e.text();
            std::ostringstream os;
            os << "not a finite number at u=" << u << ", v=" << v << " (division by zero or outside the formula's domain)";
            throw InputError(w, os.str());
          }
          obj.boxMin = obj.boxMin.cwiseMin(q);
          obj.boxMax = obj.boxMax.cwiseMax(q);
        }
    }
    tol = kJoinTolerance * std::max(obj.size(), 1e-12);
  }

  void matchSides() {
    sides = sampleSides(obj.patches, kSideSamples);
    for (SidePolyline& s : sides) s.degenerate = s.length < tol;
    overlaps = findOverlaps(obj.patches, sides, tol);
    const std::vector<OpenSpan> open = uncoveredSpans(obj.patches, sides, overlaps, tol);
    if (open.empty()) return;
    std::ostringstream os;
    const OpenSpan& o = open.front();
    const Patch& p = obj.patches[o.patch];
    os << "the solid is not closed: " << p.sideText(o.side) << " meets no other face near " << fmt(o.at);
    if (o.t.lo > p.sideRange(o.side).lo || o.t.hi < p.sideRange(o.side).hi)
      os << " (open for the parameter in [" << o.t.lo << ", " << o.t.hi << "])";
    for (size_t k = 1; k < open.size(); ++k) {
      const Patch& q = obj.patches[open[k].patch];
      os << "; also face " << obj.faces[obj.patchFace[open[k].patch]].name << " " << q.sideText(open[k].side)
         << " near " << fmt(open[k].at);
    }
    throw InputError(where(o.patch), os.str());
  }

  Vec3 pointOn(const SideSpan& s, double t) const { return obj.patches[s.patch].point(obj.patches[s.patch].sidePoint(s.side, t)); }

  // Parameter on b matching parameter ta on a.
  double partnerParameter(const SideOverlap& ov, double ta) const {
    const SidePolyline& sb = sides[ov.b.patch * 4 + int(ov.b.side)];
    double tb;
    distanceToSide(obj.patches[ov.b.patch], sb, pointOn(ov.a, ta), tb);
    return tb;
  }

  // Relative orientation: do the two patches run the shared side in the same sense (then one must flip)?
  bool sameSense(const SideOverlap& ov) const {
    const double ta = ov.a.t.mid(), tb = partnerParameter(ov, ta);
    return counterClockwiseTangent(obj.patches[ov.a.patch], ov.a.side, ta)
               .dot(counterClockwiseTangent(obj.patches[ov.b.patch], ov.b.side, tb)) > 0;
  }

  double signedVolume() const {
    // (1/3) * sum over patches of the integral of s . n dA, by 4x4 cells of 4-point Gauss-Legendre.
    static const double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    static const double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    double vol = 0;
    for (const Patch& p : obj.patches) {
      const int cells = 6;
      const double du = p.u().length() / cells, dv = p.v().length() / cells;
      for (int cu = 0; cu < cells; ++cu)
        for (int cv = 0; cv < cells; ++cv)
          for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) {
              const double u = p.u().lo + du * (cu + 0.5 + 0.5 * x[i]);
              const double v = p.v().lo + dv * (cv + 0.5 + 0.5 * x[k]);
              Vec3 su, sv;
              p.firstDerivatives(u, v, su, sv);
              vol += p.orientation() * w[i] * w[k] * 0.25 * du * dv * p.point(u, v).dot(su.cross(sv));
            }
    }
    return vol / 3.0;
  }

  void orient() {
    const int n = int(obj.patches.size());
    std::vector<std::vector<std::pair<int, bool>>> adj(n);  // neighbour, must differ in flip
    for (const SideOverlap& ov : overlaps) {
      const bool differ = sameSense(ov);
      adj[ov.a.patch].push_back({ov.b.patch, differ});
      adj[ov.b.patch].push_back({ov.a.patch, differ});
    }
    std::vector<int> flip(n, -1);
    for (int start = 0; start < n; ++start) {
      if (flip[start] >= 0) continue;
      flip[start] = spec.orientation == OrientationMode::AsGiven ? int(obj.patches[start].flipped()) : 0;
      std::deque<int> queue{start};
      while (!queue.empty()) {
        const int p = queue.front();
        queue.pop_front();
        for (auto [q, differ] : adj[p]) {
          const int want = flip[p] ^ int(differ);
          if (flip[q] < 0) {
            flip[q] = want;
            queue.push_back(q);
          } else if (flip[q] != want) {
            if (spec.orientation == OrientationMode::AsGiven)
              throw InputError(where(q), "its normals point the other way from those of face " +
                                             obj.faces[obj.patchFace[p]].name + "; set flip on one of them");
            throw InputError(where(q), "the faces cannot be oriented consistently (a one-sided surface?)");
          }
        }
      }
    }
    for (int p = 0; p < n; ++p) obj.patches[p].setFlipped(flip[p] == 1);
    const double vol = signedVolume();
    if (vol < 0) {
      if (spec.orientation == OrientationMode::AsGiven)
        throw InputError({spec.file, 0, "object " + spec.role, ""},
                         "with the orientation as given, the normals point into the solid (volume " + std::to_string(vol) + ")");
      for (Patch& p : obj.patches) p.setFlipped(!p.flipped());
    }
  }

  void buildJoins() {
    for (const SideOverlap& ov : overlaps) {
      SideJoin j;
      j.a = ov.a;
      j.b = ov.b;
      j.reversed = ov.reversed;
      j.smooth = true;
      for (int k = 1; k <= 3; ++k) {
        const double ta = ov.a.t.lo + ov.a.t.length() * k / 4.0, tb = partnerParameter(ov, ta);
        const Vec2 ua = obj.patches[ov.a.patch].sidePoint(ov.a.side, ta), ub = obj.patches[ov.b.patch].sidePoint(ov.b.side, tb);
        const Vec3 na = obj.patches[ov.a.patch].normal(ua.x(), ua.y()), nb = obj.patches[ov.b.patch].normal(ub.x(), ub.y());
        if (na.dot(nb) < kSmoothCos) j.smooth = false;
      }
      const int fa = obj.patchFace[ov.a.patch], fb = obj.patchFace[ov.b.patch];
      if (fa == fb && !j.smooth)
        throw InputError(where(ov.a.patch), "its patches meet with a crease along " +
                                                obj.patches[ov.a.patch].sideText(ov.a.side) +
                                                "; a face must be smooth, so make them separate faces");
      obj.joins.push_back(j);
    }
  }

  struct End {
    Vec3 p, tangent;  // tangent in the direction of travel along the chain
  };

  End startOf(const SideJoin& j, bool reversed) const {
    const double t = reversed ? j.a.t.hi : j.a.t.lo;
    const Vec3 d = sideTangent(j.a, t);
    return {pointOn(j.a, t), reversed ? Vec3(-d) : d};
  }
  End endOf(const SideJoin& j, bool reversed) const {
    const double t = reversed ? j.a.t.lo : j.a.t.hi;
    const Vec3 d = sideTangent(j.a, t);
    return {pointOn(j.a, t), reversed ? Vec3(-d) : d};
  }
  Vec3 sideTangent(const SideSpan& s, double t) const {
    Vec3 d = counterClockwiseTangent(obj.patches[s.patch], s.side, t);
    return (s.side == Side::V1 || s.side == Side::U0) ? Vec3(-d) : d;  // along increasing t
  }
  bool continues(const End& a, const End& b) const {
    return (a.p - b.p).norm() < 10 * tol && a.tangent.dot(b.tangent) > kSmoothCos;
  }

  void buildEdges() {
    std::vector<char> used(obj.joins.size(), 0);
    for (int j0 = 0; j0 < int(obj.joins.size()); ++j0) {
      const int fa = obj.patchFace[obj.joins[j0].a.patch], fb = obj.patchFace[obj.joins[j0].b.patch];
      if (used[j0] || fa == fb) continue;
      std::deque<EdgePiece> chain{{obj.joins[j0].a, false, j0, {}}};
      used[j0] = 1;
      auto samePair = [&](int k) {
        const int ga = obj.patchFace[obj.joins[k].a.patch], gb = obj.patchFace[obj.joins[k].b.patch];
        return std::min(ga, gb) == std::min(fa, fb) && std::max(ga, gb) == std::max(fa, fb);
      };
      for (bool grew = true; grew;) {
        grew = false;
        const End tail = endOf(obj.joins[chain.back().join], chain.back().reversed);
        const End head = startOf(obj.joins[chain.front().join], chain.front().reversed);
        if (continues(tail, head)) break;  // the chain has closed into a loop
        for (int k = 0; k < int(obj.joins.size()) && !grew; ++k) {
          if (used[k] || !samePair(k)) continue;
          for (bool rev : {false, true}) {
            if (continues(tail, startOf(obj.joins[k], rev))) {
              chain.push_back({obj.joins[k].a, rev, k, {}});
              used[k] = grew = true;
              break;
            }
            if (continues(endOf(obj.joins[k], rev), head)) {
              chain.push_front({obj.joins[k].a, rev, k, {}});
              used[k] = grew = true;
              break;
            }
          }
        }
      }
      Edge e;
      e.pieces.assign(chain.begin(), chain.end());
      e.faces[0] = std::min(fa, fb);
      e.faces[1] = std::max(fa, fb);
      const End tail = endOf(obj.joins[chain.back().join], chain.back().reversed);
      const End head = startOf(obj.joins[chain.front().join], chain.front().reversed);
      e.closed = continues(tail, head);
      obj.edges.push_back(e);
    }
  }

  int vertexAt(const Vec3& p) {
    for (int v = 0; v < int(obj.vertices.size()); ++v)
      if ((obj.vertices[v].position - p).norm() < 100 * tol) return v;
    Vertex vx;
    vx.position = p;
    obj.vertices.push_back(vx);
    return int(obj.vertices.size()) - 1;
  }

  bool singularPole(const SidePolyline& s) const {
    const Patch& p = obj.patches[s.patch];
    const Vec2 in = inwardParameterDirection(s.side);
    const double delta = 1e-3 * ((s.side == Side::V0 || s.side == Side::V1) ? p.v().length() : p.u().length());
    Vec3 first;
    for (int i = 0; i <= 8; ++i) {
      const double t = s.range.lo + s.range.length() * i / 8.0;
      const Vec2 uv = p.sidePoint(s.side, t) + delta * in;
      const Vec3 n = p.normal(uv.x(), uv.y());
      if (i == 0) first = n;
      else if (n.dot(first) < std::cos(3.0 * M_PI / 180.0)) return true;
    }
    return false;
  }

  void buildVertices() {
    for (int e = 0; e < int(obj.edges.size()); ++e) {
      Edge& edge = obj.edges[e];
      if (edge.closed) continue;
      const End head = startOf(obj.joins[edge.pieces.front().join], edge.pieces.front().reversed);
      const End tail = endOf(obj.joins[edge.pieces.back().join], edge.pieces.back().reversed);
      edge.vertices[0] = vertexAt(head.p);
      edge.vertices[1] = vertexAt(tail.p);
      for (int v : edge.vertices) {
        auto& list = obj.vertices[v].edges;
        if (std::find(list.begin(), list.end(), e) == list.end()) list.push_back(e);
      }
    }
    for (const SidePolyline& s : sides) {
      if (!s.degenerate || !singularPole(s)) continue;
      const int v = vertexAt(s.points.front());
      obj.vertices[v].singularPoint = obj.vertices[v].edges.empty();
      obj.vertices[v].faces.push_back(obj.patchFace[s.patch]);
    }
    for (int e = 0; e < int(obj.edges.size()); ++e)
      for (int f : obj.edges[e].faces) {
        obj.faces[f].edges.push_back(e);
        for (int v : obj.edges[e].vertices)
          if (v >= 0) obj.faces[f].vertices.push_back(v), obj.vertices[v].faces.push_back(f);
      }
    for (int v = 0; v < int(obj.vertices.size()); ++v)
      for (int f : obj.vertices[v].faces) obj.faces[f].vertices.push_back(v);
    auto uniq = [](std::vector<int>& x) {
      std::sort(x.begin(), x.end());
      x.erase(std::unique(x.begin(), x.end()), x.end());
    };
    for (Face& f : obj.faces) uniq(f.edges), uniq(f.vertices);
    for (Vertex& v : obj.vertices) uniq(v.edges), uniq(v.faces);
  }

  int faceIndex(const std::string& name, const InputLocation& w) const {
    for (int f = 0; f < int(obj.faces.size()); ++f)
      if (obj.faces[f].name == name) return f;
    throw InputError(w, "no face named '" + name + "' in this object");
  }

  double distanceToEdge(int e, const Vec3& p) const {
    double best = 1e300;
    for (const EdgePiece& piece : obj.edges[e].pieces)
      for (int i = 0; i <= 32; ++i) best = std::min(best, (pointOn(piece.span, piece.span.t.lo + piece.span.t.length() * i / 32) - p).norm());
    return best;
  }

  void applyNames() {
    std::set<std::string> taken;
    for (const Face& f : obj.faces) {
      if (!taken.insert(f.name).second)
        throw InputError({spec.file, f.sourceLine, "face " + f.name, ""}, "two faces have this name");
    }
    for (const EdgeNameHint& h : spec.edgeNames) {
      InputLocation w{spec.file, h.line, "edge " + h.name, ""};
      const int f0 = faceIndex(h.faces[0], w), f1 = faceIndex(h.faces[1], w);
      std::vector<int> cand;
      for (int e = 0; e < int(obj.edges.size()); ++e)
        if (obj.edges[e].name.empty() && std::min(f0, f1) == obj.edges[e].faces[0] && std::max(f0, f1) == obj.edges[e].faces[1])
          cand.push_back(e);
      if (cand.empty()) throw InputError(w, "faces " + h.faces[0] + " and " + h.faces[1] + " share no (unnamed) edge");
      if (cand.size() > 1 && !h.near)
        throw InputError(w, "faces " + h.faces[0] + " and " + h.faces[1] + " share " + std::to_string(cand.size()) +
                                " edges; add 'near: [x, y, z]' to say which");
      int pick = cand.front();
      if (h.near)
        for (int e : cand)
          if (distanceToEdge(e, *h.near) < distanceToEdge(pick, *h.near)) pick = e;
      if (!taken.insert(h.name).second) throw InputError(w, "this name is used twice");
      obj.edges[pick].name = h.name;
    }
    for (const VertexNameHint& h : spec.vertexNames) {
      InputLocation w{spec.file, h.line, "vertex " + h.name, ""};
      if (!h.at) throw InputError(w, "a vertex name needs 'at: [x, y, z]'");
      int pick = -1;
      for (int v = 0; v < int(obj.vertices.size()); ++v)
        if (obj.vertices[v].name.empty() && (obj.vertices[v].position - *h.at).norm() < 1e-3 * obj.size() &&
            (pick < 0 || (obj.vertices[v].position - *h.at).norm() < (obj.vertices[pick].position - *h.at).norm()))
          pick = v;
      if (pick < 0) throw InputError(w, "no derived vertex near " + fmt(*h.at));
      if (!taken.insert(h.name).second) throw InputError(w, "this name is used twice");
      obj.vertices[pick].name = h.name;
    }
    auto autoName = [&](const std::string& prefix) {
      for (int k = 0;; ++k)
        if (taken.insert(prefix + std::to_string(k)).second) return prefix + std::to_string(k);
    };
    for (Edge& e : obj.edges)
      if (e.name.empty()) e.name = autoName("e" + spec.role);
    for (Vertex& v : obj.vertices)
      if (v.name.empty()) v.name = autoName("v" + spec.role);
  }
};

}  // namespace

Object buildObject(ObjectSpec spec) {
  Builder b;
  b.spec = std::move(spec);
  b.flatten();
  b.checkFiniteAndMeasure();
  b.matchSides();
  b.orient();
  b.buildJoins();
  b.buildEdges();
  b.buildVertices();
  b.obj.findSeams();
  for (int j = 0; j < int(b.obj.joins.size()); ++j) b.obj.joins[j].edge = -1;
  for (int e = 0; e < int(b.obj.edges.size()); ++e)
    for (const EdgePiece& p : b.obj.edges[e].pieces) b.obj.joins[p.join].edge = e;
  classifyFaces(b.obj, b.tol);
  classifyEdges(b.obj, b.tol);
  classifyVertices(b.obj);
  b.applyNames();
  for (Edge& e : b.obj.edges)
    for (EdgePiece& piece : e.pieces) {
      const Patch& p = b.obj.patches[piece.span.patch];
      piece.coarse.clear();  // so that coarsePoint evaluates on the patch
      std::vector<Vec3> points;
      for (int i = 0; i <= EdgePiece::kCoarse; ++i) points.push_back(piece.coarsePoint(p, i));
      piece.coarse = std::move(points);
    }
  return std::move(b.obj);
}

}  // namespace catlas
