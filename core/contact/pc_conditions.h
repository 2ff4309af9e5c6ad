#pragma once
// The conditions a principal contact puts on a pose (DESIGN "Contact geometry"): each PC becomes one or
// more point pairs (a point of A's element on B's element, r = p_A - p_B = 0) plus tangency terms:
//   f-f point: r = 0 and n_A = -n_B            e-f point: r = 0 and t_A . n_B = 0
//   v-f, v-e, v-v, e-e cross: r = 0            e-e touch: r = 0 and t_A x t_B = 0
//   a smooth edge (a G1 seam) against a face or edge, besides its edge's terms: its faces' normal
//   opposite a face's normal, or normal to an edge's tangent
//   L: two points of the straight edge / ruling on the other element (+ tangency for ruled faces),
//      the second on the first's ruling of every ruled face side
//   PL: a point of A's plane on B's plane and opposite normals; a planar edge: three of its points.
// Parameters along a line (or at a plane's point) are fixed so the points stay apart; the rest are
// unknowns of the solve, next to the pose.
#include <vector>

#include "contact/analyse.h"
#include "contact/contact_formation.h"
#include "contact/contact_model.h"
#include "contact/pose.h"

namespace catlas {

enum class Tangency { None, FaceFace, EdgeFace, FaceEdge, EdgeEdge };

struct PointPair {
  int featureA = -1, featureB = -1;   // patch (faces), piece (edges); ignored for vertices
  std::array<double, 2> xa{}, xb{};
  std::array<bool, 2> fixedA{}, fixedB{};
  Tangency tangency = Tangency::None;
  // Both points of a line contact on one ruling: sameRulingAs is the index of the first pair, and
  // rulingAcrossA (rulingAcrossB) the parameter across A's (B's) rulings that must agree with its,
  // -1 where that side is no ruled face. Both sides can be ruled (a cylinder on a cylinder); an edge
  // on a ruled face shares only the face's (two points of the edge on the face would let the edge
  // cut a chord, held tangent at one point only to first order).
  int sameRulingAs = -1;
  int rulingAcrossA = -1, rulingAcrossB = -1;
  // A's (B's) element is a smooth edge (Edge::smooth) touching a face or edge: its faces' common
  // normal is the contact normal too. A crease's conditions let the faces tilt across it, which at a
  // smooth seam runs them into B (seamRows).
  bool seamA = false, seamB = false;
};

struct PCCondition {
  PrincipalContact pc;
  std::vector<PointPair> pairs;
};

// Is e an edge of o whose faces meet tangentially (Edge::smooth)? Its point contacts hold one
// condition more (PointPair::seamA, seamB).
bool smoothEdge(const Object& o, const ElementRef& e);

// Conditions for every PC occurrence of cf, with parameters initialised from the pose (nearest points;
// repeated PCs start at separate places).
// When hint (analyse() at pose) already holds some of the PCs, their exact contact points start them.
std::vector<PCCondition> buildConditions(const ContactModel& m, const ContactFormation& cf, const Pose& pose,
                                         const Analysis* hint = nullptr);

// Residuals of all conditions at a pose (lengths divided by the length scale).
void conditionResiduals(const ContactModel& m, const std::vector<PCCondition>& conds, const Pose& pose,
                        std::vector<double>& out);
// The rows of point pair k of condition c alone, appended to out (conditionResiduals is these, pair
// after pair). They depend on the pose, the pair's own parameters and, where it shares a ruling
// (sameRulingAs), that pair's: a Jacobian column of one pair's parameter needs no other rows.
void pairResiduals(const ContactModel& m, const PCCondition& c, size_t k, const Pose& pose, std::vector<double>& out);
// How many rows pairResiduals appends for that pair, and how many of freeParameters are its own.
int pairRowCount(const PCCondition& c, size_t k);
int pairParameterCount(const PCCondition& c, size_t k);

// Free parameters, gathered into / scattered from a flat vector (in condition order).
std::vector<double> freeParameters(const std::vector<PCCondition>& conds);
// The range of each of freeParameters, in the same order, and whether it wraps round (a closed
// edge, a cylinder's angle): a difference quotient must not step out of a range that does not wrap,
// where a pole's side folds the surface back.
struct ParameterRange {
  Interval range;
  bool periodic = false;
};
std::vector<ParameterRange> freeParameterRanges(const ContactModel& m, const std::vector<PCCondition>& conds);
void setFreeParameters(std::vector<PCCondition>& conds, const std::vector<double>& x);
// Clamps every parameter into its element's domain.
void clampParameters(const ContactModel& m, std::vector<PCCondition>& conds);
// Moves every point held at a side of its patch (or at the end of its edge piece) where the element
// goes on, across a smooth join inside a face or onto the edge's next piece, to the same point on the
// other patch or piece: a contact sliding over the join then goes on instead of stopping there.
// True when one moved.
bool crossJoins(const ContactModel& m, std::vector<PCCondition>& conds);

}  // namespace catlas
