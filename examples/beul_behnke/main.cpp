// otgen_beul_behnke EXAMPLE [OUTPUT_DIR]: the examples of Beul & Behnke 2017 (issue 11).
//   moving_target  Fig. 3 / 4: a target moving at 0.5 m/s, replanned without and with prediction
//   waypoints      Fig. 7: the aerobatic flight through three (moving) waypoints
//   disturbance    Fig. 5 / 6: a 5 m flight with a lateral gust, and with velocity noise
// Prints what it did and checked (also written to EXAMPLE_summary.txt), writes CSV files,
// gnuplot scripts and SVG plots into OUTPUT_DIR, and exits non-zero if a check fails (or on
// an I/O error, or without gnuplot). Everything is staged and moved into place at the end.
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <string>

#include "common.hpp"
#include "examples.hpp"

namespace {

using namespace beul_behnke;

struct Example {
  const char* name;
  bool (*run)(const std::filesystem::path&, StagedOutput&, std::string&);
};
constexpr Example kExamples[] = {
    {"moving_target", run_moving_target},
    {"waypoints", run_waypoints},
    {"disturbance", run_disturbance},
};

int usage(bool help) {
  fmt::print(help ? stdout : stderr,
             "usage: otgen_beul_behnke moving_target|waypoints|disturbance [OUTPUT_DIR]\n"
             "  runs one example of Beul & Behnke 2017 (Figs. 3-7) with its checks; writes CSV\n"
             "  files, SVG plots and EXAMPLE_summary.txt into OUTPUT_DIR (default {}).\n",
             OTGEN_BEUL_BEHNKE_DEFAULT_OUT);
  return help ? 0 : 2;
}

int run_example(const Example& example, const std::filesystem::path& out) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) {
    fmt::print(stderr, "otgen_beul_behnke: gnuplot not found in PATH (install gnuplot-nox)\n");
    return 1;
  }
  StagedOutput output(out, "beul_behnke");
  std::string summary;
  const bool ok = example.run(*gnuplot, output, summary);
  summary += fmt::format("\n{}: written to {}\n", ok ? "all checks passed" : "CHECKS FAILED",
                         out.string());
  write_text(output.add(std::string(example.name) + "_summary.txt"), summary);
  output.commit();
  fmt::print("{}", summary);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) return usage(false);
  const std::string name = argv[1];
  if (name == "-h" || name == "--help") return usage(true);
  std::filesystem::path out = OTGEN_BEUL_BEHNKE_DEFAULT_OUT;
  if (argc == 3) {
    if (std::string(argv[2]).starts_with("-")) return usage(false);
    out = argv[2];
  }
  for (const Example& example : kExamples) {
    if (name != example.name) continue;
    try {
      return run_example(example, out);
    } catch (const std::exception& e) {
      fmt::print(stderr, "otgen_beul_behnke: {}\n", e.what());
      return 1;
    }
  }
  return usage(false);
}
