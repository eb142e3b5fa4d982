// Independent trajectory verifier: the one check of a trajectory that the tests and
// `otgen report` share (library otgen_verifier; docs/method.md section 9).
//
// Integrates a list of constant-jerk segments exactly (in long double) from a start state and
// compares the result with the target state and the limits. It deliberately shares no code
// with the runtime: it uses only the plain data types State, Limits and Profile (of which it
// reads the fields brake_t, brake_j, t, j and start, never the member functions or the
// boundary states), so a bug in the runtime's own integration or validation cannot hide itself
// here.
//
// Error scales. A final-state error is reported both absolutely and relative to the
// magnitude of the quantity in the problem:
//
//   scale_p = max(1, |p0|, |pf|, integral of |v| dt)   (the distance the axis travels)
//   scale_v = max(1, |v0|, |vf|, integral of |a| dt)   (the total variation of v)
//   scale_a = max(1, |a0|, |af|, integral of |j| dt)   (the total variation of a)
//
// The integrals are over the verified trajectory, exactly per segment. They are the sums of
// magnitudes that the end state is built from, so a round-off or switching-time error of
// relative size eps shows up as about eps * scale. They never exceed the cruder
// max(vmax, -vmin) * T (and the like) of a trajectory that keeps its limits, but unlike those
// they do not grow with a long cruise phase that cannot influence v or a. The floor of 1
// makes the check absolute for problems whose magnitudes are all below one unit.
//
// Segment rounding. A plateau acceleration that segments describe is a sum of double products
// j * t, so it is known only to a few ulps of the largest |a|; over a long plateau that
// residual moves the velocity by up to 4 eps |a|max T and the position by 4 eps |a|max T^2/2,
// for any generator that writes segments. The final-state errors and velocity-limit excesses
// are judged beyond that drift (rounding_v, rounding_p); for ordinary problems it is ~1e-14.
//
// Limits. Velocity is checked at every segment end (the start state included) and at the
// interior extremum of a segment where the acceleration crosses zero; acceleration at every
// segment end (it is linear within a segment); jerk on every segment, whatever its duration.
// A violation is measured relative to the limit it exceeds: (v - vmax) / vmax,
// (vmin - v) / -vmin, and so on. The start state itself is part of the trajectory: a start
// outside the limits is a violation, and is also reported separately (start_violation), for
// the degenerated problems whose trajectories cannot avoid it.
//
// Degenerated starts (Tolerances::allow_start_excess). A start outside the limits (v0 beyond
// vmax or vmin, a0 beyond amax or amin, or v0 + a0 |a0| / (2 jmax) beyond a velocity limit, so
// that even maximum jerk cannot keep the velocity inside) cannot avoid exceeding a limit at
// first; the trajectory must bring the state back inside, and the only excess it may show is
// the one the start commits it to. Each check point (the start, every segment end, every
// interior velocity extremum) gets a *committed* excess over each of the four limits,
// relative to that limit like the violations above:
//
//   vmax: v + max(a, 0)^2 / (2 jmax) - vmax   (the velocity v still reaches with a ramped down
//                                              at maximum jerk; 0 when below)
//   vmin: vmin - (v - min(a, 0)^2 / (2 jmax)) (mirrored)
//   amax: a - amax,  amin: amin - a           (the acceleration itself)
//
// The committed excess is never below the plain excess of v or a at that point, and it stays
// constant while the acceleration is ramped down at maximum jerk (d/dt (v + a^2/(2 jmax)) = 0
// for j = -jmax), then falls with the velocity: it is what braking as hard as possible keeps.
// The rule, with tol = Tolerances::limits and inc = Tolerances::excess_increase:
//
// Each limit is judged on its own:
//   0. A limit that the plain excess keeps at every check point (within tol) holds: a start
//      beyond the envelope whose trajectory meets its target before the velocity crosses
//      the limit keeps every limit, and the rules below are for the excess it could not.
//   1. The state is *outside* a limit while its committed excess over it exceeds tol; only
//      a start beyond it can be.
//   2. While outside, that committed excess is non-increasing from one check point to the
//      next (at most inc larger than at the previous one) and never larger than at the start
//      (+ inc). So the only excess is the start's own, including its unavoidable overshoot
//      v0 + a0^2 / (2 jmax) - vmax for a0 > 0 (and mirrored), and it shrinks monotonically.
//   3. From the first check point where it is inside on (and for every limit the start was
//      not beyond), the plain excess of v or a at every check point is within tol (the
//      ordinary rule; the committed excess is not required there, since a target may lie on
//      or beyond the edge of the envelope that it is approached from).
//   4. Jerk is never allowed to exceed jmax.
//
// For a start inside the limits the rule reduces to the ordinary check. The velocity drift
// that the segment representation allows (see "Segment rounding") is subtracted from the
// velocity excesses, as for the ordinary check.
//
// Velocity interface. Tolerances::compare_position = false ignores the final position, and
// check_velocity_limits = false ignores the velocity limits (only acceleration and jerk limits
// constrain a velocity-interface trajectory).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/types.hpp"

namespace otgen::verify {

// One constant-jerk segment: duration t (must be >= 0), jerk j.
struct Segment {
  double t = 0.0;
  double j = 0.0;
};

// Which limit a violation refers to.
enum class LimitKind : std::uint8_t {
  None = 0,
  VelocityMax,
  VelocityMin,
  AccelerationMax,
  AccelerationMin,
  Jerk,
};

const char* limit_kind_name(LimitKind kind) noexcept;

// Excess over the limits at one check point (see "Degenerated starts" above). Index order of
// the arrays: vmax, vmin, amax, amin. Values are relative to the limit, 0 inside.
struct CheckPoint {
  long segment = -1;  // -1: the start state
  double time = 0.0;
  double v = 0.0;
  double a = 0.0;
  std::array<double, 4> excess{};     // of v and a themselves
  std::array<double, 4> committed{};  // including the unavoidable velocity overshoot
};

struct VerifyReport {
  std::size_t segments = 0;

