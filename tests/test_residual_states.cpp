// States a control loop leaves at its target: the target plus a residual velocity or
// acceleration of any magnitude down to the smallest denormal, which every solve must take
// (ok, verified), and inputs beyond the supported magnitudes, which get ErrorOutOfRange.
#include <gtest/gtest.h>

#include <cmath>

#include "otgen/axis.hpp"
#include "otgen/otgen.hpp"
#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen {
namespace {

void expect_solved(const AxisProblem& problem) {
  AxisSolution solution;
  const Result r = solve_axis(problem, solution);
  ASSERT_EQ(r, Result::Working) << "v0 " << problem.start.v << " a0 " << problem.start.a;
  ASSERT_TRUE(solution.optimal.finite());
  verify::Tolerances tol;
  tol.allow_start_excess = true;
  const verify::VerifyReport report =
      verify::verify_segments(solution.optimal, problem.target, problem.limits);
  EXPECT_TRUE(verify::ok(report, tol)) << "v0 " << problem.start.v << " a0 " << problem.start.a
                                       << ": " << verify::failures(report, tol);
}

TEST(ResidualStates, EveryMagnitudeAtTheTargetIsSolved) {
  const Limits limits{1, -1, 2, -2, 5};
  for (const double target_v : {0.0, 0.3}) {
    for (int e = -323; e <= -1; e += 2) {
      for (const double sign : {1.0, -1.0}) {
        const double r = sign * std::pow(10.0, e);
        AxisProblem velocity{{2, target_v + r, 0}, {2, target_v, 0}, limits};
        expect_solved(velocity);
        AxisProblem acceleration{{2, target_v, r}, {2, target_v, 0}, limits};
        expect_solved(acceleration);
        AxisProblem both{{2, target_v + r, -r}, {2, target_v, 0}, limits};
        expect_solved(both);
      }
    }
  }
}

TEST(ResidualStates, SynchronizedWithAMovingAxis) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.limits.fill(Limits{1, -1, 2, -2, 5});
  input.current[1] = {0, 0, 0};
  input.target[1] = {3, 0, 0};
  for (int e = -323; e <= -1; e += 4) {
    input.current[0] = {2, -std::pow(10.0, e), std::pow(10.0, e / 2)};
    input.target[0] = {2, 0, 0};
    Trajectory<2> trajectory;
    ASSERT_EQ(generator.calculate(input, trajectory), Result::Working) << "1e" << e;
    EXPECT_EQ(trajectory.profile(0).duration, trajectory.duration());
  }
}

TEST(ResidualStates, BeyondTheSupportedMagnitudesIsAnErrorOfItsOwn) {
  const char* message = nullptr;
  AxisProblem far{{0, 0, 0}, {1e300, 0, 0}, {1, -1, 1, -1, 1}};
  EXPECT_EQ(validate_axis_problem(far, &message), Result::ErrorOutOfRange);
  EXPECT_NE(std::string(message).find("pf"), std::string::npos) << message;
  AxisProblem tiny_jerk{{0, 0, 0}, {0, 1, 0}, {1, -1, 1, -1, 8e-253}, Interface::Velocity};
  EXPECT_EQ(validate_axis_problem(tiny_jerk, &message), Result::ErrorOutOfRange);
  EXPECT_NE(std::string(message).find("jmax"), std::string::npos) << message;
  AxisSolution solution;
  EXPECT_EQ(solve_axis(tiny_jerk, solution), Result::ErrorOutOfRange);
}

}  // namespace
}  // namespace otgen
