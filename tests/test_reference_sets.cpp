// otgen's single-axis solve against the reference sets (Ruckig 0.17.3 durations) and the
// independent verifier. Data: tests/data (see its README.md); never a path outside the repository.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/types.hpp"
#include "support/failure_log.hpp"
#include "support/reference_sets.hpp"
#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing {
namespace {

// A profile's reported duration must equal the sum of its phases to this relative precision.
constexpr double kDurationConsistency = 1e-12;
// Failures (and informational cases) printed in full; the rest are only counted.
constexpr std::size_t kMaxPrinted = 20;

AxisProblem axis_problem(const ReferenceAxis& axis) {
  AxisProblem problem;
  problem.start = axis.start;
  problem.target = axis.target;
  problem.limits = axis.limits;
  return problem;
}

std::string context(const ReferenceSet& set, const ReferenceProblem& problem) {
  return set.name + " " + problem.id + ": " + describe_axis(problem.axes.at(0));
}

struct Summary {
  std::size_t problems = 0;
  std::size_t compared = 0;       // reference ok, otgen ok
  std::size_t matched = 0;        // durations_agree
  std::size_t shorter = 0;        // otgen shorter than the reference (beyond the tolerance)
  std::size_t longer = 0;         // otgen longer than the reference (failure)
  std::size_t ruckig_failed = 0;  // reference status is a Ruckig failure
  std::size_t verified = 0;
  double max_duration_deviation = 0.0;  // largest |T - T_ref| / max(1, T_ref) among matches
  double max_scaled_error_p = 0.0;
  double max_scaled_error_v = 0.0;
  double max_scaled_error_a = 0.0;
  double max_limit_violation = 0.0;
};

// Solves every problem of a single-axis position set and checks it:
// - reference ok: otgen ok, duration within the tolerance of the reference (shorter only with a
//   verified profile: counted and printed), profile verified;
// - reference a Ruckig failure: otgen ok and verified;
// - reference ErrorInvalidInput: otgen must report an error;
// - any other status: failure (unknown to this test).
void check_single_axis_set(const std::string& name) {
  const ReferenceSet& set = reference_set(name);
  ASSERT_GT(set.size(), 0u);
  FailureLog failures(name + " vs reference");
  std::vector<std::string> shorter_cases;
  Summary sum;
  AxisSolution solution;

  for (std::size_t i = 0; i < set.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& ref = set.results[i];
    const std::string where = context(set, problem);
    ++sum.problems;
    if (problem.axes.size() != 1 || problem.interface != "position") {
      failures.add(where, "not a single-axis position problem");
      continue;
    }
    const AxisProblem axis = axis_problem(problem.axes[0]);
    const Result result = solve_axis(axis, solution);

    if (ref.status == "ErrorInvalidInput") {
      if (!is_error(result)) failures.add(where, "reference ErrorInvalidInput but otgen ok");
      continue;
    }
    const bool ref_ok = ref.is_ok();
    if (!ref_ok && !is_ruckig_failure(ref.status)) {
      failures.add(where, "unknown reference status " + ref.status);
      continue;
    }
    if (!ref_ok) ++sum.ruckig_failed;
    if (is_error(result)) {
      failures.add(where, std::string("solve_axis returned ") + result_name(result) +
                              " (reference " + ref.status + ")");
      continue;
    }

    const Profile& profile = solution.optimal;
    if (profile.start.p != axis.start.p || profile.start.v != axis.start.v ||
        profile.start.a != axis.start.a) {
      failures.add(where, "profile start differs from the problem's start");
    }
    const VerifyReport report = verify_segments(profile, axis.target, axis.limits);
    const bool verified = ok(report);
    const double T = profile.duration;
    if (verified) {
      ++sum.verified;
    } else {
      failures.add(where,
                   "profile not verified: " + verify::failures(report) + "\n  " + describe(report));
    }
    sum.max_scaled_error_p = std::max(sum.max_scaled_error_p, report.scaled_error_p);
    sum.max_scaled_error_v = std::max(sum.max_scaled_error_v, report.scaled_error_v);
    sum.max_scaled_error_a = std::max(sum.max_scaled_error_a, report.scaled_error_a);
    sum.max_limit_violation = std::max(sum.max_limit_violation, report.limit_violation);

    const double phase_sum = static_cast<double>(report.duration);
    if (!(std::fabs(T - phase_sum) <= kDurationConsistency * std::max(1.0, T))) {
      failures.add(where, format("profile.duration %.17g but its phases sum to %.17g (diff %.3g)",
                                 T, phase_sum, T - phase_sum));
    }

    if (!ref_ok) continue;
    ++sum.compared;
    const double diff = T - ref.duration;
    if (durations_agree(T, ref.duration)) {
      ++sum.matched;
      sum.max_duration_deviation =
          std::max(sum.max_duration_deviation, duration_disagreement(T, ref.duration));
    } else if (diff < 0.0) {
      ++sum.shorter;
      const std::string line =
          where + format(": otgen %.17g, reference %.17g, shorter by %.3g", T, ref.duration, -diff);
      shorter_cases.push_back(line + (verified ? " (verified)" : " (NOT verified)"));
      if (!verified) {
        failures.add(where, format("shorter than the reference (%.17g < %.17g, by %.3g) and the "
                                   "profile is not verified",
                                   T, ref.duration, -diff));
      }
    } else {
      // Includes a NaN duration.
      ++sum.longer;
      failures.add(
          where, format("duration %.17g, reference %.17g (longer by %.3g)", T, ref.duration, diff));
    }
  }

  std::printf(
      "[ %s ] %zu problems: %zu compared, %zu matched (max rel. deviation %.3g), %zu shorter, %zu "
      "longer, %zu Ruckig failures, %zu verified; max scaled errors p %.3g v %.3g a %.3g, max "
      "limit violation %.3g\n",
      name.c_str(), sum.problems, sum.compared, sum.matched, sum.max_duration_deviation,
      sum.shorter, sum.longer, sum.ruckig_failed, sum.verified, sum.max_scaled_error_p,
      sum.max_scaled_error_v, sum.max_scaled_error_a, sum.max_limit_violation);
  for (std::size_t i = 0; i < shorter_cases.size() && i < kMaxPrinted; ++i) {
    std::printf("[ %s ] shorter than Ruckig: %s\n", name.c_str(), shorter_cases[i].c_str());
  }
  if (shorter_cases.size() > kMaxPrinted) {
    std::printf("[ %s ] ... %zu shorter cases in all\n", name.c_str(), shorter_cases.size());
  }
  failures.report();
}

TEST(ReferenceSets, Pos1InsideMatchesRuckigAndVerifies) { check_single_axis_set("pos1_inside"); }

TEST(ReferenceSets, Pos1ZeroMatchesRuckigAndVerifies) { check_single_axis_set("pos1_zero"); }

TEST(ReferenceSets, Edge1MatchesRuckigAndVerifies) {
  // Problems where Ruckig reports ErrorExecutionTimeCalculation are valid: otgen must solve and
  // verify them (no duration to compare).
  check_single_axis_set("edge1");
}

// The case order is an optimization only (docs/method.md section 6): solving with the cold order
// and with one CaseOrder carried from problem to problem must give the same result, bit for bit.
void check_order_independence(const std::string& name) {
  const ReferenceSet& set = reference_set(name);
  ASSERT_GT(set.size(), 0u);
  FailureLog failures(name + " cold vs persistent case order");
  AxisSolution cold;
  AxisSolution warm;
  CaseOrder order;
  std::size_t profiles_differ = 0;
  std::size_t warm_cases = 0;
  std::size_t cold_cases = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    if (problem.axes.size() != 1) continue;
    const AxisProblem axis = axis_problem(problem.axes[0]);
    const Result r_cold = solve_axis(axis, cold, nullptr);
    const Result r_warm = solve_axis(axis, warm, &order);
    const std::string where = context(set, problem);
    if (is_error(r_cold) || is_error(r_warm) || r_cold != r_warm) {
      failures.add(where, std::string("results: cold ") + result_name(r_cold) + ", persistent " +
                              result_name(r_warm));
      continue;
    }
    cold_cases += cold.cases_evaluated;
    warm_cases += warm.cases_evaluated;
    const double tc = cold.optimal.duration;
    const double tw = warm.optimal.duration;
    if (std::bit_cast<std::uint64_t>(tc) != std::bit_cast<std::uint64_t>(tw)) {
      failures.add(where, format("durations differ: cold %.17g, persistent %.17g (diff %.3g)", tc,
                                 tw, tw - tc));
    }
    if (cold.optimal.t != warm.optimal.t || cold.optimal.j != warm.optimal.j) ++profiles_differ;
  }
  std::printf(
      "[ %s ] cold vs persistent order: %zu duration mismatches, %zu problems whose phase "
      "arrays differ (informational); cases evaluated: cold %zu, persistent %zu\n",
      name.c_str(), failures.size(), profiles_differ, cold_cases, warm_cases);
  failures.report();
}

