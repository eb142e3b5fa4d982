// Phase synchronization (homothetic motion, Kröger 2011; docs/method.md section 2): every axis
// moves along one straight line in the space of the axes, its jerk, acceleration, velocity and
// displacement being a constant ratio times those of a reference axis.
//
// Kröger's three conditions, as decided here (the reference axis kappa is the one with the
// largest Step-1 minimum duration; the ratio vector lambda has lambda_kappa = 1, signed):
//
//   1. Collinearity: the vectors pf - p0, v0, vf, a0 and af over the enabled axes lie on one
//      line. Each vector is weighed by what it contributes to the path over the motion's
//      duration T: |pf - p0|, |v| T, |a| T^2 / 2 (its largest component). The line's
//      direction is the largest of them, and every component of every vector x must lie on
//      it, |x_k - lambda_k x_kappa| * weight <= kCollinear * (the largest contribution), for
//      pf - p0 plus the rounding of the two subtractions (kCollinearPositionUlps ulps of the
//      positions; tolerances.hpp). Relative to the motion's own magnitudes: the decision does
//      not change when the problem is scaled in length or time, and a vector whose share of
//      the path is rounding (an acceleration passing zero in an online loop) cannot break
//      the line. pf - p0 = 0 with moving states takes the direction from v or a; all five
//      vectors zero, or a whole motion below the rounding of the positions, is "at rest":
//      each axis' own optimum, reported as synchronized.
//   2. Scaled limits: each axis' profile is the reference axis' time-optimal profile scaled
//      by lambda_k (same phase durations; jerks and the changes of p, v, a scaled). Kröger
//      requires lambda_k times the reference's limits (vmax/vmin and amax/amin swapped for a
//      negative lambda_k) to lie within axis k's limits; that is sufficient, not necessary,
//      so what decides is what the scaled profile actually reaches: its jerk, its
//      acceleration at every phase boundary and its velocity at every phase boundary and
//      interior extremum must keep axis k's limits (kLimit, relative). A phase-synchronized
//      trajectory never exceeds any axis' limits.
//   3. Duration: the reference's minimum must be the time-synchronization duration
//      (synchronization_time over every axis' reachable durations); otherwise the
//      homothetic motion would not be the time-optimal synchronized one. (Where Condition 2
//      holds, every axis has a profile of that duration, so no inoperative interval can hold
//      it: Condition 3 guards against numerical disagreement; on pos3_phase the 26 problems
//      whose synchronization time is an interval's end all fail Condition 2 first.)
//
// When a condition fails, the axes are time-synchronized instead (synchronize_time_solved,
// from the same Step-1 solutions) and the outcome says which condition failed. Phase
// synchronization applies when every enabled axis' start is inside its limits and the axes
// are all position axes or all velocity axes; with a mix of interfaces or a degenerated
// start the fallback reason is Unsupported.
//
// Velocity interface (every enabled axis Interface::Velocity: target v and a, position free,
// velocity limits not constraining): the line is in the space of velocities and
// accelerations. Condition 1 takes v0, vf, a0, af only (no displacement), weighed by their
// contribution to the velocity over T: |v| and |a| T, with the same relative test. The scaled
// profiles' positions follow from their starts (p_k0 + lambda_k (p_ref - p_ref0)); Condition
// 2 checks jerk and acceleration only; Condition 3 is unchanged. The straight line's 1-D
// problem has the velocity interface and the tightened acceleration and jerk limits.
//
// PhaseMode::StraightLine (Kröger Sec. VI, "a matrix B'' ... which does not exceed the
// original constraints"): whenever Condition 1 holds the straight line is kept. If the
// scaled reference profile fails Condition 2, one 1-D problem is solved along the line, the
// reference axis' own, with limits that every axis keeps: the tightest of every axis' limits
// divided by |lambda_k|. The duration may then exceed the time-synchronized one. Fallback
// only when Condition 1 fails, when a start is outside its limits or the interfaces are
// mixed (Unsupported), or when the start or target is outside the tightened limits of the line (an
// axis would have to exceed its limits along the line: ScaledLimits).
//
// No allocation, no exceptions, no I/O; stack use is a few hundred bytes beyond solve_axis'.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "otgen/axis.hpp"
#include "otgen/synchronization.hpp"

