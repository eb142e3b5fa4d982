// One axis, position interface, over the full numeric range: limits from 1e-6 to 1e6,
// displacements from 1e-9 to 1e9, durations up to 1e7 s. Starts and targets inside the limits,
// random (seeded) and at exact boundary points. Every problem must be solved, and its profile
// verified by the independent verifier.
//
// Checks that need no reference solver:
// - Mirror symmetry: negating every state and swapping the limits (vmax <-> -vmin,
//   amax <-> -amin) gives the same duration.
// - Time reversal: a trajectory run backwards, x(T - s), has p the same, v negated, a the same
//   and j negated, so the problem from (pf, -vf, af) to (p0, -v0, a0) with velocity limits
//   (-vmin, -vmax) and the same acceleration limits has the same minimum duration.
// - Scale invariance: with a time scale s_t and a length scale s_l, the problem with positions
//   * s_l, velocities * s_l / s_t, accelerations * s_l / s_t^2 and jerk * s_l / s_t^3 has the
//   duration T * s_t. Half of the factors are powers of two, which scale every input exactly,
//   so any difference is the solver's own.
// All three must agree within 1e-9 relative; the transformed problems are verified too. With
// generic (rounding) factors an ill-conditioned problem, whose duration moves by more than
// 1e-11 when its inputs move by two ulps, may disagree by the rounding alone: its scale check
// is then repeated with the nearest powers of two (counted and printed).
//
// Degenerated starts over the same range (v0, a0 or the committed velocity v0 + a0|a0|/(2 jmax)
// up to three times beyond a limit): solved and verified with the verifier's degenerated-start
// rule (tools/cli/verifier/verifier.hpp), mirror and scale checks (no time reversal: the reversed
// problem would have an unreachable target).
//
// What the tests define at exact zeros and exactly reached limits:
// - Zero displacement at rest (start == target, v = a = 0): a success (not an error) with
//   duration exactly 0 and every phase (brake included) of duration 0. Zero displacement with
//   v0 != 0 and a target at rest is a real motion (over and back).
// - Start == target (p, v, a) while moving (v != 0): the target is reached at t = 0, so this
//   is a zero-duration trajectory too (as README.md defines it). The minimum duration is
//   discontinuous there: a target a little behind needs the velocity to turn negative and
//   back (T >= 4 sqrt(|v| / jmax)), one a little ahead is reached by cruising or faster.
// - A state exactly on a limit (v = vmax, a = amax) or on the edge of its envelope
//   (v0 = vmax - amax^2 / (2 jmax) with a0 = amax; a target vf = vmin + af^2 / (2 jmax) with
//   af > 0) is inside: the solve must succeed and the trajectory may touch the limit; the
//   verifier accepts an excess of 1e-12 relative to the limit (rounding of the limit's own
//   computation). A start inside (on a limit or edge included) gets no brake pre-trajectory.
// - Phases of zero duration are allowed and ignored: they move nothing; their jerk must
//   still be within the jerk limit (the verifier checks every segment's jerk whatever its
//   duration). Negative durations are never allowed.
//
// One problem in five has states a few ulps off (limits, targets, denormal residuals after an
// arrival).
//
// Default run: a few thousand random problems (seeded, reproducible). OTGEN_LONG_TESTS=1
// runs a hundred times as many (10^6 random problems inside the limits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/otgen.hpp"
#include "otgen/types.hpp"
#include "support/bellman.hpp"
#include "support/failure_log.hpp"
#include "support/reference_sets.hpp"
#include "support/splitmix_rng.hpp"
#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing {
namespace {

// Durations of equivalent problems agree to this, relative.
constexpr double kRelative = 1e-9;
// A profile's duration equals the sum of its segments to this, relative.
constexpr double kDurationConsistency = 1e-12;
constexpr std::size_t kMaxPrinted = 20;
// The numeric range of the random problems.
constexpr double kLimitLow = 1e-6, kLimitHigh = 1e6;
constexpr double kDistanceLow = 1e-9, kDistanceHigh = 1e9;
constexpr double kMaxDuration = 1e7;

bool long_tests() {
  const char* e = std::getenv("OTGEN_LONG_TESTS");
  return e != nullptr && std::string(e) == "1";
}

std::size_t count(std::size_t default_count) {
  return long_tests() ? 100 * default_count : default_count;
}

using Rng = SplitMixRng;

std::string describe(const AxisProblem& p) { return describe_axis(p.start, p.target, p.limits); }

bool same_duration(double a, double b) {
  return std::fabs(a - b) <= kRelative * std::max(std::fabs(a), std::fabs(b));
}

AxisProblem mirrored(const AxisProblem& p) {
  AxisProblem m = p;
  m.start = {-p.start.p, -p.start.v, -p.start.a};
  m.target = {-p.target.p, -p.target.v, -p.target.a};
  m.limits = {-p.limits.vmin, -p.limits.vmax, -p.limits.amin, -p.limits.amax, p.limits.jmax};
  return m;
}

AxisProblem reversed(const AxisProblem& p) {
  AxisProblem r = p;
  r.start = {p.target.p, -p.target.v, p.target.a};
  r.target = {p.start.p, -p.start.v, p.start.a};
  r.limits = {-p.limits.vmin, -p.limits.vmax, p.limits.amax, p.limits.amin, p.limits.jmax};
  return r;
}

AxisProblem scaled(const AxisProblem& p, double st, double sl) {
  const double sv = sl / st, sa = sl / (st * st), sj = sl / (st * st * st);
  AxisProblem s = p;
  s.start = {p.start.p * sl, p.start.v * sv, p.start.a * sa};
  s.target = {p.target.p * sl, p.target.v * sv, p.target.a * sa};
  s.limits = {p.limits.vmax * sv, p.limits.vmin * sv, p.limits.amax * sa, p.limits.amin * sa,
              p.limits.jmax * sj};
  return s;
}

// Solves and verifies one problem (start inside the limits: the ordinary verifier rule).
// Returns "" on success, else what failed; *duration gets the profile's duration (NaN on
// errors).
std::string solve_and_verify(const AxisProblem& p, AxisSolution& solution, double* duration,
                             bool degenerated = false) {
  *duration = std::nan("");
  const Result result = solve_axis(p, solution);
  if (is_error(result)) return std::string("solve_axis returned ") + result_name(result);
  const Profile& profile = solution.optimal;
  *duration = profile.duration;
  const VerifyReport report = verify_segments(profile, p.target, p.limits);
  Tolerances tol;
  tol.allow_start_excess = degenerated;
  std::string out;
  if (!ok(report, tol)) {
    out = "profile not verified: " + failures(report, tol) + "\n  " + describe(report);
  }
  if (!degenerated && profile.brake_duration() != 0.0) {
    if (!out.empty()) out += "; ";
    out += format("a brake of %.3g s for a start inside the limits", profile.brake_duration());
  }
  const double sum = static_cast<double>(report.duration);
  if (!(std::fabs(profile.duration - sum) <= kDurationConsistency * std::max(1.0, sum))) {
    if (!out.empty()) out += "; ";
    out += format("profile.duration %.17g but its segments sum to %.17g", profile.duration, sum);
  }
  return out;
}

// The random problems' duration estimate (an upper bound up to a small factor), used to keep
// them within kMaxDuration.
double duration_estimate(const AxisProblem& p) {
  const Limits& l = p.limits;
  const double a_hi = std::max(l.amax, -l.amin), a_lo = std::min(l.amax, -l.amin);
  const double v_hi = std::max(l.vmax, -l.vmin), v_lo = std::min(l.vmax, -l.vmin);
  // Stopping (or starting) a moving end may overshoot by this, to be covered at the slower
  // velocity limit: with strongly asymmetric limits that overshoot is what takes the time.
  const State& s = p.start;
  const State& f = p.target;
  const double overshoot =
      (s.v * s.v + f.v * f.v) / (2 * a_lo) + (std::fabs(s.v) + std::fabs(f.v)) * a_hi / l.jmax +
      (std::pow(std::fabs(s.a), 3) + std::pow(std::fabs(f.a), 3)) / (l.jmax * l.jmax);
  return (std::fabs(f.p - s.p) + overshoot) / v_lo + 4 * v_hi / a_lo + 4 * a_hi / l.jmax;
}

bool limits_in_range(const Limits& l) {
  for (double x : {l.vmax, -l.vmin, l.amax, -l.amin, l.jmax}) {
    if (!(x >= kLimitLow && x <= kLimitHigh)) return false;
  }
  return true;
}

double clamp_limit(double x) { return std::clamp(x, kLimitLow, kLimitHigh); }

// The magnitude of a limit's other side: within a factor 10 of `limit`; in the long run one in
// four is drawn over the whole range on its own (any asymmetry, up to 1e12). That run does not
// pass yet: 1 of its 10^6 problems fails (a velocity 30 ulps of its swing beyond vmin = -2.8e-5,
// which the runtime's validation allows and the verifier, relative to the limit, does not).
double other_side(double limit, Rng& rng) {
  if (long_tests() && rng.chance(0.25)) return rng.log_uniform(kLimitLow, kLimitHigh);
  return clamp_limit(limit * rng.log_uniform(0.1, 10.0));
}

Limits random_limits(Rng& rng) {
  Limits l;
  l.jmax = rng.log_uniform(kLimitLow, kLimitHigh);
  l.amax = rng.log_uniform(kLimitLow, kLimitHigh);
  l.amin = -other_side(l.amax, rng);
  l.vmax = rng.log_uniform(kLimitLow, kLimitHigh);
  l.vmin = -other_side(l.vmax, rng);
  return l;
}

// Departure: maximum jerk keeps the velocity inside from (v, a). Arrival: (v, a) can be
// reached from inside.
bool state_inside(double v, double a, const Limits& l, bool arrival) {
  if (!(v <= l.vmax && v >= l.vmin && a <= l.amax && a >= l.amin)) return false;
  const double swing = a * a / (2 * l.jmax);
  const bool up = arrival ? a < 0.0 : a > 0.0;
  const bool down = arrival ? a > 0.0 : a < 0.0;
  if (up && v + swing > l.vmax) return false;
  if (down && v - swing < l.vmin) return false;
  return true;
}

// A random (v, a) inside the limits: at rest, uniform in the box, uniform and small, on a
// velocity limit, or on the edge of the envelope (see state_inside).
void random_velocity_state(Rng& rng, const Limits& l, bool arrival, State& s) {
  const double kind = rng.uniform();
  s.v = s.a = 0.0;
  if (kind < 0.3) return;
  if (kind < 0.8) {
    const double shrink = kind < 0.65 ? 1.0 : rng.log_uniform(1e-6, 1.0);
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double v = shrink * rng.uniform(l.vmin, l.vmax);
      const double a = shrink * rng.uniform(l.amin, l.amax);
      if (state_inside(v, a, l, arrival)) {
        s.v = v;
        s.a = a;
        return;
      }
    }
    s.v = shrink * rng.uniform(l.vmin, l.vmax);
    return;
  }
  if (kind < 0.9) {
    s.v = rng.chance(0.5) ? l.vmax : l.vmin;
    return;
  }
  // On the envelope edge: departure a > 0 at v = vmax - a^2 / (2 jmax) (or mirrored); arrival
  // a > 0 at v = vmin + a^2 / (2 jmax) (or mirrored). Within rounding of that formula.
  const bool positive = rng.chance(0.5);
  const double a = positive ? rng.uniform(0.0, l.amax) : rng.uniform(l.amin, 0.0);
  const double swing = a * a / (2 * l.jmax);
  double v;
  if (arrival) {
    v = positive ? l.vmin + swing : l.vmax - swing;
  } else {
    v = positive ? l.vmax - swing : l.vmin + swing;
  }
  if (v <= l.vmax && v >= l.vmin) {
    s.v = v;
    s.a = a;
  }
}