TEST(ReferenceSets, Pos1InsideCaseOrderDoesNotChangeDurations) {
  check_order_independence("pos1_inside");
}

TEST(ReferenceSets, Pos1ZeroCaseOrderDoesNotChangeDurations) {
  check_order_independence("pos1_zero");
}

// Beul & Behnke, ICUAS 2017, Fig. 2 (docs/method.md section 8): rest to rest from 0 to 5 with
// vmax = 1, amax = 0.5, jmax = 1 has switching times 0.5, 1.5, 0.5, 2.5, 0.5, 1.5, 0.5 s.
void check_fig2(double direction) {
  AxisProblem problem;
  problem.start = {0.0, 0.0, 0.0};
  problem.target = {5.0 * direction, 0.0, 0.0};
  problem.limits = {1.0, -1.0, 0.5, -0.5, 1.0};
  SCOPED_TRACE(describe_axis(problem.start, problem.target, problem.limits));
  AxisSolution solution;
  const Result result = solve_axis(problem, solution);
  ASSERT_FALSE(is_error(result)) << result_name(result);
  const Profile& p = solution.optimal;
  constexpr std::array<double, kPhases> kTimes{0.5, 1.5, 0.5, 2.5, 0.5, 1.5, 0.5};
  constexpr std::array<double, kPhases> kJerks{1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0};
  for (std::size_t k = 0; k < kPhases; ++k) {
    EXPECT_NEAR(p.t[k], kTimes[k], 1e-12) << "phase " << k + 1;
    EXPECT_NEAR(p.j[k], direction * kJerks[k], 1e-12) << "phase " << k + 1;
  }
  EXPECT_NEAR(p.duration, 7.5, 1e-12);
  EXPECT_EQ(p.signs, ControlSigns::UDDU) << control_signs_name(p.signs);
  EXPECT_EQ(p.limits, ReachedLimits::ACC0_ACC1_VEL) << reached_limits_name(p.limits);
  EXPECT_EQ(p.direction, direction > 0 ? Direction::Up : Direction::Down)
      << direction_name(p.direction);
  const VerifyReport report = verify_segments(p, problem.target, problem.limits);
  EXPECT_TRUE(ok(report)) << failures(report) << "\n" << describe(report);
}

TEST(ReferenceSets, BeulBehnkeFig2) { check_fig2(1.0); }

TEST(ReferenceSets, BeulBehnkeFig2Mirrored) { check_fig2(-1.0); }

}  // namespace
}  // namespace otgen::testing
