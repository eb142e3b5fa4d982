#include "otgen/interception.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "otgen/target_motion.hpp"
#include "tolerances.hpp"

namespace otgen {

namespace {

// The axes' problems toward their targets' states at a candidate T, and whether T is feasible.
class InterceptionProblems {
 public:
  InterceptionProblems(const SynchronizationAxes& axes, std::span<const bool> moving) noexcept
      : axes_(axes), moving_(moving) {}

  // T passes the reachable durations of every enabled axis toward its target's state at T
  // (Step 1; synchronization_time, to its rounding). Records gap(): T less the largest of
  // the axes' minimum durations (negative: some axis cannot be there that early).
  bool reachable(double duration) noexcept {
    aim_at(duration);
    std::size_t count = 0;
    double slowest = 0.0;
    for (std::size_t k = 0; k < size(); ++k) {
      if (!axes_.enabled[k]) continue;
      CaseOrder* order = axes_.orders.empty() ? nullptr : &axes_.orders[k];
      AxisSolution& solution = axes_.solutions[k];
      bool solved = !is_error(solve_axis(at_[k], solution, order));
      if (solved && at_[k].free.any()) {
        // Free components fixed where the axis' own optimum toward the target at T ends
        // (fix_free_components' first attempt), as time synchronization does.
        const AxisProblem free = at_[k];
        solved = !is_error(fix_free_components(free, solution.optimal, 0, at_[k])) &&
                 !is_error(solve_axis(at_[k], solution, order));
      }
      if (!solved) {
        gap_ = 0.0;  // no measure: bisect
        return false;
      }
      durations_[count] = reachable_durations(axes_.solutions[k]);
      slowest = std::max(slowest, durations_[count++].t_min);
    }
    gap_ = duration - slowest;
    const DurationRequest exactly{duration, 0.0};
    return synchronization_time(std::span(durations_.data(), count), exactly) == duration;
  }
  double gap() const noexcept { return gap_; }

  // Reachable, and the synchronization finds each axis' profile of exactly T (written to the
  // profiles).
  bool feasible(double duration) noexcept {
    if (!reachable(duration)) return false;
    double synchronized = 0.0;
    const DurationRequest exactly{duration, 0.0, true};
    if (is_error(synchronize_time_solved(aimed(), exactly, synchronized))) return false;
    // The targets were aimed at their states at T: the synchronization may take a profile
    // within its rounding of it (an inoperative interval's end moves with the target).
    return std::fabs(synchronized - duration) <= tolerance::kSynchronizationRounding * duration;
  }

  // The axes of the synchronization toward the targets' states at the last T given.
  SynchronizationAxes aimed() const noexcept {
    SynchronizationAxes out = axes_;
    out.problems = std::span<const AxisProblem>(at_.data(), size());
    return out;
  }

  void aim_at(double duration) noexcept {
    for (std::size_t k = 0; k < size(); ++k) {
      at_[k] = axes_.problems[k];
      if (moving_[k]) at_[k].target = target_state_at(axes_.problems[k].target, duration);
    }
  }