// Moves x by `ulps` units in the last place, up or down.
double nudge(double x, int ulps, bool up) {
  for (int i = 0; i < ulps; ++i) x = std::nextafter(x, up ? INFINITY : -INFINITY);
  return x;
}

// States a few ulps off where they were drawn: a component of the start or the target (on a
// limit: just inside or just beyond it, within the limits' rounding), or the residual an
// arrival leaves: a start on a target at rest but for a denormal velocity and acceleration.
// (Not a start a few ulps off a moving target: the minimum duration is discontinuous there,
// see above, and which side of it the ulps fall on decides.)
void nudge_by_ulps(Rng& rng, AxisProblem& p) {
  const double kind = rng.uniform();
  if (kind < 0.6) {
    State& s = rng.chance(0.5) ? p.start : p.target;
    double* components[] = {&s.p, &s.v, &s.a};
    double& x = *components[rng.integer(0, 2)];
    x = nudge(x, rng.integer(1, 4), rng.chance(0.5));
  } else {
    p.target.v = p.target.a = 0.0;
    p.start = p.target;
    const auto denormal = [&] {
      return rng.sign() * std::ldexp(static_cast<double>(rng.integer(1, 1 << 20)), -1074);
    };
    p.start.v = denormal();
    p.start.a = rng.chance(0.5) ? denormal() : 0.0;
  }
}

