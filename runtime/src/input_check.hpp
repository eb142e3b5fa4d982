// Input validation of one axis (used by the solve, the CLI and the API), and the test
// whether a start state lies outside the limits (then the brake brings it back first).
#pragma once

#include "otgen/axis.hpp"

namespace otgen::detail {

// True when the start state is outside the limits: beyond a velocity or acceleration limit,
// or moving so that even maximum jerk cannot keep the velocity inside. With the velocity
// interface only the acceleration limits count.
bool start_outside_limits(const AxisProblem& p) noexcept;

// True when the start's velocity or acceleration itself is beyond a limit. A start that is
// outside the limits only by the envelope (maximum jerk cannot keep the velocity inside for
// ever) may still reach its target before the velocity crosses the limit: that profile keeps
// every limit and is tried before the brake.
bool start_beyond_limits(const AxisProblem& p) noexcept;

// The problem with the target values of its free components set to zero: they are ignored
// (may be NaN), and the solve never reads them (the scale, the inputs of the solvers).
inline AxisProblem without_free_values(const AxisProblem& p) noexcept {
  AxisProblem q = p;
  if (p.free.velocity) q.target.v = 0.0;
  if (p.free.acceleration) q.target.a = 0.0;
  return q;
}

}  // namespace otgen::detail