namespace otgen {

// Why a requested phase-synchronized (or straight-line) motion was replaced by a
// time-synchronized one: the condition that failed (Unsupported: position and velocity axes
// mixed, or a start outside the limits).
enum class PhaseFallback : std::uint8_t { None, Collinearity, ScaledLimits, Duration, Unsupported };

const char* phase_fallback_name(PhaseFallback f) noexcept;  // "condition 1: collinearity", ...

enum class PhaseMode : std::uint8_t {
  Homothetic,    // Kröger's phase synchronization: time-optimal, or time sync as fallback
  StraightLine,  // keep the line whenever the states are collinear, possibly slower
};

enum class Collinearity : std::uint8_t {
  Collinear,
  NotCollinear,
  AtRest,  // every vector is zero, or the motion is below the positions' rounding
};

// Condition 1 for the enabled axes: with pf - p0, v0, vf, a0, af for position axes, with v0,
// vf, a0, af only when every enabled axis has the velocity interface. `reference` is the axis
// the ratios refer to (enabled); `time_scale` (> 0, seconds) weighs the vectors against each
// other when choosing the line's direction (the motion's duration; values <= 0 count as 1). Writes
// ratios[k] (lambda_k; 1 for the reference, 0 for disabled axes) when Collinear. A reference axis
// with a zero component along the direction is NotCollinear: its motion does not follow the line.
Collinearity test_collinearity(const AxisProblem* problems, const bool* enabled, std::size_t count,
                               std::size_t reference, double time_scale, double* ratios) noexcept;

// `ratio` times `reference` (a profile without brake, of an axis whose target position is
// `reference_target_p`) for an axis from `start` to the target position `target_p`: the same
// phase durations; jerks, velocities and accelerations scaled by ratio, and the positions at
// the phase boundaries the target's plus ratio times the reference's offset from its own
// target. So the two axes' path is the straight line through both targets, whatever the
// rounding of the start states (which Condition 1 allows to lie off it by its tolerance) and
// of the reference's end position: in an online loop, one cycle's rounding is not carried
// into the next and the line does not drift. The case fields (signs, reached limits, slot)
// are the reference's; the direction is mirrored for a negative ratio.
void scale_profile(const Profile& reference, double reference_target_p, double ratio,
                   const State& start, double target_p, Profile& out) noexcept;

// True when the profile keeps `limits` (kLimit relative): its jerk on every phase of non-zero
// duration, its acceleration at every phase boundary, its velocity at every phase boundary
// and at the extrema inside phases.
bool profile_within_limits(const Profile& profile, const Limits& limits) noexcept;

struct PhaseOutcome {
  Synchronization applied = Synchronization::None;    // Phase / StraightLine, or Time on fallback
  PhaseFallback fallback = PhaseFallback::None;       // the failed condition when applied == Time
  std::size_t reference = 0;                          // the reference axis kappa
  std::array<double, kMaxSynchronizedAxes> ratios{};  // lambda (valid when not a fallback)
};

// Phase synchronization of the axes (disabled ones hold still), in the mode asked for: Step 1
// per axis (min_durations[k]: each axis' own minimum), the three conditions, the scaled
// profiles or the time-synchronized fallback. Input errors of an axis are returned as they
// are; a fallback returns what synchronize_time_solved returns (ErrorSynchronization where no
// fixed-duration case fits an axis). With at most one enabled axis the request is met
// trivially (each axis' own optimum). The solutions are scratch: after a straight line at
// tightened limits, solutions[reference] holds the line problem's solution. (A DurationRequest
// is time synchronization's: Generator falls back to it when the phase-synchronized duration
// does not meet the request; the fallback takes `arrival_slack`, DurationRequest's.)
Result synchronize_phase(const SynchronizationAxes& axes, PhaseMode mode, double& duration,
                         PhaseOutcome& outcome, double arrival_slack = 0.0) noexcept;

}  // namespace otgen