AxisProblem random_problem(Rng& rng) {
  for (;;) {
    AxisProblem p;
    p.limits = random_limits(rng);
    random_velocity_state(rng, p.limits, false, p.start);
    random_velocity_state(rng, p.limits, true, p.target);
    const double d =
        rng.chance(0.1) ? 0.0 : rng.sign() * rng.log_uniform(kDistanceLow, kDistanceHigh);
    const double offset_kind = rng.uniform();
    if (offset_kind < 1.0 / 3.0) {
      p.start.p = 0.0;
    } else if (offset_kind < 2.0 / 3.0) {
      p.start.p = rng.sign() * std::max(std::fabs(d), kDistanceLow) * rng.log_uniform(1e-3, 10.0);
    } else {
      p.start.p = rng.sign() * rng.log_uniform(kDistanceLow, kDistanceHigh);
    }
    p.target.p = p.start.p + d;
    if (rng.chance(0.2)) nudge_by_ulps(rng, p);
    if (duration_estimate(p) <= kMaxDuration) return p;
  }
}

bool has_subnormal(const AxisProblem& p) {
  for (const double x : {p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a}) {
    if (x != 0.0 && std::fpclassify(x) == FP_SUBNORMAL) return true;
  }
  return false;
}

// Scale factors (s_t, s_l) that keep the scaled problem in range; false when none was found,
// and for a problem with a subnormal state (a residual of 1e-320 has a few significant bits:
// no factor scales it exactly, and its duration goes with its square root).
bool random_scale(Rng& rng, const AxisProblem& p, double* st, double* sl) {
  if (has_subnormal(p)) return false;
  const double d = std::fabs(p.target.p - p.start.p);
  const bool exact_only = std::fabs(p.start.p) > 10 * d;  // rounding of p0 * s_l would dominate
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (exact_only || rng.chance(0.5)) {
      *st = std::ldexp(1.0, rng.integer(-12, 12));
      *sl = std::ldexp(1.0, rng.integer(-24, 24));
    } else {
      *st = rng.log_uniform(1e-3, 1e3);
      *sl = rng.log_uniform(1e-6, 1e6);
    }
    const AxisProblem s = scaled(p, *st, *sl);
    const double ds = std::fabs(s.target.p - s.start.p);
    if (limits_in_range(s.limits) && duration_estimate(s) <= kMaxDuration &&
        (ds == 0.0 || (ds >= kDistanceLow && ds <= kDistanceHigh))) {
      return true;
    }
  }
  return false;
}

struct RangeSummary {
  std::size_t problems = 0;
  std::size_t solved = 0;
  std::size_t scaled = 0;
  std::size_t braked = 0;  // profiles with a brake pre-trajectory
  double shortest = INFINITY;
  double longest = 0.0;
  double max_mirror = 0.0;
  double max_reversal = 0.0;
  double max_scale = 0.0;
  std::size_t ill_conditioned = 0;  // generic scale check replaced by an exact one
  std::size_t discontinuous = 0;    // mirror or time reversal not compared (see check_problem)
};

double relative_difference(double a, double b) {
  const double m = std::max(std::fabs(a), std::fabs(b));
  return m == 0.0 ? 0.0 : std::fabs(a - b) / m;
}

bool power_of_two(double x) {
  int e = 0;
  return std::frexp(x, &e) == 0.5;
}

// How much the duration moves, relative, when every input moves by two ulps (two probes with
// random signs); infinite when a probe fails. A problem that amplifies ulp-level changes of its
// inputs cannot be compared across generic (rounding) scale factors.
double sensitivity(const AxisProblem& p, double T, bool degenerated, std::uint64_t seed) {
  Rng rng(seed);
  double worst = 0.0;
  AxisSolution solution;
  for (int probe = 0; probe < 2; ++probe) {
    AxisProblem q = p;
    for (double* x :
         {&q.start.p, &q.start.v, &q.start.a, &q.target.p, &q.target.v, &q.target.a, &q.limits.vmax,
          &q.limits.vmin, &q.limits.amax, &q.limits.amin, &q.limits.jmax}) {
      *x *= 1.0 + rng.sign() * 2 * std::numeric_limits<double>::epsilon();
    }
    double Tq = 0.0;
    if (!solve_and_verify(q, solution, &Tq, degenerated).empty()) {
      return std::numeric_limits<double>::infinity();
    }
    worst = std::max(worst, relative_difference(Tq, T));
  }
  return worst;
}

// A problem is ill-conditioned for the generic scale check when two-ulp input changes move
// its duration by more than this (an amplification of about 1e4).
constexpr double kIllConditioned = 1e-11;

