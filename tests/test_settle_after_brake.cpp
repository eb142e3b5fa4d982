// A braked axis synchronized to a duration thousands of times its own minimum: after its brake
// it must creep (8.4e-6 m/s against vmax = 0.027), and from the brake's end, where the
// acceleration is still at 21 m/s^2, the shapes' polynomials lose that creep to cancellation
// (a velocity of 1e-4 of the start's swing, held for 1e6 s). Step 2 then settles the
// acceleration to zero at maximum jerk after the brake and searches from there, as it does for
// a moving start inside the limits (fixed_duration.cpp, append_settle_to_brake). Found as 154
// ErrorSynchronization among the 200,000 Generator problems of the results fingerprint
// (tests/support/fingerprint.hpp), 16 of them with every axis' minimum within 1e7 s; Ruckig
// 0.17.3 fails all of them (its trajectory duration limit, or no profile).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "otgen/otgen.hpp"
#include "support/fingerprint.hpp"
#include "support/verified_synchronization.hpp"
#include "verifier/verifier.hpp"

namespace otgen::testing {
namespace {

// The third axis' start (a0 = 19 against amin = -0.011) swings to 32 m/s and 46 km past its
// target, then cruises back for 1.04e6 s; the first axis (own minimum 384 s) is braked from
// a0 = -29.6 by one ramp, so the settling ramp is the brake's second piece.
TEST(SettleAfterBrake, OneRampBrakeSettlesInItsSecondPiece) {
  const std::vector<AxisProblem> axes{
      position_axis({-3.8465536526030881, 0.02083488559787109, -29.642728600923956},
                    {4.8500007963587333, -0.013113710460124418, 0},
                    {0.027496542205280292, -0.027496542205280292, 79.873746268286069,
                     -79.873746268286069, 97.859336094086999}),
      position_axis({4.7096776666465967, 0.15821584148556153, 4.4663374722833309},
                    {2.3731090736371936, 0, 0},
                    {0.4284418990830941, -0.010686552072220806, 6.1582493475500204,
                     -0.32955000404972856, 60.698555390697294}),
      position_axis({3.5750155947936513, -0.029354561449207221, 19.074278499162336},
                    {-6.0469527364259807, 0, 0},
                    {0.044367016113542546, -0.044367016113542546, 82.273904998773261,
                     -0.011399360222977432, 5.6171043673099055})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 3u);
  EXPECT_NEAR(T, minima[2], 1e-12 * minima[2]);  // the slowest minimum, no retry past it
  EXPECT_GT(T / minima[0], 2000.0);
  // (The settled profile itself: its brake ramp, then the settling ramp of opposite jerk.)
  const Profile settled = verified_fixed_duration(axes[0], T);
  EXPECT_GT(settled.brake_t[1], 0.0);
  EXPECT_EQ(settled.brake_j[1], -settled.brake_j[0]);
}

// The second axis is braked by a ramp onto amax and a hold there (two pieces): the settling
// ramp begins its first phase, which ramps on with the same jerk (4.4e6 s, 9.5e4 times the
// axis' own minimum).
TEST(SettleAfterBrake, RampAndHoldBrakeSettlesInTheFirstPhase) {
  const std::vector<AxisProblem> axes{
      position_axis({-6.0060790952337006, -15.015122493644387, 0}, {7.4261093409931291, 0, 0},
                    {47.392849860442858, -47.392849860442858, 0.017223751353397487,
                     -0.017223751353397487, 4.8800985165141801}),
      position_axis({7.51620282046078, -0.15648723595498837, -6.4099169907011522},
                    {-4.9454622939715946, -0.050534408887469899, 0},
                    {0.10647070071020176, -0.10647070071020176, 4.4044350120063758,
                     -4.4044350120063758, 4.8872487249969039}),
      position_axis({1.781208950789555, 0.13012540910707582, 3.0175129465115154},
                    {-4.5134826457758193, 0, 0},
                    {0.4381154088839217, -0.4381154088839217, 4.9290724186870474,
                     -0.01836271538422414, 0.017360944563473143}),
      position_axis({1.0509776223851635, 0, 0},
                    {-6.7527830329700507, -0.098438257187113437, -0.43140616905250107},
                    {0.36938934753614722, -0.36938934753614722, 0.17183130937291549,
                     -1.1967050658281941, 8.6459432208647495})};
  std::vector<double> minima;
  const double T = synchronized(axes, &minima);
  ASSERT_EQ(minima.size(), 4u);
  EXPECT_NEAR(T, minima[2], 1e-12 * minima[2]);
  const Profile settled = verified_fixed_duration(axes[1], T);
  EXPECT_GT(settled.brake_t[1], 0.0);
  EXPECT_EQ(settled.brake_j[1], 0.0);  // the hold at amax
  EXPECT_EQ(settled.j[0], -settled.brake_j[0]);
}

// Generator problems of the fingerprint's distribution (1 to 4 axes, limits 0.01 to 100 of any
// asymmetry, a tenth of the starts 1.5 times beyond them, targets at rest and moving, a fifth
// with the velocity interface; time, phase and time-if-necessary synchronization, a fifth with
// a minimum duration), from a seed of their own: none ends in ErrorSynchronization or
// ErrorNoProfile, and every axis of every trajectory passes the independent verifier. 200,000
// problems (20,000 in the sanitizer build; OTGEN_LONG_TESTS=1: 2,000,000); the runtime before
// the settling had 154 ErrorSynchronization in the fingerprint's own 200,000.
TEST(SettleAfterBrake, FingerprintGeneratorProblemsSynchronize) {
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
#ifdef OTGEN_SANITIZED_BUILD
  const std::size_t standard = 20000;
#else
  const std::size_t standard = 200000;
#endif
  const std::size_t count = long_tests && std::string(long_tests) == "1" ? 2000000 : standard;
  FingerprintRng rng(0x5e771e);
  std::size_t ok = 0, unreachable = 0, failed = 0, wrong = 0, braked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const InputParameter<kDynamicDOFs> input = random_generator_input(rng);
    const std::size_t n = input.size();
    Generator<kDynamicDOFs> generator(0.001);
    Trajectory<kDynamicDOFs> trajectory;
    const Result r = generator.calculate(input, trajectory);
    if (r == Result::ErrorUnreachableTarget) {
      ++unreachable;
      continue;
    }
    if (is_error(r)) {
      if (++failed <= 5) ADD_FAILURE() << "problem " << i << ": " << result_name(r);
      continue;
    }
    ++ok;
    for (std::size_t k = 0; k < n; ++k) {
      AxisProblem p;
      p.start = input.current[k];
      p.target = input.target[k];
      p.limits = input.limits[k];
      p.interface = input.interface[k];
      const Profile& profile = trajectory.profile(k);
      if (profile.brake_duration() > 0.0) ++braked;
      const verify::VerifyReport report = verify::verify_profile(p, profile);
      const verify::Tolerances tol = verify::tolerances_for(p);
      if (!verify::ok(report, tol) && ++wrong <= 5) {
        ADD_FAILURE() << "problem " << i << " axis " << k << ": " << verify::failures(report, tol);
      }
    }
  }
  std::printf(
      "%zu problems: %zu ok (%zu braked axes), %zu unreachable, %zu errors, %zu axes "
      "not verified\n",
      count, ok, braked, unreachable, failed, wrong);
  EXPECT_EQ(failed, 0u);
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace otgen::testing
