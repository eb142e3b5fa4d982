// The synchronized problems that the long runs found failing, some of which have tests of their
// own (tests/data/synchronized_reproducers.problems.csv, where they come from: tests/data/
// README.md), all together as a control loop uses them: each synchronized, every axis verified,
// and replanned from its own states at 0.001 to 1 - 1e-6 of its duration and a cycle before its
// end, arriving when the first plan does (verified_synchronization.hpp). Four of them did not:
// the first plan's axes sampled near the end of 1.6e6 s agreed on what was left only to that
// time's ulp, and one sampled state in a cruise was 2.2e-10 beyond vmax (types.cpp, at_time;
// profile_builder.cpp, anchor_end_on_target); replanned, an axis then had no profile of the
// slowest remainder and the synchronization moved on, as far as 280,049 s for 0.28 s.
#include <gtest/gtest.h>

#include <vector>

#include "otgen/otgen.hpp"
#include "support/reference_sets.hpp"
#include "support/verified_synchronization.hpp"

namespace otgen::testing {
namespace {

TEST(SynchronizedReproducers, SynchronizeVerifiedAndReplannedOnTime) {
  const std::vector<ReferenceProblem> problems = load_problem_set("synchronized_reproducers");
  ASSERT_EQ(problems.size(), 16u);
  for (const ReferenceProblem& problem : problems) {
    SCOPED_TRACE(problem.id);
    std::vector<AxisProblem> axes;
    for (const ReferenceAxis& axis : problem.axes) {
      axes.push_back(position_axis(axis.start, axis.target, axis.limits));
    }
    EXPECT_GT(synchronized(axes), 0.0);
  }
}

}  // namespace
}  // namespace otgen::testing