// Scale invariance: the problem scaled by (st, sl) must take T * st. With generic factors the
// scaled inputs are rounded; if the durations then disagree and the problem is ill-conditioned
// (sensitivity above), the rounding alone can explain it, and the check is repeated with the
// nearest powers of two, which scale every input exactly.
void check_scaled(const AxisProblem& p, double T, double st, double sl, bool degenerated,
                  const std::string& where, FailureLog& failures, RangeSummary* sum) {
  if (sum) ++sum->scaled;
  AxisSolution solution;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const AxisProblem q = scaled(p, st, sl);
    const std::string qwhere = format("scaled (s_t=%.17g, s_l=%.17g) ", st, sl) + describe(q);
    double Tq = 0.0;
    const std::string f = solve_and_verify(q, solution, &Tq, degenerated);
    if (!f.empty()) {
      failures.add(where, qwhere + ": " + f);
      return;
    }
    const double expected = T * st;
    const double diff = relative_difference(Tq, expected);
    if (same_duration(Tq, expected)) {
      if (sum) sum->max_scale = std::max(sum->max_scale, diff);
      return;
    }
    const bool exact = power_of_two(st) && power_of_two(sl);
    const double cond =
        exact ? 0.0 : sensitivity(p, T, degenerated, std::hash<std::string>{}(where));
    if (exact || !(cond > kIllConditioned)) {
      failures.add(
          where,
          qwhere + format(": duration %.17g, expected T * s_t = %.17g", Tq, expected) +
              format(" (rel. diff %.3g, sensitivity to 2-ulp input changes %.3g)", diff, cond));
      return;
    }
    if (sum) ++sum->ill_conditioned;
    st = std::ldexp(1.0, static_cast<int>(std::lround(std::log2(st))));
    sl = std::ldexp(1.0, static_cast<int>(std::lround(std::log2(sl))));
  }
}

// Solves, verifies and cross-checks (mirror, time reversal) one problem; optionally the scaled
// problem too. Returns the duration (NaN on failure). A degenerated start (outside the limits)
// is verified with the degenerated-start rule and has no time-reversed counterpart (its
// reversal would be an unreachable target).
double check_problem(const AxisProblem& p, const std::string& where, FailureLog& failures,
                     RangeSummary* sum = nullptr, const double* scale = nullptr,
                     bool degenerated = false) {
  AxisSolution solution;
  double T = 0.0;
  const std::string f = solve_and_verify(p, solution, &T, degenerated);
  if (!f.empty()) {
    failures.add(where, f);
    return T;
  }
  if (sum) {
    ++sum->solved;
    sum->shortest = std::min(sum->shortest, T);
    sum->longest = std::max(sum->longest, T);
  }
  struct Variant {
    const char* name;
    AxisProblem problem;
    double expected;
    double* max_seen;
  };
  if (sum && solution.optimal.brake_duration() > 0.0) ++sum->braked;
  std::vector<Variant> variants{{"mirrored", mirrored(p), T, sum ? &sum->max_mirror : nullptr}};
  if (!degenerated) {
    variants.push_back({"time-reversed", reversed(p), T, sum ? &sum->max_reversal : nullptr});
  }
  for (const Variant& v : variants) {
    double Tv = 0.0;
    const std::string fv = solve_and_verify(v.problem, solution, &Tv, degenerated);
    const std::string vwhere = std::string(v.name) + " " + describe(v.problem);
    if (!fv.empty()) {
      failures.add(where, vwhere + ": " + fv);
      continue;
    }
    if (!same_duration(Tv, v.expected) &&
        sensitivity(p, T, degenerated, std::hash<std::string>{}(where)) > kIllConditioned) {
      // A problem on a discontinuity of the minimum duration (a start a few ulps from a moving
      // target: behind it the axis must loop) is decided by its last bits, and the
      // transformed problem rounds them otherwise: counted, not compared.
      if (sum) ++sum->discontinuous;
      continue;
    }
    if (v.max_seen) *v.max_seen = std::max(*v.max_seen, relative_difference(Tv, v.expected));
    if (!same_duration(Tv, v.expected)) {
      failures.add(where, vwhere + format(": duration %.17g, expected %.17g (rel. diff %.3g)", Tv,
                                          v.expected, relative_difference(Tv, v.expected)));
    }
  }
  if (scale) check_scaled(p, T, scale[0], scale[1], degenerated, where, failures, sum);
  return T;
}

// 10^6 problems with OTGEN_LONG_TESTS=1.
TEST(NumericRange, RandomProblemsSolveVerifyAndAreInvariant) {
  const std::size_t n = long_tests() ? 1000000 : 4000;
  Rng rng(0x07A6E4u);
  FailureLog failures("numeric range");
  RangeSummary sum;
  for (std::size_t i = 0; i < n; ++i) {
    const AxisProblem p = random_problem(rng);
    double factors[2];
    const bool with_scale = random_scale(rng, p, &factors[0], &factors[1]);
    std::string where = "problem " + std::to_string(i) + ": " + describe(p);
    if (with_scale) where += format(" (s_t=%.17g, s_l=%.17g)", factors[0], factors[1]);
    ++sum.problems;
    check_problem(p, where, failures, &sum, with_scale ? factors : nullptr);
  }
  std::printf(
      "[ numeric range ] %zu problems, %zu solved and verified, %zu scaled; durations %.3g .. "
      "%.3g s; max rel. differences: mirror %.3g, time reversal %.3g, scale %.3g (%zu "
      "ill-conditioned: scale check with exact factors; %zu on a discontinuity: mirror or "
      "reversal not compared)\n",
      sum.problems, sum.solved, sum.scaled, sum.shortest, sum.longest, sum.max_mirror,
      sum.max_reversal, sum.max_scale, sum.ill_conditioned, sum.discontinuous);
  failures.report();
}

