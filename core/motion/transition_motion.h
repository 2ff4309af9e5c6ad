#pragma once
// Feasibility of a neighbouring transition motion (Sec. 4.3-4.4): from a valid state <CF_i, C_i> to a
// hypothesised LN CF_h, construct a compliant motion and check every step with analyse().
//  - remove (action set 2): keep the kept PCs and move, a small step, in a direction that breaks the
//    removed ones: away along their normals, or turned about a kept contact, over discretised
//    directions (1-DOF motions are among them; infinitesimal removals need one step);
//  - change (action set 1): a keep motion of CF_i to where the change can happen (realise(CF_h) near
//    C_i gives the place), then the change itself; the keep motion follows the path tau with obstacle
//    tracing (Alg. 2-3) when it is finite and blocked;
//  - a change from a 1-DOF CF_i: checked one by one where it can happen along CF_i's curve (cf_curve.h);
//  - a change of several PCs at once from a CF_i with >= 2 DOF: at C_i and by the pivot rotations only
//    (unless settings.multiChangeMotions). Such a change needs the motion to meet two region
//    boundaries at once; the ones found (Example 3) are at C_i, at a pivot, or along a 1-DOF curve,
//    and the reverse transition (the same two PCs changed back) is searched from CF_h's side too;
//  - immediate rejection (Fig. 14): a kept vertex-vertex PC allows only pure rotation, which cannot
//    slide another PC from an edge onto one of its vertices.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "graph/contact_graph.h"
#include "graph/ln_hypothesis.h"
#include "motion/compliant_motion.h"

namespace catlas {

struct TransitionResult {
  bool feasible = false;
  Pose reached = Pose::Identity();  // a configuration of CF_h at the end of the motion
  Analysis analysis;                // analyse() there
  std::vector<Pose> motion;         // from C_i to reached
  std::string kind;                 // motion type (App. B names), "remove", ...
  std::string search;               // which search found it: here, pivot, curve, guided, tracing, remove
  std::string whyNot;
  // The search's cost (set by the transition pool): analyse() computations and seconds on its thread.
  std::uint64_t analyseCalls = 0;
  double seconds = 0;
  // With settings.metContacts: the first configuration of each CF the guided keep motion ran into
  // (at most kMaxMetContacts), feasible or not.
  std::vector<MetContact> met;
};
inline constexpr size_t kMaxMetContacts = 3;

struct TransitionSettings {
  StepSize step;
  int M = 4, N = 400;
  int realiseStarts = 3;
  // A change of two or more PCs at once from a CF_i with two or more DOF: also search the finite keep
  // motions (guided, then obstacle tracing), not only the change at C_i and the pivot rotations.
  bool multiChangeMotions = false;
  bool metContacts = false;  // record the contacts a keep motion runs into (TransitionResult::met)
  const std::atomic<bool>* cancel = nullptr;  // generation's cancel flag, checked at every step
};

struct CfCurve;
// curve: from.cf's curve through from.pose when CF_i has one DOF (traceCfCurve), shared by all of the
// state's hypotheses; traced here when null.
TransitionResult findTransition(const ContactModel& m, const GraphState& from, const Hypothesis& h,
                                const TransitionSettings& settings, const CfCurve* curve = nullptr);

// Where the keep motion for a change should take A (obstacle tracing's goal): a B-side change slides A
// along B's tangent plane onto the new element of B; an A-side change turns A about the contact point
// so that the new element of A comes down towards B. nullopt when the change gives no direction.
std::optional<Pose> keepMotionGoal(const ContactModel& m, const GraphState& from, const Hypothesis& h);

// Fig. 14: true when the hypothesis can be rejected without constructing any motion.
bool immediatelyInfeasible(const Hypothesis& h, const Object& a, const Object& b);

// Removal: one small step keeping `keep` that leaves exactly `keep` (the removed PCs broken).
TransitionResult tryRemove(const ContactModel& m, const GraphState& from, const ContactFormation& keep, const StepSize& step);

struct TraceProblem;
struct TracePoint;
// The keep motion for a change, re-aimed at every step at the changed PC's new element (slide on B,
// turn on A, roll over B's edge); ends with the change itself where CF_i gives way. p and path advance.
// met: when given, the first configuration of each CF with a new contact that a step ran into, with
// the motion to it: the poses after p up to it (at most kMaxMetContacts over the vector).
bool guidedKeepMotion(const ContactModel& m, const TraceProblem& pb, const Hypothesis& h, TracePoint& p, std::vector<Pose>& path,
                      std::vector<MetContact>* met = nullptr);

// The rotation onto an element bounding the contact (a face tipping onto its edge or vertex, an edge
// onto its vertex or face), by an angular step or two about axes through the new element.
bool pivotChange(const ContactModel& m, const TraceProblem& pb, const GraphState& from, const Hypothesis& h,
                 TracePoint& p, std::vector<Pose>& path);

// Is there a CF-compliant motion between two configurations of the same CF (same CF-connected region)?
// The straight way, obstacle tracing from where it stops, then the screw way (screwToward).
bool cfConnected(const ContactModel& m, const ContactFormation& cf, const Pose& a, const Analysis& anA, const Pose& b,
                 const TransitionSettings& settings, std::vector<Pose>* path = nullptr);

}  // namespace catlas
