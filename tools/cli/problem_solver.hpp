// Solves the problems of a problem file with the runtime, the way a control loop would:
// one solver object, one persistent CaseOrder per axis index, no allocation per solve.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "otgen/axis.hpp"
#include "problem_file.hpp"

namespace otgen::cli {

struct ProblemResult {
  Result status = Result::ErrorUnsupported;
  double duration = 0.0;               // valid when status is not an error
  std::vector<double> axis_durations;  // each axis' own minimum duration
  std::vector<Profile> profiles;       // each axis' time-optimal profile
  double calc_us = 0.0;                // wall time of solve(), when timed
};

class ProblemSolver {
 public:
  ProblemSolver();

  // Sizes `result` for `problem` so that solve() does not allocate.
  static void prepare(const Problem& problem, ProblemResult& result);

  // What is supported so far: one axis, or several axes without synchronization (each axis
  // on its own, duration = the longest), for either interface (passed to solve_axis in each
  // AxisProblem; the status is the runtime's, ErrorUnsupported included). Several axes with
  // time or phase synchronization are ErrorUnsupported — after checking the axes' inputs,
  // so bad input is still reported.
  void solve(const Problem& problem, ProblemResult& result);

 private:
  std::vector<CaseOrder> orders_;          // per axis index, kept across problems
  std::unique_ptr<AxisSolution> scratch_;  // large: on the heap, reused
};

// Solves all problems: one untimed warm-up pass, then every problem timed back to back
// with std::chrono::steady_clock (calc_us). The results are those of the timed pass.
std::vector<ProblemResult> solve_all_timed(const std::vector<Problem>& problems);

// Solves all problems once, untimed.
std::vector<ProblemResult> solve_all(const std::vector<Problem>& problems);

}  // namespace otgen::cli
