// The multi-axis API: independent axes, the selection vector, the control-loop update, the
// axis count at compile time and at run time; limits without defaults, result codes, the
// minimum and discrete durations, synchronization only where necessary or per axis, position
// extrema and times at a position, the calculation's duration.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "otgen/otgen.hpp"
#include "support/reference_sets.hpp"
#include "verifier/verifier.hpp"

using namespace otgen;
using otgen::testing::reference_set;
using otgen::testing::ReferenceProblem;
using otgen::testing::ReferenceSet;
using otgen::verify::verify_segments;

TEST(Api, SingleAxisBeulBehnkeFigure2) {
  Generator<1> generator(0.001);
  InputParameter<1> input;
  input.target[0] = {5, 0, 0};
  input.limits[0] = {1, -1, 0.5, -0.5, 1};
  Trajectory<1> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);
  std::array<State, 1> s;
  trajectory.at_time(7.5, s);
  EXPECT_NEAR(s[0].p, 5.0, 1e-12);
  trajectory.at_time(3.75, s);  // the middle of the cruise
  EXPECT_NEAR(s[0].v, 1.0, 1e-12);
}

TEST(Api, IndependentAxesAndSelectionVector) {
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.synchronization = Synchronization::None;
  input.current = {State{0, 0, 0}, State{1, 0.5, 0}, State{2, 0, 0}};
  input.target = {State{5, 0, 0}, State{-1, 0, 0}, State{9, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  input.enabled[2] = false;
  Trajectory<3> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.independent_min_durations()[0], 7.5, 1e-12);
  EXPECT_GT(trajectory.independent_min_durations()[1], 0.0);
  EXPECT_EQ(trajectory.independent_min_durations()[2], 0.0);
  EXPECT_DOUBLE_EQ(trajectory.duration(), std::max(trajectory.independent_min_durations()[0],
                                                   trajectory.independent_min_durations()[1]));
  std::array<State, 3> s;
  trajectory.at_time(1.0, s);
  EXPECT_EQ(s[2].p, 2.0);  // the disabled axis stays where it is
}

TEST(Api, TimeSynchronizedAxesEndTogether) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.target = {State{5, 0, 0}, State{1, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  Trajectory<2> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);  // the slower axis' minimum (Fig. 2)
  EXPECT_NEAR(trajectory.profile(1).duration, 7.5, 1e-12);
  EXPECT_LT(trajectory.independent_min_durations()[1], 7.5);
  std::array<State, 2> s;
  trajectory.at_time(7.5, s);
  EXPECT_NEAR(s[1].p, 1.0, 1e-9);
  EXPECT_NEAR(s[1].v, 0.0, 1e-9);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  // Both axes at rest on one line: phase synchronization, the same duration, a straight line
  // (test_synchronization_phase.cpp has the rest).
  input.synchronization = Synchronization::Phase;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Phase);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::None);
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);
  trajectory.at_time(2.0, s);
  EXPECT_NEAR(s[1].p, s[0].p / 5, 1e-12);
  input.enabled[1] = false;  // one active axis: synchronization is trivial
  EXPECT_EQ(generator.calculate(input, trajectory), Result::Working);
}

