// Solves the problems of a problem file with the runtime, the way a control loop would:
// one solver object, one persistent CaseOrder per axis index, no allocation per solve.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/phase_synchronization.hpp"
#include "otgen/synchronization.hpp"
#include "problem_file.hpp"

namespace otgen::cli {

struct ProblemResult {
  Result status = Result::ErrorUnsupported;
  double duration = 0.0;               // valid when status is not an error
  std::vector<double> axis_durations;  // each axis' own minimum duration
  std::vector<Profile> profiles;       // each axis' profile (synchronized when time-synced)
  Synchronization sync_applied = Synchronization::None;  // what the profiles are
  PhaseFallback phase_fallback = PhaseFallback::None;    // why phase sync fell back to time
  double calc_us = 0.0;                                  // wall time of solve(), when timed
};

class ProblemSolver {
 public:
  ProblemSolver();
  ~ProblemSolver();

  // Sizes `result` for `problem` so that solve() does not allocate.
  static void prepare(const Problem& problem, ProblemResult& result);

  // Back to the cold case orders (CaseOrder::reset): the next solve is that of a problem
  // alone, whatever was solved before.
  void forget_case_orders() noexcept;

  // One axis; several axes without synchronization (each axis on its own, duration = the
  // longest) or time-synchronized (synchronize_time: ErrorSynchronization where the derived
  // fixed-duration cases give no profile), for either interface (the status is the
  // runtime's); phase-synchronized or straight-line (synchronize_phase, with its fallback to
  // time synchronization). sync_applied says what the profiles are; a single axis is
  // trivially synchronized as asked.
  // A problem with a moving target (Problem::motions) goes through Generator, which meets
  // it at the earliest time (otgen/target_motion.hpp); so does one of several axes with free
  // target components (NaN vf or af: Generator fixes them before synchronizing).
  void solve(const Problem& problem, ProblemResult& result);

 private:
  void solve_with_generator(const Problem& problem, ProblemResult& result);
  struct Planner;  // Generator, input and trajectory of kDynamicDOFs
  std::unique_ptr<Planner> planner_;
  std::vector<CaseOrder> orders_;          // per axis index, kept across problems
  std::vector<AxisSolution> solutions_;    // per axis index, for synchronization
  std::unique_ptr<AxisSolution> scratch_;  // large: on the heap, reused
};

// Solves all problems (solve_all: each as if alone), then solves every one again, timed back
// to back with std::chrono::steady_clock and the case orders carried along as in a control
// loop (calc_us). The results written are solve_all's. With `threads` > 1 the problems are
// split into that many contiguous chunks, each solved by its own thread and solver; the
// results, in input order, do not depend on the thread count, only calc_us does (a time).
std::vector<ProblemResult> solve_all_timed(const std::vector<Problem>& problems,
                                           std::size_t threads = 1);

// Solves all problems once, untimed, each with the cold case orders (so the result of a
// problem does not depend on the problems before it), chunked over `threads` as above.
std::vector<ProblemResult> solve_all(const std::vector<Problem>& problems, std::size_t threads = 1);

}  // namespace otgen::cli
