#include "support/verified_synchronization.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/bellman.hpp"
#include "verifier/verifier.hpp"

namespace otgen::testing {

AxisProblem position_axis(const State& start, const State& target, const Limits& limits) {
  AxisProblem p;
  p.start = start;
  p.target = target;
  p.limits = limits;
  return p;
}

Profile verified_fixed_duration(const AxisProblem& axis, double duration, Profile* own) {
  AxisSolution solution;
  Profile p;
  EXPECT_EQ(solve_axis(axis, solution), Result::Working);
  if (own) *own = solution.optimal;
  EXPECT_EQ(solve_fixed_duration(axis, duration, p, solution.optimal.direction, -1, nullptr,
                                 &solution.optimal),
            Result::Working);
  EXPECT_EQ(p.duration, duration);
  expect_verified(axis, p);
  return p;
}

void expect_verified(const AxisProblem& problem, const Profile& profile) {
  const verify::VerifyReport report = verify::verify_profile(problem, profile);
  const verify::Tolerances tol = verify::tolerances_for(problem);
  EXPECT_TRUE(verify::ok(report, tol)) << verify::failures(report, tol);
}

double synchronized(const std::vector<AxisProblem>& axes, std::vector<double>* minima,
                    Replans replans) {
  InputParameter<kDynamicDOFs> input(axes.size());
  for (std::size_t k = 0; k < axes.size(); ++k) {
    input.current[k] = axes[k].start;
    input.target[k] = axes[k].target;
    input.limits[k] = axes[k].limits;
    input.interface[k] = axes[k].interface;
  }
  input.synchronization = Synchronization::Time;
  Generator<kDynamicDOFs> generator(0.001);
  Trajectory<kDynamicDOFs> trajectory;
  const Result r = generator.calculate(input, trajectory);
  EXPECT_FALSE(is_error(r)) << result_name(r);
  if (is_error(r)) return -1.0;
  if (minima) minima->clear();
  for (std::size_t k = 0; k < axes.size(); ++k) {
    SCOPED_TRACE("axis " + std::to_string(k));
    expect_verified(axes[k], trajectory.profile(k));
    EXPECT_NEAR(trajectory.profile(k).duration, trajectory.duration(),
                1e-9 * trajectory.duration());
    if (minima) minima->push_back(trajectory.independent_min_durations()[k]);
  }
  if (replans == Replans::Checked) expect_bellman(input, trajectory, generator);
  return trajectory.duration();
}

void expect_bellman(const InputParameter<kDynamicDOFs>& input,
                    const Trajectory<kDynamicDOFs>& trajectory,
                    Generator<kDynamicDOFs>& generator) {
  const double T = trajectory.duration();
  std::vector<double> times;
  for (const double fraction : {0.001, 0.1, 0.37, 0.5, 0.9, 0.999, 1 - 1e-6}) {
    times.push_back(fraction * T);
  }
  if (T > 2 * generator.cycle_time()) times.push_back(T - generator.cycle_time());
  bellman::SynchronizedReplan r;
  r.input = input;
  for (const double t : times) {
    bellman::replan_synchronized_at(trajectory, t, generator, r);
    SCOPED_TRACE(bellman::input_csv(r.replan, "replan at " + std::to_string(t / T) + " T"));
    EXPECT_FALSE(r.error()) << result_name(r.result);
    EXPECT_FALSE(r.off_remainder())
        << "arrives in " << r.duration << " s, not " << T - t << " s (allowed " << r.allowed << ")";
  }
}

}  // namespace otgen::testing