TEST(Api, ControlLoopReachesTheTarget) {
  Generator<1> generator(0.001);
  InputParameter<1> input;
  input.current[0] = {0, 0.3, -0.2};
  input.target[0] = {2, 0, 0};
  input.limits[0] = {1, -1.5, 2, -1, 3};
  OutputParameter<1> output;
  Trajectory<1> first;
  ASSERT_EQ(generator.calculate(input, first), Result::Working);
  int cycles = 0;
  Result r = Result::Working;
  while (r == Result::Working && cycles < 100000) {
    r = generator.update(input, output);
    ASSERT_FALSE(is_error(r)) << "cycle " << cycles;
    // The fed-back state is the one commanded: the trajectory is followed, not planned again.
    EXPECT_EQ(output.new_calculation, cycles == 0) << "cycle " << cycles;
    EXPECT_EQ(output.trajectory.duration(), first.duration());
    EXPECT_NEAR(output.time, 0.001 * (cycles + 1), 1e-12);
    output.pass_to_input(input);
    ++cycles;
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_NEAR(cycles * 0.001, first.duration(), 0.0011);
  EXPECT_NEAR(output.new_state[0].p, 2.0, 1e-9);
}

TEST(Api, UpdatePlansAnewWhenTheInputChanges) {
  Generator<1> generator(0.001);
  InputParameter<1> input;
  input.current[0] = {0, 0, 0};
  input.target[0] = {1, 0, 0};
  input.limits[0] = {1, -1, 2, -2, 5};
  OutputParameter<1> output;
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_TRUE(output.new_calculation);
  output.pass_to_input(input);
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_FALSE(output.new_calculation);  // followed
  const double followed = output.trajectory.duration();
  // A measured state off the commanded one by 1e-9: planned anew from it.
  output.pass_to_input(input);
  input.current[0].p += 1e-9;
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_TRUE(output.new_calculation);
  EXPECT_NEAR(output.time, 0.001, 1e-15);
  EXPECT_LT(output.trajectory.duration(), followed);  // it started two cycles later
  // So is a new target, and the same input again after an error.
  output.pass_to_input(input);
  input.target[0].p = 2;
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_TRUE(output.new_calculation);
  input.limits[0].jmax = -1;
  EXPECT_EQ(generator.update(input, output), Result::ErrorJerkLimit);
  input.limits[0].jmax = 5;
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_TRUE(output.new_calculation);
}

TEST(Api, InterfaceChosenPerAxis) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.synchronization = Synchronization::None;
  input.interface[1] = Interface::Velocity;
  input.target = {State{5, 0, 0}, State{123.0, 1, 0}};  // the velocity axis ignores p
  input.limits.fill(Limits{2, -2, 1, -1, 1});
  Trajectory<2> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.independent_min_durations()[1], 2.0, 1e-12);  // up to a = 1 and back
  std::array<State, 2> s;
  trajectory.at_time(trajectory.duration(), s);
  EXPECT_NEAR(s[0].p, 5.0, 1e-12);
  EXPECT_NEAR(s[1].v, 1.0, 1e-12);
  EXPECT_NEAR(s[1].a, 0.0, 1e-12);
}

// The axis count at run time (kDynamicDOFs) gives what the compile-time count gives, in
// every synchronization, on the multi-axis reference sets.
template <std::size_t N>
void expect_same_as_static(const ReferenceProblem& problem, Synchronization sync) {
  Generator<N> fixed(0.001);
  Generator<kDynamicDOFs> dynamic(0.001);
  InputParameter<N> a;
  InputParameter<kDynamicDOFs> b(N);
  a.synchronization = b.synchronization = sync;
  for (std::size_t k = 0; k < N; ++k) {
    a.current[k] = b.current[k] = problem.axes[k].start;
    a.target[k] = b.target[k] = problem.axes[k].target;
    a.limits[k] = b.limits[k] = problem.axes[k].limits;
  }
  Trajectory<N> ta;
  Trajectory<kDynamicDOFs> tb;
  ASSERT_EQ(fixed.calculate(a, ta), dynamic.calculate(b, tb)) << problem.id;
  EXPECT_EQ(tb.size(), N);
  EXPECT_EQ(ta.duration(), tb.duration()) << problem.id;
  EXPECT_EQ(ta.synchronization_applied(), tb.synchronization_applied()) << problem.id;
  for (std::size_t k = 0; k < N; ++k) {
    EXPECT_EQ(ta.profile(k).t, tb.profile(k).t) << problem.id << " axis " << k;
    EXPECT_EQ(ta.profile(k).j, tb.profile(k).j) << problem.id << " axis " << k;
  }
}

TEST(Api, RunTimeAxisCountMatchesCompileTime) {
  const ReferenceSet& three = reference_set("pos3_phase");
  const ReferenceSet& seven = reference_set("pos7_time");
  for (std::size_t i = 0; i < 300; ++i) {
    for (Synchronization sync : {Synchronization::Time, Synchronization::Phase,
                                 Synchronization::StraightLine, Synchronization::None}) {
      expect_same_as_static<3>(three.problems[i * 10], sync);
      expect_same_as_static<7>(seven.problems[i * 5], sync);
    }
  }
}

TEST(Api, RunTimeAxisCountBeyondCapacityIsInvalid) {
  Generator<kDynamicDOFs> generator(0.001);
  InputParameter<kDynamicDOFs> input(kMaxSynchronizedAxes + 1);
  Trajectory<kDynamicDOFs> trajectory;
  EXPECT_EQ(generator.calculate(input, trajectory), Result::ErrorInvalidInput);
  InputParameter<kDynamicDOFs> none(0);  // no axis: nothing to do
  EXPECT_EQ(generator.calculate(none, trajectory), Result::Working);
  EXPECT_EQ(trajectory.duration(), 0.0);
}

