// Replans that NumericRange.RandomSynchronizedAxesSolveAndVerify's long run (2·10^6 problems,
// 3·10^6 replans) found arriving far from the remainder: a state sampled on the plan lay beyond
// a velocity limit, so the replan braked, or the slowest axis' minimum came out a few ulps of its
// position past another axis' only duration. Each is planned and replanned as a control loop
// would (synchronized: every axis verified, the replans arriving with the plan).
#include <gtest/gtest.h>

#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

// A hold of 856 s after the last ramp, onto a cruise at vmax = 0.0064: the validation's level
// there is that ramp's rounding, -3.3e-14 m/s^2, which the segments end on af = 0 without
// (profile_builder.cpp, level_end). The states kept it, and integrated back from the target
// the cruise began 2.8e-11 beyond vmax: replanned from a state in it, the axis braked and
// arrived 1.9e-6 s late (problem 773452).
TEST(ReplansNearLimits, HoldAfterTheLastRampIsAtTheTargetAccelerationInTheStatesToo) {
  const std::vector<AxisProblem> axes{
      position_axis({0, 0, 0}, {0, 1.5750256090898063, 0.0027420620096619713},
                    {1.9207618917489848, -3.3539243677792685, 0.0042828405638464804,
                     -0.00049427461866043793, 933484.5417043115}),
      position_axis(
          {0, 4.9406564584124654e-324, 0}, {-0.48653774337576899, -160.17856721927512, 0},
          {70.19654600180462, -200.00141880893756, 781781.8368116538, -1000000, 8837.847836554487}),
      position_axis({-127643.53417985266, -83.752986320726279, 583.6749216056977},
                    {-154815.83032285038, 0.006441752324488269, 0},
                    {0.006441752324488269, -376.65566047597042, 698.02928993726778,
                     -167.02873982491909, 206082.92676769188}),
      position_axis({7.3479764359476689e-06, -10.299352676953658, 0},
                    {0.0016733967783869215, -0.0078807588634277666, -0.028923815199432747},
                    {5.5892727817594379, -7.274820129737213, 82.126385147024223,
                     -47.702072032754877, 7518.3024191525601})};
  InputParameter<kDynamicDOFs> input(axes.size());
  for (std::size_t k = 0; k < axes.size(); ++k) {
    input.current[k] = axes[k].start;
    input.target[k] = axes[k].target;
    input.limits[k] = axes[k].limits;
  }
  Generator<kDynamicDOFs> generator(0.001);
  Trajectory<kDynamicDOFs> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  // Every state of the cruise's axis within its velocity limit (as the input check judges).
  const Profile& cruise = trajectory.profile(2);
  for (double share = 0.05; share < 1.0; share += 0.05) {
    const State s = cruise.at_time(share * trajectory.duration());
    EXPECT_LE(s.v, axes[2].limits.vmax * (1 + 2.5e-13)) << "at " << share << " of the duration";
  }
  expect_bellman(input, trajectory, generator);
}

// A start on vmax, ramping its acceleration of 0.0085 to zero there, toward a target on vmax:
// a cruise and nothing more. A profile with a final dip onto aMin and back, whose hold at aMin
// came out -5.6e-6 s, passed the durations' test (1e-10 of a velocity of 5.1e9 normalized
// units) and, clamped, the final velocity's (its miss of 3e-8 m/s is 7e-12 of the speed): it
// cruised 3e-8 beyond vmax, and replanned 1e-6 of its duration before the end the axis braked
// and went the long way round, 1.86e6 s (candidate.cpp; problem 314910).
TEST(ReplansNearLimits, ClampedHoldIsRoundingOnlyWhereItsVelocityIs) {
  const AxisProblem onto_vmax =
      position_axis({-42120.374524400679, 4173.6513163477657, 0.0085154537188307355},
                    {13437.319809652967, 4173.6513163854479, 0},
                    {4173.6513163854479, -7471.9671981204856, 0.028065383150842674,
                     -0.005351071073130171, 962.16613429140409});
  const AxisProblem at_rest =
      position_axis({-46771.764151912357, 0, -1.4821969375237396e-323}, {-46771.764151912357, 0, 0},
                    {506.08050303802639, -1466.7626964743665, 0.00090878777617092775,
                     -3.7679369894037555, 1.3181230310248864e-05});
  AxisSolution solution;
  ASSERT_EQ(solve_axis(onto_vmax, solution), Result::Working);
  // (The cruise only: no phase reaches aMin.)
  for (std::size_t k = 0; k <= kPhases; ++k) {
    EXPECT_GT(solution.optimal.boundary[k].a, onto_vmax.limits.amin / 2) << "boundary " << k;
  }
  EXPECT_NEAR(synchronized({onto_vmax, at_rest}), 13.311532306481432, 1e-9);
}

// Replanned 1e-6 of a 6.1e6 s plan before its end: the slowest axis cruises at vmax = 3.9e-5 m/s
// at 238 m, and its minimum came out 4.6e-9 s (six ulps of its position at that speed) longer
// than the remainder, just past the only duration another axis reaches before 95 s (a rigid
// remainder at 150519 m/s): the axes arrived 6.9e5 s later. The slowest axis' cruise is
// shortened to that duration instead (synchronization.cpp, shorten_at_rest; problem 312763).
TEST(ReplansNearLimits, SlowestMinimumJustPastAnotherAxisOnlyDurationIsThatDuration) {
  const std::vector<AxisProblem> axes{
      position_axis({237.85105444693994, 3.8803193215323536e-05, 0},
                    {-0.1774098375362442, -555.24629993284861, 261.47468061119559},
                    {3.8803193215323536e-05, -2035.3197718145882, 591.40338099817882,
                     -774.62379839033053, 9909.1666065409008}),
      position_axis({-16.336044074910532, 2.2987808080936794, 0.14494247718470704},
                    {0.00029413881543847948, 2.9476261157187977, 0.066614382286158236},
                    {8.5712557419969126, -5.0358070463050115, 4.4627967708202938,
                     -1.8289129698874331, 0.012769488790575472}),
      position_axis({72.376288816757608, 3.9249162969282776, 2.5884511133746002e-06},
                    {96.451789648978888, 3.9249321744976711, 0},
                    {4.6258118473004872, -0.66277702156576312, 0.0056750719254738003,
                     -1477.6892879178095, 701.08983689953902}),
      position_axis({-923282.0398375229, 150518.50659409291, 0.049076452030286356},
                    {3.1302692351004795e-11, 150518.80762878311, 0},
                    {150518.80762878311, -154469.49704547823, 1.0831043563399108,
                     -0.72172643943546499, 2610.7904928391081})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  // What remained of the plan; the slowest axis' own minimum is 4.6e-9 s longer.
  EXPECT_NEAR(T, 6.1340039670467377, 1e-8);
  EXPECT_GT(minima[0], T + 4e-9);
}

}  // namespace
}  // namespace otgen::testing
