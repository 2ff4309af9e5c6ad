#pragma once
// A 1-DOF CF's region as a curve (Sec. 4.4: "If a neighboring transition motion is constrained to be a
// 1-DOF motion, there are only a finite number of possible neighboring transition motions. Our
// algorithm simply checks the feasibility of each possible neighboring transition motion one by one").
// When CF_i has one DOF, every CF_i-compliant motion runs along the curve of its configurations
// through C_i, one way or the other, until CF_i gives way: a PC reaches the boundary of its elements,
// another contact appears, or A would enter B. The curve is traced once per state, both ways, in
// steps along its tangent projected back onto CF_i; every change hypothesis of the state is then
// checked at the few places the change can happen (transition_motion.cpp) instead of each searching
// the same curve again with the guided keep motion and obstacle tracing.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "graph/contact_graph.h"
#include "motion/obstacle_tracing.h"
#include "motion/transition_motion.h"

namespace catlas {

struct CurveBranch {
  std::vector<TracePoint> points;     // CF_i's configurations after C_i, about a step apart, in order
  std::optional<TracePoint> beyond;   // the first configuration past the end, when A does not enter B there
  bool closed = false;                // came back to C_i: a closed curve (the other branch runs the same way back)
  std::string end;                    // why the branch ends
};

struct CfCurve {
  std::array<CurveBranch, 2> branches;  // along the tangent at C_i, then against it
  // Either branch took a step or found what lies past its end (none did where C_i has no single
  // tangent direction).
  bool traced() const {
    for (const CurveBranch& b : branches)
      if (!b.points.empty() || b.beyond) return true;
    return false;
  }
};

// Both branches of from.cf's curve through from.pose; each ends where CF_i gives way, located to half
// the contact tolerance, or after settings.N steps.
CfCurve traceCfCurve(const ContactModel& m, const GraphState& from, const TransitionSettings& settings);

}  // namespace catlas
