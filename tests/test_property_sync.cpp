// Property tests of multi-axis synchronization over random problems (support/sync_property.hpp
// draws them and states every check): 1 to 7 position axes, starts and targets inside the
// limits, on them, moving, at exact zeros and degenerated (outside the limits), limits over a
// wide range; each problem through otgen::Generator with Synchronization::Time and with
// Synchronization::None. Every axis must get a profile, time-synchronized ones all of the
// same duration (at least every axis' minimum, in no axis' inoperative interval, the smallest
// such), each verified by the independent verifier.
//
// An error is a failure, ErrorSynchronization included: the fixed-duration (Step 2) cases
// are still being completed, and this test is meant to show how far. Each test prints a
// census (ok / ErrorSynchronization / other errors / check failures by axis count, the
// failing axes by their Step-1 case, start and target kind and T / t_min) and the first
// failing problems as problem-file lines (tests/data/README.md) that `otgen batch` reads,
// plus solve_fixed_duration calls for single failing axes. tests/tools/sync_failure_census
// prints the same census for any number of problems without failing.
//
// Mixed interfaces: about half the axes with Interface::Velocity (their Step 2 is the
// velocity interface's fixed-duration family), time and no synchronization.
//
// Problem counts. Default: 10^5 problems in total (each with both synchronizations), spread
// evenly over the axis counts (one test per axis count, so ctest -j runs them in parallel), and
// 2 * 10^4 mixed-interface problems. OTGEN_LONG_TESTS=1 runs a hundred times as many (10^7),
// as test_numeric_range.cpp does. Under the sanitizers (OTGEN_SANITIZE=ON defines
// OTGEN_SANITIZED_BUILD, tests/CMakeLists.txt) the default counts are divided by
// kSanitizerDivisor: the instrumented build is three to four times slower (measured: the
// 10^5 problems take about 6 s of CPU in the normal build, about 25 s under ASan + UBSan).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/sync_property.hpp"

namespace otgen::testing {
namespace {

using sync_property::Census;
using sync_property::kMaxAxes;

constexpr std::uint64_t kSeed = 0x5F0C'5EED'2024ull;
constexpr std::uint64_t kMixedSeed = 0x5F0C'0E10'C175ull;
constexpr std::size_t kDefaultProblems = 100000;  // over all axis counts
constexpr std::size_t kDefaultMixedProblems = 20000;
// Failing problems printed, per kind (ErrorSynchronization, other errors, failed checks).
constexpr std::size_t kExamplesPerKind = 5;
#ifdef OTGEN_SANITIZED_BUILD
constexpr std::size_t kSanitizerDivisor = 4;
#else
constexpr std::size_t kSanitizerDivisor = 1;
#endif

bool long_tests() {
  const char* e = std::getenv("OTGEN_LONG_TESTS");
  return e != nullptr && std::string(e) == "1";
}

std::size_t scaled_count(std::size_t default_count) {
  return long_tests() ? 100 * default_count : default_count / kSanitizerDivisor;
}

// The share of `total` problems that has `axes` axes (even split, remainder to the first).
std::size_t share(std::size_t total, std::size_t axes) {
  return total / kMaxAxes + (axes - 1 < total % kMaxAxes ? 1 : 0);
}

void report(const Census& census, const std::string& title) {
  census.print(stdout, title, false);  // the failing problems follow as test failures
  for (const std::string& e : census.examples()) ADD_FAILURE() << title << ": " << e;
  EXPECT_EQ(census.failures(), 0u)
      << title << ": " << census.failures() << " of " << census.problems() << " problems failed ("
      << census.sync_errors() << " ErrorSynchronization); census and examples printed above";
}

class PropertySync : public ::testing::TestWithParam<std::size_t> {};

TEST_P(PropertySync, TimeAndNoneSynchronizationSolveAndVerify) {
  const std::size_t axes = GetParam();
  const std::size_t n = share(scaled_count(kDefaultProblems), axes);
  Census time(kExamplesPerKind), none(kExamplesPerKind);
  for (std::size_t i = 0; i < n; ++i) {
    const sync_property::SyncProblem problem = sync_property::random_problem(kSeed, axes, i);
    time.add(problem, sync_property::check_problem(problem, Synchronization::Time));
    none.add(problem, sync_property::check_problem(problem, Synchronization::None));
  }
  const std::string suffix = " (" + std::to_string(axes) + " axes)";
  report(time, "Synchronization::Time" + suffix);
  report(none, "Synchronization::None" + suffix);
}

INSTANTIATE_TEST_SUITE_P(Random, PropertySync, ::testing::Range<std::size_t>(1, kMaxAxes + 1),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           return std::to_string(info.param) + "Axes";
                         });

TEST(PropertySyncMixedInterfaces, TimeAndNoneSynchronizationSolveAndVerify) {
  const std::size_t total = scaled_count(kDefaultMixedProblems);
  Census time(kExamplesPerKind), none(kExamplesPerKind);
  for (std::size_t axes = 1; axes <= kMaxAxes; ++axes) {
    for (std::size_t i = 0; i < share(total, axes); ++i) {
      const sync_property::SyncProblem problem =
          sync_property::random_problem(kMixedSeed, axes, i, 0.5);
      time.add(problem, sync_property::check_problem(problem, Synchronization::Time));
      none.add(problem, sync_property::check_problem(problem, Synchronization::None));
    }
  }
  report(time, "mixed interfaces, Synchronization::Time");
  report(none, "mixed interfaces, Synchronization::None");
}

}  // namespace
}  // namespace otgen::testing
