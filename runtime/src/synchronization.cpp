#include "otgen/synchronization.hpp"

#include <algorithm>
#include <cmath>

namespace otgen {

AxisDurations reachable_durations(const AxisSolution& solution) noexcept {
  AxisDurations d;
  if (solution.valid_count == 0) return d;
  d.t_min = solution.valid[0].duration;
  // The reachable durations are [T1, T2], [T3, T4], ..., [Tn, inf): an odd count. An even
  // count means one of these shrank to a point, the first one: a start that is its own
  // target (zero duration, then only loops), or start and target on a velocity limit
  // (only the cruise itself, then the long way round). Then (T1, T2) is blocked.
  const std::size_t first = solution.valid_count % 2 == 0 ? 0 : 1;
  for (std::size_t i = first; i + 1 < solution.valid_count; i += 2) {
    d.inoperative[d.interval_count++] = {solution.valid[i].duration,
                                         solution.valid[i + 1].duration};
  }
  return d;
}

namespace {

bool blocked(double t, const AxisDurations* axes, std::size_t count) noexcept {
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < axes[k].interval_count; ++i) {
      const Interval& z = axes[k].inoperative[i];
      if (t > z.begin && t < z.end) return true;
    }
  }
  return false;
}

}  // namespace

double synchronization_time(const AxisDurations* axes, std::size_t count) noexcept {
  double t_min = 0.0;
  for (std::size_t k = 0; k < count; ++k) t_min = std::max(t_min, axes[k].t_min);
  if (!blocked(t_min, axes, count)) return t_min;
  // Otherwise the answer is the end of an interval: the smallest end above t_min that no
  // other interval covers. Bounded: at most count * kMaxInoperativeIntervals candidates.
  double best = -1.0;
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < axes[k].interval_count; ++i) {
      const double t = axes[k].inoperative[i].end;
      if (t >= t_min && (best < 0.0 || t < best) && !blocked(t, axes, count)) best = t;
    }
  }
  return best;
}

Result synchronize_time(const AxisProblem* problems, const bool* enabled, std::size_t count,
                        AxisSolution* solutions, CaseOrder* orders, Profile* profiles,
                        double* min_durations, double& duration) noexcept {
  if (count > kMaxSynchronizedAxes) return Result::ErrorInvalidInput;
  for (std::size_t k = 0; k < count; ++k) {
    min_durations[k] = 0.0;
    if (!enabled[k]) continue;
    const Result r = solve_axis(problems[k], solutions[k], orders ? &orders[k] : nullptr);
    if (is_error(r)) return r;
    min_durations[k] = solutions[k].optimal.duration;
  }
  return synchronize_time_solved(problems, enabled, count, solutions, orders, profiles, duration);
}

Result synchronize_time_solved(const AxisProblem* problems, const bool* enabled, std::size_t count,
                               const AxisSolution* solutions, CaseOrder* orders, Profile* profiles,
                               double& duration) noexcept {
  if (count > kMaxSynchronizedAxes) return Result::ErrorInvalidInput;
  std::array<AxisDurations, kMaxSynchronizedAxes> reachable{};
  std::size_t active = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (enabled[k]) reachable[active++] = reachable_durations(solutions[k]);
  }
  duration = synchronization_time(reachable.data(), active);
  int unused_slot = -1;
  for (std::size_t k = 0; k < count; ++k) {
    Profile& p = profiles[k];
    if (!enabled[k]) {
      p = Profile{};
      p.start = problems[k].start;
      p.boundary.fill(problems[k].start);
      continue;
    }
    // A valid Step-1 profile of the synchronization time (the slowest axis' optimum, or the
    // end of an inoperative interval) is taken as it is; otherwise Step 2.
    const AxisSolution& s = solutions[k];
    bool found = false;
    for (std::size_t i = 0; i < s.valid_count && !found; ++i) {
      if (std::abs(s.valid[i].duration - duration) <= 1e-12 * std::max(1.0, duration)) {
        p = s.valid[i];
        found = true;
      }
    }
    if (found) continue;
    // The axis' own optimum usually moves the way its slower profile has to; the case that
    // gave it its profile in the last cycle goes first (in a control loop the continuation
    // of that profile is found again: no switching between shapes of the same duration).
    int& last = orders ? orders[k].fixed_duration_slot : unused_slot;
    const Result r = solve_fixed_duration(problems[k], duration, p, s.optimal.direction, last);
    if (is_error(r)) return r;
    last = p.slot;
  }
  return Result::Working;
}

}  // namespace otgen
