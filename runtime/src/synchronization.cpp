#include "otgen/synchronization.hpp"

#include <algorithm>

namespace otgen {

AxisDurations reachable_durations(const AxisSolution& solution) noexcept {
  AxisDurations d;
  if (solution.valid_count == 0) return d;
  d.t_min = solution.valid[0].duration;
  for (std::size_t i = 1; i + 1 < solution.valid_count; i += 2) {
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

}  // namespace otgen
