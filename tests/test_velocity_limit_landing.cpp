// Velocity limits far smaller than the velocity swing, in the segments (t, j) a user or the
// independent verifier integrates. Found by NumericRange.RandomSynchronizedAxesSolveAndVerify's
// long run: 9 of its 2·10^6 problems had a velocity 1e-12 to 1.4e-11 of a limit beyond it.
//
// Landing after a hold (5 of them): a ramp from a hold onto a limit 10^4 times smaller than the
// swing before it reached the limit only to a few ulps of that swing, beyond the limit's own
// rounding plus the drift of a plateau's rounding, which is what the verifier allows. The hold
// before the ramp is now shortened by the excess the segments integrate to (profile_builder.cpp,
// land_on_velocity_limits).
//
// Validation (2 of them): the validation allowed a velocity beyond a limit the rounding of the
// largest acceleration times the time elapsed, and counted the target's acceleration among
// them, not only the accelerations reached so far as the verifier does (candidate.cpp).
//
// Landing after a ramp (the other 2): three ramps onto a limit 10^4 times smaller than the swing,
// without a hold; the ramp of opposite jerk before the last one and the last one are now
// shortened alike.
#include <gtest/gtest.h>

#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

// The first axis swings from -0.456 m/s onto vmax = 2.9e-5 and cruises there for 9,743 s; its
// segments ended 8e-16 m/s beyond (1.4e-11 of the limit).
TEST(VelocityLimitLanding, CruiseOnATinyVmaxAfterAHold) {
  const std::vector<AxisProblem> axes{
      position_axis({-0.0022104024873100176, -0.45617053387234896, 0},
                    {-0.0062751954120483858, -1.1410703690242783, -22.342441137196005},
                    {2.8922273171031075e-05, -2.1084616812814083, 3237.5699493233687,
                     -107.3466758895413, 218.72972833130345}),
      position_axis({-0.0060348721021213168, 1574.478468578468, -3.1178861634483477},
                    {-0.0060349022590565826, 52351.707342295027, 25.213735000048679},
                    {58497.564951304739, -6189.2050400187291, 30.209954688093877,
                     -8.3968521074242179, 50.298089370736733})};
  EXPECT_GT(synchronized(axes), 9744.0);
}

// The second axis swings from -650 m/s onto vmax = 0.084 (8.7e-12 of it beyond before).
TEST(VelocityLimitLanding, CruiseOnASmallVmaxAfterALargeSwing) {
  const std::vector<AxisProblem> axes{
      position_axis({0, -765.67648440568178, 398.8325043271908},
                    {0.46269009673721123, -225.75176848908274, -20.129132435974842},
                    {1114.6833771511713, -1806.84991239482, 1937.0306112052419, -222.52455908022901,
                     494.59815739854997}),
      position_axis({84.100989277404452, -649.73767341221992, 0},
                    {84.104707668539262, -3135.4828925144452, -5378.0738799885876},
                    {0.084349459488885045, -3738.9473553697271, 507025.48561972566,
                     -103845.96442923622, 4612.1923764593184}),
      position_axis({0.68559650038608888, 0.00018550450878203199, 0},
                    {-64.215469923316093, -0.00024035409764407815, 0},
                    {0.00018550450878203199, -0.00034004019335640836, 1.8768368312005574,
                     -15.585356524412965, 0.33231739318971487}),
      position_axis({1.0084845216490437e-08, -7.6118174791162216, 0},
                    {-1.1361198602729467e-07, -0.029626723545187483, -0.00053435099156558231},
                    {0.00025892206966468648, -7.6118174791162216, 0.10241398700233513,
                     -0.17523995474263385, 0.0020179903380966183})};
  EXPECT_GT(synchronized(axes), 1.8e6);
}

