#include "contact/realise.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "contact/element_feature.h"
#include "contact/never_read.h"
#include "contact/pc_conditions.h"

namespace catlas {
namespace {

// z = (translation / L, rotation vector, contact parameters): translations in units of the length
// scale so that a minimum-norm step weighs turning and shifting alike.
Pose poseFrom(const Pose& base, const Eigen::VectorXd& z, double L) {
  Pose p = Pose::Identity();
  const Vec3 dr(z[3], z[4], z[5]);
  const double a = dr.norm();
  const Eigen::Matrix3d R = a > 0 ? Eigen::AngleAxisd(a, dr / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
  p.linear() = R * base.linear();
  p.translation() = base.translation() + L * Vec3(z[0], z[1], z[2]);
  return p;
}

struct Solve {
  const ContactModel& m;
  std::vector<PCCondition> conds;
  Pose base;
  bool translationOnly = false;  // keep A's orientation (restore contacts by moving A only)

  Eigen::VectorXd residual(const Eigen::VectorXd& z) {
    std::vector<double> params(z.data() + 6, z.data() + z.size());
    setFreeParameters(conds, params);
    std::vector<double> r;
    conditionResiduals(m, conds, poseFrom(base, z, m.lengthScale()), r);
    return Eigen::Map<Eigen::VectorXd>(r.data(), Eigen::Index(r.size()));
  }

  // Where each point pair's rows sit in the residual, and which pair each free parameter belongs to
  // (freeParameters' order): a parameter's Jacobian column is non-zero only in its pair's rows and
  // those of the pairs on its ruling, so only they are evaluated (the other rows' central
  // differences are exactly 0). The pose's six columns still take all rows.
  struct PairRows {
    size_t cond, pair;
    Eigen::Index first, count;
  };
  std::vector<PairRows> layout = {};
  std::vector<std::vector<size_t>> affects = {};  // per free parameter: indices into layout

  // False (and the Jacobian takes every row for every column) if the layout does not add up.
  bool buildLayout(Eigen::Index rows, Eigen::Index parameters) {
    layout.clear(), affects.clear();
    Eigen::Index first = 0;
    for (size_t c = 0; c < conds.size(); ++c)
      for (size_t k = 0; k < conds[c].pairs.size(); ++k) {
        layout.push_back({c, k, first, pairRowCount(conds[c], k)});
        first += layout.back().count;
      }
    for (size_t li = 0; li < layout.size(); ++li) {
      const PCCondition& c = conds[layout[li].cond];
      std::vector<size_t> rowsOf{li};
      for (size_t lj = 0; lj < layout.size(); ++lj)
        if (layout[lj].cond == layout[li].cond && c.pairs[layout[lj].pair].sameRulingAs == int(layout[li].pair)) rowsOf.push_back(lj);
      for (int i = 0; i < pairParameterCount(c, layout[li].pair); ++i) affects.push_back(rowsOf);
    }
    const bool ok = first == rows && Eigen::Index(affects.size()) == parameters;
    if (!ok) affects.clear();
    return ok;
  }

  // The rows of the pairs `which` at z (their parameters set from z).
  Eigen::VectorXd someResiduals(const Eigen::VectorXd& z, const std::vector<size_t>& which) {
    std::vector<double> params(z.data() + 6, z.data() + z.size());
    setFreeParameters(conds, params);
    const Pose p = poseFrom(base, z, m.lengthScale());
    std::vector<double> r;
    for (size_t li : which) pairResiduals(m, conds[layout[li].cond], layout[li].pair, p, r);
    return Eigen::Map<Eigen::VectorXd>(r.data(), Eigen::Index(r.size()));
  }

  void clampZ(Eigen::VectorXd& z) {
    std::vector<double> params(z.data() + 6, z.data() + z.size());
    setFreeParameters(conds, params);
    clampParameters(m, conds);
    const std::vector<double> back = freeParameters(conds);
    for (size_t i = 0; i < back.size(); ++i) z[6 + Eigen::Index(i)] = back[i];
  }

  // Levenberg-Marquardt with plain (identity) damping: the conditions rarely fix all unknowns, and
  // identity damping makes each step the smallest move that reduces them (minimum-norm Gauss-Newton
  // as the damping shrinks), so the solution stays near the start. Returns the final residual norm.
  double run(Pose& pose, int iterations) {
    base = pose;
    const std::vector<double> p0 = freeParameters(conds);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(6 + Eigen::Index(p0.size()));
    for (size_t i = 0; i < p0.size(); ++i) z[6 + Eigen::Index(i)] = p0[i];
    Eigen::VectorXd F = residual(z);
    double cost = F.squaredNorm(), lambda = 1e-3;
    for (int it = 0; it < iterations && std::sqrt(cost) > 1e-12; ++it) {
      buildLayout(F.size(), z.size() - 6);  // each iteration: cheap, and safe whatever crossJoins moved
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(F.size(), z.size());
      for (Eigen::Index k = 0; k < z.size(); ++k) {
        const double h = 1e-7;
        Eigen::VectorXd zp = z, zm = z;
        zp[k] += h, zm[k] -= h;
        if (k < 6 || size_t(k - 6) >= affects.size()) {
          J.col(k) = (residual(zp) - residual(zm)) / (2 * h);
          continue;
        }
        const std::vector<size_t>& which = affects[size_t(k - 6)];
        const Eigen::VectorXd d = (someResiduals(zp, which) - someResiduals(zm, which)) / (2 * h);
        Eigen::Index at = 0;
        for (size_t li : which) {
          J.col(k).segment(layout[li].first, layout[li].count) = d.segment(at, layout[li].count);
          at += layout[li].count;
        }
      }
      if (translationOnly) J.middleCols<3>(3).setZero();
      residual(z);  // restore the parameters of z
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::VectorXd g = J.transpose() * F;
      bool improved = false;
      for (int tries = 0; tries < 10 && !improved; ++tries) {
        Eigen::MatrixXd A = JtJ;
        // Damp the pose, hardly the contact parameters: the nearest pose is wanted, wherever on the
        // elements the contact then lies.
        const double mu = lambda * (JtJ.diagonal().maxCoeff() + 1e-12);
        A.diagonal().head<6>().array() += mu;
        A.diagonal().tail(A.rows() - 6).array() += 1e-6 * mu;
        Eigen::VectorXd zn = z - A.ldlt().solve(g);
        // Keep each step's rotation small: the linearisation holds only near the current pose.
        const double rot = zn.segment<3>(3).norm();
        if (rot > 0.5) zn.segment<3>(3) *= 0.5 / rot;
        clampZ(zn);
        const Eigen::VectorXd Fn = residual(zn);
        if (Fn.squaredNorm() < cost) {
          // Re-base on the accepted pose so rotations compose exactly.
          base = poseFrom(base, zn, m.lengthScale());
          zn.head<6>().setZero();
          z = zn, F = Fn, cost = Fn.squaredNorm();
          lambda = std::max(lambda / 5, 1e-12);
          improved = true;
          // A point held at a patch's side or an edge piece's end where its element goes on: on the
          // next patch or piece, the next step can carry it further (the residual is the same).
          if (crossJoins(m, conds)) {
            const std::vector<double> moved = freeParameters(conds);
            for (size_t i = 0; i < moved.size(); ++i) z[6 + Eigen::Index(i)] = moved[i];
            F = residual(z), cost = F.squaredNorm();
          }
        } else {
          lambda *= 8;
          residual(z);
        }
      }
      if (!improved) break;
    }
    residual(z);
    pose = poseFrom(base, z, m.lengthScale());
    return std::sqrt(cost);
  }
};

Pose perturbed(const Pose& p, std::mt19937& rng, double transScale) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Vec3 dr(n(rng), n(rng), n(rng)), dt(n(rng), n(rng), n(rng));
  Eigen::VectorXd z(6);
  z << transScale * dt, 0.25 * dr;
  return poseFrom(p, z, 1.0);
}

}  // namespace

double solveConditions(const ContactModel& m, std::vector<PCCondition>& conds, Pose& pose, int iterations,
                       bool translationOnly) {
  Solve solve{m, std::move(conds), pose, translationOnly};
  const double res = solve.run(pose, iterations);
  conds = std::move(solve.conds);
  return res;
}

RealiseResult realiseKeepingHeldPose(const ContactModel& m, const ContactFormation& cf, const Pose& pose) {
  RealiseResult r;
  r.analysis = analyse(m, pose);
  if (!r.analysis.penetration && r.analysis.cf == cf) {
    r.ok = true;
    r.pose = pose;
    return r;
  }
  return realise(m, cf, pose);
}

namespace {
// realise()'s and realiseAnywhere()'s message for a CF no pose reads (contact/never_read.h).
std::string noPoseReads(const ContactModel& m, const ContactFormation& cf, const std::string& why) {
  return "no pose reads " + cf.text(m.a(), m.b()) + ": " + why;
}
}  // namespace

RealiseResult realise(const ContactModel& m, const ContactFormation& cf, const Pose& start, const RealiseOptions& opt) {
  RealiseResult best;
  best.residual = 1e300;
  if (std::optional<std::string> why = whyNoPoseReads(cf, m.a(), m.b())) {
    // No start helps: say why instead of searching.
    best.pose = start;
    best.analysis = analyse(m, start);
    best.message = noPoseReads(m, cf, *why);
    return best;
  }
  std::mt19937 rng(opt.seed);
  Pose from = start;
  for (int s = 0; s < opt.starts; ++s) {
    if (s > 0) from = perturbed(start, rng, 0.05 * m.a().size() * (1 + s / 4));
    const Analysis here = analyse(m, from);
    Solve solve{m, buildConditions(m, cf, from, &here), from};
    Pose pose = from;
    const double res = solve.run(pose, opt.iterations);
    ++best.startsTried;
    if (res * m.lengthScale() > 0.05 * m.epsilon()) {
      if (res < best.residual) best.residual = res, best.pose = pose;
      continue;
    }
    const Analysis an = analyse(m, pose);
    if (!an.penetration && an.cf == cf) {
      best.ok = true, best.pose = pose, best.residual = res, best.analysis = an;
      return best;
    }
    if (res < best.residual) best.residual = res, best.pose = pose, best.analysis = an;
  }
  std::ostringstream os;
  os << "not realisable from here: " << best.startsTried << " starts tried, best residual " << best.residual;
  if (best.residual * m.lengthScale() <= 0.05 * m.epsilon())
    os << " (the conditions hold, but analyse finds " << (best.analysis.penetration ? "penetration" : best.analysis.cf.text(m.a(), m.b())) << ")";
  best.message = os.str();
  best.analysis = analyse(m, best.pose);
  return best;
}

namespace {

struct ElementPoint {
  Vec3 p;    // on the element, in its object's frame
  Vec3 out;  // away from the object there: a face's normal; for an edge or vertex, from the box centre
};

// Up to `count` points spread over element e of object o (A when ofA).
std::vector<ElementPoint> pointsOf(const ContactModel& m, bool ofA, const ElementRef& e, int count) {
  const Object& o = ofA ? m.a() : m.b();
  const Vec3 centre = 0.5 * (o.boxMin + o.boxMax);
  const auto outward = [&](const Vec3& q) {
    const Vec3 d = q - centre;
    return d.norm() > 1e-12 ? Vec3(d.normalized()) : Vec3::UnitZ();
  };
  std::vector<ElementPoint> out;
  if (e.kind == ElementKind::Vertex) {
    out.push_back({o.vertices[e.index].position, outward(o.vertices[e.index].position)});
  } else if (e.kind == ElementKind::Edge) {
    const Edge& ed = o.edges[e.index];
    for (int k = 0; k < count; ++k) {
      const double f = (k + 0.5) / count * double(ed.pieces.size());
      const int piece = std::min(int(f), int(ed.pieces.size()) - 1);
      const Feature fe = Feature::edgePiece(o, e.index, piece, Pose::Identity());
      const double t = fe.range(0).lo + (f - piece) * fe.range(0).length();
      const Vec3 q = fe.point(&t);
      out.push_back({q, outward(q)});
    }
  } else {
    // An interior lattice of each of the face's patch grids: about `count` points in all, the first
    // at the middle of the first patch. (Not evenly spaced sample indices: the samples are stored row
    // by row, and such indices all fell on one side of the patch, where its normal may be a
    // neighbour's; the starts there straddled the next face.)
    std::vector<int> patches;
    for (int pi = 0; pi < int(o.patches.size()); ++pi)
      if (o.patchFace[size_t(pi)] == e.index) patches.push_back(pi);
    if (patches.empty()) return out;
    const int perPatch = (count + int(patches.size()) - 1) / int(patches.size());
    const int side = std::max(1, int(std::ceil(std::sqrt(double(perPatch)))));
    for (int pi : patches) {
      const PatchGrid& g = m.grids(ofA)[size_t(pi)];
      for (int k = 0; k < side * side; ++k) {
        const int a = (k % side + side / 2) % side, b = (k / side + side / 2) % side;
        const int i = int(std::lround((a + 0.5) / side * g.nu)), j = int(std::lround((b + 0.5) / side * g.nv));
        const SurfaceSample& smp = m.samples(ofA)[size_t(g.at(std::clamp(i, 0, g.nu), std::clamp(j, 0, g.nv)))];
        out.push_back({smp.p, smp.n});
      }
    }
  }
  return out;
}

// Starts with A's element of a PC brought to its element of B from outside, at points spread over
// B's element, A turned so that its element faces B's there, then turned about that direction: for
// contacts on B's sides or underside, or in a cavity, which starts above B do not reach. First the
// CF's first PC at quarter turns; then, as a quarter turn lays A's faces parallel to B's where both
// are box-like (a cube whose vertical edge is to touch a wall comes flush with it instead), turns
// halfway between, tilted a little off the contact normal; then the same for the CF's other PCs.
RealiseResult realiseBeside(const ContactModel& m, const ContactFormation& cf, const RealiseOptions& opt) {
  RealiseResult last;
  struct Turn {
    double about, tilt;  // radians: about B's normal at the point, then across it
  };
  const std::vector<Turn> quarters = {{0, 0}, {M_PI / 2, 0}, {M_PI, 0}, {3 * M_PI / 2, 0}};
  const std::vector<Turn> between = {{M_PI / 4, 0.2}, {3 * M_PI / 4, -0.2}, {5 * M_PI / 4, 0.2}, {7 * M_PI / 4, -0.2}};
  // A's and B's points are found once per PC; the turn sets are tried in order, each at every point.
  auto tryAt = [&](const PrincipalContact& pc) {
    const std::vector<ElementPoint> onA = pointsOf(m, true, pc.a, 1), onB = pointsOf(m, false, pc.b, 8);
    if (onA.empty()) return false;
    const ElementPoint& a = onA.front();
    for (const std::vector<Turn>* turns : {&quarters, &between})
      for (const ElementPoint& b : onB) {
        const Eigen::Matrix3d face = Eigen::Quaterniond::FromTwoVectors(a.out, -b.out).toRotationMatrix();
        const Vec3 across = b.out.unitOrthogonal();
        for (const Turn& turn : *turns) {
          const Eigen::Matrix3d R = Eigen::AngleAxisd(turn.about, b.out).toRotationMatrix() *
                                    Eigen::AngleAxisd(turn.tilt, across).toRotationMatrix() * face;
          Pose p = Pose::Identity();
          p.linear() = R;
          p.translation() = b.p + 0.02 * m.lengthScale() * b.out - R * a.p;
          RealiseOptions one = opt;
          one.starts = 1;
          last = realise(m, cf, p, one);
          if (last.ok) return true;
        }
      }
    return false;
  };
  if (cf.empty()) return last;
  const PrincipalContact& first = cf.entries().begin()->first;
  if (tryAt(first)) return last;
  for (const auto& [pc, n] : cf.entries())
    if (!(pc == first) && tryAt(pc)) return last;
  return last;
}

}  // namespace

RealiseResult realiseAnywhere(const ContactModel& m, const ContactFormation& cf, const RealiseOptions& opt) {
  // Orientations: the 24 rotations of a cube, then A is put just above B.
  RealiseResult last;
  if (std::optional<std::string> why = whyNoPoseReads(cf, m.a(), m.b())) {
    last.message = noPoseReads(m, cf, *why);  // no orientation helps
    return last;
  }
  std::vector<Eigen::Matrix3d> rotations;
  for (int i = 0; i < 3; ++i)
    for (int s : {1, -1})
      for (int k = 0; k < 4; ++k) {
        Vec3 up = Vec3::Zero();
        up[i] = s;
        const Eigen::Matrix3d toUp = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), up).toRotationMatrix();
        rotations.push_back(toUp * Eigen::AngleAxisd(M_PI / 2 * k, Vec3::UnitZ()).toRotationMatrix());
      }
  const Vec3 cB = 0.5 * (m.b().boxMin + m.b().boxMax);
  const Vec3 cA = 0.5 * (m.a().boxMin + m.a().boxMax);
  for (const Eigen::Matrix3d& R : rotations) {
    Pose p = Pose::Identity();
    p.linear() = R;
    const Vec3 ext = (R * (m.a().boxMax - m.a().boxMin)).cwiseAbs();
    p.translation() = Vec3(cB.x(), cB.y(), m.b().boxMax.z() + 0.5 * ext.z()) - R * cA;
    RealiseOptions one = opt;
    one.starts = 2;
    last = realise(m, cf, p, one);
    if (last.ok) return last;
  }
  const RealiseResult beside = realiseBeside(m, cf, opt);
  if (beside.ok) return beside;
  last.message = "no pose found for " + cf.text(m.a(), m.b()) + " from 24 orientations above B nor from starts at its PCs' elements of B";
  return last;
}

