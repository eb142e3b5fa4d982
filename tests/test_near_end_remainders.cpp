// Remainders of synchronized profiles replanned in their last 2% in a moving target's frame
// (InterceptionFrames.OnlineLoopConverges, loops 83, 137, 175 and 185 of 92 time-synchronized
// ones): the frame change rounds the relative state to the absolute positions' ulps, which
// leaves it 1e-10 off the final piece it was on. Each was an error; each must solve, and every
// profile must pass the independent verifier.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "otgen/otgen.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

AxisProblem to_rest(const State& start, const Limits& limits) { return {start, {}, limits}; }

double slowest(const std::vector<double>& minima) {
  double t = 0.0;
  for (double m : minima) t = std::max(t, m);
  return t;
}

// Axis 2's Step 2 has no profile at the slowest minimum, 4e-10 s above its own: its short
// phases are 1e-5 of its long ramp, and its polynomials' coefficients rounding. The
// synchronization is lengthened (synchronize_time_solved), by at most 4.1e-6 relative. (Ruckig
// 0.17.3 answers 0.098126986, 5.5e-7 relative above the slowest minimum.)
TEST(NearEndRemainders, SynchronizationStepsOverAHoleOfStep2) {
  const std::vector<AxisProblem> axes = {
      to_rest({-0.00074823495845108279, 0.017307435794424897, -0.20152491723319804},
              {1.7689935514780297, -1.5766434522428241, 3.1877855069105685, -0.20152491723319799,
               8.2312183798573866}),
      to_rest({0.00095125584739008673, -0.029083318803900138, 0.59278789890915884},
              {1.4079935422094072, -0.49507785138486793, 0.66211562491804943, -0.30334091190433465,
               6.041220664366131}),
      to_rest({8.1613760393395296e-05, -0.0024952267267732697, 0.050858714549933667},
              {1.5106705836128735, -0.7269460871481368, 1.3634620668064448, -0.86967898638244301,
               0.51831138562505497})};
  std::vector<double> minima;
  const double duration = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 3u);
  EXPECT_GE(duration, slowest(minima));
  EXPECT_LE(duration, slowest(minima) * (1 + 4.1e-6));
}

// No Step-1 case validates: the lone final ramp ends 9.1e-12 m/s off the target (1.5 times the
// validation's tolerance) and the corrections are 1e-10 of the ramp. Step 2 just above the
// ramp's duration gives the profile (near_piece_rescue.hpp), 2.4e-10 relative above Ruckig
// 0.17.3's 0.06300834776350165 s.
TEST(NearEndRemainders, StepOneJustOffTheFinalRamp) {
  const AxisProblem axis =
      to_rest({0.00061321779321121817, -0.029196978560485476, 0.92676540783198591},
              {0.16293930704909398, -0.63812643684991566, 4.4096634333069149, -0.99509112736862226,
               14.708613078635688});
  AxisSolution solution;
  ASSERT_EQ(solve_axis(axis, solution), Result::Working);
  expect_verified(axis, solution.optimal);
  const double ramp = axis.start.a / axis.limits.jmax;
  EXPECT_GE(solution.optimal.duration, ramp);
  EXPECT_NEAR(solution.optimal.duration, 0.06300834776350165, 1e-9 * ramp);
}

// The remainders of synchronized profiles that end early and wait at their target at rest,
// replanned from states their positions resolve only to their rounding: a lone final ramp (axis
// 0, 1.4e-8 s before the others; axis 1 already waits) and the ramp pair from the position (axis
// 0, 1.7e-9 s before axis 1). Step 2's shapes lose the wait; the piece then holds the target
// (fixed_duration.cpp, final_piece). Ruckig 0.17.3 finds only slower minima for those axes
// (0.1236584 s and 0.0397312 s), whose synchronization is then slower.
// Replanned from their states (verified_synchronization.hpp): the ramp pair's axis 0 ends 1.0e-12
// m/s off its target in the segments (2.8e-10 of its swing, which the validation accepts); its
// states at 0.1 and 0.37 of the duration, in its long ramp, the phase holding the middle, were
// integrated forward from the start, and replanned from there the lone ramp had to make up that
// velocity: 9.4e-7 s late. That phase is now integrated back from the target (types.cpp,
// at_time; profile_builder.cpp, anchor_end_on_target).
TEST(NearEndRemainders, PieceWaitsAtItsTarget) {
  std::vector<double> minima;
  const std::vector<AxisProblem> lone_ramp = {
      to_rest({0.00041972870076367741, -0.01020939929811715, 0.16555429548764045},
              {1.3222684444117372, -2.8947303178620389, 3.6484011665191032, -3.1680861311097317,
               1.3423034966861827}),
      to_rest({0, 0, 0}, {0.81770191732463038, -1.0211818482303825, 0.45343374809974979,
                          -0.42271110743225038, 48.324045518855506}),
      to_rest({0.0010930141721237074, -0.026586261191907573, 0.43111931646806928},
              {1.8909859302487324, -1.9997464644390301, 0.65259679349546806, -0.79410464518735602,
               3.4954870805314515})};
  const double after_lone_ramp = synchronized(lone_ramp, &minima);
  EXPECT_EQ(after_lone_ramp, slowest(minima));
  const std::vector<AxisProblem> ramp_pair = {
      to_rest({4.806398064793882e-05, -0.0036292711225810459, 0.18269549182990585},
              {0.60896619921523665, -1.7142638800470071, 2.9185633856218702, -1.3498618359889885,
               4.5983947750993135}),
      to_rest({0.00020008842196017618, -0.013664465665182313, 0.49763565090555412},
              {0.16719622858178751, -0.87762232340801982, 0.49763565090555412, -0.42325344028013906,
               20.28104795652461})};
  const double after_ramp_pair = synchronized(ramp_pair, &minima);
  EXPECT_EQ(after_ramp_pair, slowest(minima));
}

}  // namespace
}  // namespace otgen::testing
