// libFuzzer target (issue 8): arbitrary bytes as a problem file, through what `otgen batch`
// does with it: the problem-file reader, the solver and both result writers (into memory).
// A rejected file (CliError) is a fine answer; any other exception, a sanitizer report or a
// broken invariant below is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "batch_output.hpp"
#include "cli_error.hpp"
#include "problem_file.hpp"
#include "problem_solver.hpp"

namespace {

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_problem_file: %s\n", what);
  std::abort();
}

std::size_t count_lines(const std::string& text) {
  std::size_t lines = 0;
  for (const char c : text) {
    lines += c == '\n' ? 1 : 0;
    // Everything written must stay one record per line of printable text.
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f) {
      broken("control character in the output");
    }
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace otgen::cli;
  std::vector<Problem> problems;
  try {
    problems =
        read_problem_text("fuzz.csv", std::string(reinterpret_cast<const char*>(data), size));
  } catch (const CliError&) {
    return 0;
  }
  const std::vector<ProblemResult> results = solve_all_timed(problems);  // as otgen batch
  if (results.size() != problems.size()) broken("one result per problem");
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (otgen::is_error(results[i].status)) continue;
    if (!std::isfinite(results[i].duration) || results[i].duration < 0.0) {
      broken("a solved problem without a finite, non-negative duration");
    }
  }
  std::ostringstream results_text;
  write_results(results_text, problems, results);
  if (count_lines(results_text.str()) != problems.size() + 1) broken("one results row per problem");
  std::ostringstream segments_text;
  write_segments(segments_text, problems, results);
  count_lines(segments_text.str());
  return 0;
}