  // Total duration (sum of the segment durations) and the integrated final state.
  long double duration = 0.0L;
  long double final_p = 0.0L;
  long double final_v = 0.0L;
  long double final_a = 0.0L;

  // Final-state errors |final - target|, absolute and divided by the scales above.
  double error_p = 0.0;
  double error_v = 0.0;
  double error_a = 0.0;
  double scale_p = 1.0;
  double scale_v = 1.0;
  double scale_a = 1.0;
  double rounding_p = 0.0;  // drift the segment representation allows (see above)
  double rounding_v = 0.0;
  double scaled_error_p = 0.0;
  double scaled_error_v = 0.0;
  double scaled_error_a = 0.0;

  // Extremes seen along the trajectory (velocity including interior extrema).
  double v_highest = 0.0;
  double v_lowest = 0.0;
  double a_highest = 0.0;
  double a_lowest = 0.0;
  double j_largest = 0.0;  // largest |j|

  // Largest relative limit violation anywhere (0 when every limit holds), and where:
  // segment index (-1 for the start state) and time from the start.
  double limit_violation = 0.0;
  LimitKind violation_kind = LimitKind::None;
  long violation_segment = -1;
  double violation_time = 0.0;
  double violation_value = 0.0;  // the offending v, a or j
  // Relative violation of the start state alone (v0 and a0).
  double start_violation = 0.0;
  // Largest relative jerk violation (0 when |j| <= jmax everywhere).
  double jerk_violation = 0.0;
  long jerk_violation_segment = -1;
  // Every check point in time order: the start, interior velocity extrema, segment ends.
  std::vector<CheckPoint> checkpoints;

  // Input defects.
  std::size_t negative_durations = 0;
  std::size_t non_finite = 0;  // NaN or infinite values among start, target, limits, segments
  // verify_segments(Profile, ...) only: the profile's duration field, and whether it differs
  // from the sum of its segments by more than kDurationSum * max(1, T) (or is not finite).
  double declared_duration = 0.0;
  bool duration_mismatch = false;
};

// How far a profile's stated duration may differ from the sum of its segments, relative.
inline constexpr double kDurationSum = 1e-9;

struct Tolerances {
  double p = 1e-9;        // scaled final position error
  double v = 1e-9;        // scaled final velocity error
  double a = 1e-10;       // scaled final acceleration error
  double limits = 1e-12;  // relative limit violation
  // Degenerated starts: accept the start's own, shrinking excess (rule in the header comment).
  bool allow_start_excess = false;
  double excess_increase = 1e-12;  // relative growth of a committed excess still accepted
  // Velocity interface: the final position is free and the velocity limits do not apply.
  bool compare_position = true;
  bool check_velocity_limits = true;
};

// Verifies the segments segs[0..n) from `start`. `segs` may be null when n == 0.
VerifyReport verify_segments(const State& start, const State& target, const Limits& limits,
                             const Segment* segs, std::size_t n);

// Verifies a runtime profile: its brake pre-trajectory (p.brake_t, p.brake_j), then its 7 phases
// (p.t, p.j), from p.start, and compares p.duration with the segments' sum. Reads nothing else.
VerifyReport verify_segments(const Profile& profile, const State& target, const Limits& limits);

// A runtime profile against its problem: as above, but from problem.start (the profile's own
// start is not trusted), to problem.target within problem.limits.
VerifyReport verify_profile(const AxisProblem& problem, const Profile& profile);
// The tolerances for `problem`: the defaults, with a degenerated start allowed its own excess
// and, for the velocity interface, the final position free and the velocity limits ignored.
Tolerances tolerances_for(const AxisProblem& problem);

// The largest relative limit excess beyond what the start commits the motion to, as one
// number for tables (otgen report): jerk excess; for each limit (velocity limits only with
// `check_velocity_limits`) the growth of its committed excess while the state is outside it,
// then its plain excess from the first check point inside on. 0 when every limit holds by
// the degenerated-start rule with zero tolerances; for a start inside the limits it is the
// largest plain excess.
double excess_beyond_start(const VerifyReport& report, bool check_velocity_limits = true);

// True when no duration is negative, the profile's duration is its segments' sum, every value is
// finite, the scaled final-state errors are within the tolerances and no limit is exceeded by more
// than tol.limits (relative), or, with tol.allow_start_excess, the limits are kept by the
// degenerated-start rule above.
bool ok(const VerifyReport& report, const Tolerances& tol = Tolerances{});

// Human-readable summary (one line), and the list of failed checks ("" when ok).
std::string describe(const VerifyReport& report);
std::string failures(const VerifyReport& report, const Tolerances& tol = Tolerances{});

// The duration policy against a reference (Ruckig's durations in tests/data, or any other
// yardstick): two durations agree when they differ by at most kDurationAgreement *
// max(1, T_reference). A longer duration than that is a failure; a shorter one is accepted
// only with a trajectory that this verifier accepts.
inline constexpr double kDurationAgreement = 1e-9;
// |t - reference| / max(1, |reference|): what kDurationAgreement bounds.
inline double duration_disagreement(double t, double reference) {
  return std::fabs(t - reference) / std::max(1.0, std::fabs(reference));
}
inline bool durations_agree(double t, double reference) {
  return duration_disagreement(t, reference) <= kDurationAgreement;
}

}  // namespace otgen::verify
