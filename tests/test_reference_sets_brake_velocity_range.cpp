// Degenerated starts (brake pre-trajectory), the velocity interface and the wide-range edge set
// against the reference sets (Ruckig 0.17.3 durations, tests/data/README.md) and the independent
// verifier:
//
// - pos1_uniform: start and target uniform in the limit box. Reference ok: otgen ok with the
//   reference's duration; reference ErrorInvalidInput (target unreachable): otgen returns an
//   error. About 8% of the starts are degenerated (outside the velocity envelope): their
//   trajectories are verified with Tolerances::allow_start_excess (the only limit excess is
//   the start's own, shrinking until the state is inside; rule in tools/cli/verifier/verifier.hpp).
// - vel1: velocity interface (target v and a only, velocity limits do not apply): every problem
//   ok with the reference's duration, final v and a verified, acceleration and jerk limits kept.
// - edge1: limits over six decades; every problem ok and verified, including the ones where
//   Ruckig failed (long durations).
//
// Duration policy (durations_agree in tools/cli/verifier/verifier.hpp): a duration within
// 1e-9 * max(1, T_ref) of the reference matches; a longer one is a failure; a shorter one is
// accepted only with a verified profile, and printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

constexpr double kDurationConsistency = 1e-12;
constexpr std::size_t kMaxPrinted = 20;

// The test's own classification of a degenerated start, without any slack: v0 or a0 beyond a
// limit, or a velocity limit crossed even with maximum jerk (position interface); for the
// velocity interface only the acceleration limits count.
bool start_outside(const AxisProblem& p) {
  const State& s = p.start;
  const Limits& l = p.limits;
  if (s.a > l.amax || s.a < l.amin) return true;
  if (p.interface == Interface::Velocity) return false;
  if (s.v > l.vmax || s.v < l.vmin) return true;
  const double swing = s.a * s.a / (2 * l.jmax);
  return (s.a > 0.0 && s.v + swing > l.vmax) || (s.a < 0.0 && s.v - swing < l.vmin);
}

struct SetSummary {
  std::size_t problems = 0;
  std::size_t degenerated = 0;  // starts outside the limits (test's classification)
  std::size_t degenerated_ok = 0;
  std::size_t with_brake = 0;  // otgen profiles with a non-zero brake
  std::size_t expected_errors = 0;
  std::size_t compared = 0;
  std::size_t matched = 0;
  std::size_t shorter = 0;
  std::size_t ruckig_failed = 0;
  std::size_t verified = 0;
  double max_deviation = 0.0;
  double max_brake = 0.0;
  long double max_duration = 0.0L;
};

