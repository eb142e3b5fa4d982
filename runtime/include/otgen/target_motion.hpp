// Moving targets (Beul & Behnke 2017, Sec. III-E): a target moving with constant velocity or
// constant acceleration, p_t(t) = p + v t + a t^2 / 2, met at the earliest time T at which
// every axis can be in the target's state at T.
//
// Seen from the target, a target of constant velocity is a fixed target at (0, 0, 0) with
// the velocity limits shifted by its velocity, and its acceleration shifts the acceleration
// limits by a constant: exact, so every case, synchronization and request of a fixed target
// applies. A target that accelerates makes the relative velocity limits vary with time.
// There the target frame with the widest relative velocities the absolute limits allow
// while the target is within them (a relaxation, so its optimum is a lower bound on T) is
// planned first; when that trajectory keeps the absolute velocity limits it is the earliest
// interception, otherwise T is searched over the fixed-duration solutions (interception.hpp).
#pragma once

#include "otgen/axis.hpp"
#include "otgen/types.hpp"

namespace otgen {

// The moving target's state at time t after the calculation (constant acceleration).
State target_state_at(const State& target, double t) noexcept;

// The times t >= 0 at which the moving target's velocity is within the axis' velocity limits
// (closed; end is infinite for a target of constant velocity strictly inside them).
struct TimeWindow {
  double begin = 0.0;
  double end = 0.0;
  bool empty() const noexcept { return !(begin <= end); }
};
TimeWindow target_velocity_window(const State& target, const Limits& limits) noexcept;

// ErrorTargetBeyondLimits where the target's own motion cannot be matched: its acceleration
// not strictly inside (amin, amax), a constant velocity not strictly inside (vmin, vmax), or
// an accelerating target whose velocity is outside the limits at every t >= 0 (the velocity
// interface: only the acceleration). Also
// ErrorNonFiniteInput for a non-finite target. Otherwise Working, and the window.
Result check_target_motion(const AxisProblem& absolute, TimeWindow& window) noexcept;

// The axis problem seen from its moving target: start relative to the target's state now,
// target (0, 0, 0), acceleration limits shifted by target.a, velocity limits shifted by
// target.v where target.a == 0 (then `exact`), else widened to every relative velocity the
// absolute limits allow within `window` (`exact` false: a relaxation). The velocity
// interface, which its velocity limits do not constrain, keeps them: exact.
struct RelativeProblem {
  AxisProblem problem;
  bool exact = true;
};
RelativeProblem relative_problem(const AxisProblem& absolute, const TimeWindow& window) noexcept;

// Adds the target's motion back to a profile planned in its frame from the absolute `start`:
// the absolute profile (same jerks and durations; past its end it moves on with the target).
void add_target_motion(Profile& profile, const State& start, const State& target) noexcept;

// Whether the profile's velocity stays within [vmin, vmax] (each to kLimit of it) from 0 to
// its end.
bool keeps_velocity_limits(const Profile& profile, const Limits& limits) noexcept;

}  // namespace otgen
