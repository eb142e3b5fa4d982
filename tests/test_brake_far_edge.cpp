// Starts beyond the velocity envelope whose brake ends on the far envelope edge (the ramp to
// zero acceleration after it lands on the other velocity limit): rounding left that end an ulp
// beyond the edge, and Step 1 had no profile (brake.cpp). Found as 3,533 ErrorNoProfile among
// the 2,000,000 single-axis problems of the results fingerprint (tests/support/fingerprint.hpp);
// Ruckig 0.17.3 solves 1,216 of them, otgen now every one, to 7e-13 of Ruckig's durations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "otgen/axis.hpp"
#include "support/fingerprint.hpp"
#include "verifier/verifier.hpp"

namespace otgen::testing {
namespace {

bool verified(const AxisProblem& problem, const Profile& profile, std::string& why) {
  const verify::VerifyReport report = verify::verify_profile(problem, profile);
  const verify::Tolerances tol = verify::tolerances_for(problem);
  if (verify::ok(report, tol)) return true;
  why = verify::failures(report, tol);
  return false;
}

// From a0 = 14.5 (jmax 0.41) the velocity swings to 258 against vmax = 0.0526: the brake ramps
// for 39.6 s and holds amin for 151.5 s, and the ramp after it lands on vmin, from where the
// axis cruises back 26,714 m. Ruckig 0.17.3: 508315.60765416099 s.
TEST(BrakeFarEdge, CruiseBackAfterABrakeOntoTheFarEdge) {
  const AxisProblem problem{{-2.5555933284852621, -0.030148771725164985, 14.542533981430829},
                            {0.958697350950521, 0, 0},
                            {0.052580738308562955, -0.052580738308562955, 20.254596608090406,
                             -1.6603750146327141, 0.40942267048432546}};
  AxisSolution solution;
  ASSERT_EQ(solve_axis(problem, solution), Result::Working);
  std::string why;
  EXPECT_TRUE(verified(problem, solution.optimal, why)) << why;
  EXPECT_NEAR(solution.optimal.duration, 508315.60765416099, 1e-9 * 508315.6);
  EXPECT_GT(solution.optimal.brake_duration(), 190.0);
}

// The fingerprint's problems (limits 0.01 to 100 of any asymmetry, starts inside and 1.5 times
// beyond them, targets at rest and moving, a fifth with the velocity interface): every one
// solves or is answered unreachable, and every profile passes the independent verifier.
// 20,000 problems (OTGEN_LONG_TESTS=1: 2,000,000).
TEST(BrakeFarEdge, FingerprintProblemsAllSolve) {
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
  const std::size_t count = long_tests && std::string(long_tests) == "1" ? 2000000 : 20000;
  FingerprintRng rng(0x5eed2026);
  std::size_t solved = 0, unreachable = 0, failed = 0, wrong = 0;
  for (std::size_t i = 0; i < count; ++i) {
    AxisProblem p;
    random_axis(rng, p.start, p.target, p.limits, p.interface);
    AxisSolution s;
    const Result r = solve_axis(p, s);
    if (r == Result::ErrorUnreachableTarget) {
      ++unreachable;
      continue;
    }
    if (is_error(r)) {
      if (++failed <= 5) ADD_FAILURE() << "problem " << i << ": " << result_name(r);
      continue;
    }
    ++solved;
    std::string why;
    if (!verified(p, s.optimal, why) && ++wrong <= 5)
      ADD_FAILURE() << "problem " << i << ": " << why;
  }
  std::printf("%zu problems: %zu solved, %zu unreachable, %zu errors, %zu not verified\n", count,
              solved, unreachable, failed, wrong);
  EXPECT_EQ(failed, 0u);
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace otgen::testing
