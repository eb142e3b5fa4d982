// Random multi-axis problems and their checks, shared by the property tests of
// synchronization (test_property_sync.cpp) and the standalone census program
// (tools/sync_failure_census.cpp). No Google Test here: the census program links without it.
//
// Problems. 1 to kMaxAxes axes, each with its own limits drawn around a per-problem length
// and time scale (within a factor 5; an odd axis in seven within a factor 100), and
// random start and target states: at rest (exact zeros), anywhere inside the limits, small,
// on a velocity or acceleration limit, on the edge of the velocity envelope, and (for the
// start) degenerated (outside the limits: braked first). Targets may move (non-zero velocity
// and acceleration); some displacements are exactly zero and some targets equal their start.
// Every problem comes from its own seed (base seed, axis count, index), so one problem is
// reproduced without drawing the ones before it. Random numbers: std::mt19937_64 (its output
// is specified bit for bit) turned into doubles by our own bit arithmetic, never by the
// standard distributions (whose algorithms are implementation-defined); only std::log and
// std::exp of the log-uniform draws come from the math library.
//
// Checks (check_problem), with the reference taken from cold, independent solve_axis calls:
// - every axis gets a profile (any error is a failure; ErrorSynchronization is diagnosed:
//   which axes have no profile of the synchronization time, and their Step-1 cases);
// - Synchronization::Time: every profile lasts the trajectory's duration, which is at least
//   every axis' own minimum, inside no axis' inoperative interval, and the smallest such
//   duration (synchronization_time of the reachable durations);
// - Synchronization::None: every axis' profile is its own minimum, the trajectory's duration
//   the largest of them;
// - the reported independent minimum durations are those of solve_axis;
// - every profile passes the independent verifier (tools/cli/verifier/verifier.hpp): final state,
// limits
//   (with the degenerated-start rule for the starts drawn outside), jerk; a start inside the
//   limits gets no brake; the velocity interface ignores position and velocity limits.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "otgen/otgen.hpp"

namespace otgen::testing::sync_property {

constexpr std::size_t kMaxAxes = 7;

// std::mt19937_64 with portable conversions to doubles and integers.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t bits() { return engine_(); }
  double uniform() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo, double hi);
  double sign() { return (bits() >> 63) ? 1.0 : -1.0; }
  bool chance(double p) { return uniform() < p; }
  // [lo, hi]; the modulo bias (< 2^-50 here) is irrelevant and portable.
  int integer(int lo, int hi) {
    return lo + static_cast<int>(bits() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::mt19937_64 engine_;
};

struct AxisCase {
  AxisProblem problem;
  bool degenerated = false;  // start drawn outside the limits (the brake is expected)
  const char* start_kind = "";
  const char* target_kind = "";
};

struct SyncProblem {
  std::uint64_t seed = 0;
  std::size_t index = 0;
  std::size_t axes = 0;
  std::array<AxisCase, kMaxAxes> axis{};
};

// The seed of problem `index` with `axes` axes drawn from `base_seed`.
std::uint64_t problem_seed(std::uint64_t base_seed, std::size_t axes, std::size_t index);

// A random problem; `velocity_share` is the chance that an axis has the velocity interface
// (with a positive share at least one axis has it).
SyncProblem random_problem(std::uint64_t base_seed, std::size_t axes, std::size_t index,
                           double velocity_share = 0.0);

// An axis of an ErrorSynchronization problem without a profile of the synchronization time.
struct FailingAxis {
  std::size_t axis = 0;
  Profile step1;                   // its own time-optimal profile (Step 1)
  double t_min = 0.0;              // its own minimum
  double duration = 0.0;           // the synchronization time it was asked for
  Result fixed = Result::Working;  // what solve_fixed_duration answered
  // Its valid Step-1 profiles' durations (see Check::even_valid_axes).
  std::size_t valid_count = 0;
  std::array<double, kMaxValidProfiles> valid{};
};

struct Check {
  Synchronization sync = Synchronization::Time;
  Result result = Result::Working;        // Generator::calculate
  double duration = 0.0;                  // the trajectory's (or, on errors, the expected) duration
  std::vector<std::string> failures;      // checks that failed (empty: all passed)
  std::vector<FailingAxis> failing_axes;  // ErrorSynchronization diagnosis
  std::vector<std::size_t> unverified_axes;  // axes whose profile failed the verifier
  // Position axes, start != target, with an even number of valid Step-1 profiles: t_min and
  // pairs of inoperative-interval bounds make an odd number, so a bound is missing or
  // duplicated (counted, not failed). A start equal to its target is even legitimately: the
  // isolated zero duration, then the durations from the shortest loop on.
  std::size_t even_valid_axes = 0;
  // Time synchronization took the slowest axis' minimum although the valid Step-1 profiles
  // put it in an inoperative interval (every axis had a validated profile of it).
  bool slowest_in_interval = false;
  bool passed() const { return !is_error(result) && failures.empty(); }
};

Check check_problem(const SyncProblem& problem, Synchronization sync);

// Copy-pasteable forms: the problem as lines of the problem-file format of
// tests/data/README.md (header included, for `otgen batch`), and one axis as a
// solve_fixed_duration or solve_axis call.
std::string problem_csv(const SyncProblem& problem, Synchronization sync);
std::string fixed_duration_call(const AxisProblem& problem, double duration, Direction first);
std::string solve_axis_call(const AxisProblem& problem);
// The Step-1 case of a profile: "signs/limits/direction".
std::string case_name(const Profile& profile);

// Counts of outcomes by axis count; for ErrorSynchronization also by the failing axes' Step-1
// case, start and target kind and T / t_min; the failed checks by kind; the first few failing
// problems of each kind (ErrorSynchronization, other errors, failed checks).
class Census {
 public:
  explicit Census(std::size_t max_examples_per_kind = 10) : max_examples_(max_examples_per_kind) {}
  void add(const SyncProblem& problem, const Check& check);
  std::size_t problems() const;
  std::size_t failures() const;  // problems that returned an error or failed a check
  std::size_t sync_errors() const;
  // Prints the counts and the single-axis examples to `out`, and the failing problems too
  // with `with_problems`.
  void print(std::FILE* out, const std::string& title, bool with_problems = true) const;
  // The examples alone (problem CSV, failures, failing axes' solve_fixed_duration calls).
  const std::vector<std::string>& examples() const { return examples_; }

 private:
  struct Row {
    std::size_t problems = 0, ok = 0, sync_error = 0, other_error = 0, check_failed = 0;
  };
  std::size_t max_examples_;
  std::array<Row, kMaxAxes + 1> rows_{};
  std::map<std::string, std::size_t> other_errors_;
  std::map<std::string, std::size_t> failed_checks_;
  std::map<std::string, std::size_t> failing_cases_;
  std::map<std::string, std::size_t> failing_starts_;
  std::map<std::string, std::size_t> failing_targets_;
  std::map<std::string, std::size_t> failing_ratios_;
  std::map<std::string, std::size_t> failing_fixed_results_;
  std::size_t failing_axes_ = 0;
  std::size_t undiagnosed_ = 0;  // ErrorSynchronization with every axis solvable alone
  std::size_t axes_ = 0, even_valid_axes_ = 0, slowest_in_interval_ = 0;
  std::map<std::string, std::size_t> failing_valid_counts_;
  std::vector<std::string> examples_;
  std::array<std::size_t, 3> example_counts_{};
  // Per Step-1 case of a failing axis: T / t_min and the solve_fixed_duration call.
  std::map<std::string, std::pair<double, std::string>> fixed_examples_;
};

}  // namespace otgen::testing::sync_property