namespace {

// Lines a line contact's element holds, as a dimension of the 4-dimensional space of lines: a plane
// holds a 2-parameter family, a ruled face its rulings (1), a straight edge itself (0).
int linesHeld(const Object& o, const ElementRef& e) {
  if (e.kind != ElementKind::Face) return 0;
  return o.faces[e.index].planar ? 2 : 1;
}

// A line contact's codimension: the line must be one of both elements' (4 - dA - dB conditions on
// the pose), and two faces must also be tangent along it (one more, the turn about the line). An
// edge or a ruled face on a plane: 2; an edge along a cylinder, or a cylinder on a cylinder: 3.
int lineCodimension(const PrincipalContact& pc, const Object& a, const Object& b) {
  const bool twoFaces = pc.a.kind == ElementKind::Face && pc.b.kind == ElementKind::Face;
  return 4 - linesHeld(a, pc.a) - linesHeld(b, pc.b) + int(twoFaces);
}

}  // namespace

int contactDof(const ContactFormation& cf, const Object& a, const Object& b) {
  int codim = 0;
  for (const auto& [pc, n] : cf.entries()) {
    int c = 1;
    if (pc.type == ContactType::Line) c = lineCodimension(pc, a, b);
    else if (pc.type == ContactType::Plane) c = 3;
    else if (pc.a.kind == ElementKind::Vertex && pc.b.kind == ElementKind::Vertex) c = 3;
    else if ((pc.a.kind == ElementKind::Vertex && pc.b.kind == ElementKind::Edge) ||
             (pc.a.kind == ElementKind::Edge && pc.b.kind == ElementKind::Vertex))
      c = 2;
    // A point contact on a smooth edge, with no vertex: its faces' normal is the contact normal, one
    // condition more (pc_conditions' seam rows), for each side that is one.
    else if (pc.type == ContactType::Point) c += int(smoothEdge(a, pc.a)) + int(smoothEdge(b, pc.b));
    codim += c * n;
  }
  return std::max(0, 6 - codim);
}

