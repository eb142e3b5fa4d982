// Instructions per solve under callgrind (tools/callgrind_per_solve.sh runs it):
//
//   valgrind --tool=callgrind --instr-atstart=no otgen_callgrind_solve SET|FILE [--cold]
//
// Loads a problem set (a name in tests/data, or a NAME.problems.csv path) and keeps the
// problems a cold solve solves, uninstrumented; then solves every one of them once, as
// `otgen batch` times them (bench_sets.hpp: the case orders carried from problem to problem,
// or with --cold the cold order), between CALLGRIND_START_INSTRUMENTATION and
// CALLGRIND_STOP_INSTRUMENTATION, so that callgrind counts the solves alone, not the parsing.
// Prints the number of solves ("solves N"). Outside valgrind the macros do nothing.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "bench_sets.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || (argc == 3 && std::strcmp(argv[2], "--cold") != 0)) {
    std::fprintf(stderr, "usage: otgen_callgrind_solve SET|PROBLEMS.csv [--cold]\n");
    return 2;
  }
  const std::string set = argv[1];
  const bool persistent = argc != 3;
  const bool is_file = set.find('/') != std::string::npos || set.ends_with(".csv");
  const otgen::bench::SolvedSet solved = otgen::bench::solvable_problems(
      is_file ? otgen::bench::load_set_file(set) : otgen::bench::load_set(set));
  otgen::bench::SetSolver solver;
  solver.reset_orders();
  double sum = 0.0;  // keeps the solves observable
  CALLGRIND_START_INSTRUMENTATION;
  for (const otgen::bench::SetProblem& p : solved.problems) {
    solver.solve(p, persistent);
    sum += solver.duration();
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("solves %zu\nskipped %zu\nduration_sum %.17g\n", solved.problems.size(),
              solved.skipped, sum);
  return 0;
}