// The third axis ends on its target velocity, vmax = 0.0085, after a swing to -2.7 m/s: the last
// ramp comes from a hold (1.1e-12 of the limit beyond before).
TEST(VelocityLimitLanding, TargetOnATinyVmaxAfterAHold) {
  const std::vector<AxisProblem> axes{
      position_axis({57.119231464208248, -3740.8625317772699, 0}, {-41864.641668271928, 0, 0},
                    {67.394456653133517, -3740.8625317772699, 1226.2057818808044,
                     -2379.5469519870157, 3.7546001822498747}),
      position_axis({-17981684.330573685, 16.240386856318764, -0.0004547437940509788},
                    {-17981684.330560524, -11.984190059736584, 0},
                    {71.699618128218333, -11.984190059736584, 0.00059285848092598234,
                     -0.0030804809335249076, 35.739244855099493}),
      position_axis({-400.77291027205933, 0, 0}, {-15257.256399327036, 0.0085166707938047915, 0},
                    {0.0085166707938047915, -96.644623979261212, 0.0011565141492312547,
                     -2.6567386851537305, 3.9959581853506629e-06})};
  EXPECT_GT(synchronized(axes), 10789.0);
}

// The first axis ramps from -70.8 m/s through -14.1 onto vmax = vf = 0.0040 in three ramps and
// cruises there for 11,041 s; its segments ended 3.7e-13 m/s beyond (4.7e-12 of the limit past
// the verifier's allowance).
TEST(VelocityLimitLanding, ThreeRampsOntoATinyVmax) {
  const std::vector<AxisProblem> axes{
      position_axis({-41914.615008744426, -70.836444554960423, 157.95105626242292},
                    {-41914.615449439894, 0.0039711720473713059, 0},
                    {0.0039711720473713059, -120845.04658121751, 937.20754348378557,
                     -309.61532794938006, 176.08970753755403}),
      position_axis({0, -2380.8957385063113, 0}, {-219.28634657504531, 0, 0},
                    {8569.3082156267792, -16508.231554145579, 265650.44857230346,
                     -891014.1634378077, 221.05223360022885}),
      position_axis({-1.9820872513193776e-09, -0.0076568184829146719, -0.0045113347755408916},
                    {141904.05205797561, 7.8129638011004756, -1.3022876185989916},
                    {12.877577822794509, -1.9050179874935569, 0.27221439840045925,
                     -1.6700329342247426, 4835.8778678003337})};
  EXPECT_GT(synchronized(axes), 11043.0);
}

// The fourth axis dips onto vmin = -161 at a ramp's interior extremum on its way to a target at
// 8,931 m/s and 2,208 m/s^2: 3.5e-10 m/s beyond it (2.2e-12 of the limit), allowed as the
// rounding of 2,208 m/s^2 over 623 s although the acceleration so far had reached 182 only.
// The neighbour shape ends on the limit.
TEST(VelocityLimitValidation, ExcessAllowedOnlyForTheAccelerationsReached) {
  const std::vector<AxisProblem> axes{
      position_axis({53357925.940722734, 0, 0}, {53357701.429276221, 0, 0},
                    {607.01028410683421, -2591.6787918064865, 0.0011320087096629422,
                     -0.25214156957477468, 1666.4344664405021}),
      position_axis({-448.50959269906542, -5.1689790153250807e-318, 0}, {-448.50959269906542, 0, 0},
                    {1.7214084041875816e-05, -2.3347499519197665e-05, 1.9977787879666322,
                     -0.0060545564447413228, 0.012574889704432381}),
      position_axis({-114473146.43216226, 0.0069171645372675533, 0.0063447757184410128},
                    {-114473147.30933355, -0.001582424164751531, -0.0016047574392178635},
                    {0.0069171659756990262, -0.0026208687118290906, 0.010774536598090146,
                     -0.0022771928717603002, 2274.1974219909171}),
      position_axis({-0.013439669353905656, 0, 0},
                    {0.44433516190877526, 8930.7124225670868, 2208.1815234595601},
                    {230753.61481536337, -161.15359772558469, 2986.8809795100879,
                     -26914.357574134967, 268.155383595898})};
  EXPECT_GT(synchronized(axes), 631.0);
}

}  // namespace
}  // namespace otgen::testing