std::vector<PoseTangent> manifoldTangents(const ContactModel& m, const ContactFormation& cf, const Pose& pose, const Analysis* hint) {
  std::vector<PoseTangent> out;
  std::vector<PCCondition> conds = buildConditions(m, cf, pose, hint);
  const double L = m.lengthScale();
  // Linearised where buildConditions put the conditions (1 % of the range off a pole), not solved
  // onto the manifold first: that let a contact near another slide onto it (an edge's point onto
  // its end vertex on the same face), whose dependency the rank then counted. Unsolved, a dependent
  // row keeps a singular value of the residual's size (2e-6 for Example 2's {(fA1-L-fB1,1)}), and
  // manifoldDof's generic count covers that.
  const std::vector<double> x0 = freeParameters(conds);
  const std::vector<ParameterRange> ranges = freeParameterRanges(m, conds);
  const int n = 6 + int(x0.size());
  auto residuals = [&](const Eigen::VectorXd& z) {
    // z: translation (in units of L), rotation vector, then the free contact parameters.
    std::vector<double> x(x0.begin(), x0.end());
    for (int k = 0; k < int(x.size()); ++k) x[k] += z[6 + k];
    setFreeParameters(conds, x);
    std::vector<double> r;
    conditionResiduals(m, conds, poseFrom(pose, z, L), r);
    return Eigen::Map<Eigen::VectorXd>(r.data(), long(r.size())).eval();
  };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd r0 = residuals(zero);
  const long rows = r0.size();
  if (rows == 0) {
    for (int k = 0; k < 6; ++k) out.push_back(PoseTangent::Unit(k));
    return out;
  }
  Eigen::MatrixXd J(rows, n);
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    // One-sided at a parameter's end, where a step out would cross a pole (the normal flips there).
    bool forward = true, backward = true;
    if (k >= 6 && !ranges[k - 6].periodic) {
      forward = x0[k - 6] + h <= ranges[k - 6].range.hi;
      backward = x0[k - 6] - h >= ranges[k - 6].range.lo;
    }
    Eigen::VectorXd zp = zero, zm = zero;
    zp[k] = h, zm[k] = -h;
    if (forward && backward) J.col(k) = (residuals(zp) - residuals(zm)) / (2 * h);
    else if (forward) J.col(k) = (residuals(zp) - r0) / h;
    else J.col(k) = (r0 - residuals(zm)) / h;
  }
  setFreeParameters(conds, x0);
  // Null space of J, then the span of its pose part.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double tol = 1e-6 * std::max(1.0, sv.size() ? sv[0] : 0.0);
  int rank = 0;
  for (long k = 0; k < sv.size(); ++k) rank += sv[k] > tol;
  const Eigen::MatrixXd null = svd.matrixV().rightCols(n - rank);
  if (null.cols() == 0) return out;
  Eigen::JacobiSVD<Eigen::MatrixXd> poseSvd(null.topRows(6), Eigen::ComputeThinU);
  const Eigen::VectorXd ps = poseSvd.singularValues();
  for (long k = 0; k < ps.size(); ++k)
    if (ps[k] > 1e-6) out.push_back(poseSvd.matrixU().col(k));
  return out;
}

Pose moveAlong(const ContactModel& m, const Pose& pose, const PoseTangent& z) {
  return poseFrom(pose, z, m.lengthScale());
}

int manifoldDof(const ContactModel& m, const ContactFormation& cf, const Pose& pose, const Analysis* hint) {
  const int dof = int(manifoldTangents(m, cf, pose, hint).size());
  // Dependent constraints only add freedom, so the generic count is a lower bound; at a pole of a
  // parametrisation the linearisation loses a direction and the rank would undercount.
  return std::max(dof, contactDof(cf, m.a(), m.b()));
}

}  // namespace catlas
