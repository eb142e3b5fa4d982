// Time synchronization, Step 1: every axis' minimum and inoperative intervals give the
// synchronization time; against the reference generator's durations on the multi-axis sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "otgen/synchronization.hpp"
#include "support/failure_log.hpp"
#include "support/reference_sets.hpp"
#include "support/verifier.hpp"

namespace otgen::testing {
namespace {

TEST(SynchronizationTime, IntervalsAreOpenAndSkipped) {
  AxisDurations a{1.0, 1, {{Interval{2.0, 5.0}}}};
  AxisDurations b{3.0, 0, {}};
  AxisDurations both[] = {a, b};
  EXPECT_DOUBLE_EQ(synchronization_time(both, 2), 5.0);  // 3 lies in a's (2, 5)
  b.t_min = 2.0;
  AxisDurations at_begin[] = {a, b};
  EXPECT_DOUBLE_EQ(synchronization_time(at_begin, 2), 2.0);  // the interval is open
  AxisDurations c{4.0, 1, {{Interval{4.5, 7.0}}}};
  AxisDurations chained[] = {a, b, c};
  // 4 is in a's interval; a's end 5 is in c's interval; c's end 7 is free.
  EXPECT_DOUBLE_EQ(synchronization_time(chained, 3), 7.0);
}

// Durations agree with the reference when |T - T_ref| <= 1e-9 * max(1, T_ref).
void check_set(const std::string& name, std::size_t min_coverage_percent) {
  const ReferenceSet& set = reference_set(name);
  FailureLog failures(name + " synchronization time");
  std::size_t compared = 0, beyond_minimum = 0, shorter_axis = 0, synchronized = 0;
  for (std::size_t i = 0; i < set.problems.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& ref = set.results[i];
    if (ref.status != "ok") continue;
    std::vector<AxisDurations> axes;
    bool solved = true, reference_slower = false;
    for (std::size_t k = 0; k < problem.axes.size(); ++k) {
      const ReferenceAxis& axis = problem.axes[k];
      AxisSolution solution;
      if (is_error(solve_axis({axis.start, axis.target, axis.limits}, solution, nullptr))) {
        failures.add(problem.id, "axis " + std::to_string(k) + " not solved");
        solved = false;
        break;
      }
      axes.push_back(reachable_durations(solution));
      if (k < ref.per_dof_min_durations.size()) {
        const double want = ref.per_dof_min_durations[k];
        const double got = axes.back().t_min;
        if (std::abs(got - want) <= 1e-9 * std::max(1.0, want)) continue;
        // A shorter minimum counts only when independently verified (the reference misses
        // some profiles on the envelope's edge, as in edge1); the reference's
        // synchronization time then does not apply.
        if (got < want && ok(verify_segments(solution.optimal, axis.target, axis.limits))) {
          reference_slower = true;
          continue;
        }
        failures.add(problem.id, format("axis minimum %.17g, reference %.17g", got, want));
      }
    }
    if (!solved) continue;
    if (reference_slower) {
      ++shorter_axis;
      continue;
    }
    const double t_sync = synchronization_time(axes.data(), axes.size());
    double t_min = 0.0;
    for (const AxisDurations& a : axes) t_min = std::max(t_min, a.t_min);
    if (t_sync > t_min * (1 + 1e-12)) ++beyond_minimum;
    ++compared;
    if (!(std::abs(t_sync - ref.duration) <= 1e-9 * std::max(1.0, ref.duration))) {
      failures.add(problem.id,
                   format("synchronization time %.17g, reference %.17g", t_sync, ref.duration));
    }
    // Step 2: where the fixed-duration cases derived so far give every axis a profile of the
    // synchronization time, each one must verify independently and end at that time.
    const std::size_t n = problem.axes.size();
    std::vector<AxisProblem> problems;
    for (const ReferenceAxis& axis : problem.axes) {
      problems.push_back({axis.start, axis.target, axis.limits});
    }
    std::vector<AxisSolution> solutions(n);
    std::vector<Profile> profiles(n);
    std::vector<double> minima(n);
    bool enabled[kMaxSynchronizedAxes];
    for (std::size_t k = 0; k < n; ++k) enabled[k] = true;
    double duration = 0.0;
    const Result r = synchronize_time(problems.data(), enabled, n, solutions.data(), nullptr,
                                      profiles.data(), minima.data(), duration);
    if (r == Result::ErrorSynchronization) continue;
    if (is_error(r)) {
      failures.add(problem.id, std::string("synchronize_time: ") + result_name(r));
      continue;
    }
    ++synchronized;
    if (!(std::abs(duration - t_sync) <= 1e-12 * std::max(1.0, t_sync))) {
      failures.add(problem.id,
                   format("synchronized %.17g, synchronization time %.17g", duration, t_sync));
    }
    for (std::size_t k = 0; k < n; ++k) {
      const VerifyReport report =
          verify_segments(profiles[k], problem.axes[k].target, problem.axes[k].limits);
      const double got = static_cast<double>(report.duration);
      if (!ok(report) || !(std::abs(got - duration) <= 1e-9 * std::max(1.0, duration))) {
        failures.add(problem.id, "axis " + std::to_string(k) + ": " + testing::failures(report) +
                                     format(" (duration %.17g of %.17g)", got, duration));
      }
    }
  }
  std::printf(
      "[ %s ] %zu problems compared, %zu synchronized beyond the slowest axis' "
      "minimum, %zu with a verified axis faster than the reference's; Step 2 gave all "
      "axes a profile in %zu (%.1f%%)\n",
      name.c_str(), compared, beyond_minimum, shorter_axis, synchronized,
      compared ? 100.0 * static_cast<double>(synchronized) / compared : 0.0);
  EXPECT_GT(compared, 0u);
  // Coverage of the fixed-duration cases derived so far (measured: pos3_time 67.5%,
  // pos7_time 29.9%, edge3 45.5%): a floor against regressions, to be raised with the cases.
  EXPECT_GE(synchronized * 100, compared * min_coverage_percent);
  failures.report();
}

TEST(SynchronizationTime, Pos3TimeMatchesReference) { check_set("pos3_time", 65); }
TEST(SynchronizationTime, Pos7TimeMatchesReference) { check_set("pos7_time", 28); }
TEST(SynchronizationTime, Edge3MatchesReferenceWhereItSolved) { check_set("edge3", 42); }

}  // namespace
}  // namespace otgen::testing