 private:
  std::size_t size() const noexcept { return axes_.problems.size(); }
  const SynchronizationAxes& axes_;
  std::span<const bool> moving_;
  std::array<AxisProblem, kMaxSynchronizedAxes> at_{};
  std::array<AxisDurations, kMaxSynchronizedAxes> durations_{};
  double gap_ = 0.0;
};

// The candidate durations: continuous, or the multiples m * step.
struct Candidates {
  double step = 0.0;
  double at(double index) const noexcept { return step > 0.0 ? index * step : index; }
  double index_at_or_after(double t) const noexcept {
    if (!(step > 0.0)) return t;
    double m = std::ceil(t / step);
    if (m > 0.0 && (m - 1.0) * step >= t) m -= 1.0;
    if (m * step < t) m += 1.0;
    return m;
  }
  // Between two indices, or none left (they are neighbours).
  bool middle(double lo, double hi, double& mid) const noexcept {
    mid = step > 0.0 ? std::floor(lo + (hi - lo) / 2) : lo + (hi - lo) / 2;
    return mid > lo && mid < hi;
  }
};

// The first feasible candidate in (lo, hi], lo infeasible and hi feasible: the bracket is
// narrowed on reachability (Step 1 only), by regula falsi on the gap where the boundary is an
// axis' minimum duration crossing T (Illinois: the end that stays has its gap halved), else
// by bisection, to the resolution of T (at most kRefineSteps candidates). The result is
// confirmed with the Step-2 profiles; where they miss it (an interval's end within the
// synchronization's rounding), a candidate that far later, else hi as it was.
constexpr int kRefineSteps = 128;

double refine(InterceptionProblems& problems, const Candidates& candidates, double lo,
              double hi) noexcept {
  const double feasible_hi = hi;
  problems.reachable(candidates.at(lo));
  double gap_lo = problems.gap();
  problems.reachable(candidates.at(hi));
  double gap_hi = problems.gap();
  int kept = 0;  // which end stayed last: -1 lo, +1 hi
  for (int i = 0; i < kRefineSteps; ++i) {
    double mid = 0.0;
    if (!candidates.middle(lo, hi, mid)) break;
    if (candidates.step <= 0.0 && gap_lo < 0.0 && gap_hi >= 0.0) {
      const double secant = lo + (hi - lo) * (gap_lo / (gap_lo - gap_hi));
      if (secant > lo && secant < hi) mid = secant;
    }
    if (problems.reachable(candidates.at(mid))) {
      hi = mid;
      gap_hi = problems.gap();
      if (kept == -1) gap_lo /= 2;
      kept = -1;
    } else {
      lo = mid;
      gap_lo = problems.gap();
      if (kept == 1) gap_hi /= 2;
      kept = 1;
    }
  }
  if (problems.feasible(candidates.at(hi))) return hi;
  const double later =
      candidates.step > 0.0 ? hi + 1.0 : hi * (1 + 4 * tolerance::kSynchronizationRounding);
  if (later < feasible_hi && problems.feasible(candidates.at(later))) return later;
  return feasible_hi;
}

}  // namespace

Result intercept_by_search(const SynchronizationAxes& axes, std::span<const bool> moving,
                           double lower, double upper, const DurationRequest& request,
                           double& duration) noexcept {
  if (!axes.consistent() || moving.size() != axes.problems.size()) {
    return Result::ErrorInvalidInput;
  }
  InterceptionProblems problems(axes, moving);
  const Candidates candidates{request.step};
  double lo = candidates.index_at_or_after(std::max(lower, request.minimum));
  if (!(candidates.at(lo) <= upper)) return Result::ErrorTargetNotInterceptable;
  double hi = lo;
  bool found = problems.feasible(candidates.at(lo));
  if (!found) {
    // Step up geometrically (from a positive start) over the window, then bisect.
    const double first = std::max(candidates.at(lo), upper * 0x1p-40);
    const double ratio = std::isfinite(upper)
                             ? std::max(1.0 + 1.0 / kInterceptionScanSteps,
                                        std::pow(upper / first, 1.0 / kInterceptionScanSteps))
                             : 1.0 + 1.0 / kInterceptionScanSteps;
    double t = first;
    for (int i = 0; i < 2 * kInterceptionScanSteps && !found; ++i) {
      t = std::min(t * ratio, upper);
      hi = std::max(candidates.index_at_or_after(t), lo + (request.step > 0.0 ? 1.0 : 0.0));
      if (candidates.at(hi) > upper) break;
      found = problems.feasible(candidates.at(hi));
      if (!found) lo = hi;
      if (t >= upper) break;
    }
    if (!found) return Result::ErrorTargetNotInterceptable;
    hi = refine(problems, candidates, lo, hi);
  }
  // The profiles of the feasible candidate.
  const double at = candidates.at(hi);
  if (!problems.feasible(at)) return Result::ErrorSynchronization;
  duration = 0.0;
  for (std::size_t k = 0; k < axes.problems.size(); ++k) {
    axes.min_durations[k] = axes.enabled[k] ? axes.solutions[k].optimal.duration : 0.0;
    if (axes.enabled[k]) duration = std::max(duration, axes.profiles[k].duration);
  }
  return Result::Working;
}

}  // namespace otgen
