// Moving targets: the target frame against the absolute frame, zero motion against a fixed
// target, the errors of targets that cannot be met, and the online loop that re-predicts the
// target every cycle.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

#include "otgen/interception.hpp"
#include "otgen/otgen.hpp"
#include "support/sync_property.hpp"

namespace otgen {
namespace {

using testing::sync_property::Rng;

Limits random_limits(Rng& rng) {
  Limits l;
  l.vmax = rng.log_uniform(0.2, 5.0);
  l.vmin = -rng.log_uniform(0.2, 5.0);
  l.amax = rng.log_uniform(0.2, 5.0);
  l.amin = -rng.log_uniform(0.2, 5.0);
  l.jmax = rng.log_uniform(0.5, 50.0);
  return l;
}

// A start inside the limits (and the velocity envelope), a target moving at constant velocity.
AxisProblem random_moving(Rng& rng) {
  AxisProblem p;
  p.limits = random_limits(rng);
  const Limits& l = p.limits;
  p.start = {rng.uniform(-5, 5), rng.uniform(0.6 * l.vmin, 0.6 * l.vmax), 0.0};
  p.start.a = rng.uniform(0.0, 0.5) * (rng.chance(0.5) ? std::sqrt(l.jmax * (l.vmax - p.start.v))
                                                       : -std::sqrt(l.jmax * (p.start.v - l.vmin)));
  p.start.a = std::clamp(p.start.a, 0.5 * l.amin, 0.5 * l.amax);
  p.target = {rng.uniform(-5, 5), rng.uniform(0.7 * l.vmin, 0.7 * l.vmax), 0.0};
  return p;
}

// For a target of constant velocity the target frame is exact: the search in the absolute
// frame (over the fixed-duration solutions, from T = 0) must find the same earliest T.
TEST(InterceptionFrames, AbsoluteFrameSearchEqualsTargetFrame) {
  std::size_t compared = 0, searched_later = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    Rng rng(77 + 1000003 * i);
    const AxisProblem absolute = random_moving(rng);
    InputParameter<1> input;
    input.current[0] = absolute.start;
    input.target[0] = absolute.target;
    input.limits[0] = absolute.limits;
    input.target_motion[0] = TargetMotion::Moving;
    Generator<1> generator(0.001);
    Trajectory<1> in_target_frame;
    ASSERT_EQ(generator.calculate(input, in_target_frame), Result::Working) << i;
    const double t_frame = in_target_frame.duration();

    std::array<AxisSolution, 1> solutions;
    std::array<Profile, 1> profiles;
    std::array<double, 1> min_durations{};
    const std::array<bool, 1> enabled{true}, moving{true};
    const SynchronizationAxes axes{
        std::span(&absolute, 1), enabled, solutions, {}, profiles, min_durations};
    double t_search = 0.0;
    const Result r = intercept_by_search(axes, moving, 0.0, 1e3 * (1 + t_frame), {}, t_search);
    ASSERT_FALSE(is_error(r)) << std::setprecision(17) << i << ": " << result_name(r) << " from "
                              << absolute.start.p << ' ' << absolute.start.v << ' '
                              << absolute.start.a << " to " << absolute.target.p << ' '
                              << absolute.target.v << " limits " << absolute.limits.vmax << ' '
                              << absolute.limits.vmin << ' ' << absolute.limits.amax << ' '
                              << absolute.limits.amin << ' ' << absolute.limits.jmax
                              << " (target frame: " << t_frame << " s)";
    ++compared;
    // The search may step over a feasible stretch shorter than its step (never report an
    // infeasible one): later is possible in principle, earlier is an error of either method.
    EXPECT_GE(t_search, t_frame * (1 - 1e-9)) << i;
    if (t_search > t_frame * (1 + 1e-9)) ++searched_later;
  }
  std::printf("%zu compared, the absolute-frame search later in %zu\n", compared, searched_later);
  EXPECT_EQ(searched_later, 0u);
}

// A moving target with zero velocity and acceleration is a fixed target at rest: the target
// frame gives today's fixed-target durations (the frame only translates the positions).
TEST(InterceptionFrames, ZeroMotionIsTheFixedTarget) {
  for (std::uint64_t i = 0; i < 400; ++i) {
    Rng rng(991 + 1000003 * i);
    InputParameter<3> input;
    input.synchronization = i % 2 ? Synchronization::Time : Synchronization::None;
    for (std::size_t k = 0; k < 3; ++k) {
      const AxisProblem p = random_moving(rng);
      input.current[k] = p.start;
      input.target[k] = {p.target.p, 0.0, 0.0};
      input.limits[k] = p.limits;
    }
    Generator<3> generator(0.001);
    Trajectory<3> fixed, moving;
    ASSERT_EQ(generator.calculate(input, fixed), Result::Working);
    input.target_motion.fill(TargetMotion::Moving);
    ASSERT_EQ(generator.calculate(input, moving), Result::Working);
    EXPECT_EQ(moving.duration(), fixed.duration()) << i;
    for (std::size_t k = 0; k < 3; ++k) {
      const State a = fixed.profile(k).final_state(), b = moving.profile(k).final_state();
      EXPECT_NEAR(a.p, b.p, 1e-12 * (1 + std::fabs(a.p))) << i;
      EXPECT_EQ(moving.profile(k).t, fixed.profile(k).t) << i;
    }
  }
}

// The velocity interface: a target velocity that ramps on (a moving target's velocity and
// acceleration, the position free) is met in its velocity and acceleration at T, and no
// earlier (a scan of fixed-duration profiles toward its state at earlier times).
TEST(InterceptionFrames, VelocityInterfaceMeetsARampingVelocity) {
  for (std::uint64_t i = 0; i < 200; ++i) {
    Rng rng(313 + 1000003 * i);
    InputParameter<1> input;
    input.interface[0] = Interface::Velocity;
    const Limits l = random_limits(rng);
    input.limits[0] = {Limits::kUnset, Limits::kUnset, l.amax, l.amin, l.jmax};
    input.current[0] = {0.0, rng.uniform(-2, 2), rng.uniform(0.5 * l.amin, 0.5 * l.amax)};
    input.target[0] = {0.0, rng.uniform(-2, 2), rng.uniform(0.5 * l.amin, 0.5 * l.amax)};
    input.target_motion[0] = TargetMotion::Moving;
    Generator<1> generator(0.001);
    Trajectory<1> t;
    ASSERT_EQ(generator.calculate(input, t), Result::Working) << i;
    const double at = t.duration();
    const State want = target_state_at(input.target[0], at);
    const State got = t.profile(0).final_state();
    EXPECT_NEAR(got.v, want.v, 1e-9 * (1 + std::fabs(want.v))) << i;
    EXPECT_NEAR(got.a, want.a, 1e-9 * (1 + std::fabs(want.a))) << i;
    // No earlier time: 200 evenly spaced below T, none with a fixed-duration profile that
    // ends in the target's velocity and acceleration then.
    for (int s = 1; s < 200; ++s) {
      const double earlier = at * s / 200;
      AxisProblem fixed{input.current[0], target_state_at(input.target[0], earlier),
                        input.limits[0], Interface::Velocity};
      fixed.limits.vmax = kMaxMagnitude;
      fixed.limits.vmin = -kMaxMagnitude;
      Profile p;
      if (is_error(solve_fixed_duration(fixed, earlier, p))) continue;
      const State end = p.final_state();
      EXPECT_FALSE(std::fabs(end.v - fixed.target.v) <= 1e-9 * (1 + std::fabs(fixed.target.v)) &&
                   std::fabs(end.a - fixed.target.a) <= 1e-9 * (1 + std::fabs(fixed.target.a)))
          << i << ": met at " << earlier << " before " << at;
    }
  }
}

TEST(InterceptionFrames, TargetsThatCannotBeMet) {
  InputParameter<1> input;
  input.limits[0] = {1.0, -1.0, 1.0, -1.0, 1.0};
  input.target_motion[0] = TargetMotion::Moving;
  Generator<1> generator(0.001);
  Trajectory<1> t;
  // Faster than the axis may move, or exactly as fast (it can never catch up from behind).
  input.target[0] = {5.0, 1.5, 0.0};
  EXPECT_EQ(generator.calculate(input, t), Result::ErrorTargetBeyondLimits);
  input.target[0] = {5.0, 1.0, 0.0};
  EXPECT_EQ(generator.calculate(input, t), Result::ErrorTargetBeyondLimits);
  // Accelerating harder than the axis can.
  input.target[0] = {5.0, 0.0, 1.2};
  EXPECT_EQ(generator.calculate(input, t), Result::ErrorTargetBeyondLimits);
  // Already beyond the velocity limit and accelerating away.
  input.target[0] = {5.0, 1.5, 0.1};
  EXPECT_EQ(generator.calculate(input, t), Result::ErrorTargetBeyondLimits);
  // Accelerating away: at 0.5 m/s^2 from 0.9 m/s it leaves the limit at 0.2 s, 5 m ahead.
  input.target[0] = {5.0, 0.9, 0.5};
  EXPECT_EQ(generator.calculate(input, t), Result::ErrorTargetNotInterceptable);
  // The same acceleration from -0.2 m/s keeps the target within the limits for 2.4 s: met.
  input.target[0] = {0.05, -0.2, 0.5};
  EXPECT_EQ(generator.calculate(input, t), Result::Working);
  // A non-finite target motion.
  input.target[0] = {5.0, NAN, 0.0};
  EXPECT_EQ(generator.calculate(input, t), Result::ErrorNonFiniteInput);
}

std::string describe(const InputParameter<3>& in, std::size_t n) {
  std::ostringstream out;
  out << std::setprecision(17) << synchronization_name(in.synchronization) << '\n';
  for (std::size_t k = 0; k < n; ++k) {
    const State &c = in.current[k], &t = in.target[k];
    const Limits& l = in.limits[k];
    out << c.p << ' ' << c.v << ' ' << c.a << ' ' << t.p << ' ' << t.v << ' ' << t.a << ' '
        << l.vmax << ' ' << l.vmin << ' ' << l.amax << ' ' << l.amin << ' ' << l.jmax << '\n';
  }
  return out.str();
}

// The online loop: the target re-predicted every cycle (its new state given as the target),
// the commanded state fed back. Every cycle plans anew; the axes arrive when the first plan
// said (Bellman in the target frame, to a cycle) and then move with the target, without error.
// 200 loops (OTGEN_LONG_TESTS=1: 2000, about 18 minutes on a loaded 2-core machine).
TEST(InterceptionFrames, OnlineLoopConverges) {
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
  const std::uint64_t count = long_tests && std::string(long_tests) == "1" ? 2000 : 200;
  std::size_t loops = 0, late = 0, unfinished = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    Rng rng(4242 + 1000003 * i);
    const std::size_t n = 1 + i % 3;
    auto input = std::make_unique<InputParameter<3>>();
    input->synchronization = i % 2 ? Synchronization::Time : Synchronization::None;
    for (std::size_t k = 0; k < n; ++k) {
      const AxisProblem p = random_moving(rng);
      input->current[k] = p.start;
      input->target[k] = p.target;
      if (i % 4 == 3) {
        input->target[k].a = 0.05 * p.limits.amax;
        input->target[k].v = -0.3 * p.limits.vmax;
      }
      input->limits[k] = p.limits;
      input->target_motion[k] = TargetMotion::Moving;
    }
    for (std::size_t k = n; k < 3; ++k) input->enabled[k] = false;
    const double cycle = 0.001;
    Generator<3> generator(cycle);
    auto output = std::make_unique<OutputParameter<3>>();
    Result r = generator.update(*input, *output);
    if (r == Result::ErrorTargetNotInterceptable) continue;
    ASSERT_FALSE(is_error(r)) << i << ": " << result_name(r);
    ++loops;
    const double planned = output->trajectory.duration();
    const std::size_t arrival = static_cast<std::size_t>(std::ceil(planned / cycle));
    std::size_t finished_at = 0;
    for (std::size_t c = 1; c < arrival + 400; ++c) {
      output->pass_to_input(*input);
      bool target_left = false;
      for (std::size_t k = 0; k < n; ++k) {
        input->target[k] = target_state_at(input->target[k], cycle);
        target_left =
            target_left || target_velocity_window(input->target[k], input->limits[k]).empty();
      }
      // An accelerating target leaves the velocity limits at last: no axis can follow it.
      if (target_left && finished_at != 0) break;
      r = generator.update(*input, *output);
      EXPECT_FALSE(is_error(r)) << i << " cycle " << c << ": " << result_name(r) << " (finished at "
                                << finished_at << ", planned " << planned << " s, window end "
                                << target_velocity_window(input->target[0], input->limits[0]).end
                                << " s)\n"
                                << describe(*input, n);
      if (is_error(r)) break;
      if (r == Result::Finished && finished_at == 0) finished_at = c + 1;
      if (finished_at != 0 && c > finished_at) {
        // On the target: its state one cycle ahead.
        for (std::size_t k = 0; k < n; ++k) {
          const State want = target_state_at(input->target[k], cycle);
          const State& got = output->new_state[k];
          const double scale = 1 + std::fabs(want.p);
          ASSERT_NEAR(got.p, want.p, 1e-9 * scale) << i << " cycle " << c << " axis " << k;
          ASSERT_NEAR(got.v, want.v, 1e-9 * (1 + std::fabs(want.v))) << i << " cycle " << c;
          ASSERT_NEAR(got.a, want.a, 1e-9 * (1 + std::fabs(want.a))) << i << " cycle " << c;
        }
      }
    }
    if (is_error(r)) continue;  // (failed above)
    if (finished_at == 0) ++unfinished;
    EXPECT_NE(finished_at, 0u) << i << ": never finished (planned " << planned << " s)";
    if (finished_at > arrival + 1) ++late;
  }
  std::printf("%zu online loops, %zu unfinished, %zu finished later than the first plan said\n",
              loops, unfinished, late);
  EXPECT_EQ(late, 0u);
}

}  // namespace
}  // namespace otgen
