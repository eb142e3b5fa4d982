#include "report_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "accuracy.hpp"
#include "args.hpp"
#include "atomic_file.hpp"
#include "beul_table.hpp"
#include "cli_error.hpp"
#include "exact_accuracy.hpp"
#include "exact_reference_file.hpp"
#include "op_count_report.hpp"
#include "op_counts.hpp"
#include "problem_file.hpp"
#include "reference_file.hpp"

namespace otgen::cli {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kUsage =
    "usage: otgen report [--out DIR] [--generated DIR] [--data DIR]\n"
    "\n"
    "A developer's tool: compares the generated solvers' operation counts with Beul &\n"
    "Behnke's Table III and otgen's results with the reference sets. Run it from the\n"
    "repository root (the defaults are relative to the current directory), or name the\n"
    "directories. Writes DIR/op_counts.md and DIR/accuracy.md:\n"
    "  --out DIR        where the tables go (default: report; created if missing)\n"
    "  --generated DIR  where op_counts.json is (default: generated)\n"
    "  --data DIR       reference sets NAME.problems.csv + NAME.reference.csv,\n"
    "                   beul_table3.csv and the exact references exact/NAME.exact.csv\n"
    "                   (default: tests/data)\n";

constexpr std::array<OptionSpec, 3> kOptions = {{
    {"out", "--out", "", true},
    {"generated", "--generated", "", true},
    {"data", "--data", "", true},
}};

constexpr std::string_view kProblemsSuffix = ".problems.csv";

// Names of the reference sets in `dir`, sorted: NAME.problems.csv with NAME.reference.csv.
std::vector<std::string> find_reference_sets(const fs::path& dir) {
  std::error_code error;
  fs::directory_iterator it(dir, error);
  if (error) {
    throw CliError(
        fmt::format("{}: cannot list the data directory: {}", dir.string(), error.message()));
  }
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : it) {
    const std::string file = entry.path().filename().string();
    if (!file.ends_with(kProblemsSuffix)) continue;
    const std::string name = file.substr(0, file.size() - kProblemsSuffix.size());
    if (fs::exists(dir / (name + ".reference.csv"))) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The output directory need not exist yet, but the nearest part of it that does must be a
// writable directory: checked before the minutes of solving, not after.
void check_output_tree(const fs::path& out_dir) {
  std::error_code error;
  fs::path existing = fs::absolute(out_dir, error);
  while (!fs::exists(existing, error) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, error)) {
    throw CliError(fmt::format("{}: cannot create the output directory: '{}' is not a directory",
                               out_dir.string(), existing.string()));
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw CliError(fmt::format("{}: cannot create the output directory: '{}': {}", out_dir.string(),
                               existing.string(), std::strerror(errno)));
  }
}

void print_set_summary(std::ostream& out, const SetAccuracy& s) {
  if (s.all_unsupported()) {
    fmt::print(out, "  {:<14} {:>6} problems: all unsupported\n", s.name, s.problems);
    return;
  }
  fmt::print(out,
             "  {:<14} {:>6} problems: {} ok, {} unsupported, {} errors; vs Ruckig {} match, "
             "{} shorter, {} longer; max rel. dT {:.3g}, max limit excess {:.3g}\n",
             s.name, s.problems, s.ok, s.unsupported, s.errors, s.match, s.shorter, s.longer,
             s.max_duration_error, static_cast<double>(s.max_limit_violation));
}

void print_exact_summary(std::ostream& out, const ExactAccuracy& s) {
  fmt::print(out,
             "  {:<14} vs exact: {} compared, duration error worst {:.3g} ulps (p99 {:.3g}), "
             "final state worst {:.3g} / {:.3g} / {:.3g} ulps (p / v / a), {} not fastest, {} "
             "faster\n",
             s.name, s.compared, s.worst_duration_ulps, s.p99_duration_ulps, s.worst_p_ulps,
             s.worst_v_ulps, s.worst_a_ulps, s.not_fastest, s.faster);
}

}  // namespace