// Solves and checks every problem of a single-axis set (see the file comment).
void check_set(const std::string& name, Interface interface) {
  const ReferenceSet& set = reference_set(name);
  ASSERT_GT(set.size(), 0u);
  const std::string expected_interface = interface == Interface::Velocity ? "velocity" : "position";
  FailureLog failures(name + " vs reference");
  std::vector<std::string> shorter_cases;
  SetSummary sum;
  AxisSolution solution;

  for (std::size_t i = 0; i < set.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& ref = set.results[i];
    const std::string where = name + " " + problem.id + " (" + problem.interface +
                              "): " + describe_axis(problem.axes.at(0));
    ++sum.problems;
    if (problem.axes.size() != 1 || problem.interface != expected_interface) {
      failures.add(where, "not a single-axis " + expected_interface + " problem");
      continue;
    }
    AxisProblem axis;
    axis.start = problem.axes[0].start;
    axis.target = problem.axes[0].target;
    axis.limits = problem.axes[0].limits;
    axis.interface = interface;
    const bool degenerated = start_outside(axis);
    if (degenerated) ++sum.degenerated;

    const Result result = solve_axis(axis, solution);
    if (ref.status == "ErrorInvalidInput") {
      ++sum.expected_errors;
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
                              (degenerated ? " (degenerated start)" : "") + " (reference " +
                              ref.status + ")");
      continue;
    }
    if (degenerated) ++sum.degenerated_ok;

    const Profile& profile = solution.optimal;
    if (profile.start.p != axis.start.p || profile.start.v != axis.start.v ||
        profile.start.a != axis.start.a) {
      failures.add(where, "profile start differs from the problem's start");
    }
    if (profile.brake_duration() > 0.0) ++sum.with_brake;
    if (!degenerated && profile.brake_duration() != 0.0) {
      failures.add(where, format("a brake of %.3g s for a start inside the limits",
                                 profile.brake_duration(), 0.0, 0.0));
    }
    sum.max_brake = std::max(sum.max_brake, profile.brake_duration());

    Tolerances tol;
    tol.allow_start_excess = degenerated;
    if (interface == Interface::Velocity) {
      tol.compare_position = false;
      tol.check_velocity_limits = false;
    }
    const VerifyReport report = verify_segments(profile, axis.target, axis.limits);
    const bool verified = ok(report, tol);
    if (verified) {
      ++sum.verified;
    } else {
      failures.add(where, std::string("profile not verified") +
                              (degenerated ? " (degenerated start)" : "") + ": " +
                              verify::failures(report, tol) + "\n  " + describe(report));
    }
    const double T = profile.duration;
    sum.max_duration = std::max(sum.max_duration, report.duration);
    const double segment_sum = static_cast<double>(report.duration);
    if (!(std::fabs(T - segment_sum) <= kDurationConsistency * std::max(1.0, T))) {
      failures.add(where, format("profile.duration %.17g but brake and phases sum to %.17g "
                                 "(diff %.3g)",
                                 T, segment_sum, T - segment_sum));
    }

    if (!ref_ok) continue;
    ++sum.compared;
    const double diff = T - ref.duration;
    if (durations_agree(T, ref.duration)) {
      ++sum.matched;
      sum.max_deviation = std::max(sum.max_deviation, duration_disagreement(T, ref.duration));
    } else if (diff < 0.0) {
      ++sum.shorter;
      shorter_cases.push_back(
          where +
          format(": otgen %.17g, reference %.17g, shorter by %.3g", T, ref.duration, -diff) +
          (verified ? " (verified)" : " (NOT verified)"));
      if (!verified) {
        failures.add(where, format("shorter than the reference (%.17g < %.17g, by %.3g) and not "
                                   "verified",
                                   T, ref.duration, -diff));
      }
    } else {
      failures.add(where, format("duration %.17g, reference %.17g (longer by %.3g)%s", T,
                                 ref.duration, diff) +
                              (degenerated ? " (degenerated start)" : ""));
    }
  }

  std::printf(
      "[ %s ] %zu problems: %zu degenerated starts (%zu solved, %zu profiles with a brake, "
      "longest brake %.3g s), %zu expected errors, %zu compared, %zu matched (max rel. "
      "deviation %.3g), %zu shorter, %zu Ruckig failures, %zu verified, longest %.6Lg s\n",
      name.c_str(), sum.problems, sum.degenerated, sum.degenerated_ok, sum.with_brake,
      sum.max_brake, sum.expected_errors, sum.compared, sum.matched, sum.max_deviation, sum.shorter,
      sum.ruckig_failed, sum.verified, sum.max_duration);
  for (std::size_t i = 0; i < shorter_cases.size() && i < kMaxPrinted; ++i) {
    std::printf("[ %s ] shorter than Ruckig: %s\n", name.c_str(), shorter_cases[i].c_str());
  }
  failures.report();
}

TEST(ReferenceSetsBrakeVelocityRange, Pos1UniformMatchesRuckigAndVerifies) {
  check_set("pos1_uniform", Interface::Position);
}

TEST(ReferenceSetsBrakeVelocityRange, Vel1MatchesRuckigAndVerifies) {
  check_set("vel1", Interface::Velocity);
}

TEST(ReferenceSetsBrakeVelocityRange, Edge1AllSolvedAndVerified) {
  check_set("edge1", Interface::Position);
}

}  // namespace
}  // namespace otgen::testing