// ---------------------------------------------------------------------------------------
// Limits without defaults, result codes

TEST(Api, UnsetLimitsAreAnInputError) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.target = {State{1, 0, 0}, State{2, 0, 0}};
  Trajectory<2> trajectory;
  EXPECT_TRUE(std::isnan(Limits{}.vmax) && std::isnan(Limits{}.jmax));
  EXPECT_EQ(generator.calculate(input, trajectory), Result::ErrorMissingLimit);
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  for (double Limits::*field :
       {&Limits::vmax, &Limits::vmin, &Limits::amax, &Limits::amin, &Limits::jmax}) {
    InputParameter<2> missing = input;
    missing.limits[1].*field = Limits::kUnset;
    EXPECT_EQ(generator.calculate(missing, trajectory), Result::ErrorMissingLimit);
    missing.enabled[1] = false;  // a disabled axis needs none
    EXPECT_EQ(generator.calculate(missing, trajectory), Result::Working);
  }
  // The low-level solve refuses a NaN limit as non-finite.
  AxisSolution solution;
  EXPECT_EQ(solve_axis({State{}, State{1, 0, 0}, Limits{}}, solution), Result::ErrorNonFiniteInput);
}

TEST(Api, VelocityAxisNeedsNoVelocityLimits) {
  Generator<1> generator(0.001);
  InputParameter<1> input;
  input.interface[0] = Interface::Velocity;
  input.current[0] = {0, 0.2, 0.1};
  input.target[0] = {0, 1.5, 0};
  input.limits[0] = Limits{.amax = 1, .amin = -1, .jmax = 1};
  Trajectory<1> unset;
  ASSERT_EQ(generator.calculate(input, unset), Result::Working);
  input.limits[0].vmax = 2;  // velocity limits do not constrain a velocity axis
  input.limits[0].vmin = -2;
  Trajectory<1> set;
  ASSERT_EQ(generator.calculate(input, set), Result::Working);
  EXPECT_NEAR(unset.duration(), set.duration(), 1e-12 * set.duration());
  std::array<State, 1> s;
  unset.at_time(unset.duration(), s);
  EXPECT_NEAR(s[0].v, 1.5, 1e-12);
  EXPECT_NEAR(s[0].a, 0.0, 1e-12);
  input.limits[0].jmax = Limits::kUnset;
  EXPECT_EQ(generator.calculate(input, set), Result::ErrorMissingLimit);
}

TEST(Api, ResultCodesAreOtgensOwnAndNamed) {
  // Working and Finished as in Ruckig; every error in otgen's own block, none of Ruckig's
  // numbers (-1, -100 ... -111).
  EXPECT_EQ(static_cast<int>(Result::Working), 0);
  EXPECT_EQ(static_cast<int>(Result::Finished), 1);
  const Result errors[] = {
      Result::ErrorInvalidInput,      Result::ErrorNonFiniteInput,    Result::ErrorMissingLimit,
      Result::ErrorVelocityLimit,     Result::ErrorAccelerationLimit, Result::ErrorJerkLimit,
      Result::ErrorUnreachableTarget, Result::ErrorOutOfRange,        Result::ErrorNoProfile,
      Result::ErrorSynchronization,   Result::ErrorUnsupported};
  for (Result r : errors) {
    const int value = static_cast<int>(r);
    EXPECT_TRUE(is_error(r));
    EXPECT_LE(value, -201);
    EXPECT_GE(value, -299);
    EXPECT_STRNE(result_name(r), "unknown");
  }
  EXPECT_STREQ(result_name(Result::ErrorMissingLimit), "ErrorMissingLimit");
}

// ---------------------------------------------------------------------------------------
// Minimum duration, discrete durations

// Every enabled axis' profile verified against its target and limits, and of the
// trajectory's duration when `synchronized`.
template <std::size_t N>
void expect_verified(const InputParameter<N>& input, const Trajectory<N>& trajectory,
                     bool synchronized) {
  for (std::size_t k = 0; k < N; ++k) {
    if (!input.enabled[k]) continue;
    const auto report = verify_segments(trajectory.profile(k), input.target[k], input.limits[k]);
    EXPECT_TRUE(ok(report)) << "axis " << k << ": " << otgen::verify::failures(report);
    if (synchronized) {
      EXPECT_NEAR(static_cast<double>(report.duration), trajectory.duration(),
                  1e-12 * trajectory.duration())
          << "axis " << k;
    }
  }
}

