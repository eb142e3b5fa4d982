// Bellman consistency (the principle of optimality) as a property: replanning from the state
// at time t of a time-optimal trajectory gives its remainder, so it arrives when the
// trajectory does, T' = T - t, to 1e-9 of T. Tried at a random t and just before the end (a
// sub-cycle remainder: 1e-4 T and 1e-7 T left), for one axis (solve_axis) and for several
// time-synchronized axes (Generator::calculate), on the random problems of the property tests.
//
// Both must pass at all three times. A synchronized (Step-2) profile can end on a case boundary
// whose last ramp's segments leave the acceleration a few ulps off its level (6.1e-16 after
// ramps of 0.11, the last one of 8.4e-14 s); a state sampled inside that ramp carried the
// residual, so the lone final ramp from it missed the target position by 7.8e-14 and the axis'
// next profile was a 64 s loop (problem 240391 of the long run's 300 k, the last test below).
// The last ramp is now levelled onto the target acceleration (profile_builder.cpp, level_end).
//
// What the inputs themselves resolve is allowed on top: where the displacement is only a few
// thousand ulps of the positions, moving the target by the rounding of those positions moves
// the minimum duration further than 1e-9 T (the duration goes with the cube root of a small
// displacement). That spread is measured by solving again with the start or the target moved
// by kResolutionUlps ulps (the spread of those solves among themselves, so that a miss of the
// solve under test does not excuse itself), not assumed. OTGEN_LONG_TESTS=1 runs a hundred
// times as many problems and passes: one axis 0 misses in 5.8 M replans; time-synchronized 0
// errors and 0 off the remainder at each of the three times of 300 k problems (was 47 / 291 at
// 1e-4 T left and 1136 / 142 at 1e-7 T left before the final pieces HOLD_RAMP and
// RAMP_HOLD_RAMP, Step 2's use of them and the braked profiles of starts beyond the envelope,
// and 0 / 1 at 1e-7 T left before level_end). `otgen_bellman_census` lists every failing one-axis
// replan as a solve_axis call, `otgen_bellman_census --sync` every failing synchronized one as
// problem-file lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "otgen/otgen.hpp"
#include "support/bellman.hpp"
#include "support/sync_property.hpp"

namespace otgen::testing {
namespace {

using namespace bellman;

std::size_t problem_count(std::size_t default_count) {
  const char* long_tests = std::getenv("OTGEN_LONG_TESTS");
  if (long_tests && std::string(long_tests) == "1") return 100 * default_count;
#ifdef OTGEN_SANITIZED_BUILD
  return default_count / 10;
#else
  return default_count;
#endif
}

// The kinds that must pass: every replan time, for one axis and for synchronized axes.
constexpr std::size_t kCheckedKindsOneAxis = kReplanKinds;
constexpr std::size_t kCheckedKindsSynchronized = kReplanKinds;

// "N (a / b / c)": a total and its split over the first `kinds` replan kinds.
std::string by_kind(const std::array<std::size_t, kReplanKinds>& counts,
                    std::size_t kinds = kReplanKinds) {
  std::size_t total = 0;
  std::string split;
  for (std::size_t i = 0; i < kinds; ++i) {
    total += counts[i];
    split += (i ? " / " : "") + std::to_string(counts[i]) + " at " + kReplanKindNames[i];
  }
  return std::to_string(total) + " (" + split + ")";
}

TEST(Bellman, OneAxisReplannedFromItsOwnStates) {
  const std::size_t count = problem_count(20000);
  std::size_t tried = 0, shown = 0;
  std::array<std::size_t, kReplanKinds> failures{}, errors{};
  for (std::size_t i = 0; i < count; ++i) {
    replan_one_axis(i, [&](const OneAxisReplan& r) {
      ++tried;
      if (!r.error() && !r.off_remainder()) return;
      ++(r.error() ? errors : failures)[r.kind];
      if (r.kind >= kCheckedKindsOneAxis || ++shown > 5) return;
      if (r.error()) {
        ADD_FAILURE() << "problem " << i << ", replanned at t = " << r.t << " of " << r.T << ": "
                      << result_name(r.result) << "\n"
                      << sync_property::solve_axis_call(r.replan);
      } else {
        ADD_FAILURE() << "problem " << i << ", replanned at t = " << r.t << " of T = " << r.T
                      << ": " << r.duration << " s instead of " << r.T - r.t << " (allowed "
                      << r.allowed << ")\n"
                      << sync_property::solve_axis_call(r.replan);
      }
    });
  }
  std::printf("one axis: %zu replans; errors %s; off the remainder %s\n", tried,
              by_kind(errors).c_str(), by_kind(failures).c_str());
  EXPECT_EQ(by_kind(errors, kCheckedKindsOneAxis), by_kind({}, kCheckedKindsOneAxis));
  EXPECT_EQ(by_kind(failures, kCheckedKindsOneAxis), by_kind({}, kCheckedKindsOneAxis));
}

TEST(Bellman, TimeSynchronizedAxesReplannedFromTheirOwnStates) {
  const std::size_t count = problem_count(3000);
  std::size_t tried = 0, shown = 0;
  std::array<std::size_t, kReplanKinds> failures{}, errors{};
  Generator<kDynamicDOFs> generator(0.001);
  for (std::size_t i = 0; i < count; ++i) {
    replan_synchronized(i, generator, [&](const SynchronizedReplan& r) {
      ++tried;
      if (!r.error() && !r.off_remainder()) return;
      ++(r.error() ? errors : failures)[r.kind];
      if (r.kind >= kCheckedKindsSynchronized || ++shown > 5) return;
      if (r.error()) {
        ADD_FAILURE() << "problem " << i << " (" << r.axes << " axes), replanned at t = " << r.t
                      << " of " << r.T << ": " << result_name(r.result) << "\n"
                      << input_csv(r.replan, "replan" + std::to_string(i));
      } else {
        ADD_FAILURE() << "problem " << i << " (" << r.axes << " axes), replanned at t = " << r.t
                      << " of T = " << r.T << ": " << r.duration << " s instead of " << r.T - r.t
                      << " (allowed " << r.allowed << ")\n"
                      << input_csv(r.replan, "replan" + std::to_string(i));
      }
    });
  }
  std::printf("time-synchronized: %zu replans; errors %s; off the remainder %s\n", tried,
              by_kind(errors).c_str(), by_kind(failures).c_str());
  EXPECT_EQ(by_kind(errors, kCheckedKindsSynchronized), by_kind({}, kCheckedKindsSynchronized));
  EXPECT_EQ(by_kind(failures, kCheckedKindsSynchronized), by_kind({}, kCheckedKindsSynchronized));
}

// The long run's one synchronized miss (see above): 1e-7 T before the end, the replan takes the
// remainder (it took a 71.6 s loop).
TEST(Bellman, TimeSynchronizedRemainderOfALastRampOnACaseBoundary) {
  Generator<kDynamicDOFs> generator(0.001);
  std::size_t checked = 0;
  replan_synchronized(240391, generator, [&](const SynchronizedReplan& r) {
    ++checked;
    EXPECT_FALSE(r.error()) << kReplanKindNames[r.kind] << ": " << result_name(r.result);
    EXPECT_FALSE(r.off_remainder())
        << kReplanKindNames[r.kind] << ": " << r.duration << " s instead of " << r.T - r.t;
  });
  EXPECT_EQ(checked, kReplanKinds);
}

}  // namespace
}  // namespace otgen::testing
