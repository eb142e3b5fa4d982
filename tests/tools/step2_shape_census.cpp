// Census of the Step-2 shapes that give the profiles of time synchronization, for the order in
// which Step 2 tries them (runtime/src/step2_order.hpp).
//
//   build/tests/otgen_step2_census [--problems N] [--seed S]
//
// N random problems (default 2000000) of the property test's generator (support/sync_property),
// spread evenly over 2 to 7 axes, from the census' own seed by default (not the test's: the
// order is measured on problems the tests do not draw). For each problem every position axis
// is solved alone (Step 1); where the slowest axis' minimum lies in no inoperative interval,
// each other position axis is solved for that duration in the index order of the shapes
// (solve_fixed_duration without its own optimum), and the shape that gave its profile is
// counted, keyed by the reached limits of that axis' own optimum. Prints, per key, the shapes
// that ever gave a profile, most frequent first, with their counts and the share of the key's
// solves they cover, then the table of step2_order.hpp. Exit status 0; 2 on bad arguments.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "generated/position_step2.hpp"
#include "otgen/axis.hpp"
#include "support/sync_property.hpp"

namespace sp = otgen::testing::sync_property;

namespace {

constexpr std::uint64_t kCensusSeed = 0x5F0C'57E9'2026ull;
constexpr std::size_t kShapes = otgen::generated::kPositionStep2CaseCount;
constexpr std::size_t kKeys = 8;          // the enumerators of ReachedLimits
constexpr std::size_t kTableWidth = 100;  // the columns of the table printed (.clang-format)

// Names of the ReachedLimits enumerators, by value.
constexpr std::array<const char*, kKeys> kKeyNames{
    "ACC0_ACC1_VEL", "ACC0_ACC1", "ACC1_VEL", "ACC0_VEL", "VEL", "ACC1", "ACC0", "NONE"};

// The enumerator of a shape, from its solver's name (position_step2_udud_t1256: UdudT1256), for
// the table printed.
std::string enumerator(std::size_t shape) {
  const std::string solver = otgen::generated::kPositionStep2Cases[shape].solver;
  const std::string prefix = "position_step2_";
  std::string out;
  bool upper = true;
  for (char c : solver.substr(prefix.size())) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

int usage() {
  std::fprintf(stderr, "usage: otgen_step2_census [--problems N] [--seed S]\n");
  return 2;
}

bool parse_u64(const char* s, std::uint64_t& out) {
  char* end = nullptr;
  out = std::strtoull(s, &end, 0);
  return end != s && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t problems = 2000000, seed = kCensusSeed;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--problems") == 0 && has_value) {
      if (!parse_u64(argv[++i], problems)) return usage();
    } else if (std::strcmp(argv[i], "--seed") == 0 && has_value) {
      if (!parse_u64(argv[++i], seed)) return usage();
    } else {
      return usage();
    }
  }
  using namespace otgen;
  std::array<std::array<std::uint64_t, kShapes>, kKeys> wins{};
  std::uint64_t solves = 0, other = 0;
  constexpr std::size_t kFirstAxes = 2, kLastAxes = 7;
  const std::uint64_t per_count = problems / (kLastAxes - kFirstAxes + 1);
  for (std::size_t axes = kFirstAxes; axes <= kLastAxes; ++axes) {
    for (std::uint64_t index = 0; index < per_count; ++index) {
      const sp::SyncProblem problem = sp::random_problem(seed, axes, index);
      std::vector<AxisSolution> solutions(problem.axes);
      double slowest = 0.0;
      bool solved = true;
      for (std::size_t k = 0; k < problem.axes && solved; ++k) {
        solved = !is_error(solve_axis(problem.axis[k].problem, solutions[k]));
        slowest = std::max(slowest, solutions[k].optimal.duration);
      }
      if (!solved) continue;
      // (An axis whose valid profiles hold the minimum has no profile of it, as a rule.)
      bool held = false;
      for (const AxisSolution& s : solutions) {
        // (Between valid 1 and 2, 3 and 4, ...: the inoperative intervals of an odd count, as
        // synchronization.cpp reads them. An even count, which begins with an isolated point and
        // is held between 0 and 1 there, is read the same way here: the table was measured so.)
        for (std::size_t i = 1; i + 1 < s.valid_count; i += 2) {
          held = held || (slowest > s.valid[i].duration && slowest < s.valid[i + 1].duration);
        }
      }
      if (held) continue;
      for (std::size_t k = 0; k < problem.axes; ++k) {
        const AxisProblem& p = problem.axis[k].problem;
        const AxisSolution& s = solutions[k];
        if (p.interface != Interface::Position || s.optimal.duration == slowest) continue;
        Profile out;
        if (is_error(
                solve_fixed_duration(p, slowest, out, s.optimal.direction, -1, nullptr, nullptr))) {
          continue;
        }
        ++solves;
        const auto key = static_cast<std::size_t>(s.optimal.limits);
        if (out.slot >= 2 * kShapes || key >= kKeys) {
          ++other;  // (a final piece or another resort)
          continue;
        }
        ++wins[key][out.slot % kShapes];
      }
    }
  }
  std::printf("# %llu Step-2 solves (%llu by other means than a shape), seed %#llx\n",
              static_cast<unsigned long long>(solves), static_cast<unsigned long long>(other),
              static_cast<unsigned long long>(seed));
  std::string table;
  for (std::size_t key = 0; key < kKeys; ++key) {
    std::vector<std::size_t> shapes;
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < kShapes; ++i) {
      if (wins[key][i] > 0) shapes.push_back(i);
      total += wins[key][i];
    }
    // Most frequent first; ties by index, so the table is reproducible.
    std::stable_sort(shapes.begin(), shapes.end(),
                     [&](std::size_t a, std::size_t b) { return wins[key][a] > wins[key][b]; });
    std::printf("%s: %llu solves\n", kKeyNames[key], static_cast<unsigned long long>(total));
    std::uint64_t covered = 0;
    table += std::string("    // ") + kKeyNames[key] + "\n";
    std::string line = "    {";
    for (std::size_t n = 0; n < shapes.size(); ++n) {
      covered += wins[key][shapes[n]];
      std::printf("  %2zu %3zu %8llu %6.2f%%\n", n, shapes[n],
                  static_cast<unsigned long long>(wins[key][shapes[n]]),
                  100.0 * static_cast<double>(covered) / static_cast<double>(total));
      const std::string item = "C::" + enumerator(shapes[n]) + (n + 1 < shapes.size() ? "," : "},");
      if (line.size() + 1 + item.size() > kTableWidth) {  // (wrapped as clang-format would)
        table += line + "\n";
        line = "     ";
      }
      line += (line.back() == '{' || line.back() == ' ' ? "" : " ") + item;
    }
    table += line + "\n";
  }
  std::printf("# step2_order.hpp, kMeasured:\n%s", table.c_str());
  return 0;
}
