// Waypoint sequences (waypoints.hpp): every leg meets its waypoint (moving ones in their state
// when met, counted from the calculation) within the limits, checked by the independent
// verifier from the leg's own start; the legs join without a jump; no waypoints is the plain
// calculation. OTGEN_LONG_TESTS=1 runs a hundred times as many chains.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "otgen/waypoints.hpp"
#include "support/sync_property.hpp"
#include "verifier/verifier.hpp"

namespace otgen {
namespace {

using testing::sync_property::Rng;
constexpr std::size_t kAxes = 3;
using Input = InputParameter<kAxes>;

Limits random_limits(Rng& rng) {
  return {rng.log_uniform(0.5, 5.0), -rng.log_uniform(0.5, 5.0), rng.log_uniform(0.5, 5.0),
          -rng.log_uniform(0.5, 5.0), rng.log_uniform(1.0, 50.0)};
}

// A state well inside the limits (its acceleration within the velocity envelope).
State random_state(Rng& rng, const Limits& l, bool at_rest) {
  if (at_rest) return {rng.uniform(-5, 5), 0.0, 0.0};
  State s{rng.uniform(-5, 5), rng.uniform(0.5 * l.vmin, 0.5 * l.vmax), 0.0};
  const double room = std::sqrt(l.jmax * std::min(l.vmax - s.v, s.v - l.vmin));
  s.a = std::clamp(rng.uniform(-0.5, 0.5) * room, 0.3 * l.amin, 0.3 * l.amax);
  return s;
}

TEST(Waypoints, LegsMeetTheirWaypoints) {
  std::size_t chains = 0, legs = 0, moving_met = 0, free_met = 0;
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
  const std::uint64_t count = long_tests && std::string(long_tests) == "1" ? 30000 : 300;
  for (std::uint64_t i = 0; i < count; ++i) {
    Rng rng(606 + 1000003 * i);
    auto input = std::make_unique<Input>();
    input->synchronization = i % 3 == 0 ? Synchronization::None : Synchronization::Time;
    std::vector<Waypoint<kAxes>> waypoints(1 + i % 3);
    for (std::size_t k = 0; k < kAxes; ++k) {
      input->limits[k] = random_limits(rng);
      input->current[k] = random_state(rng, input->limits[k], false);
      input->target[k] = random_state(rng, input->limits[k], true);
      for (Waypoint<kAxes>& w : waypoints) {
        w.state[k] = random_state(rng, input->limits[k], false);
        if (rng.chance(0.3)) {
          w.motion[k] = TargetMotion::Moving;
          w.state[k].a = 0.0;  // constant velocity: always within reach
        }
        // Passed at any velocity, or with any acceleration, sometimes (fixed waypoints).
        const bool free_v = rng.chance(0.15), free_a = rng.chance(0.15);
        if (w.motion[k] == TargetMotion::Fixed) w.free[k] = {free_v, free_a};
      }
    }
    Generator<kAxes> generator(0.001);
    auto trajectory = std::make_unique<WaypointTrajectory<kAxes, 4>>();
    auto scratch = std::make_unique<Input>();
    auto leg_scratch = std::make_unique<Trajectory<kAxes>>();
    const Result r =
        calculate_waypoints(generator, *input, waypoints, *trajectory, *scratch, *leg_scratch);
    if (is_error(r)) {
      std::string free_text;
      for (const Waypoint<kAxes>& w : waypoints) {
        for (std::size_t k = 0; k < kAxes; ++k) {
          free_text += std::to_string(w.free[k].velocity) + std::to_string(w.free[k].acceleration) +
                       (w.motion[k] == TargetMotion::Moving ? "m " : "f ");
        }
        free_text += "| ";
      }
      ADD_FAILURE() << i << ": " << result_name(r) << " after " << trajectory->leg_count()
                    << " legs; waypoints (free v, free a, motion per axis): " << free_text;
      continue;
    }
    ASSERT_EQ(trajectory->leg_count(), waypoints.size() + 1);
    ++chains;
    // Each axis' chain: every leg from where the previous ended, to its waypoint.
    for (std::size_t k = 0; k < kAxes; ++k) {
      State start = input->current[k];
      for (std::size_t leg = 0; leg < trajectory->leg_count(); ++leg) {
        ++legs;
        const Profile& p = trajectory->profile(leg, k);
        const double begin = trajectory->leg_begin(leg, k);
        const bool last = leg + 1 == trajectory->leg_count();
        EXPECT_EQ(p.start.p, start.p) << i << " leg " << leg;
        EXPECT_EQ(p.start.v, start.v) << i << " leg " << leg;
        State goal = last ? input->target[k] : waypoints[leg].state[k];
        // A moving waypoint is met in its state at the leg's begin plus the axis' duration.
        if (!last && waypoints[leg].motion[k] == TargetMotion::Moving) {
          goal = target_state_at(goal, begin + p.duration);
          ++moving_met;
        }
        // A free component is met at whatever value the profile ends with.
        const FreeComponents free = last ? FreeComponents{} : waypoints[leg].free[k];
        if (free.velocity) goal.v = p.final_state().v;
        if (free.acceleration) goal.a = p.final_state().a;
        if (free.any()) ++free_met;
        const AxisProblem problem{start, goal, input->limits[k], Interface::Position};
        const verify::VerifyReport report = verify::verify_profile(problem, p);
        EXPECT_TRUE(verify::ok(report))
            << i << " leg " << leg << " axis " << k << ": " << verify::failures(report)
            << " (previous waypoint: "
            << (leg == 0
                    ? "start"
                    : std::string(waypoints[leg - 1].motion[k] == TargetMotion::Moving ? "moving"
                                                                                       : "fixed") +
                          (waypoints[leg - 1].free[k].velocity ? ", free v" : "") +
                          (waypoints[leg - 1].free[k].acceleration ? ", free a" : ""))
            << "; start " << start.p << ' ' << start.v << ' ' << start.a << ")";
        if (last) break;
        // The next leg begins when this one ends (synchronized: all axes together), where the
        // profile is then, and sampling the whole trajectory there agrees.
        const double end = trajectory->leg_begin(leg + 1, k);
        if (input->synchronization == Synchronization::None) {
          EXPECT_EQ(end, begin + p.duration) << i;
        }
        // (Synchronized: the leg's duration, which the begin times round.)
        const bool alone = input->synchronization == Synchronization::None;
        start = p.at_time(alone ? p.duration : end - begin);
        const State next = trajectory->profile(leg + 1, k).start;
        EXPECT_NEAR(next.p, start.p, 1e-12 * (1 + std::fabs(start.p))) << i;
        EXPECT_NEAR(next.v, start.v, 1e-12 * (1 + std::fabs(start.v))) << i;
        if (!alone) start = next;
        std::array<State, kAxes> sampled{};
        trajectory->at_time(end, sampled);
        EXPECT_NEAR(sampled[k].p, start.p, 1e-12 * (1 + std::fabs(start.p))) << i;
        EXPECT_NEAR(sampled[k].v, start.v, 1e-12 * (1 + std::fabs(start.v))) << i;
      }
    }
  }
  std::printf("%zu chains, %zu legs, %zu moving and %zu free waypoint axes met\n", chains, legs,
              moving_met, free_met);
}

TEST(Waypoints, NoWaypointsIsThePlainCalculation) {
  Rng rng(5150);
  Input input;
  for (std::size_t k = 0; k < kAxes; ++k) {
    input.limits[k] = random_limits(rng);
    input.current[k] = random_state(rng, input.limits[k], false);
    input.target[k] = random_state(rng, input.limits[k], false);
  }
  Generator<kAxes> generator(0.001);
  Trajectory<kAxes> plain;
  ASSERT_FALSE(is_error(generator.calculate(input, plain)));
  WaypointTrajectory<kAxes, 1> chained;
  Input scratch;
  Trajectory<kAxes> leg;
  ASSERT_FALSE(is_error(calculate_waypoints(generator, input, {}, chained, scratch, leg)));
  ASSERT_EQ(chained.leg_count(), 1u);
  EXPECT_EQ(chained.duration(), plain.duration());
  for (std::size_t k = 0; k < kAxes; ++k) EXPECT_EQ(chained.profile(0, k).t, plain.profile(k).t);
  // A moving waypoint with a free component: refused (its end could lie beyond the envelope
  // the next leg starts in).
  WaypointTrajectory<kAxes, 2> two;
  std::array<Waypoint<kAxes>, 1> moving_free{};
  moving_free[0].state = input.target;
  moving_free[0].motion[1] = TargetMotion::Moving;
  moving_free[0].free[1].velocity = true;
  EXPECT_EQ(calculate_waypoints(generator, input, std::span(moving_free), two, scratch, leg),
            Result::ErrorInvalidInput);
  // More waypoints than legs: refused.
  const std::array<Waypoint<kAxes>, 1> one{};
  EXPECT_EQ(calculate_waypoints(generator, input, std::span(one), chained, scratch, leg),
            Result::ErrorInvalidInput);
}

}  // namespace
}  // namespace otgen
