// The multi-axis API: independent axes, the selection vector, the control-loop update, the
// axis count at compile time and at run time.
#include <gtest/gtest.h>

#include "otgen/otgen.hpp"
#include "support/reference_sets.hpp"

using namespace otgen;
using otgen::testing::reference_set;
using otgen::testing::ReferenceProblem;
using otgen::testing::ReferenceSet;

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
  EXPECT_EQ(trajectory.synchronization_applied(), SyncApplied::Time);
  // Both axes at rest on one line: phase synchronization, the same duration, a straight line
  // (test_synchronization_phase.cpp has the rest).
  input.synchronization = Synchronization::Phase;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), SyncApplied::Phase);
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
