#include "contact/pc_conditions.h"

#include <algorithm>
#include <cmath>

#include "contact/element_feature.h"
#include "contact/projection.h"

namespace catlas {
namespace {

int dimOf(const ElementRef& e) { return e.kind == ElementKind::Face ? 2 : e.kind == ElementKind::Edge ? 1 : 0; }

Feature makeFeature(const Object& o, const ElementRef& e, int feature, const Pose& pose) {
  if (e.kind == ElementKind::Face) return Feature::face(o, feature, pose);
  if (e.kind == ElementKind::Edge) return Feature::edgePiece(o, e.index, feature, pose);
  return Feature::vertex(o, e.index, pose);
}

struct ElementSample {
  int feature;
  std::array<double, 2> x;
  Vec3 p;  // B frame
};

std::vector<ElementSample> sampleElement(const ContactModel& m, bool ofA, const ElementRef& e, const Pose& pose) {
  const Object& o = ofA ? m.a() : m.b();
  std::vector<ElementSample> out;
  if (e.kind == ElementKind::Vertex) {
    out.push_back({-1, {0, 0}, pose * o.vertices[e.index].position});
  } else if (e.kind == ElementKind::Edge) {
    for (int k = 0; k < int(o.edges[e.index].pieces.size()); ++k) {
      const Feature f = Feature::edgePiece(o, e.index, k, pose);
      for (int i = 0; i <= 32; ++i) {
        const double t = f.range(0).lo + f.range(0).length() * i / 32;
        out.push_back({k, {t, 0}, f.point(&t)});
      }
    }
  } else {
    std::vector<const SurfaceSample*> mine;
    for (const SurfaceSample& s : m.samples(ofA))
      if (o.patchFace[s.patch] == e.index) mine.push_back(&s);
    const size_t stride = std::max<size_t>(1, mine.size() / 400);
    for (size_t i = 0; i < mine.size(); i += stride) out.push_back({mine[i]->patch, {mine[i]->uv.x(), mine[i]->uv.y()}, pose * mine[i]->p});
  }
  return out;
}

struct NearestPair {
  double d;
  ElementSample a, b;
};

// Nearest sample pairs between two elements, the closest first, keeping pairs apart from each other.
std::vector<NearestPair> nearestPairs(const ContactModel& m, const PrincipalContact& pc, const Pose& pose, int count) {
  const std::vector<ElementSample> sa = sampleElement(m, true, pc.a, pose), sb = sampleElement(m, false, pc.b, Pose::Identity());
  std::vector<NearestPair> all;
  for (const ElementSample& a : sa) {
    NearestPair best{1e300, a, sb.front()};
    for (const ElementSample& b : sb) {
      const double d = (a.p - b.p).squaredNorm();
      if (d < best.d) best = {d, a, b};
    }
    all.push_back(best);
  }
  std::sort(all.begin(), all.end(), [](const NearestPair& x, const NearestPair& y) { return x.d < y.d; });
  std::vector<NearestPair> chosen;
  const double apart = 0.2 * m.a().size();
  for (const NearestPair& p : all) {
    bool far = true;
    for (const NearestPair& c : chosen) far = far && (c.a.p - p.a.p).norm() > apart;
    if (far) chosen.push_back(p);
    if (int(chosen.size()) == count) break;
  }
  while (int(chosen.size()) < count) chosen.push_back(all[chosen.size() % all.size()]);
  return chosen;
}

// Moves face parameters at or near a pole to 1 % of the range inside the rectangle. Near counts too:
// within a finite-difference step of the pole the Jacobian's step crosses it, where the normal
// flips, and one huge entry hides the other conditions' rank (an ellipsoid's pole read 6 DOF).
void offPole(const Feature& f, std::array<double, 2>& x) {
  constexpr double inside = 1e-2;
  int across = -1;
  if (!f.atPole(x.data(), across, inside)) return;
  const int k = 1 - across;
  const Interval r = f.range(k);
  x[k] = x[k] <= r.mid() ? r.lo + inside * r.length() : r.hi - inside * r.length();
}

// The start of B's parameters for a point q (B frame) on element e of B.
void projectParams(const ContactModel& m, const ElementRef& e, const Vec3& q, int& feature, std::array<double, 2>& x) {
  if (e.kind == ElementKind::Face) {
    const Projection pr = projectToFace(m.b(), e.index, q);
    feature = pr.patch, x = {pr.uv.x(), pr.uv.y()};
  } else if (e.kind == ElementKind::Edge) {
    const Projection pr = projectToEdge(m.b(), e.index, q);
    feature = pr.piece, x = {pr.uv.x(), 0};
  }
}

// Which of n + 1 evenly spaced samples along parameter k of the line (the others at `at`) face the
// other element: project onto it, in its object's frame (toOther), inside rather than at its boundary.
std::vector<bool> facingSamples(const Feature& line, int k, const std::array<double, 2>& at, const Object& o,
                                const ElementRef& other, const Pose& toOther, int n) {
  const Interval r = line.range(k);
  std::vector<bool> facing(size_t(n) + 1, false);
  for (int i = 0; i <= n; ++i) {
    std::array<double, 2> x = at;
    x[k] = r.lo + r.length() * i / n;
    const Vec3 ql = toOther * line.point(x.data());
    const Projection pr = other.kind == ElementKind::Face ? projectToFace(o, other.index, ql) : projectToEdge(o, other.index, ql);
    facing[size_t(i)] = !pr.onBoundary;
  }
  return facing;
}

// The longest circular run of true among samples 0..n-1 (sample n is sample 0 again): its first
// sample and length; length 0 when there is none.
std::pair<int, int> longestCircularRun(const std::vector<bool>& facing, int n) {
  int bestStart = -1, bestLen = 0;
  for (int s0 = 0; s0 < n; ++s0) {
    if (!facing[size_t(s0)] || facing[size_t((s0 + n - 1) % n)]) continue;  // runs start after a gap
    int len = 0;
    while (len < n && facing[size_t((s0 + len) % n)]) ++len;
    if (len > bestLen) bestStart = s0, bestLen = len;
  }
  return {bestStart, bestLen};
}

// Parameters spread along a line element (straight edge or ruling) over the part that faces the other
// element at this pose (A's pose: the line's points, in B's frame, are projected onto the other element
// in its own object's frame); fractions of that part. Along a closed edge (periodic parameter) the part
// is the longest run of facing samples round the seam, which may wrap past the parameter's end.
std::vector<double> spreadAlong(const Feature& line, int k, const std::array<double, 2>& at, const ContactModel& m,
                                const ElementRef& other, bool otherIsB, const Pose& pose, const std::vector<double>& fractions) {
  const Interval r = line.range(k);
  const Pose toOther = otherIsB ? Pose::Identity() : pose.inverse();
  const Object& o = otherIsB ? m.b() : m.a();
  // 33 samples along the line; where fewer than two face the other element (a contact shorter than
  // the sample spacing, as a half-disc across the end of a cylinder's ruling), 257.
  int n = 32;
  std::vector<bool> facing = facingSamples(line, k, at, o, other, toOther, n);
  if (std::count(facing.begin(), facing.end(), true) < 2) facing = facingSamples(line, k, at, o, other, toOther, n = 256);
  const double h = r.length() / n;
  double lo = r.hi, hi = r.lo;
  if (line.periodic(k) && !std::all_of(facing.begin(), facing.end() - 1, [](bool f) { return f; })) {
    const auto [start, len] = longestCircularRun(facing, n);
    if (len > 0) lo = r.lo + start * h, hi = lo + (len - 1) * h;
  } else {
    for (int i = 0; i <= n; ++i)
      if (facing[size_t(i)]) lo = std::min(lo, r.lo + r.length() * i / n), hi = std::max(hi, r.lo + r.length() * i / n);
  }
  if (!(hi > lo)) {
    // Nothing (or one sample) faces it: around where the contact was (the hint's parameter), else the
    // whole line.
    lo = std::max(r.lo, at[k] - r.length() / 64), hi = std::min(r.hi, at[k] + r.length() / 64);
    if (!(hi > lo)) lo = r.lo, hi = r.hi;
  }
  std::vector<double> out;
  for (double f : fractions) {
    double t = lo + f * (hi - lo);
    if (t > r.hi) t -= r.length();  // past the seam: the same point of the closed edge
    out.push_back(t);
  }
  return out;
}

// What a smooth edge adds (PointPair::seamA, seamB), from which sides have a normal of their own (a
// seam's faces', a face's): both, opposite normals; one, the other side's crease edge in its plane.
enum class SeamTerm { None, OppositeNormals, EdgeOfBInAsPlane, EdgeOfAInBsPlane };

SeamTerm seamTerm(const PointPair& pp, int dimA, int dimB) {
  if (!pp.seamA && !pp.seamB) return SeamTerm::None;
  const bool normalA = pp.seamA || dimA == 2, normalB = pp.seamB || dimB == 2;
  if (normalA && normalB) return SeamTerm::OppositeNormals;
  return normalA ? SeamTerm::EdgeOfBInAsPlane : SeamTerm::EdgeOfAInBsPlane;
}

// The rows of seamTerm: the contact normal is the seam's faces' normal.
void seamRows(const PointPair& pp, const Feature& fa, const Feature& fb, const FeatureEval& ea, const FeatureEval& eb,
              std::vector<double>& out) {
  if (!pp.seamA && !pp.seamB) return;  // the usual case: no seam, no normal to fetch
  const Vec3 na = pp.seamA ? fa.sideFaceNormal(pp.xa.data()) : ea.n, nb = pp.seamB ? fb.sideFaceNormal(pp.xb.data()) : eb.n;
  switch (seamTerm(pp, fa.dim(), fb.dim())) {
    case SeamTerm::OppositeNormals: {
      const Vec3 s = na + nb;
      out.insert(out.end(), {s.x(), s.y(), s.z()});
      break;
    }
    case SeamTerm::EdgeOfBInAsPlane: out.push_back(eb.d[0].normalized().dot(na)); break;
    case SeamTerm::EdgeOfAInBsPlane: out.push_back(ea.d[0].normalized().dot(nb)); break;
    case SeamTerm::None: break;
  }
}

int seamRowCount(const PointPair& pp, int dimA, int dimB) {
  const SeamTerm t = seamTerm(pp, dimA, dimB);
  return t == SeamTerm::None ? 0 : t == SeamTerm::OppositeNormals ? 3 : 1;
}

Tangency pointTangency(const PrincipalContact& pc, const Feature& fa, const Feature& fb, const NearestPair& np) {
  const ElementKind ka = pc.a.kind, kb = pc.b.kind;
  if (ka == ElementKind::Face && kb == ElementKind::Face) return Tangency::FaceFace;
  if (ka == ElementKind::Edge && kb == ElementKind::Face) return Tangency::EdgeFace;
  if (ka == ElementKind::Face && kb == ElementKind::Edge) return Tangency::FaceEdge;
  if (ka == ElementKind::Edge && kb == ElementKind::Edge) {
    const Vec3 ta = fa.eval(np.a.x.data()).d[0].normalized(), tb = fb.eval(np.b.x.data()).d[0].normalized();
    return ta.cross(tb).norm() < 0.1 ? Tangency::EdgeEdge : Tangency::None;
  }
  return Tangency::None;
}

// The parameter across the rulings of a line contact's face on one side (-1: not a ruled face, or
// the two points on different patches): the line's own side runs along `along`; the other side's
// rulings come from the model.
int rulingAcross(const ContactModel& m, bool ofA, const ElementRef& e, int patch, int otherPatch, int along) {
  if (e.kind != ElementKind::Face || patch != otherPatch || patch < 0) return -1;
  if ((ofA ? m.a() : m.b()).faces[e.index].planar) return -1;
  if (along >= 0) return 1 - along;
  const int ruling = m.rulings(ofA)[patch];
  return ruling == 1 ? 0 : ruling == 2 ? 1 : -1;
}

// The second point of a line contact shares the first's ruling on every ruled face side: on a ruled
// face the line is one of its rulings (App. A), and only that holds the contact's codimension.
void shareRulings(const ContactModel& m, const PointPair& first, PointPair& pp, int alongA, int alongB, const PrincipalContact& pc) {
  pp.rulingAcrossA = rulingAcross(m, true, pc.a, pp.featureA, first.featureA, alongA);
  pp.rulingAcrossB = rulingAcross(m, false, pc.b, pp.featureB, first.featureB, alongB);
  if (pp.rulingAcrossA >= 0 || pp.rulingAcrossB >= 0) pp.sameRulingAs = 0;
}

PCCondition lineCondition(const ContactModel& m, const PrincipalContact& pc, const Pose& pose, const NearestPair& np) {
  PCCondition c{pc, {}};
  const Object& A = m.a();
  const Object& B = m.b();
  // Which side carries the line: a straight edge, or a non-planar ruled face (planar faces take any).
  const bool aEdge = pc.a.kind == ElementKind::Edge, bEdge = pc.b.kind == ElementKind::Edge;
  const bool aPlanar = pc.a.kind == ElementKind::Face && A.faces[pc.a.index].planar;
  const bool lineOnA = aEdge || (!bEdge && !aPlanar);
  const Feature fa = makeFeature(A, pc.a, np.a.feature, pose), fb = makeFeature(B, pc.b, np.b.feature, Pose::Identity());
  const Feature& line = lineOnA ? fa : fb;
  const ElementRef lineEl = lineOnA ? pc.a : pc.b;
  const int ruling = lineEl.kind == ElementKind::Face ? m.rulings(lineOnA)[line.patch()] : 0;
  const int along = lineEl.kind == ElementKind::Edge ? 0 : (ruling == 1 ? 1 : 0);  // parameter along the line
  const std::array<double, 2> at = lineOnA ? np.a.x : np.b.x;
  const std::vector<double> ts = spreadAlong(line, along, at, m, lineOnA ? pc.b : pc.a, lineOnA, pose, {0.2, 0.8});
  for (int k = 0; k < 2; ++k) {
    PointPair pp;
    pp.featureA = np.a.feature, pp.featureB = np.b.feature;
    pp.xa = np.a.x, pp.xb = np.b.x;
    std::array<double, 2>& lx = lineOnA ? pp.xa : pp.xb;
    std::array<bool, 2>& fixed = lineOnA ? pp.fixedA : pp.fixedB;
    lx[along] = ts[k];
    fixed[along] = true;
    // The other side starts at the projection of the line point.
    const Vec3 q = line.point(lx.data());
    if (lineOnA) projectParams(m, pc.b, q, pp.featureB, pp.xb);
    else {
      const Projection pr = pc.a.kind == ElementKind::Face ? projectToFace(A, pc.a.index, pose.inverse() * q)
                                                            : projectToEdge(A, pc.a.index, pose.inverse() * q);
      pp.featureA = pc.a.kind == ElementKind::Face ? pr.patch : pr.piece;
      pp.xa = {pr.uv.x(), pr.uv.y()};
    }
    if (k == 1) shareRulings(m, c.pairs[0], pp, lineOnA ? along : -1, lineOnA ? -1 : along, pc);
    if (k == 0 && pc.a.kind == ElementKind::Face && pc.b.kind == ElementKind::Face) pp.tangency = Tangency::FaceFace;
    if (k == 0 && pc.a.kind == ElementKind::Edge && pc.b.kind == ElementKind::Face && !B.faces[pc.b.index].planar)
      pp.tangency = Tangency::EdgeFace;
    if (k == 0 && pc.a.kind == ElementKind::Face && pc.b.kind == ElementKind::Edge && !A.faces[pc.a.index].planar)
      pp.tangency = Tangency::FaceEdge;
    c.pairs.push_back(pp);
  }
  return c;
}

PCCondition planeCondition(const ContactModel& m, const PrincipalContact& pc, const Pose& pose, const NearestPair& np) {
  PCCondition c{pc, {}};
  const Object& A = m.a();
  if (pc.a.kind == ElementKind::Face && pc.b.kind == ElementKind::Face) {
    // A point of A's face that lies over B's face (nearest to the middle of the overlap), fixed.
    const std::vector<ElementSample> sa = sampleElement(m, true, pc.a, pose);
    std::vector<const ElementSample*> over;
    Vec3 centre = Vec3::Zero();
    for (const ElementSample& s : sa) {
      const Projection pr = projectToFace(m.b(), pc.b.index, s.p);
      if (!pr.onBoundary) over.push_back(&s), centre += s.p;
    }
    const ElementSample* pick = &np.a;
    if (!over.empty()) {
      centre /= double(over.size());
      for (const ElementSample* s : over)
        if ((s->p - centre).norm() < (pick->p - centre).norm() || pick == &np.a) pick = s;
    }
    PointPair pp;
    pp.featureA = pick->feature, pp.xa = pick->x, pp.fixedA = {true, true};
    projectParams(m, pc.b, pick->p, pp.featureB, pp.xb);
    pp.tangency = Tangency::FaceFace;
    c.pairs.push_back(pp);
    return c;
  }
  // A planar curved edge on a planar face: three of its points.
  const bool edgeOnA = pc.a.kind == ElementKind::Edge;
  const Feature fe = edgeOnA ? makeFeature(A, pc.a, np.a.feature, pose) : makeFeature(m.b(), pc.b, np.b.feature, Pose::Identity());
  const std::vector<double> ts = spreadAlong(fe, 0, edgeOnA ? np.a.x : np.b.x, m, edgeOnA ? pc.b : pc.a, edgeOnA, pose, {0.1, 0.5, 0.9});
  for (double t : ts) {
    PointPair pp;
    pp.featureA = np.a.feature, pp.featureB = np.b.feature, pp.xa = np.a.x, pp.xb = np.b.x;
    const Vec3 q = fe.point(&t);
    if (edgeOnA) {
      pp.xa = {t, 0}, pp.fixedA = {true, true};
      projectParams(m, pc.b, q, pp.featureB, pp.xb);
    } else {
      pp.xb = {t, 0}, pp.fixedB = {true, true};
      const Projection pr = projectToFace(A, pc.a.index, pose.inverse() * q);
      pp.featureA = pr.patch, pp.xa = {pr.uv.x(), pr.uv.y()};
    }
    c.pairs.push_back(pp);
  }
  return c;
}

}  // namespace

bool smoothEdge(const Object& o, const ElementRef& e) { return e.kind == ElementKind::Edge && o.edges[e.index].smooth; }

std::vector<PCCondition> buildConditions(const ContactModel& m, const ContactFormation& cf, const Pose& pose,
                                         const Analysis* hint) {
  std::vector<PCCondition> out;
  for (const auto& [pc, n] : cf.entries()) {
    // Sampled starts only where the hint has too few regions of this PC to replace them all (the
    // sampling is a quadratic search over both elements' samples, and the hint is the usual case).
    int hinted = 0;
    if (hint)
      for (const ContactRegion& r : hint->regions) hinted += r.pc == pc;
    std::vector<NearestPair> starts = hinted >= n ? std::vector<NearestPair>(n) : nearestPairs(m, pc, pose, n);
    // Exact contact points of the same PC found by analyse() replace the sampled starts.
    if (hint) {
      int k = 0;
      for (const ContactRegion& r : hint->regions) {
        if (!(r.pc == pc) || k >= n) continue;
        NearestPair& np = starts[k++];
        np.a.feature = r.featureA, np.a.x = r.xa;
        np.b.feature = r.featureB, np.b.x = r.xb;
        // B's side from A's contact point where A is now (the hint may be from a nearby pose).
        if (pc.b.kind != ElementKind::Vertex && pc.a.kind != ElementKind::Vertex) {
          const Vec3 q = makeFeature(m.a(), pc.a, np.a.feature, pose).point(np.a.x.data());
          projectParams(m, pc.b, q, np.b.feature, np.b.x);
        }
      }
    }
    // Off the poles: there one parameter does nothing and the solve would stall.
    for (NearestPair& np : starts) {
      if (pc.a.kind == ElementKind::Face) offPole(Feature::face(m.a(), np.a.feature, pose), np.a.x);
      if (pc.b.kind == ElementKind::Face) offPole(Feature::face(m.b(), np.b.feature, Pose::Identity()), np.b.x);
    }
    for (int k = 0; k < n; ++k) {
      const NearestPair& np = starts[k];
      if (pc.type == ContactType::Line) {
        out.push_back(lineCondition(m, pc, pose, np));
      } else if (pc.type == ContactType::Plane) {
        out.push_back(planeCondition(m, pc, pose, np));
      } else {
        PointPair pp;
        pp.featureA = np.a.feature, pp.featureB = np.b.feature, pp.xa = np.a.x, pp.xb = np.b.x;
        const Feature fa = makeFeature(m.a(), pc.a, np.a.feature, pose), fb = makeFeature(m.b(), pc.b, np.b.feature, Pose::Identity());
        pp.tangency = pointTangency(pc, fa, fb, np);
        pp.seamA = smoothEdge(m.a(), pc.a) && pc.b.kind != ElementKind::Vertex;
        pp.seamB = smoothEdge(m.b(), pc.b) && pc.a.kind != ElementKind::Vertex;
        out.push_back({pc, {pp}});
      }
    }
  }
  return out;
}

namespace {

// How far apart two points' parameters across the rulings are, as a fraction of the range; the
// short way round where the parameter is periodic (a cylinder's angle either side of its seam).
double acrossGap(const Feature& f, int k, const std::array<double, 2>& x, const std::array<double, 2>& first) {
  const double length = std::max(f.range(k).length(), 1e-12);
  double d = (x[k] - first[k]) / length;
  if (f.periodic(k)) d -= std::round(d);
  return d;
}

}  // namespace

void pairResiduals(const ContactModel& m, const PCCondition& c, size_t k, const Pose& pose, std::vector<double>& out) {
  const double L = m.lengthScale();
  const PointPair& pp = c.pairs[k];
  const Feature fa = makeFeature(m.a(), c.pc.a, pp.featureA, pose), fb = makeFeature(m.b(), c.pc.b, pp.featureB, Pose::Identity());
  // A face's eval carries its normal, the very numbers faceNormal would compute again from the
  // same derivatives (half of the formulas' evaluations here were that repeat).
  const FeatureEval ea = fa.eval(pp.xa.data()), eb = fb.eval(pp.xb.data());
  const Vec3 r = (ea.p - eb.p) / L;
  out.insert(out.end(), {r.x(), r.y(), r.z()});
  switch (pp.tangency) {
    case Tangency::FaceFace: {
      const Vec3 s = ea.n + eb.n;
      out.insert(out.end(), {s.x(), s.y(), s.z()});
      break;
    }
    case Tangency::EdgeFace: out.push_back(ea.d[0].normalized().dot(eb.n)); break;
    case Tangency::FaceEdge: out.push_back(eb.d[0].normalized().dot(ea.n)); break;
    case Tangency::EdgeEdge: {
      const Vec3 x = ea.d[0].normalized().cross(eb.d[0].normalized());
      out.insert(out.end(), {x.x(), x.y(), x.z()});
      break;
    }
    case Tangency::None: break;
  }
  seamRows(pp, fa, fb, ea, eb, out);
  if (pp.sameRulingAs >= 0) {
    // Both points on one ruling: the parameter across the rulings agrees.
    const PointPair& first = c.pairs[pp.sameRulingAs];
    if (pp.rulingAcrossA >= 0) out.push_back(acrossGap(fa, pp.rulingAcrossA, pp.xa, first.xa));
    if (pp.rulingAcrossB >= 0) out.push_back(acrossGap(fb, pp.rulingAcrossB, pp.xb, first.xb));
  }
}

int pairRowCount(const PCCondition& c, size_t k) {
  const PointPair& pp = c.pairs[k];
  int rows = 3;
  switch (pp.tangency) {
    case Tangency::FaceFace: case Tangency::EdgeEdge: rows += 3; break;
    case Tangency::EdgeFace: case Tangency::FaceEdge: rows += 1; break;
    case Tangency::None: break;
  }
  rows += seamRowCount(pp, dimOf(c.pc.a), dimOf(c.pc.b));
  if (pp.sameRulingAs >= 0) rows += int(pp.rulingAcrossA >= 0) + int(pp.rulingAcrossB >= 0);
  return rows;
}

int pairParameterCount(const PCCondition& c, size_t k) {
  const PointPair& pp = c.pairs[k];
  int n = 0;
  for (int i = 0; i < dimOf(c.pc.a); ++i) n += !pp.fixedA[i];
  for (int i = 0; i < dimOf(c.pc.b); ++i) n += !pp.fixedB[i];
  return n;
}

void conditionResiduals(const ContactModel& m, const std::vector<PCCondition>& conds, const Pose& pose, std::vector<double>& out) {
  out.clear();
  for (const PCCondition& c : conds)
    for (size_t k = 0; k < c.pairs.size(); ++k) pairResiduals(m, c, k, pose, out);
}

std::vector<double> freeParameters(const std::vector<PCCondition>& conds) {
  std::vector<double> x;
  for (const PCCondition& c : conds)
    for (const PointPair& pp : c.pairs) {
      for (int k = 0; k < dimOf(c.pc.a); ++k)
        if (!pp.fixedA[k]) x.push_back(pp.xa[k]);
      for (int k = 0; k < dimOf(c.pc.b); ++k)
        if (!pp.fixedB[k]) x.push_back(pp.xb[k]);
    }
  return x;
}

std::vector<ParameterRange> freeParameterRanges(const ContactModel& m, const std::vector<PCCondition>& conds) {
  std::vector<ParameterRange> out;
  for (const PCCondition& c : conds)
    for (const PointPair& pp : c.pairs) {
      const Feature fa = makeFeature(m.a(), c.pc.a, pp.featureA, Pose::Identity());
      const Feature fb = makeFeature(m.b(), c.pc.b, pp.featureB, Pose::Identity());
      for (int k = 0; k < dimOf(c.pc.a); ++k)
        if (!pp.fixedA[k]) out.push_back({fa.range(k), fa.periodic(k)});
      for (int k = 0; k < dimOf(c.pc.b); ++k)
        if (!pp.fixedB[k]) out.push_back({fb.range(k), fb.periodic(k)});
    }
  return out;
}

void setFreeParameters(std::vector<PCCondition>& conds, const std::vector<double>& x) {
  size_t i = 0;
  for (PCCondition& c : conds)
    for (PointPair& pp : c.pairs) {
      for (int k = 0; k < dimOf(c.pc.a); ++k)
        if (!pp.fixedA[k]) pp.xa[k] = x[i++];
      for (int k = 0; k < dimOf(c.pc.b); ++k)
        if (!pp.fixedB[k]) pp.xb[k] = x[i++];
    }
}

namespace {

// x (on patch `patch` of o's face) held at a side of the patch's rectangle where a smooth join inside
// the face (not an edge) continues onto another patch: the same point on that patch, by the join's
// running parameter (linear along both sides: a start for the solve, which then corrects it).
bool acrossFaceJoin(const Object& o, int& patch, std::array<double, 2>& x) {
  const Feature f = Feature::face(o, patch, Pose::Identity());
  for (int k = 0; k < 2; ++k) {
    if (f.periodic(k)) continue;
    const Interval r = f.range(k);
    const double e = 1e-9 * r.length();
    const bool atLo = x[k] <= r.lo + e, atHi = x[k] >= r.hi - e;
    if (!atLo && !atHi) continue;
    const Side side = k == 0 ? (atLo ? Side::U0 : Side::U1) : (atLo ? Side::V0 : Side::V1);
    const double t = x[1 - k];
    for (const SideJoin& j : o.joins) {
      if (!j.smooth || j.edge >= 0) continue;
      for (int end = 0; end < 2; ++end) {
        const SideSpan& here = end ? j.b : j.a;
        const SideSpan& there = end ? j.a : j.b;
        if (here.patch != patch || here.side != side || there.patch == patch || !here.t.contains(t, e)) continue;
        if (o.patchFace[there.patch] != o.patchFace[patch]) continue;
        double frac = (t - here.t.lo) / std::max(here.t.length(), 1e-300);
        if (j.reversed) frac = 1 - frac;
        const Vec2 uv = o.patches[there.patch].sidePoint(there.side, there.t.lo + frac * there.t.length());
        patch = there.patch;
        x = {uv.x(), uv.y()};
        return true;
      }
    }
  }
  return false;
}

// x on piece `piece` of o's edge, at the piece's end where the next (or previous) piece of the edge
// begins: the same point on that piece. A closed edge's last piece goes on with its first.
bool acrossEdgePieces(const Object& o, int edge, int& piece, std::array<double, 2>& x) {
  const Edge& ed = o.edges[edge];
  const int n = int(ed.pieces.size());
  if (n < 2) return false;
  const EdgePiece& p = ed.pieces[piece];
  const double e = 1e-9 * p.span.t.length();
  const bool atLo = x[0] <= p.span.t.lo + e, atHi = x[0] >= p.span.t.hi - e;
  if (!atLo && !atHi) return false;
  // Along the edge a piece runs from lo to hi, or from hi to lo when reversed.
  const bool atEnd = atHi != p.reversed;
  const int next = atEnd ? piece + 1 : piece - 1;
  if ((next < 0 || next >= n) && !ed.closed) return false;
  const int to = (next + n) % n;
  const EdgePiece& q = ed.pieces[to];
  // Entering `to` from its start (when going forward) or its end (going back).
  const bool atStartOfTo = atEnd;
  x[0] = (atStartOfTo != q.reversed) ? q.span.t.lo : q.span.t.hi;
  piece = to;
  return true;
}

}  // namespace

bool crossJoins(const ContactModel& m, std::vector<PCCondition>& conds) {
  bool moved = false;
  auto cross = [&](const Object& o, const ElementRef& e, int& feature, std::array<double, 2>& x, const std::array<bool, 2>& fixed) {
    if (fixed[0] || fixed[1] || feature < 0) return;
    if (e.kind == ElementKind::Face) moved |= acrossFaceJoin(o, feature, x);
    else if (e.kind == ElementKind::Edge) moved |= acrossEdgePieces(o, e.index, feature, x);
  };
  for (PCCondition& c : conds)
    for (PointPair& pp : c.pairs) {
      if (pp.sameRulingAs >= 0) continue;
      cross(m.a(), c.pc.a, pp.featureA, pp.xa, pp.fixedA);
      cross(m.b(), c.pc.b, pp.featureB, pp.xb, pp.fixedB);
    }
  return moved;
}

void clampParameters(const ContactModel& m, std::vector<PCCondition>& conds) {
  for (PCCondition& c : conds)
    for (PointPair& pp : c.pairs) {
      makeFeature(m.a(), c.pc.a, pp.featureA, Pose::Identity()).clamp(pp.xa.data());
      makeFeature(m.b(), c.pc.b, pp.featureB, Pose::Identity()).clamp(pp.xb.data());
    }
}

}  // namespace catlas
