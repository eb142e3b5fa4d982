#include "batch_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

#include "args.hpp"
#include "atomic_file.hpp"
#include "batch_output.hpp"
#include "cli_error.hpp"
#include "problem_file.hpp"
#include "problem_solver.hpp"

namespace otgen::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: otgen batch PROBLEMS.csv -o RESULTS.csv [--segments SEGMENTS.csv] [--threads N]\n"
    "\n"
    "Solves every problem of PROBLEMS.csv (the reference-set format: header\n"
    "id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax) and writes\n"
    "  RESULTS.csv   id,status,duration,calc_us[,per_dof_min_durations,sync_applied]\n"
    "                (the last two for files with multi-axis problems: each axis' own\n"
    "                minimum joined with ';', and the synchronization the trajectory got:\n"
    "                time, phase, straight_line or none; a phase or straight-line problem\n"
    "                that fell back to time synchronization says why, e.g.\n"
    "                'time (condition 2: scaled limits)'; empty on errors)\n"
    "  SEGMENTS.csv  id,dof,seg,t,j: each axis' non-zero constant-jerk segments in order:\n"
    "                the brake pre-trajectory's (degenerated starts only), then the 7-phase\n"
    "                profile's; seg numbers them 1, 2, ... per axis (brake included), and\n"
    "                the t of an axis sum to its duration\n"
    "calc_us is the solve time per problem, timed back to back after a warm-up pass.\n"
    "  --threads N   solve with N threads (default 1; 0: one per core), each taking a\n"
    "                contiguous chunk of the problems; the results are the same and in the\n"
    "                same order for any N (calc_us is then timed with the threads running)\n"
    "\n"
    "Neither output may name PROBLEMS.csv (however spelled), and their directories must\n"
    "exist and be writable: both are checked before anything is solved. An interrupted\n"
    "run (Ctrl-C, SIGTERM) removes its temporary files and leaves the outputs as they were.\n"
    "\n"
    "Input rules (a file that breaks one is an error naming file, line and field, and no\n"
    "output file is written):\n"
    "  - rows that share an id are one problem and must be consecutive: an id that comes\n"
    "    back after another problem is an error (it would give two result rows);\n"
    "  - an id is not empty and has no control characters (bytes below 0x20, and 0x7f);\n"
    "  - a number is [+|-](DIGITS[.DIGITS] | .DIGITS)[(e|E)[+|-]DIGITS], or nan or inf:\n"
    "    a '.' or an exponent needs digits after it, so '8.' or '1e' (what a file cut off\n"
    "    in its last number ends with) is an error; a missing final newline is fine.\n";

constexpr std::array<OptionSpec, 3> kOptions = {{
    {"output", "--output", "-o", true},
    {"segments", "--segments", "", true},
    {"threads", "--threads", "", true},
}};

// More threads than this is a typo, not a machine.
constexpr std::size_t kMaxThreads = 256;

std::size_t parse_threads(const std::optional<std::string>& text) {
  if (!text) return 1;
  std::size_t threads = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), threads);
  if (text->empty() || error != std::errc() || end != text->data() + text->size() ||
      threads > kMaxThreads) {
    throw CliError(fmt::format("otgen batch: option '--threads': expected a whole number from 0 "
                               "to {}, got '{}'",
                               kMaxThreads, *text),
                   kExitUsage);
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return threads;
}

}  // namespace

int run_batch(std::span<const std::string> args, std::ostream& out) {
  const ParsedArgs parsed = parse_args("batch", args, kOptions);
  if (parsed.has("help")) {
    out << kUsage;
    return kExitOk;
  }
  if (parsed.positional.size() != 1) {
    throw CliError(parsed.positional.empty()
                       ? "otgen batch: missing the problem file (see 'otgen batch --help')"
                       : fmt::format("otgen batch: expected one problem file, got {} "
                                     "(see 'otgen batch --help')",
                                     parsed.positional.size()),
                   kExitUsage);
  }
  const std::optional<std::string> output = parsed.value("output");
  if (!output) fail_missing_option("batch", "-o RESULTS.csv");
  const std::optional<std::string> segments = parsed.value("segments");
  if (output->empty() || (segments && segments->empty())) {
    throw CliError("otgen batch: empty output file name", kExitUsage);
  }
  if (segments && same_file(*segments, *output)) {
    throw CliError("otgen batch: -o and --segments name the same file", kExitUsage);
  }
  const std::size_t threads = parse_threads(parsed.value("threads"));
  const std::array<std::filesystem::path, 1> inputs = {parsed.positional[0]};
  check_not_an_input(*output, inputs, "batch");
  if (segments) check_not_an_input(*segments, inputs, "batch");
  // Before the work: a run of minutes must not end in "cannot write".
  check_output_directory(*output);
  if (segments) check_output_directory(*segments);

  // Read everything first: a bad input file must fail before any output file exists.
  const std::vector<Problem> problems = read_problem_file(parsed.positional[0]);
  const std::vector<ProblemResult> results = solve_all_timed(problems, threads);

  // Both files are staged and committed together: a failure leaves neither behind.
  AtomicFile results_file(*output);
  write_results(results_file.stream(), problems, results);
  std::vector<AtomicFile*> outputs = {&results_file};
  std::optional<AtomicFile> segments_file;
  if (segments) {
    segments_file.emplace(*segments);
    write_segments(segments_file->stream(), problems, results);
    outputs.push_back(&*segments_file);
  }
  commit_together(outputs);

  std::map<std::string_view, std::size_t> statuses;
  for (const ProblemResult& r : results) ++statuses[result_name(r.status)];
  std::vector<std::string> counts;
  for (const auto& [status, n] : statuses) counts.push_back(fmt::format("{} {}", status, n));
  fmt::print(out, "{}: {} problems{}{}\n", *output, problems.size(), counts.empty() ? "" : ": ",
             fmt::join(counts, ", "));
  return kExitOk;
}

}  // namespace otgen::cli
