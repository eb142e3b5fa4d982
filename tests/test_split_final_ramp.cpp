// Step 2's last resort for a target that accelerates (fixed_duration.cpp, split_final_ramp): its
// last ramp from zero acceleration is split off, the shapes are searched to that ramp's start,
// and the ramp is appended. Both targets here lie on the edge of their envelope at vmax
// (vf + af |af| / (2 jmax) = vmax, to rounding), so they are reached only through a cruise on
// vmax, beside a vmin 10^4 to 10^5 times larger; asked to last 5.2 and 435 times their own
// minimum, the shapes found no profile and the problems ended in ErrorSynchronization. Found by
// NumericRange.RandomSynchronizedAxesSolveAndVerify's long run (2 of its 2·10^6 problems);
// Ruckig 0.17.3 fails both.
#include <gtest/gtest.h>

#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

// The axis' profile at `duration` ends with the target's last ramp: the target's jerk, from zero
// acceleration.
void expect_ends_with_the_ramp(const AxisProblem& axis, double duration) {
  const Profile p = verified_fixed_duration(axis, duration);
  std::size_t last = 0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (p.t[k] > 0.0) last = k;
  }
  const double jerk = axis.target.a > 0.0 ? axis.limits.jmax : -axis.limits.jmax;
  EXPECT_EQ(p.j[last], jerk);
  EXPECT_GE(p.t[last], axis.target.a / jerk);
}

// The fourth axis creeps at vmax = 3.1e-5 (vmin = -12.5) to arrive at -0.46 m/s and -55.6 m/s^2;
// the slowest axis takes 36,606 s, 435 times its minimum.
TEST(SplitFinalRamp, TargetOnItsEnvelopeEdgeAtATinyVmax) {
  const std::vector<AxisProblem> axes{
      position_axis({-3322410.8350705905, 0, 0}, {-3322410.8349313661, -3.1819975218175096e-06, 0},
                    {9.1798688259551379e-06, -8.5116730788742237e-06, 0.35967978731682143,
                     -1.8235439598654049, 1.2211871178399147e-05}),
      position_axis({1.4821969375237396e-323, 30304.789166808812, 235.53868160019891},
                    {7.1422715938517998, 0.37943841605381123, 0.020946178663268006},
                    {30312.710191327842, -8000.0329646519531, 372.03279119294263,
                     -181.12594423900251, 3501.9756848795391}),
      position_axis({0, -65902.894604112633, -4.38936769230774}, {-729.15631710199852, 0, 0},
                    {15303.711726385041, -65902.902239984294, 6.0642233832603507,
                     -7.1061769008933817, 608.40454994910738}),
      position_axis({1.8051779527910449e-06, -5.4187759482468013e-05, -0.0018267169088013106},
                    {7.841898005408461e-06, -0.46196893003542894, -55.584786597598253},
                    {3.051585038021265e-05, -12.494291962139766, 191.15132034279233,
                     -208.85289795861343, 3343.8010896058536})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 4u);
  EXPECT_EQ(T, minima[2]);
  expect_ends_with_the_ramp(axes[3], T);
}

// The third axis is braked from 0.146 m/s onto vmax = 0.049 (vmin = -17,171), creeps 1,041 m and
// ramps down to -7,287 m/s at -34,000 m/s^2; the slowest axis takes 110,310 s, 5.2 times its
// minimum.
TEST(SplitFinalRamp, BrakedStartToATargetOnItsEnvelopeEdge) {
  const std::vector<AxisProblem> axes{
      position_axis({0, -1.4255864776150266e-05, -8.3082678063375672e-06},
                    {0.00020004544255412408, 2.5138726332377224e-05, 0},
                    {2.5138726332377224e-05, -1.4707447491654778e-05, 9.0639295552525756e-05,
                     -9.5435268214754565e-06, 7.6428206363818822e-05}),
      position_axis({0, 6.9458897462720177, -0.00084961916365975136},
                    {8.8337624861467334e-09, 6.5516304961491283, -0.00016452254391445995},
                    {9.4008258670786482, -1.6665317293770516, 0.00059753264118317015,
                     -0.00029128835906699327, 7.7243241191011665}),
      position_axis({0, 0.14623816540695064, 0}, {0, -7286.7297326460412, -33997.257964818709},
                    {0.049056846292111808, -17170.613464336719, 39285.686250261839,
                     -291800.29119577864, 79308.949984397303})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 3u);
  EXPECT_EQ(T, minima[1]);
  expect_ends_with_the_ramp(axes[2], T);
}

}  // namespace
}  // namespace otgen::testing
