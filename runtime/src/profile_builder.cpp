#include "profile_builder.hpp"

#include <algorithm>
#include <cmath>

#include "profile_middle.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

namespace {

// The velocity limit that phase k cruises on (a hold at zero acceleration that starts on it, in
// the forward chain), or 0.
double cruise_limit(const AxisProblem& problem, const Profile& p, std::size_t k) noexcept {
  if (problem.interface != Interface::Position || p.j[k] != 0.0 || !(p.t[k] > 0.0)) return 0.0;
  const State& s = p.boundary[k];
  if (s.a != 0.0) return 0.0;
  const Limits& l = problem.limits;
  for (const double limit : {l.vmax, l.vmin}) {
    if (std::abs(s.v - limit) <= tolerance::kInputOnLimit * std::abs(limit)) return limit;
  }
  return 0.0;
}

// The end on the target exactly, and the phases from the one holding the profile's middle on
// integrated back from it, so that every state sampled there (Profile::at_time takes it from
// the phase's end, at a time measured back from the profile's end) is consistent with the
// target to the rounding of its own magnitudes, not of the whole profile's: replanning from a
// state near the end then finds
// the remainder (Bellman), and an axis that has arrived holds its target without residual.
// The forward and the backward chain meet where that middle phase begins, where they differ by
// what the validation accepted of the end state (a state sampled in that phase, integrated
// forward, would carry the difference to the remainder: a lone final ramp 1e-12 m/s off its
// target, replanned, arrived 9.4e-7 s late). Accelerations keep their forward values: ramps
// end on their plateau levels exactly.
void anchor_end_on_target(const AxisProblem& problem, Profile& p) noexcept {
  State& end = p.boundary[kPhases];
  if (problem.interface == Interface::Position) end.p = problem.target.p;
  if (!problem.free.velocity) end.v = problem.target.v;  // (a free one ends as integrated)
  if (!problem.free.acceleration) end.a = problem.target.a;
  const std::size_t middle = phase_middle(p.t).phase;
  // The velocity's rounding scale: the durations come from the case's equations in units where
  // the whole swing is O(1), so a phase's velocity change is known to a few ulps of that swing,
  // not of its own (a final ramp pair of 1.9e-6 m/s after a swing of 37 m/s: 3.5e-15 off).
  // (Summed where a cruise on a limit needs it.)
  double swing = -1.0;
  const auto velocity_swing = [&]() {
    if (swing < 0.0) {
      swing = std::max(std::abs(problem.start.v), std::abs(problem.target.v));
      for (std::size_t k = 0; k < kPhases; ++k) {
        swing += p.t[k] * std::max(std::abs(p.boundary[k].a), std::abs(p.boundary[k + 1].a));
      }
    }
    return swing;
  };
  for (std::size_t k = kPhases; k-- > middle;) {
    const double h = p.t[k];
    const State& next = p.boundary[k + 1];
    State& s = p.boundary[k];
    const double change = h * (s.a + h * p.j[k] / 2);
    const double cruise = k > 0 ? cruise_limit(problem, p, k - 1) : 0.0;
    // The end of a cruise on a velocity limit stays on it: integrated back through a ramp it is
    // a few ulps of the swing off (3.4e-14 beyond vmax = 1.6e-4 after a ramp from -193 m/s:
    // 2.2e-10 of it), and a state sampled in the cruise's second half, replanned, would start
    // beyond the limit and brake, or, inside it (3.5e-15 inside vmin = -1.9e-6 after a swing of
    // 37 m/s, before a final pair to rest), cruise slower than the profile does: over the
    // 1.36e5 s that remained, 2.5e-4 s sooner.
    const bool on_limit = cruise != 0.0 && std::abs(next.v - change - cruise) <=
                                               tolerance::kSnapVelocity * velocity_swing();
    s.v = on_limit ? cruise : next.v - change;
    s.p = next.p - h * (s.v + h * (s.a / 2 + h * p.j[k] / 6));
  }
}

// A sum kept as an unevaluated pair hi + lo (error-free transformations: Knuth's two-sum and
// the fma residual of a product), so that the acceleration the segments reach is known exactly
// to far below an ulp.
struct ExactSum {
  double hi = 0.0, lo = 0.0;
  void add(double x) noexcept {
    const double s = hi + x;
    const double b = s - hi;
    lo += (hi - (s - b)) + (x - b);
    hi = s;
  }
  void add_product(double a, double b) noexcept {
    const double p = a * b;
    add(p);
    lo += std::fma(a, b, -p);
  }
  double minus(double x) const noexcept { return (hi - x) + lo; }
};

// The plateau levels exact in the segments too. A hold's acceleration is, in the segments
// (t, j) a user or the verifier integrates, a0 plus the sum of the ramps' j t, each rounded in
// physical units: a few ulps off the level the validation snapped the ramp onto, which a long
// hold turns into a velocity drift (3.1e-16 over a 34 302 s hold at zero: 1.8e-7 of
// position). The ramp before each hold is lengthened or shortened by that residual over its
// jerk (where the residual is within the snap's own tolerance, kSnapAcceleration), the hold
// by the opposite, so the duration stays; the states move by the residual times that shift,
// far below their rounding. Bounded: one pass over the phases.
void level_holds(const AxisProblem& problem, Profile& p) noexcept {
  ExactSum a;
  a.add(problem.start.a);
  std::size_t ramp = kPhases;  // the last ramp so far
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (!(p.t[k] > 0.0)) continue;
    if (p.j[k] != 0.0) {
      a.add_product(p.j[k], p.t[k]);
      ramp = k;
      continue;
    }
    if (ramp == kPhases) continue;
    const double level = p.boundary[k].a;
    const double residual = a.minus(level);
    const double j = p.j[ramp], t = p.t[ramp];
    const double scale = std::max({std::abs(level), std::abs(p.boundary[ramp].a), std::abs(j) * t});
    if (residual == 0.0 || !(std::abs(residual) <= tolerance::kSnapAcceleration * scale)) continue;
    const double shift = -residual / j;
    if (!(t + shift > 0.0) || !(p.t[k] - shift > 0.0)) continue;
    // The new ramp duration, and the sum again with it (the shift rounds to the ramp's ulps).
    a.add_product(j, -t);
    p.t[ramp] = t + shift;
    a.add_product(j, p.t[ramp]);
    p.t[k] -= shift;
  }
}

