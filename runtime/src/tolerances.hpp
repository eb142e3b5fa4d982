// Every numerical tolerance of the runtime, in one place. Values are relative, in the
// normalized problem (jMax = 1, O(1) magnitudes), see normalization.hpp; those of the root
// finders are relative to the polynomial's own terms.
#pragma once

#include <limits>

namespace otgen::tolerance {

inline constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// A duration this far below zero (relative to the profile's duration) is rounding: clamp it.
inline constexpr double kNegativeDuration = 1e-10;
// A ramp that ends this close to a plateau level (relative to the accelerations and the
// ramp involved) ends on it: some tens of ulps.
inline constexpr double kSnapAcceleration = 1e-14;
// A ramp that ends this close to a velocity limit, relative to the velocity swing (its
// rounding: some tens of ulps), ends on it; limits are kept to this rounding too.
inline constexpr double kSnapVelocity = 1e-14;
// ... but beyond a limit only by the rounding of the velocity reached so far: a sum of
// products a t, each rounded, so known to this many ulps of the largest acceleration times
// the time elapsed (the verifier's segment rounding, tools/cli/verifier) plus as many of the
// velocity changes summed by the validation's own integration.
inline constexpr double kSegmentRoundingUlps = 4.0;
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
// Where Step 2 has no profile of a duration, it is searched again with the displacement moved
// by half the positions' own resolution (kPositionUlps of their magnitude), then the velocity
// interface's Step 2 stands in for the position's, each revalidated as a profile of the problem
// (synchronization.cpp, shifted_target_profile and unresolved_position_profile), but only where
// that resolution is at least this share of the motion (the larger of the displacement and the
// distance the start and target velocities cover over the duration): a million times the
// rounding of positions near the origin. Elsewhere the positions resolve the motion, and the
// searches would cost the failing tries of every blocked minimum three more Step-2 searches.
inline constexpr double kUnresolvedMotion = 1e-9;
// A state read back within this many ulps of the one commanded (each of position, velocity and
// acceleration, of its magnitude) cannot be told from it: the trajectory being followed may
// continue from it where the reading's difference, carried to the end, is all it misses by
// (followed_remainder.hpp).
inline constexpr double kReadBackUlps = 4.0;
// The end position is also known only to the timing of a ramp, whose duration is a difference
// of accelerations: this many ulps of the largest acceleration (over the jerk), times the
// largest velocity (see validate_candidate).
inline constexpr double kAccelerationUlpsInPosition = 4.0;
// Likewise a hold at an acceleration a, whose duration is a difference of velocities over a:
// this many ulps of the largest velocity (over a), times that velocity.
inline constexpr double kVelocityUlpsInPosition = 4.0;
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
// ... and the velocity envelope v +- a^2 / (2 jmax) of a start or target also to this many ulps
// of the larger of its terms (its own rounding; see input_check.cpp).
inline constexpr double kEnvelopeRoundingUlps = 4.0;
// A brake's ramp that ends within this many ulps of its swing from an acceleration limit ends
// on it (see brake.cpp).
inline constexpr double kBrakeEndUlps = 8.0;
// A brake designed to end on the far envelope edge (its last ramp to zero acceleration lands on
// the other velocity limit) that rounding left beyond that edge has its last phase shortened by
// one ulp, then twice as many, at most this many times (see brake.cpp).
inline constexpr int kBrakeEdgeSteps = 16;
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
// A valid Step-1 candidate's cruise is retimed onto the target position by at most this share
// of its duration (time_cruise_on_position: ten times the validation's kFinalPosition).
inline constexpr double kCruiseTiming = 1e-9;
// A Step-1 case is skipped where a necessary condition of its valid profiles fails by more
// than this, relative to the condition's magnitudes (axis.cpp, may_be_valid): far beyond what
// the validation forgives (its clamped durations, limit and end-state tolerances, rounding), so
// that a case that could give a valid profile is evaluated.
inline constexpr double kNecessaryConditionMargin = 1e-6;
// A candidate that leaves its position to the validation is skipped where its quickly integrated
// end position misses by more than twice the validation's largest tolerance plus this of the
// motion's magnitudes (candidate.hpp, may_meet_position): far beyond the validation's snapping
// of levels (1e-14) and the two integrations' rounding.
inline constexpr double kQuickPositionMargin = 1e-9;
// The time unit (normalization.hpp, scale_of) skips the displacement's cube root where |dp| / jmax
// exceeds the cube of the limits' time by this, relative: far beyond the roundings of the cube,
// the quotient and the cube roots (a few ulps), so that the root is certainly the longer time.
inline constexpr double kCubeRootSkipMargin = 1e-9;
// A free final velocity that ends on a velocity limit is also tried this many ulps of the
// problem's velocity scale inside it, where the limit itself has no profile (its swing's
// rounding; axis.cpp, evaluate_free).
inline constexpr double kOnLimitInside = 64.0;
// The minimum durations of axes replanned from the states of one synchronized trajectory
// agree to this, relative (each is rounded at the magnitudes of its own long trajectory; 4e-12
// seen): an inoperative interval begins only this far after its first duration, and a
// Step-1 profile this close to the synchronization time is taken as it is (within the 1e-9
// to which a synchronized profile must last the trajectory's duration).
inline constexpr double kSynchronizationRounding = 1e-10;
// ... and an axis with no profile of the synchronization time arrives early by at least this
// much, in seconds, where it has to (synchronization.cpp, EarlyArrival): a remainder near the
// end of a motion is rigid, so a loop that plans every cycle from states read back a few ulps
// off lets the axes' arrivals drift apart by what that leaves unresolved (1.2e-10 s after 172
// cycles of seven axes), while the synchronization's relative rounding shrinks with the
// remainder. A nanosecond is below any control cycle's resolution.
inline constexpr double kSynchronizationArrival = 1e-9;
// ... and the slowest axis' minimum that another axis' inoperative interval holds is searched for
// with every shape and pass (the chance that the interval is no real one) where it lies within
// this of the interval's nearer end, relative: there a tangent root split by rounding into two
// valid profiles leaves a sliver (in the default tests 399 of 400 minima this close had a
// profile). Deeper inside, only the previous cycle's shape and the plain pass toward the
// optimum's direction are tried (Step2Resorts::FirstPlainPass): of 640 minima there that had a
// profile, 639 had it by those, and of the reference sets' 372, none had one.
inline constexpr double kSliverInterval = 1e-6;
// ... and a valid Step-1 profile within this many ulps of the synchronization time is of that
// time (the slowest axis' minimum, an interval's end; a few operations apart).
inline constexpr double kSameDurationUlps = 4.0;
// Where an axis still has no profile of the synchronization time, the synchronization moves on to
// that axis' next valid profile at most this many times (synchronize_time_solved).
inline constexpr int kSynchronizationJumps = 2;
// Where an axis' Step 2 has no profile of the synchronization time outside its inoperative
// intervals (a numerical hole: from a remainder a few ulps off a synchronized trajectory, whose
// short phases are 1e-5 of its long ramp, the generated polynomials' coefficients are rounding
// of 1e-15 beside terms of 1; holes of 1e-9 relative seen, scattered over the first 1e-8
// above the axis' minimum), the synchronization is tried at durations this much longer,
// relative, then each time kSynchronizationRetryGrowth times that, kSynchronizationRetries times
// in all: bounded work, and at worst 4.1e-6 relative slower than the synchronization time
// (Ruckig's own answer for the first such problem seen was 5.5e-7 relative above it).
// Step 1's last resort (near_piece_rescue.hpp): a final piece whose end state misses the target
// by at most this (normalized, relative to the state's magnitudes, at least 1: a thousand times
// the validation's tolerances) has the remainder just off its manifold; seen 1.5e-10 off, from a
// synchronized profile replanned in a moving target's frame. Step 2 is tried at its duration
// times 1 + kNearPieceStretchFirst, then each time kNearPieceStretchGrowth times that stretch,
// kNearPieceStretches times (up to 6.6e-6 relative): the first that has a profile is the answer.
inline constexpr double kNearFinalPiece = 1e-7;
inline constexpr double kNearPieceStretchFirst = 1e-10;
inline constexpr double kNearPieceStretchGrowth = 4.0;
inline constexpr int kNearPieceStretches = 9;
inline constexpr double kSynchronizationRetryFirst = 1e-9;
inline constexpr double kSynchronizationRetryGrowth = 4.0;
inline constexpr int kSynchronizationRetries = 7;
// Phase synchronization, Condition 1: a component of the vectors pf - p0, v0, vf, a0, af is on
// the line when its distance from it, weighed by its contribution to the path (1, T, T^2/2),
// is at most this times the largest contribution; pf - p0 may in addition be off by
// kCollinearPositionUlps ulps of the positions subtracted. Tight enough that the scaled
// profiles end on every axis' target within the final-state tolerances.
inline constexpr double kCollinear = 1e-12;
inline constexpr double kCollinearPositionUlps = 4.0;
// ... and the displacement is mostly rounding (not used as the line's direction) when its
// positions' rounding, with this margin, reaches kCollinear of its own path.
inline constexpr double kRoughDisplacementMargin = 16.0;

// Validation: a duration of this magnitude, far beyond any the supported magnitudes give
// (kMaxNormalizedDuration = 1e50), is no duration: NaN, infinite or overflowed.
inline constexpr double kLargestDuration = 1e300;

// Step-2 refinement on a shape's equations (shape_refinement.cpp): at most this many Newton
// steps (bounded work; the caller validates the result), done early when no duration moves
// by more than this, relative to max(1, itself): its last few ulps.
inline constexpr int kShapeRefinementSteps = 4;
inline constexpr double kShapeRefinementConverged = 1e-15;

// Root exclusion (root_exclusion.cpp): the rounding of a Bernstein coefficient, relative to
// the magnitudes summed into it (a few operations per coefficient, each with its own eps,
// and the coefficients' own rounding): only a sign beyond it is certain.
inline constexpr double kBernsteinRounding = 64 * kEpsilon;

// The isolating root finder up to degree 4 (low_degree_roots.cpp).
// |p(x)| <= kPolynomialZero * sum_k |c_k| |x|^k counts as "zero within rounding": Horner's
// a priori error bound is about degree * eps times that sum, the rest a margin for the
// rounding the coefficients already carry.
inline constexpr double kPolynomialZero = 8.0 * kEpsilon;
// A leading term that is at most this fraction of another term everywhere on a finite
// interval is below the rounding level of the evaluation and is dropped (with an infinite
// bound: one whose roots are 1 / kNegligibleLeadingTerm times farther out than the others).
inline constexpr double kNegligibleLeadingTerm = kPolynomialZero;
// Roots closer than this, relative, are the same root (a few ulps: every finder's merge).
inline constexpr double kSameRoot = 4.0 * kEpsilon;
// Newton stops once the predicted error after its step is at most this fraction of the
// iterate (full precision).
inline constexpr double kNewtonConverged = 0.25 * kEpsilon;
// Only a Newton step below this fraction of the iterate can end the iteration: sqrt(eps),
// where quadratic convergence reaches full precision in one more step.
inline constexpr double kNewtonNoiseStep = 0x1p-26;
// A Newton step is taken only if it is at most 1 / kNewtonProgress of the step before the
// last one (else bisection): as in rtsafe, but strict enough to reject the linear
// convergence (by 2/3 or 3/4 per step) of Newton far out on an x^3 or x^4 slope.
inline constexpr double kNewtonProgress = 4.0;
// Iteration cap of a safeguarded Newton solve on one monotone piece (bisection alone
// reaches adjacent doubles in fewer).
inline constexpr int kNewtonIterations = 100;
// Below this fraction of b^2 the discriminant b^2 - 4ac has lost 10 or more bits to
// cancellation and is recomputed with the products' rounding errors.
inline constexpr double kCancellingDiscriminant = 0x1p-10;
// A bracket whose small end is below this fraction of its large end spans more than two
// binades: bisection splits it at the geometric mean, floored at kGeometricSplitFloor of the
// large end (the small end may be zero), instead of the midpoint.
inline constexpr double kGeometricSplitRatio = 0.25;
inline constexpr double kGeometricSplitFloor = 0x1p-52;
// Finite intervals reaching beyond this |x| are clamped to the root bound, like infinite
// ones, so that x^4 cannot overflow (the coefficients are normalized to at most 2).
inline constexpr double kLargeInterval = 0x1p64;
// Margin on the Fujiwara root bound, which is attained exactly by some polynomials (x - r).
inline constexpr double kRootBoundMargin = 1.0625;

// The closed forms of quadratics and quartics (quartic.cpp), which defer to the isolating
// finder where these say they are unreliable.
// A quadratic (or quadratic factor) whose discriminant is this small against its terms has
// (nearly) a double root: the closed form cannot tell two close real roots from a complex pair.
inline constexpr double kNearDoubleRoot = 1e-6;
// A quartic whose leading coefficient is at most this against the others is nearly a cubic:
// Ferrari's reduction would divide by it.
inline constexpr double kNegligibleQuarticLead = 1e-8;
// A depressed quartic whose linear term is this small against its size^3 is biquadratic.
inline constexpr double kBiquadratic = 1e-12;
// Newton steps polishing each closed-form root on the original quartic (bounded work: the
// closed form is close, and a root that does not polish goes to the isolating finder) ...
inline constexpr int kQuarticPolishSteps = 3;
// ... after which |p(x)| must be within this of the evaluation's rounding, sum |c_k| |x|^k.
inline constexpr double kQuarticResidual = 64 * kEpsilon;

// The finder for degrees 5 and 6 (high_degree_roots.cpp): |p| within kHighDegreeZero of
// sum |c_k| |x|^k is zero (twice kPolynomialZero, for the longer Horner chain); Newton has
// converged when a step or the bracket is within
// kHighDegreeConverged of the iterate (one ulp either side).
inline constexpr double kHighDegreeZero = 16 * kEpsilon;
inline constexpr double kHighDegreeConverged = 2 * kEpsilon;

}  // namespace otgen::tolerance
