// Diagnostic program, not a test: runs the closed loops of test_closed_loop.cpp (or any number
// of them) and counts the failures by their kind, printing the first ones with reproducers.
//   otgen_closed_loop_census [--loops N] [--axes K] [--velocity SHARE] [--index I] [--seed S]
//                            [--feedback follow|replan] [--examples N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "support/closed_loop.hpp"

using namespace otgen::testing::closed_loop;

int main(int argc, char** argv) {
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
      feedback = std::string(argv[i + 1]) == "replan" ? Feedback::Replan : Feedback::Follow;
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
