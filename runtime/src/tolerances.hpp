// Every numerical tolerance of the runtime, in one place. Values are relative, in the
// normalized problem (jMax = 1, O(1) magnitudes), see normalization.hpp.
#pragma once

namespace otgen::tolerance {

// A duration this far below zero (relative to the profile's duration) is rounding: clamp it.
inline constexpr double kNegativeDuration = 1e-10;
// A ramp that ends this close to a plateau level (relative to the accelerations and the
// ramp involved) ends on it: some tens of ulps.
inline constexpr double kSnapAcceleration = 1e-14;
// A ramp that ends this close to a velocity limit, relative to the velocity swing (its
// rounding: some tens of ulps), ends on it; limits are kept to this rounding too.
inline constexpr double kSnapVelocity = 1e-14;
// Final state accepted by the solver's validation, relative to the natural scale of its
// rounding error (distance travelled, velocity and acceleration swings).
inline constexpr double kFinalPosition = 1e-10;
inline constexpr double kFinalVelocity = 1e-10;
inline constexpr double kFinalAcceleration = 1e-11;
// ... and a final velocity or acceleration off by this many of the smallest denormals is on
// the target (a residual of 1e-320 whose relative tolerance underflows to zero).
inline constexpr double kResidualDenormals = 4.0;
// A final position within this many ulps of the start's and target's magnitude is on the
// target: the target stands for half an ulp around it, and the sum p0 + dp rounds by another
// half (the distance travelled can be far smaller: a sub-cycle remainder far from zero).
inline constexpr double kPositionUlps = 2.0;
// The end position is also known only to the timing of a ramp, whose duration is a difference
// of accelerations: this many ulps of the largest acceleration (over the jerk), times the
// largest velocity (see validate_candidate).
inline constexpr double kAccelerationUlpsInPosition = 4.0;
// The velocity itself is only known to the rounding of its swing: over a long hold at a
// velocity near zero that uncertainty, not the distance travelled, dominates the position's
// error. The path that scales kFinalPosition counts this fraction of the swing per unit of
// time (so 1e-15 of the swing: a few ulps).
inline constexpr double kVelocityRoundingInPath = 1e-5;
// A limit is kept when exceeded by at most this, relative to the limit: rounding of a
// plateau acceleration (~1e-17) drifts the velocity over a long cruise (half the 1e-12
// that the verification allows).
inline constexpr double kLimit = 5e-13;
// The admissible interval of a case polynomial's unknown is widened by this, relative, so a
// root on its end (a profile on a case boundary) survives the rounding of the bounds.
inline constexpr double kRootIntervalMargin = 1e-9;
// Input checks: a start or target state on a limit (or on the velocity envelope) stays
// valid up to this excess relative to that limit; beyond it a start is braked.
inline constexpr double kInputOnLimit = kLimit / 2;
// Newton polish of a polynomial root on the original equations: steps, and the relative
// difference step of its slope.
inline constexpr int kPolishSteps = 2;
inline constexpr double kPolishDifference = 1e-7;
// A fixed-duration (Step 2) profile must last the requested duration to this, relative.
inline constexpr double kFixedDuration = 1e-12;
// A fixed-duration candidate short of (or over) the duration by at most this, relative,
// gets the difference added to its longest hold (the rounding-negative phases it lost).
inline constexpr double kAbsorbableDuration = 1e-9;
// A fixed-duration candidate is refined on its shape's equations when no duration lies
// further below zero than this, relative to the requested duration (the candidate has its
// shape and only misses the final state).
inline constexpr double kRefinableDuration = 1e-9;
// A critical point of a case's polynomial is a root lifted off the axis by the rounding
// of its coefficients when |p| there is within this of the coefficients' size (a few
// thousand ulps: the coefficients are sums of O(1) terms).
inline constexpr double kTouchingRoot = 1e-12;
// An end of a case polynomial's interval is tried as a root when |p| there is within this of
// the coefficients' size: a multiple root is as flat as its multiplicity (a triple root
// displaced by the coefficients' rounding eps moves |p| by eps but the root by eps^(1/3)),
// and the validation judges the candidate.
inline constexpr double kRootAtEnd = 1e-8;
// A valid fixed-duration candidate whose final position misses by more than this (relative
// to the normalized displacement, at least 1) is polished on its shape's equations.
inline constexpr double kPolishPosition = 1e-13;
// Two valid profiles whose durations agree to this are the same profile.
inline constexpr double kSameDuration = 1e-12;
// The minimum durations of axes replanned from the states of one synchronized trajectory
// agree to this, relative (each is rounded at the magnitudes of its own long trajectory; 4e-12
// seen): an inoperative interval begins only this far after its first duration, and a
// Step-1 profile this close to the synchronization time is taken as it is (within the 1e-9
// to which a synchronized profile must last the trajectory's duration).
inline constexpr double kSynchronizationRounding = 1e-10;
// Phase synchronization, Condition 1: a component of the vectors pf - p0, v0, vf, a0, af is on
// the line when its distance from it, weighed by its contribution to the path (1, T, T^2/2),
// is at most this times the largest contribution; pf - p0 may in addition be off by
// kCollinearPositionUlps ulps of the positions subtracted. Tight enough that the scaled
// profiles end on every axis' target within the final-state tolerances.
inline constexpr double kCollinear = 1e-12;
inline constexpr double kCollinearPositionUlps = 4.0;

}  // namespace otgen::tolerance
