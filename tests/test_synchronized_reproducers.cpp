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

#include <string>
#include <vector>

#include "otgen/otgen.hpp"
#include "support/bellman.hpp"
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

// The problems whose replans missed in the long runs of NumericRange.RandomSynchronizedAxesSolve-
// AndVerify on 62cc1b0 and then on b74c0fb (tests/data/long_run_replans.problems.csv), replanned
// as above and at the random times the first run drew. Among
// the causes: sampled states where a hold at amax = 1.9e-4 beside amin = -42071 had no profile
// (axis.cpp, refine_hold); a spurious ramp pair after a cruise on vmax = 1.08e-5 m/s that tied
// with the profile without it (axis.cpp, entry_for); a cruise 3.5e-15 inside vmin = -1.9e-6
// when integrated back from the target (profile_builder.cpp); a hold's velocity resolved to 2.3
// ulps, not 2 (synchronization.cpp, minimum_resolution). The second run's seven: sampled states
// with no profile at all, where the optimum touches a limit 10^5 times smaller than the other
// inside a ramp, or holds at such an acceleration (axis.cpp, solve_inside's last resort).
TEST(SynchronizedReproducers, LongRunReplansArriveOnTime) {
  const std::vector<ReferenceProblem> problems = load_problem_set("long_run_replans");
  ASSERT_EQ(problems.size(), 24u);
  const std::vector<std::pair<std::string, double>> random_times = {
      {"n8021", 101254.60016020437},  {"n18233", 187892.70906253179},
      {"n18924", 5848.151336955515},  {"n27925", 248984.84193742217},
      {"n31122", 810114.86027941306}, {"n33143", 325006.93639231479},
      {"n35588", 1203761.6266079538}, {"n50252", 12899.196759442311},
      {"n51697", 173788.20303672398}, {"n54873", 1009886.7131834623}};
  std::size_t replanned = 0;
  for (const ReferenceProblem& problem : problems) {
    SCOPED_TRACE(problem.id);
    std::vector<AxisProblem> axes;
    InputParameter<kDynamicDOFs> input(problem.axes.size());
    for (std::size_t k = 0; k < problem.axes.size(); ++k) {
      const ReferenceAxis& axis = problem.axes[k];
      axes.push_back(position_axis(axis.start, axis.target, axis.limits));
      input.current[k] = axis.start;
      input.target[k] = axis.target;
      input.limits[k] = axis.limits;
    }
    EXPECT_GT(synchronized(axes), 0.0);
    for (const auto& [id, t] : random_times) {
      if (id != problem.id) continue;
      Generator<kDynamicDOFs> generator(0.001);
      Trajectory<kDynamicDOFs> first;
      ASSERT_FALSE(is_error(generator.calculate(input, first)));
      bellman::SynchronizedReplan replan;
      replan.input = input;
      bellman::replan_synchronized_at(first, t, generator, replan);
      ++replanned;
      EXPECT_FALSE(replan.error()) << result_name(replan.result);
      EXPECT_FALSE(replan.off_remainder())
          << "at " << t << " of " << replan.T << ": " << replan.duration << " s remain";
    }
  }
  EXPECT_EQ(replanned, random_times.size());
}

}  // namespace
}  // namespace otgen::testing
