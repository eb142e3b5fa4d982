// A valid Step-1 profile ends on its target position only to the validation's tolerance, 1e-10 of
// its path: its durations are rounded in units of the whole motion. Its longest cruise is retimed
// onto the target position (candidate.cpp, time_cruise_on_position), so its duration is the
// exact minimum to the rounding of the inputs. Three problems of the exact reference's long run
// (otgen_exact_tests, OTGEN_LONG_TESTS=1: problems 30574, 51404 and 67381 of 10^5), starts and
// targets on limits and envelope edges, where otgen was 3.6e-12 faster, 7.9e-12 slower and
// 1.2e-11 faster than the exact minimum; that minimum moves by less than 1e-15 of itself when
// any input moves by two ulps. The minima: tests/exact's otgen_exact at 60 digits.
#include <gtest/gtest.h>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

void expect_exact_minimum(const AxisProblem& problem, double exact) {
  AxisSolution solution;
  ASSERT_EQ(solve_axis(problem, solution), Result::Working);
  EXPECT_NEAR(solution.optimal.duration / exact - 1.0, 0.0, 1e-14);
  expect_verified(problem, solution.optimal);
}

TEST(CruiseOnPosition, OnALimitToALimit) {
  expect_exact_minimum(
      position_axis({0, -0.41865840999100934, -0.004330074859846338},
                    {-0.0003237709770849741, -0.41865840914493518, 0.0087738555723334936},
                    {0.35354902498126001, -0.41865841026343315, 0.0087738555723334936,
                     -0.004330074859846338, 34412.463215530304}),
      7.7335357214334617136e-04);
}

TEST(CruiseOnPosition, OnAnEnvelopeEdgeToALimit) {
  expect_exact_minimum(
      position_axis({2.2322570584865244e-06, 199.96642357287658, 0.00090479459661652701},
                    {84.895629970153635, 199.96642346534799, -0.0012503306666532576},
                    {199.96642369108764, -121.53278349949407, 0.00172963652380838,
                     -0.0012503306666532576, 3.4626764275440367}),
      4.2454941270081722874e-01);
}

TEST(CruiseOnPosition, OnALimitToAnEnvelopeEdge) {
  expect_exact_minimum(
      position_axis({0, 0.26147735247773712, 5.9139695280817353e-06},
                    {0.093020146229546019, 0.2614773524875269, -1.3513635802900846e-06},
                    {0.26147735248806625, -0.8985198869860177, 5.9139695280817353e-06,
                     -3.4914288620887437e-06, 1.693025768776512}),
      3.5574838640677851795e-01);
}

}  // namespace
}  // namespace otgen::testing
