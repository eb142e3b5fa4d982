#include "problem_solver.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>

#include "otgen/otgen.hpp"

namespace otgen::cli {

struct ProblemSolver::Planner {
  Generator<kDynamicDOFs> generator{0.001};  // the cycle time is not used (Continuous)
  InputParameter<kDynamicDOFs> input;
  Trajectory<kDynamicDOFs> trajectory;
};

// The planner is large (a solution per possible axis): allocated once, here, so that no
// solve allocates.
ProblemSolver::ProblemSolver()
    : planner_(std::make_unique<Planner>()), scratch_(std::make_unique<AxisSolution>()) {}
ProblemSolver::~ProblemSolver() = default;

void ProblemSolver::solve_with_generator(const Problem& problem, ProblemResult& result) {
  const std::size_t axes = problem.axes.size();
  if (axes > kMaxSynchronizedAxes) {
    result.status = Result::ErrorInvalidInput;
    return;
  }
  InputParameter<kDynamicDOFs>& in = planner_->input;
  in = InputParameter<kDynamicDOFs>(axes);
  for (std::size_t k = 0; k < axes; ++k) {
    in.current[k] = problem.axes[k].start;
    in.target[k] = problem.axes[k].target;
    in.limits[k] = problem.axes[k].limits;
    in.interface[k] = problem.axes[k].interface;
    in.target_motion[k] = problem.motions[k];
    in.free[k] = problem.axes[k].free;
  }
  switch (problem.sync) {
    case Sync::Time:
      in.synchronization = Synchronization::Time;
      break;
    case Sync::Phase:
      in.synchronization = Synchronization::Phase;
      break;
    case Sync::StraightLine:
      in.synchronization = Synchronization::StraightLine;
      break;
    case Sync::None:
      in.synchronization = Synchronization::None;
      break;
  }
  Trajectory<kDynamicDOFs>& t = planner_->trajectory;
  result.status = planner_->generator.calculate(in, t);
  if (is_error(result.status)) return;
  result.status = Result::Working;
  result.duration = t.duration();
  result.sync_applied = t.synchronization_applied();
  result.phase_fallback = t.phase_fallback();
  for (std::size_t k = 0; k < axes; ++k) {
    result.profiles[k] = t.profile(k);
    result.axis_durations[k] = t.independent_min_durations()[k];
  }
}

void ProblemSolver::prepare(const Problem& problem, ProblemResult& result) {
  result.axis_durations.assign(problem.axes.size(), 0.0);
  result.profiles.assign(problem.axes.size(), Profile{});
}

void ProblemSolver::forget_case_orders() noexcept {
  for (CaseOrder& order : orders_) order.reset();
}

void ProblemSolver::solve(const Problem& problem, ProblemResult& result) {
  const std::size_t axes = problem.axes.size();
  const bool moving = std::find(problem.motions.begin(), problem.motions.end(),
                                TargetMotion::Moving) != problem.motions.end();
  const bool free = std::any_of(problem.axes.begin(), problem.axes.end(),
                                [](const AxisProblem& a) { return a.free.any(); });
  if (moving || (free && axes > 1)) {
    solve_with_generator(problem, result);
    return;
  }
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

namespace {

// Runs `solve_range(begin, end)` over `count` items split into `threads` contiguous chunks,
// one std::thread each (the calling thread takes the first). Each chunk writes only its
// own results, so the output is the same, in input order, for any thread count.
template <typename SolveRange>
void run_in_chunks(std::size_t count, std::size_t threads, const SolveRange& solve_range) {
  threads = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(count, 1));
  std::vector<std::exception_ptr> errors(threads);
  const auto chunk = [&](std::size_t t) {
    try {
      solve_range(count * t / threads, count * (t + 1) / threads);
    } catch (...) {
      errors[t] = std::current_exception();  // e.g. std::bad_alloc; rethrown after the join
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(chunk, t);
  chunk(0);
  for (std::thread& worker : workers) worker.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace

std::vector<ProblemResult> solve_all(const std::vector<Problem>& problems, std::size_t threads) {
  std::vector<ProblemResult> results(problems.size());
  run_in_chunks(problems.size(), threads, [&](std::size_t begin, std::size_t end) {
    ProblemSolver solver;  // one per thread
    for (std::size_t i = begin; i < end; ++i) {
      ProblemSolver::prepare(problems[i], results[i]);
      // Each problem as if alone: the Step-2 slot a previous problem preferred can pick
      // another of several valid synchronized profiles, and chunks have other previous ones.
      solver.forget_case_orders();
      solver.solve(problems[i], results[i]);
    }
  });
  return results;
}

std::vector<ProblemResult> solve_all_timed(const std::vector<Problem>& problems,
                                           std::size_t threads) {
  std::vector<ProblemResult> results = solve_all(problems, threads);
  // The timing pass, after solve_all's warm-up of caches and branch predictors: back to back
  // with the case orders carried from problem to problem as in a control loop, into scratch
  // results (prepared outside the timed region), so that what is written never depends on
  // the chunks.
  run_in_chunks(problems.size(), threads, [&](std::size_t begin, std::size_t end) {
    ProblemSolver solver;
    ProblemResult scratch;
    using Clock = std::chrono::steady_clock;
    for (std::size_t i = begin; i < end; ++i) {
      ProblemSolver::prepare(problems[i], scratch);
      const Clock::time_point start = Clock::now();
      solver.solve(problems[i], scratch);
      const Clock::time_point stop = Clock::now();
      results[i].calc_us = std::chrono::duration<double, std::micro>(stop - start).count();
    }
  });
  return results;
}

}  // namespace otgen::cli