// The end on the target acceleration exactly in the segments too. After the last ramp, a0 plus
// the ramps' j t, each rounded in physical units, is a few ulps of the largest of them off af
// (6.1e-16 after ramps of 0.11, whose last one, a case boundary's 8.4e-14 s, was to end on it):
// the anchored end says af, the segments before it do not, and a state sampled inside the last
// ramp carries the difference, so the lone final ramp from it misses the remainder (a 3e-14 s
// shorter ramp, 7.8e-14 of position at 2.7 m/s). The last ramp is lengthened or shortened by
// that residual over its jerk (where it is within kSnapAcceleration of the ramps' magnitudes),
// the longest hold by the opposite, so the duration stays (without a hold it changes by that
// much). Bounded: one pass over the phases.
void level_end(const AxisProblem& problem, Profile& p) noexcept {
  if (problem.free.acceleration) return;
  ExactSum a;
  a.add(problem.start.a);
  double magnitude = std::max(std::abs(problem.start.a), std::abs(problem.target.a));
  std::size_t ramp = kPhases, hold = kPhases;
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (!(p.t[k] > 0.0)) continue;
    if (p.j[k] != 0.0) {
      a.add_product(p.j[k], p.t[k]);
      magnitude = std::max(magnitude, std::abs(p.j[k] * p.t[k]));
      ramp = k;
    } else if (hold == kPhases || p.t[k] > p.t[hold]) {
      hold = k;
    }
  }
  if (ramp == kPhases) return;
  const double residual = a.minus(problem.target.a);
  if (residual != 0.0) {
    if (!(std::abs(residual) <= tolerance::kSnapAcceleration * magnitude)) return;
    const double shift = -residual / p.j[ramp];
    if (!(p.t[ramp] + shift > 0.0)) return;
    if (hold != kPhases) {
      if (!(p.t[hold] - shift > 0.0)) return;
      p.t[hold] -= shift;
    } else {
      p.duration += shift;
    }
    p.t[ramp] += shift;
  }
  // A hold after the last ramp is at af in the segments now, and so in the states: the
  // validation's level there is the ramp's rounding, which a long hold turns into a velocity
  // drift, and the states integrated back from the target (anchor_end_on_target) carried it to
  // the hold's start (a hold of 856 s at -3.3e-14 m/s^2 after a ramp onto a cruise at vmax =
  // 0.0064 started 2.8e-11 beyond it: replanned from there, the axis braked and arrived 2e-6 s
  // late).
  for (std::size_t k = ramp + 1; k < kPhases; ++k) p.boundary[k].a = problem.target.a;
}

