// The reference problem sets (tests/data/NAME.problems.csv) for the benchmark programs, and a
// solver that solves a problem the way `otgen batch` does: one axis through solve_axis, several
// through synchronize_time or synchronize_phase (the set's sync column), the case orders
// carried from problem to problem (or the cold order), with the work counters of each solve.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/phase_synchronization.hpp"
#include "otgen/synchronization.hpp"
#include "otgen/types.hpp"

namespace otgen::bench {

enum class SetSync { None, Time, Phase, StraightLine };

// One problem: its axes (consecutive rows with the same id) and its sync column.
struct SetProblem {
  std::vector<AxisProblem> axes;
  SetSync sync = SetSync::Time;
};

// Every problem of `path` (a NAME.problems.csv); exits with a message on a malformed file.
std::vector<SetProblem> load_set_file(const std::string& path);

// tests/data/<name>.problems.csv (the directory compiled in as OTGEN_BENCH_DATA_DIR).
std::vector<SetProblem> load_set(const std::string& name);

// Solves problems as `otgen batch` does. Holds the scratch of every axis, no allocation per
// solve.
class SetSolver {
 public:
  SetSolver();
  // Solves one problem; `persistent`: with the case orders kept from the previous solves
  // (previous-cycle order), else the cold order.
  Result solve(const SetProblem& problem, bool persistent) noexcept;
  void reset_orders() noexcept;

  // Of the last solve: Step-1 cases and Step-2 shapes summed over the axes, and the most of
  // one axis.
  std::size_t cases() const noexcept;
  std::size_t shapes() const noexcept;
  std::size_t axis_cases_max() const noexcept;
  std::size_t axis_shapes_max() const noexcept;
  // Of the last solve: each axis' profile and the duration.
  const Profile& profile(std::size_t axis) const noexcept { return profiles_[axis]; }
  double duration() const noexcept { return duration_; }

 private:
  std::size_t axes_ = 0;
  double duration_ = 0.0;
  std::vector<AxisSolution> solutions_;
  std::vector<CaseOrder> orders_;
  std::vector<Profile> profiles_;
  std::vector<double> minima_;
};

// The problems of a set that a cold solve solves; `skipped` counts the others.
struct SolvedSet {
  std::vector<SetProblem> problems;
  std::size_t skipped = 0;
};
SolvedSet solvable_problems(const std::vector<SetProblem>& problems);

}  // namespace otgen::bench