TEST(Api, MinimumDurationIsRespected) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.target = {State{5, 0, 0}, State{1, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  Trajectory<2> trajectory;
  input.minimum_duration = 10.0;  // longer than the 7.5 s of Fig. 2
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), 10.0, 1e-12);
  EXPECT_NEAR(trajectory.independent_min_durations()[0], 7.5, 1e-12);
  expect_verified(input, trajectory, true);
  input.minimum_duration = 3.0;  // shorter: no effect
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);
  // One axis, and with every synchronization.
  for (Synchronization sync :
       {Synchronization::Time, Synchronization::TimeIfNecessary, Synchronization::Phase,
        Synchronization::StraightLine, Synchronization::None}) {
    input.synchronization = sync;
    input.minimum_duration = 12.0;
    ASSERT_EQ(generator.calculate(input, trajectory), Result::Working)
        << synchronization_name(sync);
    EXPECT_NEAR(trajectory.duration(), 12.0, 1e-12) << synchronization_name(sync);
    expect_verified(input, trajectory, sync != Synchronization::TimeIfNecessary);
  }
  // Phase synchronization falls back: the homothetic motion has the reference's minimum.
  input.synchronization = Synchronization::Phase;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::Duration);
  input.enabled[1] = false;
  input.synchronization = Synchronization::Time;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), 12.0, 1e-12);
  expect_verified(input, trajectory, true);
  // An axis already at its target holds still for the minimum duration.
  input.enabled[1] = true;
  input.target[1] = input.current[1];
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), 12.0, 1e-12);
  expect_verified(input, trajectory, true);

  input.minimum_duration = -1.0;
  EXPECT_EQ(generator.calculate(input, trajectory), Result::ErrorInvalidInput);
  input.minimum_duration = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(generator.calculate(input, trajectory), Result::ErrorNonFiniteInput);
}

// Whether `duration` is a whole number of `cycle`s, as k * cycle is computed.
bool whole_cycles(double duration, double cycle) {
  return duration == std::round(duration / cycle) * cycle;
}

TEST(Api, DiscreteDurationIsAMultipleOfTheCycle) {
  const double cycle = 0.004;
  Generator<3> generator(cycle);
  InputParameter<3> input;
  input.current = {State{0, 0.3, -0.2}, State{1, 0, 0}, State{-2, 0.1, 0}};
  input.target = {State{2, 0, 0}, State{-1, 0, 0}, State{0.5, 0.2, 0}};
  input.limits.fill(Limits{1, -1.5, 2, -1, 3});
  input.duration_discretization = DurationDiscretization::Discrete;
  Trajectory<3> trajectory;
  for (Synchronization sync : {Synchronization::Time, Synchronization::TimeIfNecessary,
                               Synchronization::Phase, Synchronization::None}) {
    input.synchronization = sync;
    ASSERT_EQ(generator.calculate(input, trajectory), Result::Working)
        << synchronization_name(sync);
    double t_min = 0.0;
    for (double t : trajectory.independent_min_durations()) t_min = std::max(t_min, t);
    EXPECT_TRUE(whole_cycles(trajectory.duration(), cycle)) << trajectory.duration();
    EXPECT_GE(trajectory.duration(), t_min);
    EXPECT_LT(trajectory.duration(), t_min + cycle);  // no interval in the way here
    expect_verified(input, trajectory, sync == Synchronization::Time);
    if (sync == Synchronization::None) {
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_TRUE(whole_cycles(trajectory.profile(k).duration, cycle)) << "axis " << k;
      }
    }
  }
  // Together with a minimum duration: the first multiple at or after it.
  input.synchronization = Synchronization::Time;
  input.minimum_duration = 5.0011;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.duration(), 1251 * cycle);
  expect_verified(input, trajectory, true);
  // Discrete needs a cycle time.
  Generator<3> no_cycle(0.0);
  EXPECT_EQ(no_cycle.calculate(input, trajectory), Result::ErrorInvalidInput);
}

