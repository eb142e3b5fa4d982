// Degenerated starts (brake pre-trajectory), the velocity interface and the wide-range edge set
// against the reference sets (Ruckig 0.17.3 durations, tests/data/README.md) and the independent
// verifier:
//
// - pos1_uniform: start and target uniform in the limit box. Reference ok: otgen ok with the
//   reference's duration; reference ErrorInvalidInput (target unreachable): otgen returns an
//   error. About 8% of the starts are degenerated (outside the velocity envelope): their
//   trajectories are verified with Tolerances::allow_start_excess (the only limit excess is
//   the start's own, shrinking until the state is inside; rule in support/verifier.hpp).
// - vel1: velocity interface (target v and a only, velocity limits do not apply): every problem
//   ok with the reference's duration, final v and a verified, acceleration and jerk limits kept.
// - edge1: limits over six decades; every problem ok and verified, including the ones where
//   Ruckig failed (long durations).
//
// Duration policy (as in test_reference_sets.cpp and tests/data/README.md): a duration within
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
#include "support/verifier.hpp"

namespace otgen::testing {
namespace {

constexpr double kDurationTolerance = 1e-9;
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
                              testing::failures(report, tol) + "\n  " + describe(report));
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
    if (std::fabs(diff) <= kDurationTolerance * std::max(1.0, ref.duration)) {
      ++sum.matched;
      sum.max_deviation =
          std::max(sum.max_deviation, std::fabs(diff) / std::max(1.0, ref.duration));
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

TEST(Issue4ReferenceSets, Pos1UniformMatchesRuckigAndVerifies) {
  check_set("pos1_uniform", Interface::Position);
}

TEST(Issue4ReferenceSets, Vel1MatchesRuckigAndVerifies) { check_set("vel1", Interface::Velocity); }

TEST(Issue4ReferenceSets, Edge1AllSolvedAndVerified) { check_set("edge1", Interface::Position); }

// The verifier's degenerated-start rule itself, on hand-built trajectories.
// Limits: |v| <= 1, |a| <= 1, |j| <= 1.
constexpr Limits kUnit{1.0, -1.0, 1.0, -1.0, 1.0};

VerifyReport run(const State& start, const std::vector<Segment>& segs, const Limits& limits,
                 bool* ends_ok = nullptr) {
  // The target is the trajectory's own end state: only the limit checks matter here.
  const VerifyReport first = verify_segments(start, start, limits, segs.data(), segs.size());
  const State end{static_cast<double>(first.final_p), static_cast<double>(first.final_v),
                  static_cast<double>(first.final_a)};
  const VerifyReport r = verify_segments(start, end, limits, segs.data(), segs.size());
  if (ends_ok) *ends_ok = r.scaled_error_p <= 1e-15 && r.scaled_error_v <= 1e-15;
  return r;
}

Tolerances allow() {
  Tolerances tol;
  tol.allow_start_excess = true;
  return tol;
}

TEST(VerifierStartExcess, BrakeFromAboveVmaxIsAccepted) {
  // v0 = 1.5 > vmax: jerk -1 for 1 s brings a to amin = -1 and v exactly back to 1; then
  // jerk +1 for 1 s to a = 0, v = 0.5.
  const State start{0.0, 1.5, 0.0};
  const std::vector<Segment> segs{{1.0, -1.0}, {1.0, 1.0}};
  bool ends_ok = false;
  const VerifyReport r = run(start, segs, kUnit, &ends_ok);
  ASSERT_TRUE(ends_ok);
  EXPECT_FALSE(ok(r)) << "the start's excess is a violation without the option";
  EXPECT_NEAR(r.start_violation, 0.5, 1e-15);
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  ASSERT_EQ(r.checkpoints.size(), 3u);
  EXPECT_NEAR(r.checkpoints[0].committed[0], 0.5, 1e-15);
  EXPECT_NEAR(r.checkpoints[1].committed[0], 0.0, 1e-15);
}

TEST(VerifierStartExcess, UnavoidableOvershootIsAccepted) {
  // v0 = 0.9 inside, but a0 = 0.8 commits the velocity to 0.9 + 0.32 = 1.22 > vmax. Jerk -1
  // until v is back at vmax: 0.9 + 0.8 t - t^2/2 = 1, t = 0.8 + sqrt(0.44); then a = 0.8 - t
  // (about -0.66) is ramped back to zero.
  const double t1 = 0.8 + std::sqrt(0.44);
  const State start{0.0, 0.9, 0.8};
  const std::vector<Segment> segs{{t1, -1.0}, {t1 - 0.8, 1.0}};
  const VerifyReport r = run(start, segs, kUnit);
  EXPECT_EQ(r.start_violation, 0.0);  // the start itself is inside
  EXPECT_FALSE(ok(r));                // the overshoot to 1.22 is a violation without the option
  EXPECT_NEAR(r.limit_violation, 0.22, 1e-14);
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  EXPECT_NEAR(r.checkpoints[0].committed[0], 0.22, 1e-15);
  EXPECT_EQ(r.checkpoints[0].excess[0], 0.0);
  // Braking later than possible: 0.1 s at constant acceleration first raises the committed
  // velocity (0.9 + 0.08 + 0.32 = 1.3): rejected.
  const std::vector<Segment> late{{0.1, 0.0}, {t1, -1.0}, {0.5, 1.0}};
  const VerifyReport l = run(start, late, kUnit);
  EXPECT_FALSE(ok(l, allow())) << describe(l);
  EXPECT_NE(failures(l, allow()).find("grows"), std::string::npos) << failures(l, allow());
  // Braking with less than maximum jerk also overshoots more: rejected.
  const std::vector<Segment> soft{{2.0, -0.5}, {2.0, 0.5}};
  EXPECT_FALSE(ok(run(start, soft, {1.0, -1.0, 1.0, -1.0, 1.0}), allow()));
}

TEST(VerifierStartExcess, GrowingOrReturningExcessIsRejected) {
  const State start{0.0, 1.5, 0.0};
  // Accelerating first: the excess grows.
  const VerifyReport up = run(start, {{0.1, 1.0}, {1.1, -1.0}, {1.0, 1.0}}, kUnit);
  EXPECT_FALSE(ok(up, allow())) << describe(up);
  EXPECT_NE(failures(up, allow()).find("grows"), std::string::npos) << failures(up, allow());
  // Back inside at (v, a) = (1, -1), then out again: jerk +1 for 2 s gives (1, 1) and 0.5 s of
  // constant acceleration 1 reaches v = 1.5.
  const VerifyReport again = run(start, {{1.0, -1.0}, {2.0, 1.0}, {0.5, 0.0}}, kUnit);
  EXPECT_FALSE(ok(again, allow())) << describe(again);
  EXPECT_NE(failures(again, allow()).find("after the state was inside"), std::string::npos)
      << failures(again, allow());
  // Jerk beyond the limit is never accepted.
  const VerifyReport jerk = run(start, {{0.5, -2.0}, {0.5, 2.0}}, kUnit);
  EXPECT_FALSE(ok(jerk, allow()));
}

TEST(VerifierStartExcess, AccelerationAboveAmaxShrinks) {
  // a0 = 1.5 > amax and v0 = -0.5: jerk -1 for 0.5 s to amax, then on to a = 0 where v
  // peaks at -0.5 + 1.125 = 0.625 < vmax.
  const State start{0.0, -0.5, 1.5};
  const VerifyReport r = run(start, {{0.5, -1.0}, {1.0, -1.0}}, kUnit);
  EXPECT_FALSE(ok(r));
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  // Holding the acceleration above amax for 0.5 s commits the velocity to 0.25 + 1.125 > vmax:
  // an excess that the start did not have (the start was inside vmax), so the velocity
  // limit is judged by the ordinary rule, and v does exceed it.
  const VerifyReport hold = run(start, {{0.5, 0.0}, {1.5, -1.0}}, kUnit);
  EXPECT_FALSE(ok(hold, allow())) << describe(hold);
  EXPECT_NE(failures(hold, allow()).find("vmax exceeded"), std::string::npos)
      << failures(hold, allow());
}

TEST(VerifierStartExcess, InsideStartIsTheOrdinaryCheck) {
  // A start inside: the option changes nothing.
  const State start{0.0, 0.0, 0.0};
  const VerifyReport good = run(start, {{1.0, 1.0}, {1.0, -1.0}}, kUnit);
  EXPECT_TRUE(ok(good));
  EXPECT_TRUE(ok(good, allow()));
  const VerifyReport bad = run(start, {{1.0, 1.0}, {1.0, 0.0}, {1.0, -1.0}}, kUnit);  // v = 2
  EXPECT_FALSE(ok(bad));
  EXPECT_FALSE(ok(bad, allow()));
}

TEST(VerifierVelocityInterface, PositionAndVelocityLimitsIgnored) {
  // 0 -> v = 2 (beyond vmax = 1) in 2 + 2 s with a <= 1: fine for the velocity interface.
  const std::vector<Segment> segs{{1.0, 1.0}, {1.0, 0.0}, {1.0, -1.0}};
  const State start{0.0, 0.0, 0.0};
  const State target{123.0, 2.0, 0.0};  // position not reached, and irrelevant
  const VerifyReport r = verify_segments(start, target, kUnit, segs.data(), segs.size());
  Tolerances vel;
  vel.compare_position = false;
  vel.check_velocity_limits = false;
  EXPECT_TRUE(ok(r, vel)) << failures(r, vel) << "\n" << describe(r);
  EXPECT_FALSE(ok(r));
  // The acceleration limit still applies, and so does the final velocity.
  const std::vector<Segment> hard{{1.5, 1.0}, {1.5, -1.0}};
  const State target2{0.0, 2.25, 0.0};
  const VerifyReport h = verify_segments(start, target2, kUnit, hard.data(), hard.size());
  EXPECT_FALSE(ok(h, vel)) << describe(h);
  EXPECT_NE(failures(h, vel).find("amax"), std::string::npos) << failures(h, vel);
  const State wrong_v{0.0, 2.1, 0.0};
  EXPECT_FALSE(ok(verify_segments(start, wrong_v, kUnit, segs.data(), segs.size()), vel));
}

TEST(VerifierProfile, BrakeSegmentsComeFirst) {
  // Brake 1 s at jerk -1 from v0 = 1.5 (back to v = 1, a = -1), then phase 1: jerk +1 for 1 s.
  Profile p;
  p.start = {0.0, 1.5, 0.0};
  p.brake_t = {1.0, 0.0};
  p.brake_j = {-1.0, 0.0};
  p.t[0] = 1.0;
  p.j[0] = 1.0;
  const std::vector<Segment> segs{{1.0, -1.0}, {1.0, 1.0}};
  const VerifyReport direct = run(p.start, segs, kUnit);
  const State end{static_cast<double>(direct.final_p), static_cast<double>(direct.final_v),
                  static_cast<double>(direct.final_a)};
  const VerifyReport r = verify_segments(p, end, kUnit);
  EXPECT_EQ(r.segments, kBrakePhases + kPhases);
  EXPECT_EQ(r.duration, 2.0L);
  EXPECT_TRUE(ok(r, allow())) << failures(r, allow()) << "\n" << describe(r);
  EXPECT_EQ(r.final_p, direct.final_p);
  EXPECT_EQ(r.final_v, direct.final_v);
}

}  // namespace
}  // namespace otgen::testing
