// otgen_exact PROBLEMS.csv -o OUT.csv [--digits N] [--udud]
//
// Writes the exact reference of every single-axis problem of a problem file (format:
// tests/data/README.md) as an exact reference file (tools/cli/exact_reference_file.hpp):
// the minimum duration and the optimal profile from exact_solver.hpp. How the checked-in
// files tests/data/exact/*.exact.csv were made: tests/data/exact/README.md.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "cli_error.hpp"
#include "exact_csv.hpp"
#include "exact_problem.hpp"
#include "exact_solver.hpp"
#include "problem_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: otgen_exact PROBLEMS.csv -o OUT.csv [--digits N] [--udud]\n"
    "  --digits N  working precision in decimal digits (default 60)\n"
    "  --udud      also try the UDUD templates (the runtime's search leaves them out)\n";

}  // namespace

int main(int argc, char** argv) {
  std::string input, output;
  otgen::exact::ExactSolver::Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-o" && i + 1 < argc) {
      output = argv[++i];
    } else if (arg == "--digits" && i + 1 < argc) {
      options.digits = std::atoi(argv[++i]);
    } else if (arg == "--udud") {
      options.udud = true;
    } else if (input.empty() && !arg.starts_with("-")) {
      input = arg;
    } else {
      std::cerr << kUsage;
      return 2;
    }
  }
  if (input.empty() || output.empty() || options.digits < 20) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    const auto problems = otgen::cli::read_problem_file(input);
    const otgen::exact::ExactSolver solver(options);
    std::string text = otgen::exact::exact_csv_header();
    for (const otgen::cli::Problem& p : problems) {
      if (p.axes.size() != 1) {
        text += otgen::exact::exact_csv_unsupported_row(p.id);
        continue;
      }
      text +=
          otgen::exact::exact_csv_row(p.id, solver.solve(otgen::exact::exact_problem(p.axes[0])));
    }
    // Written in one go at the end: an interrupted run leaves no half file.
    std::ofstream out(output, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::cerr << "otgen_exact: cannot write " << output << "\n";
      return 1;
    }
    std::printf("%s: %zu problems\n", output.c_str(), problems.size());
  } catch (const std::exception& e) {
    std::cerr << "otgen_exact: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