TEST(Api, DiscreteDurationSkipsBlockedIntervals) {
  // Synthetic: the rounded-up duration in an interval moves on to the first multiple at or
  // after its end (an end is reachable, the interval open).
  const AxisDurations a{1.0, 1, {{Interval{2.0, 5.0}}}};
  const AxisDurations b{2.1, 0, {}};
  const AxisDurations c{0.5, 1, {{Interval{5.05, 6.0}}}};
  const AxisDurations two[] = {a, b};
  EXPECT_EQ(synchronization_time(two, {0.0, 0.5}), 10 * 0.5);  // 2.5 blocked, 5 is the end
  EXPECT_EQ(synchronization_time(two, {0.0, 0.3}), 17 * 0.3);  // 2.4 blocked, then 5.1
  const AxisDurations three[] = {a, b, c};
  EXPECT_EQ(synchronization_time(three, {0.0, 0.3}), 20 * 0.3);  // 5.1 blocked by c: 6
  EXPECT_EQ(synchronization_time(three, {6.01, 0.3}), 21 * 0.3);
  EXPECT_EQ(synchronization_time(two, {0.0, 0.0}), 5.0);  // continuous: the interval's end
  EXPECT_EQ(synchronization_time(two, {5.5, 0.0}), 5.5);

  // A real axis: a moving start and target (v 0.9 -> 0.5 over 1) cannot arrive in
  // (1.484975, 5.178829) s, as reachable_durations says.
  const AxisProblem moving{{0, 0.9, 0}, {1, 0.5, 0}, {1, -1, 0.5, -0.5, 1}};
  AxisSolution solution;
  ASSERT_EQ(solve_axis(moving, solution), Result::Working);
  const AxisDurations d = reachable_durations(solution);
  ASSERT_EQ(d.interval_count, 1u);
  const Interval blocked = d.inoperative[0];
  ASSERT_NEAR(blocked.begin, 1.484975, 1e-6);
  ASSERT_NEAR(blocked.end, 5.178829, 1e-6);
  const double cycle = 0.01;
  Generator<2> generator(cycle);
  InputParameter<2> input;
  input.current = {moving.start, State{0, 0, 0}};
  input.target = {moving.target, State{0.01, 0, 0}};  // its own minimum: 0.684 s
  input.limits.fill(moving.limits);
  input.duration_discretization = DurationDiscretization::Discrete;
  Trajectory<2> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.duration(), 140 * cycle);  // 1.39925 s rounded up: before the interval
  expect_verified(input, trajectory, true);
  input.minimum_duration = 2.0;  // inside the interval: its end, rounded up
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.duration(), 518 * cycle);
  EXPECT_GT(trajectory.duration(), blocked.end);
  expect_verified(input, trajectory, true);
  input.duration_discretization = DurationDiscretization::Continuous;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_NEAR(trajectory.duration(), blocked.end, 1e-12);
  expect_verified(input, trajectory, true);
}

// On the multi-axis reference sets: a minimum duration beyond the synchronized one and
// whole cycles, every profile verified (Step 2 at durations the problem did not choose).
template <std::size_t N>
void expect_requested_duration(const ReferenceProblem& problem, Synchronization sync,
                               int& failures) {
  const double cycle = 0.001;
  Generator<N> generator(cycle);
  InputParameter<N> input;
  input.synchronization = sync;
  for (std::size_t k = 0; k < N; ++k) {
    input.current[k] = problem.axes[k].start;
    input.target[k] = problem.axes[k].target;
    input.limits[k] = problem.axes[k].limits;
  }
  Trajectory<N> trajectory;
  if (generator.calculate(input, trajectory) != Result::Working) return;  // not this test's
  const double t_sync = trajectory.duration();
  input.duration_discretization = DurationDiscretization::Discrete;
  for (double factor : {1.0, 1.5, 4.0}) {
    input.minimum_duration = factor * t_sync;
    const Result r = generator.calculate(input, trajectory);
    bool good = r == Result::Working && whole_cycles(trajectory.duration(), cycle) &&
                trajectory.duration() >= input.minimum_duration;
    for (std::size_t k = 0; good && k < N; ++k) {
      good = ok(verify_segments(trajectory.profile(k), input.target[k], input.limits[k]));
    }
    if (!good) {
      ++failures;
      ADD_FAILURE() << problem.id << " x" << factor << ": " << result_name(r);
    }
  }
}

TEST(Api, RequestedDurationsOnReferenceSets) {
  const ReferenceSet& three = reference_set("pos3_time");
  const ReferenceSet& seven = reference_set("pos7_time");
  const ReferenceSet& phase = reference_set("pos3_phase");
  int failures = 0;
  for (std::size_t i = 0; i < 200; ++i) {
    const Synchronization time = Synchronization::Time;
    expect_requested_duration<3>(three.problems[i * 5 % three.size()], time, failures);
    expect_requested_duration<7>(seven.problems[i * 5 % seven.size()], time, failures);
    expect_requested_duration<3>(phase.problems[i * 5 % phase.size()], Synchronization::Phase,
                                 failures);
  }
  EXPECT_EQ(failures, 0);
}

