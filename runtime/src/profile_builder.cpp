#include "profile_builder.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace otgen::detail {

namespace {

// The end on the target exactly, and the phases after the one holding the profile's middle
// integrated back from it, so that every state sampled there (Profile::at_time takes a
// phase from its nearer end) is consistent with the target to the rounding of its own
// magnitudes, not of the whole profile's: replanning from a state near the end then finds
// the remainder (Bellman), and an axis that has arrived holds its target without residual.
// The forward and the backward chain meet in that middle phase, where they differ by what
// the validation accepted of the end state. Accelerations keep their forward values: ramps
// end on their plateau levels exactly.
void anchor_end_on_target(const AxisProblem& problem, Profile& p) noexcept {
  State& end = p.boundary[kPhases];
  if (problem.interface == Interface::Position) end.p = problem.target.p;
  if (!problem.free.velocity) end.v = problem.target.v;  // (a free one ends as integrated)
  if (!problem.free.acceleration) end.a = problem.target.a;
  double half = 0.0;
  for (double h : p.t) half += h / 2;
  std::size_t middle = 0;
  for (double begin = 0.0; middle + 1 < kPhases && begin + p.t[middle] < half; ++middle) {
    begin += p.t[middle];
  }
  for (std::size_t k = kPhases - 1; k > middle; --k) {
    const double h = p.t[k];
    const State& next = p.boundary[k + 1];
    State& s = p.boundary[k];
    s.v = next.v - h * (s.a + h * p.j[k] / 2);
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
  if (residual == 0.0 || !(std::abs(residual) <= tolerance::kSnapAcceleration * magnitude)) return;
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
  anchor_end_on_target(problem, p);
  // (The velocity interface's UD is its UDDU; a brake has no case of its own in a Profile.)
  p.signs = info.signs == generated::CaseSigns::UDUD ? ControlSigns::UDUD : ControlSigns::UDDU;
  p.direction = direction;
}

}  // namespace otgen::detail
