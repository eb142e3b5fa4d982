// Diagnostic program, not a test: runs the closed loops of test_closed_loop.cpp (or any number
// of them) and counts the failures by their kind, printing the first ones with reproducers.
//   otgen_closed_loop_census [--loops N] [--axes K] [--velocity SHARE] [--index I] [--seed S]
//                            [--feedback follow|replan|measured] [--examples N]
//   otgen_closed_loop_census --bellman N   (single-axis replanning from a profile's own states)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "support/closed_loop.hpp"

using namespace otgen::testing::closed_loop;

namespace {

// Single-axis Bellman census: replans from the state at a random time t of each problem's
// optimal profile (and 1e-4 T before its end, a sub-cycle remainder) and counts how far the
// replanned duration is from T - t, relative to T.
int bellman_census(std::size_t problems, std::uint64_t seed) {
  using namespace otgen;
  std::size_t shown = 0, tried = 0, within_1e9 = 0, within_1e6 = 0, within_1e3 = 0, errors = 0;
  std::size_t end_tried = 0, end_within_1e9 = 0;
  AxisSolution first, again;
  for (std::size_t i = 0; i < problems; ++i) {
    const auto problem = testing::sync_property::random_problem(seed, 1, i);
    const AxisProblem& p = problem.axis[0].problem;
    if (problem.axis[0].degenerated || is_error(solve_axis(p, first))) continue;
    const double T = first.optimal.duration;
    if (!(T > 0.0)) continue;
    testing::sync_property::Rng rng(seed + i);
    const double near_end = T * (1.0 - 1e-4);
    for (const double t : {rng.uniform(0.0, T), near_end}) {
      AxisProblem replan = p;
      replan.start = first.optimal.at_time(t);
      ++tried;
      if (is_error(solve_axis(replan, again))) {
        ++errors;
        continue;
      }
      const double deviation = std::abs(again.optimal.duration - (T - t)) / T;
      within_1e9 += deviation <= 1e-9;
      end_tried += t == near_end;
      end_within_1e9 += t == near_end && deviation <= 1e-9;
      within_1e6 += deviation <= 1e-6;
      within_1e3 += deviation <= 1e-3;
      if (deviation > 1e-9 && ++shown <= 6) {
        std::printf(
            "T %.17g t %.17g replanned %.17g (%s/%s -> %s/%s)\n%s", T, t, again.optimal.duration,
            reached_limits_name(first.optimal.limits), direction_name(first.optimal.direction),
            reached_limits_name(again.optimal.limits), direction_name(again.optimal.direction),
            testing::sync_property::solve_axis_call(replan).c_str());
        std::printf("\n");
      }
    }
  }
  std::printf(
      "Bellman: %zu replans, %zu errors; |T' - (T - t)| / T <= 1e-9: %zu, <= 1e-6: %zu, "
      "<= 1e-3: %zu\n  of them %zu at 1e-4 T before the end, %zu within 1e-9\n",
      tried, errors, within_1e9, within_1e6, within_1e3, end_tried, end_within_1e9);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--bellman") {
      return bellman_census(std::strtoull(argv[i + 1], nullptr, 10), 20261216);
    }
  }
  std::size_t loops = 1000, axes = 1, first = 0, examples = 5;
  double velocity = 0.0;
  Feedback feedback = Feedback::Follow;
  std::uint64_t seed = 20261216;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--loops") loops = std::strtoull(argv[i + 1], nullptr, 10);
    if (flag == "--axes") axes = std::strtoull(argv[i + 1], nullptr, 10);
    if (flag == "--velocity") velocity = std::strtod(argv[i + 1], nullptr);
    if (flag == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (flag == "--feedback") {
      const std::string f = argv[i + 1];
      feedback = f == "replan"     ? Feedback::Replan
                 : f == "measured" ? Feedback::Measured
                                   : Feedback::Follow;
    }
    if (flag == "--examples") examples = std::strtoull(argv[i + 1], nullptr, 10);
    if (flag == "--index") {
      first = std::strtoull(argv[i + 1], nullptr, 10);
      loops = 1;
    }
  }
  std::map<std::string, std::size_t> kinds;
  std::size_t failed = 0, shown = 0;
  for (std::size_t i = first; i < first + loops; ++i) {
    const LoopOutcome out = run_loop(random_loop(seed, axes, i, velocity, feedback), loops == 1);
    if (out.passed) continue;
    ++failed;
    std::string kind = out.failure.substr(out.failure.find("): ") + 3);
    kind = kind.substr(0, std::min(kind.find_first_of("0123456789"), std::size_t{40}));
    const std::size_t mode = out.failure.find('(');
    kind = out.failure.substr(mode + 1, out.failure.find(',', mode) - mode - 1) + ": " + kind;
    ++kinds[kind];
    if (shown++ < examples) {
      std::printf("loop %zu: %s\n%s\n", i, out.failure.c_str(), out.reproducer.c_str());
    }
  }
  std::printf("%zu loops, %zu failed\n", loops, failed);
  for (const auto& [kind, count] : kinds) std::printf("  %6zu  %s\n", count, kind.c_str());
  return failed == 0 ? 0 : 1;
}
