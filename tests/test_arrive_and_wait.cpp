// An axis whose motion lies below its positions' resolution, synchronized to a slower one: a
// stop of 1e-8 m at p = -4.4e8 (whose ulp is 6e-8). Step 1's optimum ends within that
// resolution of the target; the shapes solve for the position exactly and meet it only at
// durations far longer (Ruckig 0.17.3's own minimum of the first problem's axis is 0.0675 s
// against otgen's 0.000626 s), so Step 2 had no profile of the synchronization time and the
// problem ended in ErrorSynchronization. A target at rest is now reached on the axis' own
// optimum and held until the synchronization time (fixed_duration.cpp, arrive_and_wait).
// Found by NumericRange.RandomSynchronizedAxesSolveAndVerify's long run (6 of 2·10^6).
#include <gtest/gtest.h>

#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

AxisProblem position_axis(State start, State target, Limits limits) {
  AxisProblem p;
  p.start = start;
  p.target = target;
  p.limits = limits;
  return p;
}

// The axis' own optimum at `duration`, as the synchronization asks for it: ends with a hold
// of its target at rest that lasts the rest of the duration.
void expect_waits_at_target(const AxisProblem& axis, double duration) {
  AxisSolution own;
  ASSERT_EQ(solve_axis(axis, own), Result::Working);
  Profile p;
  ASSERT_EQ(
      solve_fixed_duration(axis, duration, p, own.optimal.direction, -1, nullptr, &own.optimal),
      Result::Working);
  EXPECT_EQ(p.duration, duration);
  EXPECT_EQ(p.j[kPhases - 1], 0.0);
  EXPECT_NEAR(p.t[kPhases - 1], duration - own.optimal.duration, 1e-12 * duration);
  EXPECT_EQ(p.boundary[kPhases - 1].v, 0.0);
  EXPECT_EQ(p.boundary[kPhases - 1].a, 0.0);
  expect_verified(axis, p);
}

// A braked start (a0 = 0.135 beyond amax = 0.101) at p = -2.0e8 whose target is its start
// position at rest, beside an axis of 0.00112 s.
TEST(ArriveAndWait, BrakedStopBelowThePositionResolution) {
  const std::vector<AxisProblem> axes{
      position_axis({-202916915.42916417, -6.3396680668604475e-05, 0.13492428507701407},
                    {-202916915.42916417, 0, 0},
                    {0.00013259485064901944, -0.00028488865540131835, 0.10136545741191168,
                     -8.8441696662022018e-06, 53478.118326904209}),
      position_axis({5484.949763404481, -0.067908820418575572, 0},
                    {5484.9497605082852, 0, -4.9406564584124654e-324},
                    {0.050193992772146985, -0.067908820418575572, 18767.11385462102,
                     -93479.846876220661, 859770.0003241282})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 2u);
  EXPECT_EQ(T, minima[1]);
  expect_waits_at_target(axes[0], T);
}

// Four axes; the second stops from -2.7e-6 m/s at p = -4.4e8 in 0.0176 s and waits for the
// slowest, 0.0559 s.
TEST(ArriveAndWait, StopBelowThePositionResolutionAmongFourAxes) {
  const std::vector<AxisProblem> axes{
      position_axis({-5.0824146647212799e-05, 3.7250067983303871e-06, 0},
                    {-5.0824146647212799e-05, -7.8820565995436114e-06, 0},
                    {3.7250067983303871e-06, -1.714369842592873e-05, 2793.3103069663844,
                     -4435.652436314128, 3.8692458251906134}),
      position_axis({-439067837.55028903, -2.7476920553453926e-06, -7.6817897105495863e-07},
                    {-439067837.55028903, 0, 0},
                    {3.678687756103643e-06, -2.747692055347425e-06, 0.00015605146216937277,
                     -2.1130631085980588e-06, 92569.673508475957}),
      position_axis({0, -3.0126789106155443e-318, -2.4248396051936292e-318}, {0, 0, 0},
                    {22889.996752416337, -44585.744705669953, 29.451338368544643,
                     -51.36596896368512, 179.78483730352326}),
      position_axis({717544.10865420278, -0.95711141114372822, 39.888571330312175},
                    {717544.10861028277, 0, 0},
                    {0.081525677232097929, -158.13556677348257, 122.01323533040809,
                     -79.824068760345767, 231936.27498297449})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 4u);
  EXPECT_EQ(T, minima[3]);
  expect_waits_at_target(axes[1], T);
}

}  // namespace
}  // namespace otgen::testing