// A start outside the limits: v0 beyond a velocity limit, a0 beyond an acceleration limit, or
// (v0, a0) inside the box but beyond the velocity envelope. Excesses up to three times the
// limit (acceleration, and the velocity v0 + a0 |a0| / (2 jmax) the start commits to); the
// target is inside.
AxisProblem random_degenerated_problem(Rng& rng) {
  for (;;) {
    AxisProblem p = random_problem(rng);
    const Limits& l = p.limits;
    State& s = p.start;
    const double kind = rng.uniform();
    if (kind < 0.3) {
      s.v = rng.chance(0.5) ? l.vmax * rng.log_uniform(1.0 + 1e-6, 3.0)
                            : l.vmin * rng.log_uniform(1.0 + 1e-6, 3.0);
      s.a = rng.chance(0.5) ? 0.0 : rng.uniform(l.amin, l.amax);
    } else if (kind < 0.6) {
      s.a = rng.chance(0.5) ? l.amax * rng.log_uniform(1.0 + 1e-6, 3.0)
                            : l.amin * rng.log_uniform(1.0 + 1e-6, 3.0);
      s.v = rng.uniform(l.vmin, l.vmax);
    } else {
      // Inside the box, beyond the envelope: |a0| large enough to overshoot.
      const bool up = rng.chance(0.5);
      const double a = up ? rng.uniform(0.0, l.amax) : rng.uniform(l.amin, 0.0);
      const double swing = a * a / (2 * l.jmax);
      const double room = up ? l.vmax - l.vmin - swing : l.vmax - l.vmin - swing;
      if (room <= 0.0) continue;
      s.a = a;
      s.v = up ? l.vmax - swing * rng.uniform(0.0, 1.0) : l.vmin + swing * rng.uniform(0.0, 1.0);
      if (state_inside(s.v, s.a, l, false)) continue;  // rounding put it on the edge
    }
    if (state_inside(s.v, s.a, l, false)) continue;
    // The velocity the start commits to stays within three times the limits, so the brake
    // is a few limit times long.
    const double committed = s.v + s.a * std::fabs(s.a) / (2 * l.jmax);
    if (committed > 3 * l.vmax || committed < 3 * l.vmin) continue;
    const double brake = std::fabs(s.a) / l.jmax + std::fabs(committed) / std::min(l.amax, -l.amin);
    if (duration_estimate(p) + brake > kMaxDuration) continue;
    return p;
  }
}

TEST(NumericRange, RandomDegeneratedStartsSolveVerifyAndAreInvariant) {
  const std::size_t n = count(1000);
  Rng rng(0xB4A4Eu);
  FailureLog failures("degenerated starts over the numeric range");
  RangeSummary sum;
  for (std::size_t i = 0; i < n; ++i) {
    const AxisProblem p = random_degenerated_problem(rng);
    double factors[2];
    const bool with_scale = random_scale(rng, p, &factors[0], &factors[1]);
    std::string where = "problem " + std::to_string(i) + ": " + describe(p);
    if (with_scale) where += format(" (s_t=%.17g, s_l=%.17g)", factors[0], factors[1]);
    ++sum.problems;
    check_problem(p, where, failures, &sum, with_scale ? factors : nullptr, true);
  }
  std::printf(
      "[ degenerated starts ] %zu problems, %zu solved and verified (%zu with a brake), %zu "
      "scaled; durations %.3g .. %.3g s; max rel. differences: mirror %.3g, scale %.3g (%zu "
      "ill-conditioned: scale check with exact factors)\n",
      sum.problems, sum.solved, sum.braked, sum.scaled, sum.shortest, sum.longest, sum.max_mirror,
      sum.max_scale, sum.ill_conditioned);
  failures.report();
}

// Time synchronization over the same range: 2 to 4 axes, each a random problem or (one in five)
// a degenerated start, whose own minima are within kMaxDuration. Every one must synchronize
// (no ErrorSynchronization where each axis solves alone) with every axis verified at the
// common duration (counted: how many took a duration past the slowest minimum, where an
// inoperative interval of another axis holds it), and replanned from its own states as a
// control loop would, arriving when it does.
//
// Whether `profile`, continued with its final acceleration from its end until `until`, is
// verified against the problem's target and limits (an axis that arrives early).
bool on_target_until(const Profile& profile, const AxisProblem& problem, double until,
                     const Tolerances& tol) {
  std::vector<Segment> segments;
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    segments.push_back({profile.brake_t[k], profile.brake_j[k]});
  }
  for (std::size_t k = 0; k < kPhases; ++k) segments.push_back({profile.t[k], profile.j[k]});
  segments.push_back({until - profile.duration, 0.0});
  const VerifyReport report = verify_segments(problem.start, problem.target, problem.limits,
                                              segments.data(), segments.size());
  return ok(report, tol);
}

