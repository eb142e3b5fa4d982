// Time synchronization: every axis' minimum and inoperative intervals give the
// synchronization time, and Step 2 gives every axis a profile of it; against the reference
// generator's durations on the multi-axis sets, verified independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "otgen/otgen.hpp"
#include "otgen/synchronization.hpp"
#include "support/failure_log.hpp"
#include "support/reference_sets.hpp"
#include "support/verified_synchronization.hpp"
#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing {
namespace {

TEST(SynchronizationTime, IntervalsAreOpenAndSkipped) {
  AxisDurations a{1.0, 1, {{Interval{2.0, 5.0}}}};
  AxisDurations b{3.0, 0, {}};
  AxisDurations both[] = {a, b};
  EXPECT_DOUBLE_EQ(synchronization_time(both), 5.0);  // 3 lies in a's (2, 5)
  b.t_min = 2.0;
  AxisDurations at_begin[] = {a, b};
  EXPECT_DOUBLE_EQ(synchronization_time(at_begin), 2.0);  // the interval is open
  AxisDurations c{4.0, 1, {{Interval{4.5, 7.0}}}};
  AxisDurations chained[] = {a, b, c};
  // 4 is in a's interval; a's end 5 is in c's interval; c's end 7 is free.
  EXPECT_DOUBLE_EQ(synchronization_time(chained), 7.0);
}

// Durations agree with the reference as durations_agree says (1e-9 * max(1, T_ref)).
// Every problem the reference solved, and every valid one it failed on (its duration cap,
// its synchronization failures), must synchronize: all axes verified at the same duration.
void check_set(const std::string& name) {
  const ReferenceSet& set = reference_set(name);
  FailureLog failures(name + " synchronization time");
  std::size_t compared = 0, beyond_minimum = 0, shorter_axis = 0, synchronized = 0;
  std::size_t reference_failures = 0;
  for (std::size_t i = 0; i < set.problems.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& ref = set.results[i];
    const bool reference_ok = ref.status == "ok";
    if (!reference_ok && !is_ruckig_failure(ref.status)) continue;
    if (!reference_ok) ++reference_failures;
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
      if (reference_ok && k < ref.per_dof_min_durations.size()) {
        const double want = ref.per_dof_min_durations[k];
        const double got = axes.back().t_min;
        if (durations_agree(got, want)) continue;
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
    const double t_sync = synchronization_time(axes);
    double t_min = 0.0;
    for (const AxisDurations& a : axes) t_min = std::max(t_min, a.t_min);
    if (t_sync > t_min * (1 + 1e-12)) ++beyond_minimum;
    if (reference_slower) ++shorter_axis;
    if (reference_ok && !reference_slower) {
      ++compared;
      if (!durations_agree(t_sync, ref.duration)) {
        failures.add(problem.id,
                     format("synchronization time %.17g, reference %.17g", t_sync, ref.duration));
      }
    }
    // Step 2: every axis a profile of the synchronization time, verified independently.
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
    const Result r =
        synchronize_time({problems, {enabled, n}, solutions, {}, profiles, minima}, {}, duration);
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
      if (!ok(report) || !durations_agree(got, duration)) {
        failures.add(problem.id, "axis " + std::to_string(k) + ": " + verify::failures(report) +
                                     format(" (duration %.17g of %.17g)", got, duration));
      }
    }
  }
  std::printf(
      "[ %s ] %zu synchronized and verified (%zu the reference failed on); %zu durations "
      "compared with the reference, %zu beyond the slowest axis' minimum, %zu with a verified "
      "axis faster than the reference's\n",
      name.c_str(), synchronized, reference_failures, compared, beyond_minimum, shorter_axis);
  EXPECT_GT(compared, 0u);
  failures.report();
}

TEST(SynchronizationTime, Pos3TimeMatchesReference) { check_set("pos3_time"); }
TEST(SynchronizationTime, Pos7TimeMatchesReference) { check_set("pos7_time"); }
// Including the problems the reference failed on (durations up to 1e6 s on one axis while
// another's own minimum is 1e-2 s).
TEST(SynchronizationTime, Edge3SucceedsEverywhere) { check_set("edge3"); }

// The first axis starts 4.8e-8 m behind its target, both at vmax = 12.1 m/s: it arrives in
// 3.9e-9 s, and otherwise only from 7318 s on (it must stand still on average while starting and
// ending at 12.1 m/s, with accelerations of 0.0087). Its valid profiles are 3.9e-9 s and a
// tangent root that rounding split in two, 1e-12 apart, so they read as an interval up to 7318 s
// and the synchronization chose the slowest other axis' 3,033 s, where Step 2 has nothing:
// ErrorSynchronization. It now moves on to the axis' next valid profile. Found by
// NumericRange.RandomSynchronizedAxesSolveAndVerify's long run; Ruckig 0.17.3:
// 7318.1077073209253 s.
TEST(SynchronizationTime, MovesOnToTheNextValidProfileOfAnAxisWithoutOne) {
  std::vector<AxisProblem> axes(3);
  axes[0].start = {-6.6927479082920332e-10, 12.09647515354211, 0.0032380239037847164};
  axes[0].target = {4.684892275307182e-08, 12.096475153542702, 0};
  axes[0].limits = {12.096475153542702, -4.2194541064831599, 0.0085639225109378353,
                    -0.0086792827182708698, 948669.08455092041};
  axes[1].start = {0, 0.045179107797673909, -0.00016508487746169591};
  axes[1].target = {-0.4252547918351855, 51.412538160199318, 2.9520879399822708};
  axes[1].limits = {27087.749533943275, -730.24991687750492, 346.22154158394295,
                    -925.26205949993812, 349.84978782147931};
  axes[2].start = {-0.90695772162417587, 12474.51405845824, 0};
  axes[2].target = {-0.90741484306394427, 4396.6751335123145, -1058.9719587171639};
  axes[2].limits = {6992.26481125385, -26.54419205622019, 45537.514793580071, -49698.376912424676,
                    617.71432731882351};
  EXPECT_NEAR(synchronized(axes), 7318.1077073209253, 1e-9 * 7318.1);
}

}  // namespace
}  // namespace otgen::testing
