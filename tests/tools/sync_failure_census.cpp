// Census of time-synchronization failures over random problems: the problems and checks of
// the property test (tests/test_property_sync.cpp, support/sync_property.hpp), without
// failing, for tracking the Step-2 coverage.
//
//   build/tests/otgen_sync_census [--problems N] [--axes K | --axes-from K0 --axes-to K1]
//                                 [--seed S] [--sync time|none] [--velocity SHARE]
//                                 [--examples E] [--index I]
//
// N problems in total (default 100000) spread evenly over the axis counts (default 1 to 7),
// from the test's seed by default, so the default run reproduces the property test's
// problems. --velocity gives each axis the velocity interface with that chance (time
// synchronization of velocity axes is not implemented: expect errors there); the test's
// mixed-interface problems are --seed 0x5F0C0E10C175 --velocity 0.5 --sync none. --index I
// checks problem I alone (of each selected axis count) and prints it. Exit status 0 whatever
// the census says; 2 on bad arguments.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "support/sync_property.hpp"

namespace sp = otgen::testing::sync_property;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: otgen_sync_census [--problems N] [--axes K | --axes-from K0 --axes-to K1] "
               "[--seed S] [--sync time|none] [--velocity SHARE] [--examples E] [--index I]\n");
  return 2;
}

bool parse_size(const char* s, std::size_t& out) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 0);
  if (end == s || *end != '\0') return false;
  out = static_cast<std::size_t>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t problems = 100000, from = 1, to = sp::kMaxAxes, examples = 10, index = 0;
  std::size_t seed = 0x5F0C'5EED'2024ull;  // the property test's kSeed
  bool single = false;
  double velocity = 0.0;
  otgen::Synchronization sync = otgen::Synchronization::Time;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (value == nullptr) return usage();
    bool good = true;
    if (arg == "--problems") {
      good = parse_size(value, problems);
    } else if (arg == "--axes") {
      good = parse_size(value, from);
      to = from;
    } else if (arg == "--axes-from") {
      good = parse_size(value, from);
    } else if (arg == "--axes-to") {
      good = parse_size(value, to);
    } else if (arg == "--seed") {
      good = parse_size(value, seed);
    } else if (arg == "--examples") {
      good = parse_size(value, examples);
    } else if (arg == "--index") {
      good = parse_size(value, index);
      single = true;
    } else if (arg == "--velocity") {
      velocity = std::atof(value);
    } else if (arg == "--sync") {
      if (std::strcmp(value, "time") == 0) {
        sync = otgen::Synchronization::Time;
      } else if (std::strcmp(value, "none") == 0) {
        sync = otgen::Synchronization::None;
      } else {
        good = false;
      }
    } else {
      good = false;
    }
    if (!good) return usage();
    ++i;
  }
  if (from < 1 || to > sp::kMaxAxes || from > to) return usage();

  sp::Census census(examples);
  const auto begin = std::chrono::steady_clock::now();
  const std::size_t counts = to - from + 1;
  for (std::size_t axes = from; axes <= to; ++axes) {
    const std::size_t n = problems / counts + (axes - from < problems % counts ? 1 : 0);
    for (std::size_t i = single ? index : 0; single ? i == index : i < n; ++i) {
      const sp::SyncProblem problem = sp::random_problem(seed, axes, i, velocity);
      const sp::Check check = sp::check_problem(problem, sync);
      census.add(problem, check);
      if (single) {
        std::printf("%s", sp::problem_csv(problem, sync).c_str());
        std::printf("result %s, duration %.17g s, %zu failed checks\n",
                    otgen::result_name(check.result), check.duration, check.failures.size());
        for (const std::string& f : check.failures) std::printf("  %s\n", f.c_str());
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  census.print(stdout, std::string(sync == otgen::Synchronization::Time ? "Time" : "None") +
                           " synchronization census, seed " + std::to_string(seed));
  std::printf("(%.1f s)\n", seconds);
  return 0;
}