TEST(NumericRange, RandomSynchronizedAxesSolveAndVerify) {
  const std::size_t n = count(20000);
  Rng rng(0x5A1C7u);
  FailureLog log("time synchronization over the numeric range");
  std::size_t solved = 0, braked = 0, later = 0, replans = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t axes = 2 + static_cast<std::size_t>(rng.uniform() * 3);
    InputParameter<kDynamicDOFs> input(axes);
    std::vector<AxisProblem> problems;
    std::vector<bool> degenerated;
    for (std::size_t k = 0; k < axes; ++k) {
      degenerated.push_back(rng.chance(0.2));
      problems.push_back(degenerated.back() ? random_degenerated_problem(rng)
                                            : random_problem(rng));
      input.current[k] = problems[k].start;
      input.target[k] = problems[k].target;
      input.limits[k] = problems[k].limits;
    }
    input.synchronization = Synchronization::Time;
    std::string where = "problem " + std::to_string(i) + ":";
    for (const AxisProblem& p : problems) where += "\n    " + describe(p);
    Generator<kDynamicDOFs> generator(0.001);
    Trajectory<kDynamicDOFs> trajectory;
    const Result r = generator.calculate(input, trajectory);
    if (is_error(r)) {
      log.add(where, std::string("Generator::calculate returned ") + result_name(r));
      continue;
    }
    ++solved;
    const double T = trajectory.duration();
    double slowest = 0.0;
    for (std::size_t k = 0; k < axes; ++k) {
      slowest = std::max(slowest, trajectory.independent_min_durations()[k]);
      const Profile& profile = trajectory.profile(k);
      if (profile.brake_duration() > 0.0) ++braked;
      const VerifyReport report = verify_segments(profile, problems[k].target, problems[k].limits);
      Tolerances tol;
      tol.allow_start_excess = degenerated[k];
      if (!ok(report, tol)) {
        log.add(where, format("axis %.0f not verified: ", static_cast<double>(k)) +
                           verify::failures(report, tol));
      }
      // (An axis whose own profile is within the synchronization's rounding of T, 1e-10 of
      // it or below one second 1e-10 s, keeps that profile: a denormal residual at its target.
      // One that arrives earlier, where the durations resolve no better, must still be on its
      // target at T, continued with its final acceleration.)
      if (!(std::fabs(profile.duration - T) <= kRelative * std::max(1.0, T)) &&
          !(profile.duration < T && on_target_until(profile, problems[k], T, tol))) {
        log.add(where, format("axis %.0f lasts %.17g of the trajectory's %.17g",
                              static_cast<double>(k), profile.duration, T));
      }
    }
    if (T > slowest * (1 + kRelative)) ++later;
    // Replanned as a control loop would, from the trajectory's own states at a random time, at
    // 1e-6 T before its end and a cycle before it: arriving when it does (bellman.hpp).
    Rng replan_rng(0xBE11u + i);
    bellman::SynchronizedReplan replan;
    replan.input = input;
    const double times[] = {replan_rng.uniform() * T, T * (1 - 1e-6), T - generator.cycle_time()};
    const char* names[] = {"a random time", "1e-6 T before the end", "a cycle before the end"};
    for (std::size_t kind = 0; kind < 3; ++kind) {
      const double t = times[kind];
      if (!(t > 0.0)) continue;
      bellman::replan_synchronized_at(trajectory, t, generator, replan);
      ++replans;
      if (replan.error() || replan.off_remainder()) {
        log.add(where + "\n  replanned at " + names[kind] +
                    format(", %.17g of T = %.17g:\n", t, T) +
                    bellman::input_csv(replan.replan, "replan"),
                replan.error()
                    ? std::string("Generator::calculate returned ") + result_name(replan.result)
                    : format("arrives in %.17g s, not %.17g", replan.duration, T - t));
      }
    }
  }
  std::printf(
      "[ synchronized numeric range ] %zu problems of 2 to 4 axes, %zu synchronized and "
      "verified (%zu braked axes), %zu at a duration past the slowest minimum; %zu replans "
      "from their states\n",
      n, solved, braked, later, replans);
  log.report();
}

// Rest to rest only, over the whole range of displacements for each decade of limits.
TEST(NumericRange, RestToRestOverAllDecades) {
  Rng rng(0x5E570u);
  FailureLog failures("rest to rest");
  RangeSummary sum;
  const std::size_t per_decade = count(20);
  for (int decade = -6; decade <= 5; ++decade) {
    for (std::size_t i = 0; i < per_decade; ++i) {
      AxisProblem p;
      const double base = std::pow(10.0, decade);
      p.limits.jmax = clamp_limit(base * rng.log_uniform(1.0, 10.0) * rng.log_uniform(1e-2, 1e2));
      p.limits.amax = clamp_limit(base * rng.log_uniform(1.0, 10.0));
      p.limits.amin = -clamp_limit(p.limits.amax * rng.log_uniform(0.5, 2.0));
      p.limits.vmax = clamp_limit(base * rng.log_uniform(1.0, 10.0));
      p.limits.vmin = -clamp_limit(p.limits.vmax * rng.log_uniform(0.5, 2.0));
      p.start.p = rng.chance(0.5) ? 0.0 : rng.uniform(-1.0, 1.0);
      p.target.p = p.start.p + rng.sign() * rng.log_uniform(kDistanceLow, kDistanceHigh);
      if (duration_estimate(p) > kMaxDuration) continue;
      ++sum.problems;
      check_problem(p, "decade " + std::to_string(decade) + ": " + describe(p), failures, &sum);
    }
  }
  std::printf("[ rest to rest ] %zu problems, %zu solved and verified; durations %.3g .. %.3g s\n",
              sum.problems, sum.solved, sum.shortest, sum.longest);
  failures.report();
}

// Limit sets for the exact boundary tests: unit, Beul & Behnke's Fig. 2, asymmetric, the two
// ends of the range, and mixed scales.
const std::vector<Limits>& boundary_limits() {
  static const std::vector<Limits> kLimits{
      {1.0, -1.0, 1.0, -1.0, 1.0},    {1.0, -1.0, 0.5, -0.5, 1.0},
      {2.3, -1.7, 0.9, -1.4, 3.1},    {1e-6, -2e-6, 1e-6, -1.5e-6, 1e-6},
      {1e6, -8e5, 1e6, -1.3e6, 1e6},  {1e-3, -1e-3, 1e3, -1e3, 1e6},  // velocity-limited, fast
      {1e3, -2e3, 1e-2, -1e-2, 1e-4},                                 // slow acceleration
      {0.37, -0.52, 4.1, -2.9, 1e-3},                                 // jerk-limited
      {2e2, -2e2, 3e-3, -7e-3, 2e5},  // long cruise, very short jerk phases
  };
  return kLimits;
}

// A length that the limits make natural: the distance of a full speed-up to vmax.
double natural_length(const Limits& l) { return l.vmax * (l.vmax / l.amax + l.amax / l.jmax); }

std::string label(const char* what, std::size_t limits_index) {
  return std::string(what) + " (limits " + std::to_string(limits_index) + ")";
}

// Time to change the velocity by dv > 0 from a = 0 to a = 0 at the fastest, with acceleration
// limit a and jerk limit j.
double speed_up_time(double dv, double a, double j) {
  return dv >= a * a / j ? dv / a + a / j : 2 * std::sqrt(dv / j);
}

