#include "batch_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "args.hpp"
#include "atomic_file.hpp"
#include "cli_error.hpp"
#include "number_format.hpp"
#include "problem_file.hpp"
#include "problem_solver.hpp"
#include "sync_text.hpp"

namespace otgen::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: otgen batch PROBLEMS.csv -o RESULTS.csv [--segments SEGMENTS.csv]\n"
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
    "calc_us is the solve time per problem, timed back to back after a warm-up pass.\n";

constexpr std::array<OptionSpec, 2> kOptions = {{
    {"output", "--output", "-o", true},
    {"segments", "--segments", "", true},
}};

void write_results(std::ostream& os, const std::vector<Problem>& problems,
                   const std::vector<ProblemResult>& results) {
  const bool multi_axis = std::any_of(problems.begin(), problems.end(),
                                      [](const Problem& p) { return p.axes.size() > 1; });
  fmt::print(os, "id,status,duration,calc_us{}\n",
             multi_axis ? ",per_dof_min_durations,sync_applied" : "");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const ProblemResult& r = results[i];
    const bool ok = !is_error(r.status);
    // "nan" for no duration, as in the reference files.
    fmt::print(os, "{},{},{},{:.3f}", problems[i].id, result_name(r.status),
               ok ? format_double(r.duration) : std::string("nan"), r.calc_us);
    if (multi_axis) {
      fmt::print(os, ",{},{}", ok ? join_doubles(r.axis_durations, ";") : "",
                 ok ? sync_applied_text(r.sync_applied, r.phase_fallback) : "");
    }
    os << '\n';
  }
}

void write_segments(std::ostream& os, const std::vector<Problem>& problems,
                    const std::vector<ProblemResult>& results) {
  os << "id,dof,seg,t,j\n";
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (is_error(results[i].status)) continue;
    for (std::size_t k = 0; k < results[i].profiles.size(); ++k) {
      const Profile& profile = results[i].profiles[k];
      std::size_t seg = 0;
      const auto write = [&](double t, double j) {
        if (!(t > 0.0)) return;  // zero-length phases (and an unused brake) are not segments
        fmt::print(os, "{},{},{},{},{}\n", problems[i].id, k, ++seg, format_double(t),
                   format_double(j));
      };
      for (std::size_t b = 0; b < kBrakePhases; ++b) write(profile.brake_t[b], profile.brake_j[b]);
      for (std::size_t phase = 0; phase < kPhases; ++phase)
        write(profile.t[phase], profile.j[phase]);
    }
  }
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
  if (segments && std::filesystem::path(*segments) == std::filesystem::path(*output)) {
    throw CliError("otgen batch: -o and --segments name the same file", kExitUsage);
  }

  // Read everything first: a bad input file must fail before any output file exists.
  const std::vector<Problem> problems = read_problem_file(parsed.positional[0]);
  const std::vector<ProblemResult> results = solve_all_timed(problems);

  AtomicFile results_file(*output);
  write_results(results_file.stream(), problems, results);
  std::optional<AtomicFile> segments_file;
  if (segments) {
    segments_file.emplace(*segments);
    write_segments(segments_file->stream(), problems, results);
    segments_file->commit();
  }
  results_file.commit();

  std::map<std::string_view, std::size_t> statuses;
  for (const ProblemResult& r : results) ++statuses[result_name(r.status)];
  std::vector<std::string> counts;
  for (const auto& [status, n] : statuses) counts.push_back(fmt::format("{} {}", status, n));
  fmt::print(out, "{}: {} problems{}{}\n", *output, problems.size(), counts.empty() ? "" : ": ",
             fmt::join(counts, ", "));
  return kExitOk;
}

}  // namespace otgen::cli
