// Starts beyond the velocity envelope whose brake ends on the far envelope edge (the ramp to
// zero acceleration after it lands on the other velocity limit): rounding left that end an ulp
// beyond the edge, and Step 1 had no profile (brake.cpp). Found as 3,533 ErrorNoProfile among
// the 2,000,000 single-axis problems of the results fingerprint (tests/support/fingerprint.hpp);
// Ruckig 0.17.3 solves 1,216 of them, otgen now every one, to 7e-13 of Ruckig's durations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "otgen/axis.hpp"
#include "support/closed_loop.hpp"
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

// In a closed loop: memoryless replanning every cycle from the state the last plan commanded,
// about 200 cycles per plan, for the first ten of the fingerprint's problems that were
// ErrorNoProfile (indices 33 to 5947 of its single-axis problems): every replan ok and verified,
// each ending when the one before it did (Bellman), the loop finishing in the cycle the first plan
// said. The replans start inside the brake, on the far edge and after it.
TEST(BrakeFarEdge, ClosedLoopsReplanFromTheirOwnStates) {
  const std::size_t indices[] = {33, 1618, 1883, 2386, 2551, 2943, 3438, 3889, 5529, 5947};
  FingerprintRng rng(0x5eed2026);
  std::size_t next = 0, loops = 0, cycles = 0;
  for (std::size_t i = 0; next < std::size(indices); ++i) {
    AxisProblem p;
    random_axis(rng, p.start, p.target, p.limits, p.interface);
    if (i != indices[next]) continue;
    ++next;
    AxisSolution s;
    ASSERT_EQ(solve_axis(p, s), Result::Working) << "problem " << i;
    closed_loop::Loop loop;
    loop.problem.axes = 1;
    loop.problem.index = i;
    loop.problem.axis[0].problem = p;
    loop.problem.axis[0].degenerated = true;
    loop.sync = Synchronization::None;
    loop.cycle = 1 / 200.5;  // of the first plan (a sub-cycle remainder at the end)
    loop.feedback = closed_loop::Feedback::Replan;
    const closed_loop::LoopOutcome out = closed_loop::run_loop(loop);
    EXPECT_TRUE(out.passed) << "problem " << i << ": " << out.failure << "\n" << out.reproducer;
    loops += out.passed;
    cycles += out.cycles;
    EXPECT_EQ(out.cycles, out.expected_cycles) << "problem " << i;
  }
  std::printf("%zu of %zu loops passed, %zu cycles\n", loops, std::size(indices), cycles);
  EXPECT_GE(cycles, 200 * std::size(indices));
}

}  // namespace
}  // namespace otgen::testing
