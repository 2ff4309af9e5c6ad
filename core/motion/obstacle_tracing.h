#pragma once
// Obstacle tracing (Sec. 4.5, Algorithms 2 and 3) for finite transition motions with two or more DOF:
// A moves CF_i-compliantly towards a goal configuration (where CF_h can be reached); when another
// contact blocks the way (an "obstacle", or the boundary of the CF_i region: an "edge of f_B"), A
// traces it sideways until it can approach the goal again. Positions are poses on the CF_i manifold;
// the path tau is the projected straight line to the goal; "left" and "right" are the two senses of
// the manifold direction across tau. Loop bounds: M re-encounters of the first obstacle after others,
// N collisions with the first obstacle alone. FindNewStart turns A about the contact normal.
#include <atomic>
#include <optional>
#include <vector>

#include "motion/compliant_motion.h"

namespace catlas {

struct TraceProblem {
  const ContactModel* model = nullptr;
  ContactFormation keep;   // CF_i: held all along the path
  ContactFormation target; // CF_h: the path ends where it appears
  Pose goal;               // a configuration with CF_h (from realise)
  StepSize step;
  int M = 4, N = 400;
  const std::atomic<bool>* cancel = nullptr;  // a set flag ends every loop at its next step
  bool cancelled() const { return cancel && cancel->load(); }
  // target == keep: a CF-connectivity test (is the goal reachable on CF_i?), reached near the goal.
  bool connecting() const { return target == keep; }
};

struct TracePoint {
  Pose pose;
  Analysis analysis;
};

struct TraceResult {
  bool reached = false;
  std::vector<Pose> path;  // from the start to the first pose with CF_h
  Analysis last;           // analyse() at the last pose
  int steps = 0;
};

// One step from p towards `to`: the plain projected step, then combined with a rotation by one angular
// step either way about the contact normal (TryPossibleStepMotions). ok: CF_i kept; reached: CF_h.
struct StepOutcome {
  bool ok = false, reached = false;
  TracePoint next;
  ElementRef obstacle;  // the element of B that blocked the step (when neither)
  // A blocked step's configuration that holds CF_i and a new contact besides, nothing penetrating
  // (the contact the step ran into), when one of the variants gave such.
  std::optional<TracePoint> met;
};
StepOutcome tryPossibleStepMotions(const TraceProblem& pb, const TracePoint& p, const Pose& to);

// The change itself where CF_i ends: CF_h realised within two steps of p (then rotation, Sec. 4.4).
bool changeHere(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path);

// Follows tau from p while steps succeed (FollowPath). Stops at the goal, at CF_h, or at a collision.
StepOutcome followPath(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path, int& budget);

// Traces the obstacle that blocked p (Alg. 3), alternating trace steps (turning D1) and approach steps
// (turning D2), until the way to the goal is free, CF_h is reached, or the loop bounds say it loops.
StepOutcome obstacleTrace(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path, ElementRef first, int sense,
                          int& m, int& n, int& budget);

// Along the boundary of the CF_i region (an edge of f_B) towards the goal (FollowEdge).
StepOutcome followEdge(const TraceProblem& pb, TracePoint& p, std::vector<Pose>& path, int sense, int& budget);

// Alg. 2 from one start.
TraceResult traceFrom(const TraceProblem& pb, const TracePoint& start);

// Alg. 2 with FindNewStart: the given start, then starts turned about the contact normal.
TraceResult obstacleTracing(const TraceProblem& pb, const TracePoint& start);

// Starting orientations for FindNewStart: A turned about the first contact's normal by k angular steps
// (both ways), each projected onto CF_i; those that keep CF_i.
std::vector<TracePoint> findNewStarts(const TraceProblem& pb, const TracePoint& start, int count);

}  // namespace catlas
