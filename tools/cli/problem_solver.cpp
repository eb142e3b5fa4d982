#include "problem_solver.hpp"

#include <algorithm>
#include <chrono>

namespace otgen::cli {

ProblemSolver::ProblemSolver() : scratch_(std::make_unique<AxisSolution>()) {}

void ProblemSolver::prepare(const Problem& problem, ProblemResult& result) {
  result.axis_durations.assign(problem.axes.size(), 0.0);
  result.profiles.assign(problem.axes.size(), Profile{});
}

void ProblemSolver::solve(const Problem& problem, ProblemResult& result) {
  const std::size_t axes = problem.axes.size();
  // Both interfaces go to the runtime: each AxisProblem carries the problem's interface.
  if (orders_.size() < axes) orders_.resize(axes);  // grows only on a new, larger dof count
  result.sync_applied = problem.sync == Sync::None ? Synchronization::None : Synchronization::Time;
  result.phase_fallback = PhaseFallback::None;
  const bool phase = problem.sync == Sync::Phase || problem.sync == Sync::StraightLine;
  if ((axes > 1 && problem.sync == Sync::Time) || phase) {
    if (solutions_.size() < axes) solutions_.resize(axes);
    bool enabled[kMaxSynchronizedAxes];
    const std::size_t enabled_count = std::min(axes, kMaxSynchronizedAxes);  // more: refused
    std::fill(enabled, enabled + enabled_count, true);
    double duration = 0.0;
    const SynchronizationAxes sync_axes{
        problem.axes,           {enabled, enabled_count}, {solutions_.data(), axes},
        {orders_.data(), axes}, result.profiles,          result.axis_durations};
    if (phase) {
      PhaseOutcome outcome;
      result.status = synchronize_phase(
          sync_axes, problem.sync == Sync::Phase ? PhaseMode::Homothetic : PhaseMode::StraightLine,
          duration, outcome);
      result.sync_applied = outcome.applied;
      result.phase_fallback = outcome.fallback;
    } else {
      result.status = synchronize_time(sync_axes, {}, duration);
    }
    result.duration = duration;
    return;
  }
  double duration = 0.0;
  for (std::size_t k = 0; k < axes; ++k) {
    const Result r = solve_axis(problem.axes[k], *scratch_, &orders_[k]);
    if (is_error(r)) {
      result.status = r;
      return;
    }
    result.profiles[k] = scratch_->optimal;
    result.axis_durations[k] = scratch_->optimal.duration;
    duration = std::max(duration, scratch_->optimal.duration);
  }
  result.status = Result::Working;
  result.duration = duration;
}

std::vector<ProblemResult> solve_all(const std::vector<Problem>& problems) {
  std::vector<ProblemResult> results(problems.size());
  ProblemSolver solver;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    ProblemSolver::prepare(problems[i], results[i]);
    solver.solve(problems[i], results[i]);
  }
  return results;
}

std::vector<ProblemResult> solve_all_timed(const std::vector<Problem>& problems) {
  std::vector<ProblemResult> results(problems.size());
  ProblemSolver solver;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    ProblemSolver::prepare(problems[i], results[i]);
    solver.solve(problems[i], results[i]);  // warm-up: caches, branch predictors, case order
  }
  using Clock = std::chrono::steady_clock;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Clock::time_point begin = Clock::now();
    solver.solve(problems[i], results[i]);
    const Clock::time_point end = Clock::now();
    results[i].calc_us = std::chrono::duration<double, std::micro>(end - begin).count();
  }
  return results;
}

}  // namespace otgen::cli
