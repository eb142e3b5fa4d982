// Step 2's last resorts for an axis at rest at one end (fixed_duration.cpp): where no shape has a
// profile of the synchronization time, an axis whose target is at rest arrives on its own
// optimum and holds the target (arrive_and_wait), and one that starts at rest holds its start
// until its own optimum departs to end at that time (wait_then_depart). Found by
// NumericRange.RandomSynchronizedAxesSolveAndVerify's long run, where 14 of 2·10^6 problems ended
// in ErrorSynchronization: 8 now arrive and wait, 3 wait and depart (the other 3 have an axis
// moving at both ends; see the README).
//
// Arriving: an axis whose motion lies below its positions' resolution, a stop of 1e-8 m at
// p = -4.4e8 (whose ulp is 6e-8). Step 1's optimum ends within that resolution of the target;
// the shapes solve for the position exactly and meet it only at durations far longer (Ruckig
// 0.17.3's own minimum of the first problem's axis is 0.0675 s against otgen's 0.000626 s).
#include <gtest/gtest.h>

#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

// The axis' own optimum at `duration`, as the synchronization asks for it: ends with a hold
// of its target at rest that lasts the rest of the duration.
void expect_waits_at_target(const AxisProblem& axis, double duration) {
  Profile own;
  const Profile p = verified_fixed_duration(axis, duration, &own);
  EXPECT_EQ(p.j[kPhases - 1], 0.0);
  EXPECT_NEAR(p.t[kPhases - 1], duration - own.duration, 1e-12 * duration);
  EXPECT_EQ(p.boundary[kPhases - 1].v, 0.0);
  EXPECT_EQ(p.boundary[kPhases - 1].a, 0.0);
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

// Departing: beside velocity limits 10^9 apart (vmax = 2.6e-5, vmin = -20424) the third axis
// creeps at vmax for 2.6e5 s to get behind its target, which passes at -43 m/s; asked to last 8%
// longer (the fourth axis' minimum), the shapes find no profile. It now waits 20,278 s first.
TEST(WaitThenDepart, CreepBesideAVelocityLimitTenToTheNineTimesLarger) {
  const std::vector<AxisProblem> axes{
      position_axis({176.55715468255019, 2.4119038280525564, 0.00042086023163464056},
                    {35376.351720000304, 0.075862475215000003, 5.3577328015605826e-05},
                    {2.4125029228025756, -0.7920629405714712, 0.00048970712473255418,
                     -0.00019149439961244798, 8.1123726089428399e-05}),
      position_axis({5265.9603501135452, -1045.4149950050926, 0},
                    {5265.9603501135452, -134.00733668078328, -3.70853581190811},
                    {2380.3160803839255, -1045.4149950050926, 11.827946278448199,
                     -23.210721811609965, 0.030085525499058158}),
      position_axis({0, 0, 0}, {-6.0711471358576491e-08, -43.372277465350045, -187.31855365747637},
                    {2.5848571487674462e-05, -20423.675888702808, 56.887494064623148,
                     -240.06722853118765, 404.50054370373175}),
      position_axis({-6.1964326435094837e-12, -4.2575420714703371, 4.0141299530353036},
                    {-6.1964326435094837e-12, -6.7737034277198118, 4.777669301058542},
                    {5.1662913681524117e-05, -6.7743035495791579, 5.7141933583581324,
                     -1.7869800808277663, 19017.907442294716})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 4u);
  EXPECT_EQ(T, minima[3]);
  Profile own;
  const Profile p = verified_fixed_duration(axes[2], T, &own);
  EXPECT_EQ(p.j[0], 0.0);
  EXPECT_NEAR(p.t[0], T - own.duration, 1e-12 * T);
  EXPECT_EQ(p.boundary[1].p, axes[2].start.p);
  EXPECT_EQ(p.boundary[1].v, 0.0);
}

}  // namespace
}  // namespace otgen::testing
