// Moving targets (target_motion.hpp, interception.hpp), checked independently: every axis
// meets its target's state at the time the trajectory says (the independent verifier), the
// limits hold in the absolute frame, and no earlier time works: a scan of the times below the
// answer, kScanPoints evenly spaced and kScanNearEnd geometrically approaching it, finds no
// time at which every synchronized axis has a fixed-duration profile (solve_fixed_duration)
// that the verifier accepts. A feasible stretch of times earlier than the answer and longer
// than T / kScanPoints would be seen; the earliest T sits where the axes' own minimum
// durations toward the moving target cross T, and the approach to it is what the near-end
// points probe. OTGEN_LONG_TESTS=1 runs a hundred times as many problems.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "otgen/otgen.hpp"
#include "support/sync_property.hpp"
#include "verifier/verifier.hpp"

namespace otgen {
namespace {

using testing::sync_property::Rng;

constexpr int kScanPoints = 200;
// Synchronized profiles last the common duration to this, relative (tolerances.hpp).
constexpr double kSynchronizationRounding = 1e-10;
constexpr int kScanNearEnd = 16;

std::size_t problem_count(std::size_t default_count) {
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
  if (long_tests && std::string(long_tests) == "1") return 100 * default_count;
#ifdef OTGEN_SANITIZED_BUILD
  return default_count / 4;
#else
  return default_count;
#endif
}

enum class Motion { ConstantVelocity, Accelerating };

using Input = InputParameter<kDynamicDOFs>;

// Limits as in the closed loops; a start inside them; a target moving within them.
std::unique_ptr<Input> random_interception(Rng& rng, std::size_t axes, Motion motion,
                                           Synchronization sync) {
  auto input = std::make_unique<Input>(axes);
  input->synchronization = sync;
  for (std::size_t k = 0; k < axes; ++k) {
    Limits& l = input->limits[k];
    l.vmax = rng.log_uniform(0.2, 5.0);
    l.vmin = -(rng.chance(0.5) ? l.vmax : rng.log_uniform(0.2, 5.0));
    l.amax = rng.log_uniform(0.2, 5.0);
    l.amin = -(rng.chance(0.5) ? l.amax : rng.log_uniform(0.2, 5.0));
    l.jmax = rng.log_uniform(0.5, 50.0);
    input->current[k] = {rng.uniform(-5, 5), rng.uniform(0.8 * l.vmin, 0.8 * l.vmax),
                         rng.uniform(0.5 * l.amin, 0.5 * l.amax)};
    // Keep the start within the velocity envelope (no brake needed).
    State& s = input->current[k];
    s.a = std::clamp(s.a, -std::sqrt(2 * l.jmax * (s.v - l.vmin) * 0.9),
                     std::sqrt(2 * l.jmax * (l.vmax - s.v) * 0.9));
    State& t = input->target[k];
    t = {rng.uniform(-5, 5), rng.uniform(0.7 * l.vmin, 0.7 * l.vmax), 0.0};
    if (motion == Motion::Accelerating) {
      // Mostly against its velocity, so that it stays within the limits a while.
      t.a = rng.log_uniform(0.01, 0.3) * (rng.chance(0.5) ? l.amax : l.amin);
      if (rng.chance(0.7) && t.a * t.v > 0) t.v = -t.v;
      t.v = std::clamp(t.v, 0.7 * l.vmin, 0.7 * l.vmax);
    }
    input->target_motion[k] = TargetMotion::Moving;
  }
  return input;
}

std::string describe_input(const Input& in) {
  std::string s = std::string("sync ") + synchronization_name(in.synchronization) + "\n";
  char line[512];
  for (std::size_t k = 0; k < in.size(); ++k) {
    const State &c = in.current[k], &t = in.target[k];
    const Limits& l = in.limits[k];
    std::snprintf(line, sizeof line,
                  "  axis %zu: start %.17g %.17g %.17g  target %.17g %.17g %.17g  "
                  "limits %.17g %.17g %.17g %.17g %.17g\n",
                  k, c.p, c.v, c.a, t.p, t.v, t.a, l.vmax, l.vmin, l.amax, l.amin, l.jmax);
    s += line;
  }
  return s;
}

AxisProblem problem_toward(const Input& in, std::size_t k, double t) {
  return {in.current[k], target_state_at(in.target[k], t), in.limits[k], in.interface[k]};
}

// Empty when axis k's profile meets its target's state at its end within the limits.
std::string check_meets(const Input& in, std::size_t k, const Profile& profile, double at) {
  const AxisProblem problem = problem_toward(in, k, at);
  const verify::VerifyReport report = verify::verify_profile(problem, profile);
  const verify::Tolerances tol = verify::tolerances_for(problem);
  if (verify::ok(report, tol)) return "";
  return "axis " + std::to_string(k) + ": " + verify::failures(report, tol);
}

// Whether the axes in `axes` all have verified fixed-duration profiles to their targets'
// states at t.
bool all_meet_at(const Input& in, const std::vector<std::size_t>& axes, double t) {
  for (std::size_t k : axes) {
    const AxisProblem problem = problem_toward(in, k, t);
    Profile p;
    if (is_error(solve_fixed_duration(problem, t, p))) return false;
    if (!check_meets(in, k, p, t).empty()) return false;
  }
  return true;
}

// An earlier time than `answer` at which the axes could all meet their targets, or -1.
double earlier_time(const Input& in, const std::vector<std::size_t>& axes, double answer) {
  for (int i = 1; i < kScanPoints; ++i) {
    const double t = answer * i / kScanPoints;
    if (all_meet_at(in, axes, t)) return t;
  }
  for (int i = 1; i <= kScanNearEnd; ++i) {
    const double t = answer * (1 - std::ldexp(1.0, -4 - i));
    if (all_meet_at(in, axes, t)) return t;
  }
  return -1.0;
}

// Empty when no time up to the end of the targets' velocity windows lets the axes meet them
// (all together when synchronized, else some axis alone).
std::string check_not_interceptable(const Input& in) {
  const bool together = in.synchronization != Synchronization::None;
  double common_end = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> all;
  bool some_axis_cannot = false;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const double end = target_velocity_window(in.target[k], in.limits[k]).end;
    common_end = std::min(common_end, end);
    all.push_back(k);
    if (!together && earlier_time(in, {k}, end) < 0 && !all_meet_at(in, {k}, end)) {
      some_axis_cannot = true;
    }
  }
  if (!together) return some_axis_cannot ? "" : "every axis alone can meet its target";
  const double t = earlier_time(in, all, common_end);
  if (t >= 0)
    return "not interceptable, yet the axes can all meet their targets at " + std::to_string(t);
  return "";
}

struct Counts {
  std::size_t solved = 0, failures = 0, not_interceptable = 0;
};

void run(std::size_t axes, Motion motion, Synchronization sync, std::size_t count,
         std::uint64_t seed) {
  Counts counts;
  Generator<kDynamicDOFs> generator(0.001);
  Trajectory<kDynamicDOFs> trajectory;
  for (std::size_t i = 0; i < count; ++i) {
    Rng rng(seed * 1000003 + i);
    const auto input = random_interception(rng, axes, motion, sync);
    const Result r = generator.calculate(*input, trajectory);
    std::string failure;
    if (r == Result::ErrorTargetNotInterceptable) {
      ++counts.not_interceptable;
      failure = check_not_interceptable(*input);
    } else if (is_error(r)) {
      failure = std::string("calculate: ") + result_name(r);
    } else {
      ++counts.solved;
      const bool independent = trajectory.synchronization_applied() == Synchronization::None;
      std::vector<std::size_t> group;
      for (std::size_t k = 0; k < axes && failure.empty(); ++k) {
        const Profile& p = trajectory.profile(k);
        // Synchronized axes meet their targets' states at the common end (an axis' profile may
        // end earlier by the synchronization's rounding, then moves on with the target).
        failure = check_meets(*input, k, p, independent ? p.duration : trajectory.duration());
        if (!failure.empty()) break;
        if (independent) {
          const double t = earlier_time(*input, {k}, p.duration);
          if (t >= 0)
            failure = "axis " + std::to_string(k) + " could meet it at " + std::to_string(t);
        } else {
          group.push_back(k);
          if (!(std::fabs(p.duration - trajectory.duration()) <=
                kSynchronizationRounding * trajectory.duration())) {
            char text[160];
            std::snprintf(text, sizeof text, "axis %zu ends at %.17g, the trajectory at %.17g (%s)",
                          k, p.duration, trajectory.duration(),
                          synchronization_name(trajectory.synchronization_applied()));
            failure = text;
          }
        }
      }
      if (failure.empty() && !independent &&
          trajectory.synchronization_applied() == Synchronization::Time) {
        const double t = earlier_time(*input, group, trajectory.duration());
        if (t >= 0) failure = "the axes could all meet their targets at " + std::to_string(t);
      }
    }
    if (!failure.empty() && ++counts.failures <= 5) {
      ADD_FAILURE() << "problem " << i << ": " << failure << "\n" << describe_input(*input);
    }
  }
  std::printf("%zu axes, %s, %s: %zu problems, %zu solved, %zu not interceptable, %zu failed\n",
              axes, motion == Motion::Accelerating ? "accelerating" : "constant velocity",
              synchronization_name(sync), count, counts.solved, counts.not_interceptable,
              counts.failures);
  EXPECT_EQ(counts.failures, 0u);
}

TEST(Interception, ConstantVelocityOneAxis) {
  run(1, Motion::ConstantVelocity, Synchronization::None, problem_count(200), 1);
}
TEST(Interception, ConstantVelocityTimeSynchronized) {
  for (std::size_t axes : {2, 3, 7}) {
    run(axes, Motion::ConstantVelocity, Synchronization::Time, problem_count(40), 2 + axes);
  }
}
TEST(Interception, ConstantVelocityIndependentAxes) {
  run(3, Motion::ConstantVelocity, Synchronization::None, problem_count(60), 3);
}
TEST(Interception, AcceleratingOneAxis) {
  run(1, Motion::Accelerating, Synchronization::None, problem_count(200), 4);
}
TEST(Interception, AcceleratingTimeSynchronized) {
  for (std::size_t axes : {2, 3, 7}) {
    run(axes, Motion::Accelerating, Synchronization::Time, problem_count(40), 5 + axes);
  }
}

// Phase synchronization in the target frame: a straight line relative to the targets (its
// duration is not the earliest interception, so only the meeting and the limits are checked).
TEST(Interception, PhaseSynchronized) {
  run(3, Motion::ConstantVelocity, Synchronization::Phase, problem_count(40), 20);
  run(3, Motion::Accelerating, Synchronization::Phase, problem_count(40), 21);
}

}  // namespace
}  // namespace otgen
