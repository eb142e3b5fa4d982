// Closed loops through Generator::update, fed back with the state it commanded, or with that
// state read back a few ulps off (see support/closed_loop.hpp): every cycle ok, the plan
// verified, every loop finishes in the cycle its first plan said (read back: within a cycle of
// it, or of a later plan's where the reading moved it, see closed_loop.hpp) and stays finished
// while the target is held. OTGEN_LONG_TESTS=1 runs a hundred times as many loops.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "support/closed_loop.hpp"

namespace otgen::testing::closed_loop {
namespace {

std::size_t loop_count(std::size_t default_count) {
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
  if (long_tests && std::string(long_tests) == "1") return 100 * default_count;
#ifdef OTGEN_SANITIZED_BUILD
  return default_count / 4;
#else
  return default_count;
#endif
}

constexpr std::uint64_t kSeed = 20261216;

void run_loops(std::size_t axes, double velocity_share, std::size_t count,
               Feedback feedback = Feedback::Follow) {
  std::size_t failures = 0, cycles = 0, moved = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const LoopOutcome out = run_loop(random_loop(kSeed, axes, i, velocity_share, feedback));
    cycles += out.cycles;
    moved += out.reading_jumps > 0 ? 1 : 0;
    if (!out.passed && ++failures <= 5) {
      ADD_FAILURE() << "loop " << i << ": " << out.failure << "\n" << out.reproducer;
    }
  }
  std::printf(
      "%zu axes, velocity share %.2f%s: %zu loops, %zu failed, %zu cycles to finish, %zu whose "
      "finish a reading moved\n",
      axes, velocity_share, feedback == Feedback::Measured ? ", measured" : "", count, failures,
      cycles, moved);
  EXPECT_EQ(failures, 0u);
}

TEST(ClosedLoop, OneAxis) { run_loops(1, 0.0, loop_count(300)); }
TEST(ClosedLoop, OneVelocityAxis) { run_loops(1, 1.0, loop_count(100)); }
TEST(ClosedLoop, TwoAxes) { run_loops(2, 0.0, loop_count(200)); }
TEST(ClosedLoop, ThreeAxes) { run_loops(3, 0.0, loop_count(200)); }
TEST(ClosedLoop, ThreeMixedAxes) { run_loops(3, 0.4, loop_count(100)); }
TEST(ClosedLoop, FiveAxes) { run_loops(5, 0.2, loop_count(100)); }
TEST(ClosedLoop, SevenAxes) { run_loops(7, 0.0, loop_count(100)); }

// The commanded state read back a few ulps off (Feedback::Measured): every cycle plans anew.
TEST(ClosedLoop, MeasuredOneAxis) { run_loops(1, 0.2, loop_count(300), Feedback::Measured); }
TEST(ClosedLoop, MeasuredTwoAxes) { run_loops(2, 0.0, loop_count(200), Feedback::Measured); }
TEST(ClosedLoop, MeasuredThreeAxes) { run_loops(3, 0.3, loop_count(200), Feedback::Measured); }
TEST(ClosedLoop, MeasuredFiveAxes) { run_loops(5, 0.2, loop_count(100), Feedback::Measured); }
TEST(ClosedLoop, MeasuredSevenAxes) { run_loops(7, 0.0, loop_count(100), Feedback::Measured); }

// The measured loops of the long run (OTGEN_LONG_TESTS=1) on bf022c0 that did not finish within
// a cycle of their first plan: near the end of a remainder, the state sampled from the plan fell
// off the thin set of states that reach the target that soon (from the state read back at cycle
// 173 of loop 2645, the exact reference's minimum is 0.529 s for the 0.026 s that remained).
// Generator::update keeps the followed remainder there (followed_remainder.hpp).
TEST(ClosedLoop, MeasuredLoopsOfTheLongRunFinishOnTime) {
  struct Case {
    std::size_t axes;
    double velocity_share;
    std::size_t index;
  };
  for (const Case& c : {Case{2, 0.0, 2645}, Case{2, 0.0, 15197}, Case{2, 0.0, 18647},
                        Case{3, 0.3, 12652}, Case{3, 0.3, 18134}}) {
    const LoopOutcome out =
        run_loop(random_loop(kSeed, c.axes, c.index, c.velocity_share, Feedback::Measured));
    EXPECT_TRUE(out.passed) << "loop " << c.index << ": " << out.failure << "\n" << out.reproducer;
  }
}

}  // namespace
}  // namespace otgen::testing::closed_loop