int run_report(std::span<const std::string> args, std::ostream& out) {
  const ParsedArgs parsed = parse_args("report", args, kOptions);
  if (parsed.has("help")) {
    out << kUsage;
    return kExitOk;
  }
  if (!parsed.positional.empty()) {
    throw CliError(fmt::format("otgen report: unexpected argument '{}' (see 'otgen report "
                               "--help')",
                               parsed.positional[0]),
                   kExitUsage);
  }
  const fs::path out_dir = parsed.value("out").value_or("report");
  // Relative to the current directory: the installed tool knows no source tree.
  const fs::path generated_dir = parsed.value("generated").value_or("generated");
  const fs::path data_dir = parsed.value("data").value_or(fs::path("tests") / "data");
  if (!fs::is_directory(generated_dir) || !fs::is_directory(data_dir)) {
    throw CliError(
        fmt::format("otgen report: {}: no such directory (run it from the repository "
                    "root, or give --generated and --data)",
                    (!fs::is_directory(generated_dir) ? generated_dir : data_dir).string()));
  }

  check_output_tree(out_dir);

  // Read and compute everything before writing anything.
  const fs::path op_counts_path = generated_dir / "op_counts.json";
  const fs::path beul_path = data_dir / "beul_table3.csv";
  const std::vector<SolverOpCounts> solvers = read_op_counts(op_counts_path);
  const std::vector<BeulRow> beul = read_beul_table(beul_path);
  std::vector<SetAccuracy> sets;
  for (const std::string& name : find_reference_sets(data_dir)) {
    const fs::path reference_path = data_dir / (name + ".reference.csv");
    sets.push_back(
        evaluate_reference_set(name, read_problem_file(data_dir / (name + ".problems.csv")),
                               read_reference_file(reference_path), reference_path.string()));
  }

  // The exact references (tests/data/exact/README.md) of the sets that have one.
  const fs::path exact_dir = data_dir / "exact";
  std::vector<ExactAccuracy> exact_sets;
  for (const std::string& name : find_reference_sets(data_dir)) {
    const fs::path exact_path = exact_dir / (name + ".exact.csv");
    if (!fs::exists(exact_path)) continue;
    exact_sets.push_back(
        evaluate_exact_set(name, read_problem_file(data_dir / (name + ".problems.csv")),
                           read_exact_reference_file(exact_path), exact_path.string()));
  }

  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error) {
    throw CliError(fmt::format("{}: cannot create the output directory: {}", out_dir.string(),
                               error.message()));
  }
  AtomicFile op_counts_md(out_dir / "op_counts.md");
  write_op_count_markdown(op_counts_md.stream(), solvers, beul, op_counts_path.string(),
                          beul_path.string());
  AtomicFile accuracy_md(out_dir / "accuracy.md");
  write_accuracy_markdown(accuracy_md.stream(), sets, data_dir.string());
  write_exact_accuracy_markdown(accuracy_md.stream(), exact_sets, exact_dir.string());
  const std::array<AtomicFile*, 2> tables = {&op_counts_md, &accuracy_md};
  commit_together(tables);

  std::size_t matched = 0;
  std::int64_t total_ops = 0;
  for (const SolverOpCounts& s : solvers) {
    matched += match_beul_row(s, beul) != nullptr ? 1 : 0;
    total_ops += s.ops.total;
  }
  fmt::print(out, "{}: {} solvers, {} operations in total, {} beside a Beul & Behnke case\n",
             (out_dir / "op_counts.md").string(), solvers.size(), total_ops, matched);
  fmt::print(out, "{}: {} reference sets\n", (out_dir / "accuracy.md").string(), sets.size());
  for (const SetAccuracy& s : sets) print_set_summary(out, s);
  for (const ExactAccuracy& s : exact_sets) print_exact_summary(out, s);
  return kExitOk;
}

}  // namespace otgen::cli