// ---------------------------------------------------------------------------------------
// Synchronization only where necessary, per axis

TEST(Api, TimeSynchronizationOnlyIfNecessary) {
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.synchronization = Synchronization::TimeIfNecessary;
  input.target = {State{5, 0, 0}, State{1, 0, 0}, State{1, 0.5, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  Trajectory<3> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  const auto& own = trajectory.independent_min_durations();
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);
  // The axes that arrive at rest keep their own optimum; the moving target is met at the end.
  EXPECT_EQ(trajectory.profile(0).duration, own[0]);
  EXPECT_EQ(trajectory.profile(1).duration, own[1]);
  EXPECT_LT(own[1], 7.5);
  EXPECT_LT(own[2], 7.5);
  EXPECT_NEAR(trajectory.profile(2).duration, 7.5, 1e-12);
  expect_verified(input, trajectory, false);
  // Every target at rest: nothing to synchronize.
  input.target[2].v = 0.0;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::None);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(trajectory.profile(k).duration, own[k]);
}

TEST(Api, AxisLeftOutOfTheSynchronization) {
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.target = {State{1, 0, 0}, State{5, 0, 0}, State{0.5, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  input.synchronized[1] = false;  // the slowest axis on its own
  Trajectory<3> trajectory;
  for (Synchronization sync :
       {Synchronization::Time, Synchronization::Phase, Synchronization::StraightLine}) {
    input.synchronization = sync;
    ASSERT_EQ(generator.calculate(input, trajectory), Result::Working)
        << synchronization_name(sync);
    const auto& own = trajectory.independent_min_durations();
    EXPECT_NEAR(own[1], 7.5, 1e-12);
    EXPECT_EQ(trajectory.profile(1).duration, own[1]);
    // The others end together, no earlier than the free axis.
    EXPECT_NEAR(trajectory.profile(0).duration, trajectory.duration(), 1e-12);
    EXPECT_NEAR(trajectory.profile(2).duration, trajectory.duration(), 1e-12);
    EXPECT_GE(trajectory.duration(), 7.5 * (1 - 1e-12));
    expect_verified(input, trajectory, false);
  }
  // Every axis left out: none synchronized.
  input.synchronization = Synchronization::Time;
  input.synchronized.fill(false);
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::None);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(trajectory.profile(k).duration, trajectory.independent_min_durations()[k]);
  }
}

// ---------------------------------------------------------------------------------------
// Position extrema, first time at a position

// The sampled extrema over [0, T] (n + 1 samples).
PositionExtrema sampled_extrema(const Profile& profile, double horizon, int n) {
  PositionExtrema e{profile.start.p, profile.start.p, 0.0, 0.0};
  for (int i = 0; i <= n; ++i) {
    const double t = horizon * i / n;
    const double p = profile.at_time(t).p;
    if (p < e.min) e = {p, e.max, t, e.time_max};
    if (p > e.max) e = {e.min, p, e.time_min, t};
  }
  return e;
}

TEST(Api, PositionExtremaAgainstDenseSampling) {
  const Limits limits{1, -1.5, 2, -1, 3};
  // Overshoots (moving away first, a moving target, a start beyond the limits: the brake).
  const AxisProblem problems[] = {{{0, 0.8, 0.5}, {-1, 0, 0}, limits},
                                  {{0, -0.5, -0.2}, {1, 0.3, 0}, limits},
                                  {{0, 1.4, 1.8}, {0.1, 0, 0}, limits},
                                  {{0, 2.5, 0}, {0, 0, 0}, limits},
                                  {{2, 0, 0}, {2, 0, 0}, limits}};
  for (const AxisProblem& problem : problems) {
    AxisSolution solution;
    ASSERT_EQ(solve_axis(problem, solution), Result::Working);
    const Profile& profile = solution.optimal;
    const double horizon = profile.duration + 0.5;  // and on after the end
    const PositionExtrema e = position_extrema(profile, horizon);
    const int n = 100000;
    const PositionExtrema s = sampled_extrema(profile, horizon, n);
    const double dt = horizon / n;
    // Between samples the position can exceed them by at most |a| dt^2 / 8 near v = 0.
    const double slack = 4.0 * dt * dt + 1e-12;
    EXPECT_LE(e.min, s.min + 1e-12);
    EXPECT_GE(e.min, s.min - slack);
    EXPECT_GE(e.max, s.max - 1e-12);
    EXPECT_LE(e.max, s.max + slack);
    // The same time, or a tie: the extremum held to rounding (a final state whose velocity
    // is a rounding residual drifts by ulps after the end).
    const auto same_time = [&](double t_exact, double t_sampled) {
      return std::abs(t_exact - t_sampled) <= 2 * dt + 1e-9 ||
             std::abs(profile.at_time(t_exact).p - profile.at_time(t_sampled).p) <= 1e-12;
    };
    EXPECT_TRUE(same_time(e.time_min, s.time_min)) << e.time_min << " " << s.time_min;
    EXPECT_TRUE(same_time(e.time_max, s.time_max)) << e.time_max << " " << s.time_max;
    EXPECT_NEAR(profile.at_time(e.time_min).p, e.min, 1e-12);
    EXPECT_NEAR(profile.at_time(e.time_max).p, e.max, 1e-12);
  }
}

