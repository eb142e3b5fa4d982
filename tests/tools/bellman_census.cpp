// Census of the one-axis Bellman failures (the property of test_bellman.cpp): every replan
// that errs or misses its remainder, printed as a solve_axis call to reproduce it.
//
//   otgen_bellman_census [PROBLEMS [FIRST]]   (default: the long run's 2,000,000 from 0)
//   otgen_bellman_census --sync [PROBLEMS [FIRST]]   time-synchronized axes (default: the long
//                                                    run's 300,000 from 0), every failing
//                                                    replan as problem-file lines
#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/bellman.hpp"
#include "support/sync_property.hpp"

namespace {

int synchronized_census(std::size_t count, std::size_t first) {
  using namespace otgen::testing;
  std::size_t tried = 0;
  std::size_t errors[bellman::kReplanKinds] = {}, off[bellman::kReplanKinds] = {};
  otgen::Generator<otgen::kDynamicDOFs> generator(0.001);
  for (std::size_t i = first; i < first + count; ++i) {
    bellman::replan_synchronized(i, generator, [&](const bellman::SynchronizedReplan& r) {
      ++tried;
      if (!r.error() && !r.off_remainder()) return;
      ++(r.error() ? errors : off)[r.kind];
      std::printf("problem %zu (%zu axes), %s: t = %.17g of T = %.17g: ", i, r.axes,
                  bellman::kReplanKindNames[r.kind], r.t, r.T);
      if (r.error()) {
        std::printf("%s\n", otgen::result_name(r.result));
      } else {
        std::printf("%.17g s instead of %.17g (off by %.3g, allowed %.3g)\n", r.duration, r.T - r.t,
                    r.duration - (r.T - r.t), r.allowed);
      }
      std::printf("%s", bellman::input_csv(r.replan, "replan" + std::to_string(i)).c_str());
    });
  }
  std::printf(
      "%zu replans; errors / off the remainder: %zu / %zu at random t, %zu / %zu at 1e-4 "
      "T left, %zu / %zu at 1e-7 T left\n",
      tried, errors[0], off[0], errors[1], off[1], errors[2], off[2]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace otgen::testing;
  if (argc > 1 && std::string(argv[1]) == "--sync") {
    return synchronized_census(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 300000,
                               argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0);
  }
  const std::size_t count = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 2000000;
  const std::size_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
  std::size_t tried = 0;
  std::size_t failed[bellman::kReplanKinds] = {};
  for (std::size_t i = first; i < first + count; ++i) {
    bellman::replan_one_axis(i, [&](const bellman::OneAxisReplan& r) {
      ++tried;
      if (!r.error() && !r.off_remainder()) return;
      ++failed[r.kind];
      std::printf("problem %zu, %s: t = %.17g of T = %.17g: ", i, bellman::kReplanKindNames[r.kind],
                  r.t, r.T);
      if (r.error()) {
        std::printf("%s\n", otgen::result_name(r.result));
      } else {
        std::printf("%.17g s instead of %.17g (off by %.3g, allowed %.3g)\n", r.duration, r.T - r.t,
                    r.duration - (r.T - r.t), r.allowed);
      }
      std::printf("%s\n", sync_property::solve_axis_call(r.replan).c_str());
      // The first profile, whose remainder from t the replan should have found.
      const otgen::Profile& q = r.first;
      std::printf("  first: %s/%s/%s, brake %.6g %.6g, t =", otgen::control_signs_name(q.signs),
                  otgen::reached_limits_name(q.limits), otgen::direction_name(q.direction),
                  q.brake_t[0], q.brake_t[1]);
      for (double tk : q.t) std::printf(" %.6g", tk);
      std::printf("\n");
      otgen::AxisProblem original = r.replan;
      original.start = q.start;
      std::printf("  first problem: %s\n", sync_property::solve_axis_call(original).c_str());
    });
  }
  std::printf("%zu replans; failed: %zu at random t, %zu at 1e-4 T left, %zu at 1e-7 T left\n",
              tried, failed[0], failed[1], failed[2]);
  return 0;
}