// A ramp onto a velocity limit far smaller than the velocity swing ends on the limit in the
// segments too. The velocity the segments (t, j) reach there is v0 plus the phases'
// a t + j t^2 / 2, each rounded in physical units: a few ulps of the velocity swing off the
// limit the validation snapped the cruise onto, which beside a limit 10^4 times smaller than the
// swing is beyond it by more than its own rounding (8e-16 beyond vmax = 2.9e-5 after a swing of
// 0.46: 1.4e-11 of the limit, which the independent verifier rejects). Where the segments'
// velocity is beyond by at most the snap's tolerance (kSnapVelocity of the swing), the excess is
// taken back before the ramp: from the hold before it (shortened by the excess over its
// acceleration), or from the ramp of opposite jerk before it (both ramps shortened by the
// excess over twice the acceleration between them, which keeps the end acceleration; by a
// multiple of the longer one's ulp, so that both move by exactly as much). The cruise after the
// ramp is lengthened by the time taken (without one, at the profile's end, the duration changes
// by that much); the states move by the excess, the rounding of their own magnitudes. Bounded:
// one pass over the phases.
void land_on_velocity_limits(const AxisProblem& problem, Profile& p) noexcept {
  if (problem.interface != Interface::Position) return;
  // Only beside a limit over 10^3 times smaller than the swing can a few ulps of the swing exceed
  // the limit's own rounding; the swing is at most some times the start's and target's
  // velocities and the limits' span.
  const Limits& l = problem.limits;
  const double span = std::abs(problem.start.v) + std::abs(problem.target.v) + l.vmax - l.vmin;
  if (span < 100 * std::min(l.vmax, -l.vmin)) return;
  ExactSum a, v;
  a.add(problem.start.a);
  v.add(problem.start.v);
  double swing = std::abs(problem.start.v);
  std::size_t before = kPhases;  // the phase before, of a positive duration
  for (std::size_t k = 0; k < kPhases; ++k) {
    const double h = p.t[k], j = p.j[k];
    if (!(h > 0.0)) continue;
    // v += a h + j h^2 / 2 with a = a.hi + a.lo, and j h as its product and residual.
    const double jh = j * h, jh_residual = std::fma(j, h, -jh);
    v.add_product(a.hi, h);
    v.add_product(a.lo, h);
    v.add_product(jh, h / 2);
    v.add_product(jh_residual, h / 2);
    a.add_product(j, h);
    swing += std::abs(p.boundary[k].a) * h + std::abs(jh) * h / 2;
    const State& end = p.boundary[k + 1];
    // (The state's velocity is the limit to the rounding of its scaling from the normalized
    // units the validation snapped it in.)
    const double near = tolerance::kSnapVelocity * swing;
    const bool onto_vmax = std::abs(end.v - l.vmax) <= near;
    const bool onto_vmin = std::abs(end.v - l.vmin) <= near;
    const std::size_t previous = before;
    before = k;
    if (j == 0.0 || end.a != 0.0 || !(onto_vmax || onto_vmin) || previous == kPhases) continue;
    const double excess = v.minus(onto_vmax ? l.vmax : l.vmin);
    const bool beyond = onto_vmax ? excess > 0.0 : excess < 0.0;
    if (!beyond || !(std::abs(excess) <= near)) continue;
    double taken = 0.0;  // the time taken from the phases before the cruise
    if (p.j[previous] == 0.0 && p.boundary[previous].a != 0.0) {
      const double level = p.boundary[previous].a;
      const double shift = excess / level;  // the hold's velocity change: level * shift
      if (!(shift > 0.0 && p.t[previous] - shift > 0.0)) continue;
      const double held = p.t[previous];
      p.t[previous] = held - shift;
      taken = held - p.t[previous];  // (exact: the shift as the hold's ulps round it)
      v.add_product(level, -taken);
    } else if (p.j[previous] == -j) {
      const double between = p.boundary[k].a;  // the acceleration the ramp starts from
      const double ulp = std::max(std::nextafter(p.t[previous], INFINITY) - p.t[previous],
                                  std::nextafter(h, INFINITY) - h);
      const double shift = std::ceil(excess / (2 * between) / ulp) * ulp;
      if (!(shift > 0.0 && p.t[previous] - shift > 0.0 && h - shift > 0.0)) continue;
      p.t[previous] -= shift;  // (exact: multiples of both ramps' ulps)
      p.t[k] -= shift;
      taken = 2 * shift;
      v.add_product(2 * between, -shift);
    } else {
      continue;
    }
    const bool cruise = k + 1 < kPhases && p.j[k + 1] == 0.0 && p.t[k + 1] > 0.0;
    if (cruise) {
      p.t[k + 1] += taken;
    } else {
      p.duration -= taken;
    }
  }
}

}  // namespace

void fill_profile(const Candidate& c, const generated::CaseInfo& info, Direction direction,
                  const AxisProblem& problem, const Scale& scale, Profile& p) noexcept {
  const double sign = direction == Direction::Up ? 1.0 : -1.0;
  const double jerk = sign * problem.limits.jmax;
  for (std::size_t k = 0; k < kPhases; ++k) {
    p.t[k] = c.t[k] * scale.time;
    p.j[k] = info.jerk_signs[k] * jerk;
  }
  const double sp = sign * scale.length, sv = sign * scale.velocity();
  const double sa = sign * scale.acceleration();
  p.boundary[0] = problem.start;
  for (std::size_t k = 1; k <= kPhases; ++k) {
    const State& n = c.boundary[k];
    p.boundary[k] = {problem.start.p + sp * n.p, n.v * sv, n.a * sa};
  }
  p.brake_t = {};  // a brake, if any, is prepended by the caller
  p.brake_j = {};
  p.start = problem.start;
  p.duration = c.duration * scale.time;
  level_holds(problem, p);
  level_end(problem, p);
  land_on_velocity_limits(problem, p);
  anchor_end_on_target(problem, p);
  // (The velocity interface's UD is its UDDU; a brake has no case of its own in a Profile.)
  p.signs = info.signs == generated::CaseSigns::UDUD ? ControlSigns::UDUD : ControlSigns::UDDU;
  p.direction = direction;
}

}  // namespace otgen::detail