TEST(Api, TrajectoryPositionQueries) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.current = {State{0, 0, 0}, State{0, 0.8, 0}};
  input.target = {State{5, 0, 0}, State{-1, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  Trajectory<2> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  // Fig. 2 is symmetric in time: half the way at half the time.
  const std::optional<double> half = trajectory.first_time_at_position(0, 2.5);
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(*half, 3.75, 1e-9);
  EXPECT_NEAR(*trajectory.first_time_at_position(0, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(*trajectory.first_time_at_position(0, 5.0), 7.5, 1e-6);
  EXPECT_FALSE(trajectory.first_time_at_position(0, 5.5).has_value());
  EXPECT_FALSE(trajectory.first_time_at_position(0, 2.5, 4.0).has_value());  // only once
  const PositionExtrema e0 = trajectory.position_extrema(0);
  EXPECT_EQ(e0.min, 0.0);
  EXPECT_NEAR(e0.max, 5.0, 1e-12);
  // Axis 1 moves away first: it passes its start again on the way back, later.
  const PositionExtrema e1 = trajectory.position_extrema(1);
  EXPECT_GT(e1.max, 0.0);
  EXPECT_NEAR(e1.min, -1.0, 1e-12);
  const std::optional<double> out = trajectory.first_time_at_position(1, e1.max / 2);
  const std::optional<double> back = trajectory.first_time_at_position(1, e1.max / 2, e1.time_max);
  ASSERT_TRUE(out && back);
  EXPECT_LT(*out, e1.time_max);
  EXPECT_GT(*back, e1.time_max);
  std::array<State, 2> s;
  for (double t : {*out, *back}) {
    trajectory.at_time(t, s);
    EXPECT_NEAR(s[1].p, e1.max / 2, 1e-12);
  }
  // Against sampling: no sample before the first time is on the far side of the position.
  const double target = e1.max / 2;
  const double first = *out;
  for (int i = 0; i < 1000; ++i) {
    const double t = first * i / 1000;
    trajectory.at_time(t, s);
    EXPECT_LT(s[1].p, target + 1e-12) << t;
  }
}

// ---------------------------------------------------------------------------------------
// The calculation's duration, following an unchanged input

TEST(Api, CalculationDurationIsMeasured) {
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.current = {State{0, 0.3, -0.2}, State{1, 0, 0}, State{-2, 0.1, 0}};
  input.target = {State{2, 0, 0}, State{-1, 0, 0}, State{0.5, 0.2, 0}};
  input.limits.fill(Limits{1, -1.5, 2, -1, 3});
  Trajectory<3> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_GT(trajectory.calculation_duration(), 0.0);
  EXPECT_LT(trajectory.calculation_duration(), 1e6);  // microseconds: well below a second
  OutputParameter<3> output;
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_TRUE(output.new_calculation);
  EXPECT_GT(output.calculation_duration, 0.0);
  EXPECT_EQ(output.calculation_duration, output.trajectory.calculation_duration());
  output.pass_to_input(input);
  ASSERT_EQ(generator.update(input, output), Result::Working);
  EXPECT_FALSE(output.new_calculation);
  EXPECT_EQ(output.calculation_duration, 0.0);  // followed: nothing calculated
}

TEST(Api, UpdateFollowsAnUnchangedInput) {
  // Without feeding new_state back, the same input every cycle: the trajectory is followed
  // to its end (a memoryless update would replan from the start forever).
  Generator<1> generator(0.001);
  InputParameter<1> input;
  input.target[0] = {1, 0, 0};
  input.limits[0] = {1, -1, 2, -2, 5};
  OutputParameter<1> output;
  Result r = Result::Working;
  int cycles = 0, calculations = 0;
  while (r == Result::Working && cycles < 100000) {
    r = generator.update(input, output);
    ASSERT_FALSE(is_error(r));
    calculations += output.new_calculation ? 1 : 0;
    ++cycles;
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_EQ(calculations, 1);
  EXPECT_NEAR(cycles * 0.001, output.trajectory.duration(), 0.0011);
  EXPECT_NEAR(output.new_state[0].p, 1.0, 1e-12);
}

TEST(Api, DiscreteLoopFinishesOnItsLastCycle) {
  const double cycle = 0.001;
  Generator<1> generator(cycle);
  InputParameter<1> input;
  input.current[0] = {0, 0.3, -0.2};
  input.target[0] = {2, 0, 0};
  input.limits[0] = {1, -1.5, 2, -1, 3};
  input.duration_discretization = DurationDiscretization::Discrete;
  OutputParameter<1> output;
  Result r = Result::Working;
  long cycles = 0;
  while (r == Result::Working && cycles < 100000) {
    r = generator.update(input, output);
    output.pass_to_input(input);
    ++cycles;
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_EQ(static_cast<double>(cycles) * cycle, output.trajectory.duration());
  EXPECT_EQ(output.time, output.trajectory.duration());
  EXPECT_NEAR(input.current[0].p, 2.0, 1e-12);
}

// ---------------------------------------------------------------------------------------
// The low-level synchronization's spans

TEST(Api, StepTwoShapesAreCounted) {
  // Axis 0 (the shorter move) gets a Step-2 profile of axis 1's minimum; axis 1 keeps its
  // own optimum and tries no shape.
  std::array<AxisProblem, 2> problems{AxisProblem{{0, 0, 0}, {1, 0, 0}, {1, -1, 1, -1, 1}},
                                      AxisProblem{{0, 0, 0}, {2, 0, 0}, {1, -1, 1, -1, 1}}};
  std::array<bool, 2> enabled{true, true};
  std::vector<AxisSolution> solutions(2);
  std::array<Profile, 2> profiles;
  std::array<double, 2> minima{};
  double duration = 0.0;
  ASSERT_EQ(synchronize_time({problems, enabled, solutions, {}, profiles, minima}, {}, duration),
            Result::Working);
  EXPECT_GE(solutions[0].shapes_evaluated, 1u);
  EXPECT_EQ(solutions[1].shapes_evaluated, 0u);
  EXPECT_GE(solutions[0].cases_evaluated, 1u);
  std::size_t tried = 0;
  Profile p;
  ASSERT_EQ(solve_fixed_duration(problems[0], duration, p, solutions[0].optimal.direction, -1,
                                 &tried, &solutions[0].optimal),
            Result::Working);
  EXPECT_EQ(tried, solutions[0].shapes_evaluated);
  // A plain solve tried no Step-2 shape.
  ASSERT_EQ(solve_axis(problems[0], solutions[0]), Result::Working);
  EXPECT_EQ(solutions[0].shapes_evaluated, 0u);
}

TEST(Api, SynchronizationAxesOfDifferentLengthsAreInvalid) {
  std::array<AxisProblem, 2> problems{AxisProblem{{0, 0, 0}, {1, 0, 0}, {1, -1, 1, -1, 1}},
                                      AxisProblem{{0, 0, 0}, {2, 0, 0}, {1, -1, 1, -1, 1}}};
  std::array<bool, 2> enabled{true, true};
  std::vector<AxisSolution> solutions(2);
  std::array<Profile, 2> profiles;
  std::array<double, 2> minima{};
  double duration = 0.0;
  EXPECT_EQ(synchronize_time({problems, enabled, solutions, {}, profiles, minima}, {}, duration),
            Result::Working);
  EXPECT_NEAR(profiles[0].duration, duration, 1e-12);
  EXPECT_EQ(synchronize_time({problems, {enabled.data(), 1}, solutions, {}, profiles, minima}, {},
                             duration),
            Result::ErrorInvalidInput);
  PhaseOutcome outcome;
  EXPECT_EQ(synchronize_phase({problems, enabled, {solutions.data(), 1}, {}, profiles, minima},
                              PhaseMode::Homothetic, duration, outcome),
            Result::ErrorInvalidInput);
  EXPECT_EQ(synchronize_phase({problems, enabled, solutions, {}, profiles, minima},
                              PhaseMode::Homothetic, duration, outcome),
            Result::Working);
  EXPECT_EQ(outcome.applied, Synchronization::Phase);
}
