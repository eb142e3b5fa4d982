#include "candidate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tolerances.hpp"

namespace otgen::detail {

namespace {

// A ramp is designed to end on a plateau level; where it does up to rounding, make it
// exact, so that the following plateau does not integrate a 1e-17 residual for 1e10.
double snap_to_level(double a, double a_start, double h, const generated::CaseInput& in) noexcept {
  const double levels[] = {0.0, in.aMax, in.aMin, in.af};
  const double tol = tolerance::kSnapAcceleration * std::max({std::abs(a), std::abs(a_start), h});
  for (double level : levels) {
    if (std::abs(a - level) <= tol) return level;
  }
  return a;
}

}  // namespace

namespace {

// A candidate whose end position passed only by the timing of a hold (`strict`: what it must
// meet without it, normalized): one Newton step on that hold, the one that moves the end
// position most per end velocity (a moment more of it adds its end velocity, and its
// acceleration carried over the phases after it), kept where it validates and misses by less.
// At 8.5e5 m/s a hold of 9.4e-4 s at -5.1 m/s^2 before a final ramp, its duration a difference
// of velocities over that acceleration, missed by 2e-5 m: an ulp of the velocity moves it by
// 2.3e-11 s.
[[gnu::noinline]] void refine_hold_timing(const generated::CaseInput& in,
                                          const JerkSigns& jerk_signs, Candidate& out,
                                          Interface interface, double position_resolution,
                                          FreeComponents free) noexcept {
  std::size_t hold = kPhases;
  double best = 0.0, slope = 0.0, after = 0.0;
  for (std::size_t k = kPhases; k-- > 0;) {
    const State& end = out.boundary[k + 1];
    if (jerk_signs[k] == 0 && out.t[k] > 0.0 && end.a != 0.0) {
      const double dp = end.v + after * end.a;
      if (std::abs(dp / end.a) > best) {
        best = std::abs(dp / end.a);
        slope = dp;
        hold = k;
      }
    }
    after += out.t[k];
  }
  if (hold == kPhases || !std::isfinite(slope) || slope == 0.0) return;
  generated::Durations t = out.t;
  t[hold] -= out.position_error / slope;
  if (!(t[hold] >= 0.0)) return;
  Candidate refined = out;
  if (integrate_candidate(in, jerk_signs, t, false, refined, interface, position_resolution, free,
                          false) &&
      std::abs(refined.position_error) < std::abs(out.position_error)) {
    out = refined;
  }
}

}  // namespace

bool integrate_candidate(const generated::CaseInput& in, const JerkSigns& jerk_signs,
                         const generated::Durations& durations, bool any_negative, Candidate& out,
                         Interface interface, double position_resolution, FreeComponents free,
                         bool refine) noexcept {
  const bool position = interface == Interface::Position;
  for (std::size_t k = 0; k < kPhases; ++k) out.t[k] = durations[k] + 0.0;  // + 0.0: never -0
  if (any_negative) {
    for (std::size_t k = 0; k < kPhases; ++k) {
      if (!(out.t[k] < 0.0)) continue;
      // A ramp that rounding made slightly negative is dropped; the next ramp takes over
      // the acceleration change it stood for, so the segments keep their plateau levels.
      // (The last ramp hands it back to the one before.)
      if (jerk_signs[k] != 0) {
        std::size_t m = k + 1;
        while (m < kPhases && jerk_signs[m] == 0) ++m;
        if (m == kPhases) {
          m = k;
          while (m > 0 && jerk_signs[--m] == 0) {
          }
        }
        if (m != k && jerk_signs[m] != 0) out.t[m] += out.t[k] * jerk_signs[k] / jerk_signs[m];
      }
      out.t[k] = 0.0;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  const double v_hi = position ? in.vMax * (1 + tolerance::kLimit) : inf;
  const double v_lo = position ? in.vMin * (1 + tolerance::kLimit) : -inf;
  const double a_hi = in.aMax * (1 + tolerance::kLimit), a_lo = in.aMin * (1 + tolerance::kLimit);
  // After a brake the velocity may still be beyond a limit (an excess the start made
  // unavoidable): it is allowed until the velocity is back inside, but must not grow.
  double v_up = std::max(v_hi, in.v0), v_down = std::min(v_lo, in.v0);
  State s{0.0, in.v0, in.a0};
  // Natural scales of the rounding errors: the distance travelled, the velocity and
  // acceleration swings integrated over the profile.
  double path = std::abs(in.dp), v_swing = std::max(std::abs(in.v0), std::abs(in.vf));
  double a_swing = std::max(std::abs(in.a0), std::abs(in.af));
  double v_peak = v_swing, a_peak = a_swing;
  double a_reached = std::abs(in.a0);  // the largest acceleration so far (not the target's)
  double v_changes = std::abs(in.v0);  // the start velocity and the changes summed since
  double hold_rounding = 0.0;          // see below
  out.duration = 0.0;
#pragma GCC unroll 7  // (a phase of zero duration costs little more than the loop's control)
  for (std::size_t k = 0; k < kPhases; ++k) {
    out.boundary[k] = s;
    const double h = out.t[k];
    const double j = jerk_signs[k];
    if (h == 0.0) {
      // A hold clamped from below zero is rounding only where the velocity it stood for is:
      // some ulps of the swing, not the wider allowance of the durations' test (1e-10 of a
      // velocity of 5.1e9 units forgave a hold of -0.19 at aMin, a drop of 0.036 that the
      // final velocity's tolerance then forgave too: a cruise 2.98e-8 m/s beyond vmax that a
      // replan braked from).
      if (any_negative && j == 0.0 && durations[k] < 0.0 &&
          std::abs(s.a * durations[k]) > tolerance::kSnapVelocity * v_swing) {
        return false;
      }
      continue;
    }
    const double v_start = s.v, a_start = s.a;
    // The velocity is known to the rounding of its swing, which can be far larger than a
    // small limit's own tolerance (vmax / |vmin| = 1e5: a ramp from 0.45 onto vmin = -8e-6).
    const double a_end = std::max(std::abs(s.a), std::abs(s.a + j * h));
    const double v_rounding = tolerance::kSnapVelocity * (v_swing + h * a_end);
    // Beyond a limit, though, only what is rounding by both measures: of the velocity's
    // magnitudes above, and of the velocity reached so far, not of the target's. The latter is
    // the segments' own rounding (their velocity is a sum of products a t, known to a few ulps
    // of the largest acceleration reached so far times the time elapsed, which the independent
    // verifier allows as well; not the target's acceleration, which is reached later) and that
    // of this integration (a few ulps of the velocity changes summed). A candidate beyond by
    // more (a ramp onto vmin = -2.8e-5 that misses it by 30 ulps of a target velocity of 0.2; a
    // dip onto vmin = -161 that passes it by 2.2e-12 of it on the way to af = 2208) does not
    // keep the limit; its neighbour shape ends on it.
    // (Where no profile keeps the limit so, a profile that touches it comes out of durations
    // known to the rounding of the whole swing: out.beyond_by_swing, a last resort.)
    const auto beyond = [&](double a_max, double elapsed, double changes) {
      if (out.beyond_by_swing) return v_rounding;
      return std::min(v_rounding, tolerance::kSegmentRoundingUlps * tolerance::kEpsilon *
                                      (a_max * elapsed + changes));
    };
    // Interior extremum of v where the acceleration crosses zero inside the phase.
    if (j != 0.0 && s.a * (s.a + j * h) < 0.0) {
      const double tau = -s.a / j;
      const double v_ext = s.v - s.a * s.a / (2 * j);
      const double excess = beyond(std::max(a_reached, std::abs(s.a)), out.duration + tau,
                                   v_changes + tau * std::abs(s.a));
      if (v_ext > v_up + excess || v_ext < v_down - excess) return false;
    }
    s.p += h * (s.v + h * (s.a / 2 + h * j / 6));
    s.v += h * (s.a + h * j / 2);
    s.a = j != 0.0 ? snap_to_level(s.a + j * h, a_start, h, in) : s.a;
    out.duration += h;
    // A ramp onto a cruise at a velocity limit ends on it exactly (the cruise then does not
    // integrate the rounding over its length).
    if (position && s.a == 0.0 && j != 0.0) {
      const double excess = beyond(std::max(a_reached, a_end), out.duration, v_changes + h * a_end);
      if (s.v <= v_hi + excess && in.vMax - s.v <= v_rounding) s.v = in.vMax;
      if (s.v >= v_lo - excess && s.v - in.vMin <= v_rounding) s.v = in.vMin;
    }
    if (s.v > v_up || s.v < v_down || s.a > a_hi || s.a < a_lo) return false;
    v_up = std::max(v_hi, s.v);  // a remaining excess may only shrink from here on
    v_down = std::min(v_lo, s.v);
    // (A cruise on a velocity limit holds it exactly, snapped above: no drift to allow.)
    const bool exact_cruise =
        j == 0.0 && s.a == 0.0 && position && (s.v == in.vMax || s.v == in.vMin);
    path += h * (std::max(std::abs(v_start), std::abs(s.v)) +
                 (exact_cruise ? 0.0 : tolerance::kVelocityRoundingInPath * v_swing));
    v_swing += h * std::max(std::abs(a_start), std::abs(s.a));
    v_changes += h * std::max(std::abs(a_start), std::abs(s.a));
    v_peak = std::max(v_peak, std::abs(s.v));
    a_peak = std::max(a_peak, std::abs(s.a));
    a_reached = std::max(a_reached, std::abs(s.a));
    // A hold at an acceleration ends where its velocity is reached: its duration is a
    // difference of velocities over that acceleration, known to their rounding, and the axis
    // moves at its velocity meanwhile. Only for a hold at least as long as that rounding,
    // though: a shorter one changes its velocity by less than the velocity's own rounding, so
    // no velocity difference sets its duration, and its motion is the position's to judge (a
    // hold of 5.6e-10 s at 3.3e-7 beside a velocity of 1.6, rounding 4e-9 s, would have forgiven
    // the whole displacement of a profile that moved 2.1e-9 to a target at its start; a cruise
    // of 4.66 s at -1.98 m/s, after a ramp onto an acceleration of -8e-17 m/s^2, its 9.2 m).
    if (j == 0.0 && s.a != 0.0) {
      const double v = std::max(std::abs(v_start), std::abs(s.v));
      const double timing = tolerance::kVelocityUlpsInPosition *
                            std::numeric_limits<double>::epsilon() * v / std::abs(s.a);
      if (h >= timing) hold_rounding = std::max(hold_rounding, v * timing);
    }
    a_swing += h * std::abs(j);
  }
  out.boundary[kPhases] = s;
  out.position_error = s.p - in.dp;
  // Below its rounding a tiny swing's tolerance underflows: the last denormals are rounding.
  constexpr double kResidual =
      tolerance::kResidualDenormals * std::numeric_limits<double>::denorm_min();
  // With a position resolution, also the timing of a ramp: its duration is the difference of
  // the accelerations at its ends over the jerk (1 here), so it is known to their rounding,
  // and the axis moves at its velocity meanwhile (a remainder replanned inside its last ramp,
  // at a velocity far above the acceleration's scale, ends no closer to the target).
  const double ramp_timing = tolerance::kAccelerationUlpsInPosition *
                             std::numeric_limits<double>::epsilon() * a_peak * v_peak;
  // (A profile that does not move is no motion to a target a few ulps away: the resolution
  // allows for the rounding of a motion's end, not for standing still.)
  const bool resolved = out.duration > 0.0 && position_resolution > 0.0;
  const double strict =
      tolerance::kFinalPosition * path + (resolved ? position_resolution + ramp_timing : 0.0);
  const double miss = std::abs(s.p - in.dp);
  const bool valid =
      (!position || miss <= strict + (resolved ? hold_rounding : 0.0)) &&
      (free.velocity || std::abs(s.v - in.vf) <= tolerance::kFinalVelocity * v_swing + kResidual) &&
      (free.acceleration ||
       std::abs(s.a - in.af) <= tolerance::kFinalAcceleration * a_swing + kResidual);
  if (valid && refine && position && miss > strict) {
    refine_hold_timing(in, jerk_signs, out, interface, position_resolution, free);
  }
  return valid;
}

bool may_meet_position(const generated::CaseInput& in, const JerkSigns& jerk_signs,
                       const generated::Durations& t, double position_resolution) noexcept {
  // (A negative or NaN duration first: the validation's clamping decides those.)
  bool all_nonnegative = true;
#pragma GCC unroll 7
  for (std::size_t k = 0; k < kPhases; ++k) all_nonnegative &= t[k] >= 0.0;
  if (!all_nonnegative) return true;
  // The end position, and the least acceleration a hold keeps (its timing's tolerance grows as
  // that shrinks).
  double p = 0.0, v = in.v0, a = in.a0, duration = 0.0;
  double least_hold = std::numeric_limits<double>::infinity();
  int holds = 0;
#pragma GCC unroll 7
  for (std::size_t k = 0; k < kPhases; ++k) {
    const double h = t[k];
    if (h == 0.0) continue;  // (most phases of the pieces this is for)
    const double j = jerk_signs[k];
    p += h * (v + h * (a / 2 + h * j / 6));
    v += h * (a + h * j / 2);
    if (j == 0.0 && a != 0.0) {
      least_hold = std::min(least_hold, std::abs(a));
      ++holds;
    }
    a += j * h;
    duration += h;
  }
  // Bounds of what the validation accepts of a candidate inside the limits (the others it
  // rejects anyway): its accelerations within the limits and the target's, its velocities
  // within the start's plus that times the duration, its path and velocity swing from those.
  const double a_bound =
      std::max(std::max(std::abs(in.a0), std::abs(in.af)), std::max(in.aMax, -in.aMin)) *
      (1 + tolerance::kQuickPositionMargin);
  const double v_bound = std::max(std::abs(in.v0), std::abs(in.vf)) + a_bound * duration;
  const double path = std::abs(in.dp) + v_bound * duration;
  const double v_swing = v_bound;
  const double ramp_timing =
      tolerance::kAccelerationUlpsInPosition * tolerance::kEpsilon * a_bound * v_swing;
  const double hold_timing = holds == 0 ? 0.0
                                        : holds * tolerance::kVelocityUlpsInPosition *
                                              tolerance::kEpsilon * v_bound * v_bound / least_hold;
  const double most =
      tolerance::kFinalPosition * (path + tolerance::kVelocityRoundingInPath * v_swing * duration) +
      position_resolution + ramp_timing + hold_timing;
  return !(std::abs(p - in.dp) >
           2 * most + tolerance::kQuickPositionMargin * (path + v_swing * duration));
}

void time_cruise_on_position(Candidate& c) noexcept {
  if (!(c.position_error != 0.0)) return;
  std::size_t cruise = kPhases;
  for (std::size_t k = 0; k < kPhases; ++k) {
    const State& s = c.boundary[k];
    if (!(c.t[k] > 0.0) || s.a != 0.0 || c.boundary[k + 1].a != 0.0 || s.v == 0.0) continue;
    if (s.v != c.boundary[k + 1].v) continue;  // (a ramp: its velocity changes)
    if (cruise == kPhases || c.t[k] > c.t[cruise]) cruise = k;
  }
  if (cruise == kPhases) return;
  const double v = c.boundary[cruise].v;
  const double shift = -c.position_error / v;
  if (!(std::abs(shift) <= tolerance::kCruiseTiming * c.duration) || !(c.t[cruise] + shift > 0.0))
    return;
  c.t[cruise] += shift;
  c.duration += shift;
  const double moved = v * shift;
  for (std::size_t m = cruise + 1; m <= kPhases; ++m) c.boundary[m].p += moved;
  c.position_error += moved;
}

double position_resolution(const AxisProblem& problem, const Scale& scale) noexcept {
  if (problem.interface != Interface::Position) return 0.0;
  const double magnitude = std::max(std::abs(problem.start.p), std::abs(problem.target.p));
  return scale.per_unit(
      tolerance::kPositionUlps * std::numeric_limits<double>::epsilon() * magnitude, 3);
}

}  // namespace otgen::detail