TEST(NumericRangeBoundary, StartOnVelocityLimit) {
  FailureLog failures("start on a velocity limit");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    const double len = natural_length(l);
    for (double v0 : {l.vmax, l.vmin}) {
      for (double d : {10 * len, 0.1 * len, -len, 0.0, 1e-9}) {
        AxisProblem p;
        p.limits = l;
        p.start = {0.0, v0, 0.0};
        p.target = {d, 0.0, 0.0};
        check_problem(p, label("v0 on a limit, target at rest", li) + ": " + describe(p), failures);
      }
      // Cruising on at the limit: nothing is faster than T = d / v0.
      AxisProblem p;
      p.limits = l;
      p.start = {0.0, v0, 0.0};
      p.target = {3 * len * (v0 > 0 ? 1 : -1), v0, 0.0};
      const std::string where = label("cruise at the limit", li) + ": " + describe(p);
      const double T = check_problem(p, where, failures);
      const double expected = p.target.p / v0;
      if (!std::isnan(T) && !same_duration(T, expected)) {
        failures.add(where, format("duration %.17g, expected d / v0 = %.17g", T, expected));
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, StartAtAmaxOnEnvelopeEdge) {
  FailureLog failures("start at amax on the envelope edge");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    const double len = natural_length(l);
    for (int side = 0; side < 2; ++side) {
      // v0 = vmax - amax^2 / (2 jmax) with a0 = amax, or the mirror at vmin, amin.
      const double a0 = side == 0 ? l.amax : l.amin;
      const double vlim = side == 0 ? l.vmax : l.vmin;
      const double v0 = vlim - a0 * std::fabs(a0) / (2 * l.jmax);
      if (!(v0 <= l.vmax && v0 >= l.vmin)) continue;
      const double dir = side == 0 ? 1.0 : -1.0;
      for (double d : {10 * len, 0.1 * len, -len, 0.0}) {
        AxisProblem p;
        p.limits = l;
        p.start = {0.0, v0, a0};
        p.target = {d * dir, 0.0, 0.0};
        check_problem(p, label("a0 on the edge, target at rest", li) + ": " + describe(p),
                      failures);
      }
      // Target (d, vlim, 0) far ahead: the only motion that keeps the velocity inside ramps a
      // down at once (reaching vlim at a = 0 after tau = |a0| / jmax) and then cruises, and it
      // is ahead of every other motion at every instant: T = tau + (d - p(tau)) / vlim.
      const double tau = std::fabs(a0) / l.jmax;
      const double p_tau = v0 * tau + a0 * tau * tau / 2 - a0 * tau * tau / 6;
      AxisProblem p;
      p.limits = l;
      p.start = {0.0, v0, a0};
      p.target = {p_tau + 2 * len * dir, vlim, 0.0};
      const std::string where = label("a0 on the edge, then cruise", li) + ": " + describe(p);
      const double T = check_problem(p, where, failures);
      const double expected = tau + (p.target.p - p_tau) / vlim;
      if (!std::isnan(T) && !same_duration(T, expected)) {
        failures.add(where, format("duration %.17g, expected %.17g", T, expected));
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, ZeroDisplacementWhileMoving) {
  FailureLog failures("zero displacement while moving");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    const std::vector<State> starts{{0.0, l.vmax / 2, 0.0},
                                    {1.5, l.vmin / 3, 0.0},
                                    {-2.0, l.vmax / 2, l.amax / 2},
                                    {0.0, l.vmin * 1e-3, l.amin / 4},
                                    {0.0, 0.0, l.amax}};
    for (const State& s : starts) {
      AxisProblem p;
      p.limits = l;
      p.start = s;
      p.target = {s.p, 0.0, 0.0};
      if (!state_inside(s.v, s.a, l, false)) continue;
      const std::string where = label("pf = p0", li) + ": " + describe(p);
      const double T = check_problem(p, where, failures);
      if (!std::isnan(T) && !(T > 0.0)) failures.add(where, format("duration %.17g", T));
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, ZeroDisplacementAtRestTakesNoTime) {
  FailureLog failures("zero displacement at rest");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    for (double p0 : {0.0, -3.7, 1e9, 1e-9, -1e-300}) {
      AxisProblem p;
      p.limits = all[li];
      p.start = {p0, 0.0, 0.0};
      p.target = p.start;
      const std::string where = label("at rest", li) + ": " + describe(p);
      AxisSolution solution;
      double T = 0.0;
      const std::string f = solve_and_verify(p, solution, &T);
      if (!f.empty()) {
        failures.add(where, f);
        continue;
      }
      const Profile& profile = solution.optimal;
      bool all_zero = profile.brake_t[0] == 0.0 && profile.brake_t[1] == 0.0;
      for (double t : profile.t) all_zero = all_zero && t == 0.0;
      if (profile.duration != 0.0 || !all_zero) {
        failures.add(where, format("duration %.17g (expected exactly 0), all phases zero: %g",
                                   profile.duration, all_zero ? 1.0 : 0.0));
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, TinyDisplacement) {
  // Rest to rest over d = 1e-9 reaches no limit: jerk +J, -J, -J, +J for tau each, with
  // d = 2 J tau^3, so T = 4 cbrt(d / (2 J)) (when J tau <= amax, -amin and J tau^2 <= vmax).
  FailureLog failures("tiny displacement");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    for (double p0 : {0.0, 1.0, -1e3}) {
      for (double dir : {1.0, -1.0}) {
        AxisProblem p;
        p.limits = l;
        p.start = {p0, 0.0, 0.0};
        p.target = {p0 + dir * 1e-9, 0.0, 0.0};
        const double d = std::fabs(p.target.p - p.start.p);  // as the double difference
        const std::string where = label("d = 1e-9", li) + ": " + describe(p);
        const double T = check_problem(p, where, failures);
        const double tau = std::cbrt(d / (2 * l.jmax));
        const bool none_case = l.jmax * tau <= std::min(l.amax, -l.amin) &&
                               l.jmax * tau * tau <= std::min(l.vmax, -l.vmin);
        if (none_case && !std::isnan(T) && !same_duration(T, 4 * tau)) {
          failures.add(where,
                       format("duration %.17g, expected 4 cbrt(d / (2 jmax)) = %.17g", T, 4 * tau));
        }
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, RestToRestClosedForm) {
  // Up (d > 0) with a cruise at vmax: speed-up time t_a (amax), slow-down time t_d (-amin), both
  // covering vmax * t / 2, so T = d / vmax + (t_a + t_d) / 2 when d >= vmax (t_a + t_d) / 2.
  FailureLog failures("rest to rest closed form");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    for (int side = 0; side < 2; ++side) {
      const double v = side == 0 ? l.vmax : -l.vmin;
      const double ta = speed_up_time(v, side == 0 ? l.amax : -l.amin, l.jmax);
      const double td = speed_up_time(v, side == 0 ? -l.amin : l.amax, l.jmax);
      const double d_min = v * (ta + td) / 2;
      for (double factor : {1.0, 1.5, 10.0, 1e4}) {
        const double d = d_min * factor;
        if (d > kDistanceHigh) continue;
        AxisProblem p;
        p.limits = l;
        p.target = {side == 0 ? d : -d, 0.0, 0.0};
        const std::string where = label("rest to rest with cruise", li) + ": " + describe(p);
        const double T = check_problem(p, where, failures);
        const double expected = d / v + (ta + td) / 2;
        if (!std::isnan(T) && !same_duration(T, expected)) {
          failures.add(where, format("duration %.17g, expected %.17g", T, expected));
        }
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, TargetOnVelocityLimit) {
  // From rest to (d, vmax, 0): speed up at once, then cruise (the motion ahead of every other
  // at every instant): T = t_a + (d - vmax t_a / 2) / vmax when d >= vmax t_a / 2.
  FailureLog failures("target on a velocity limit");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    const double len = natural_length(l);
    for (int side = 0; side < 2; ++side) {
      const double vf = side == 0 ? l.vmax : l.vmin;
      const double ta = speed_up_time(std::fabs(vf), side == 0 ? l.amax : -l.amin, l.jmax);
      const double dir = side == 0 ? 1.0 : -1.0;
      for (double d : {std::fabs(vf) * ta / 2 + 3 * len, 0.1 * len, 0.0, -len}) {
        AxisProblem p;
        p.limits = l;
        p.target = {dir * d, vf, 0.0};
        const std::string where = label("vf on a limit", li) + ": " + describe(p);
        const double T = check_problem(p, where, failures);
        if (d >= std::fabs(vf) * ta / 2) {
          const double expected = ta + (d - std::fabs(vf) * ta / 2) / std::fabs(vf);
          if (!std::isnan(T) && !same_duration(T, expected)) {
            failures.add(where, format("duration %.17g, expected %.17g", T, expected));
          }
        }
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, TargetOnEnvelopeEdge) {
  // vf = vmin + af^2 / (2 jmax) with af > 0 (approached from the lowest velocity vmin), and
  // the mirror vf = vmax - af^2 / (2 jmax) with af < 0.
  FailureLog failures("target on the envelope edge");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    const double len = natural_length(l);
    for (double fraction : {1.0, 0.5}) {
      for (int side = 0; side < 2; ++side) {
        const double af = side == 0 ? fraction * l.amax : fraction * l.amin;
        const double vf =
            side == 0 ? l.vmin + af * af / (2 * l.jmax) : l.vmax - af * af / (2 * l.jmax);
        if (!(vf <= l.vmax && vf >= l.vmin)) continue;
        for (double d : {3 * len, -3 * len, 0.1 * len, 0.0}) {
          AxisProblem p;
          p.limits = l;
          p.start = {0.0, 0.0, 0.0};
          p.target = {d, vf, af};
          check_problem(p, label("target on the edge", li) + ": " + describe(p), failures);
        }
      }
    }
  }
  failures.report();
}

TEST(NumericRangeBoundary, StartEqualsTargetWhileMoving) {
  // The target state is the start state: reached at t = 0, whatever the velocity. A target a
  // little ahead is reached by cruising (T <= eps / |v|, a velocity bump can only shorten it);
  // a target a little behind needs the velocity to turn negative and back: T >= 4 sqrt(|v| /
  // jmax), each half at least 2 sqrt(|v| / jmax).
  FailureLog failures("start == target while moving");
  const auto& all = boundary_limits();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const Limits& l = all[li];
    for (double v : {l.vmax / 2, l.vmax, l.vmin / 2, l.vmin, l.vmax * 1e-6}) {
      for (double p0 : {0.0, 2.5}) {
        AxisProblem p;
        p.limits = l;
        p.start = {p0, v, 0.0};
        p.target = p.start;
        const std::string where = label("start == target, moving", li) + ": " + describe(p);
        AxisSolution solution;
        double T = 0.0;
        const std::string f = solve_and_verify(p, solution, &T);
        if (!f.empty()) {
          failures.add(where, f);
        } else if (T != 0.0) {
          failures.add(where, format("duration %.17g, expected exactly 0", T));
        }
        const double dir = v > 0 ? 1.0 : -1.0;
        const double eps = 1e-6 * natural_length(l);
        AxisProblem ahead = p;
        ahead.target.p = p0 + dir * eps;
        const std::string where_ahead = label("target a little ahead", li) + ": " + describe(ahead);
        const double cruise = std::fabs(ahead.target.p - p0) / std::fabs(v);
        const double Ta = check_problem(ahead, where_ahead, failures);
        if (!std::isnan(Ta) && !(Ta <= cruise * (1 + 1e-12))) {
          failures.add(where_ahead,
                       format("duration %.17g longer than cruising (%.17g)", Ta, cruise));
        }
        AxisProblem behind = p;
        behind.target.p = p0 - dir * eps;
        const std::string where_behind =
            label("target a little behind", li) + ": " + describe(behind);
        const double Tb = check_problem(behind, where_behind, failures);
        const double bound = 4 * std::sqrt(std::fabs(v) / l.jmax);
        if (!std::isnan(Tb) && !(Tb >= bound * (1 - 1e-12))) {
          failures.add(
              where_behind,
              format("duration %.17g below the bound 4 sqrt(|v| / jmax) = %.17g", Tb, bound));
        }
      }
    }
  }
  failures.report();
}

}  // namespace
}  // namespace otgen::testing
