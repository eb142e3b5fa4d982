#include "gnuplot.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "cli_error.hpp"

extern char** environ;

namespace otgen::cli {

namespace {

// A gnuplot single-quoted string literal ('' is an escaped quote).
std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs `program args...` without a shell and returns its exit status (or throws).
int run_program(const std::filesystem::path& program, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string program_string = program.string();
  argv.push_back(program_string.data());
  std::vector<std::string> copies = args;
  for (std::string& arg : copies) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error =
      posix_spawn(&pid, program_string.c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    throw CliError(fmt::format("cannot run {}: {}", program_string, std::strerror(error)));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw CliError(fmt::format("waiting for {} failed", program_string));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::optional<std::filesystem::path> find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path != nullptr ? path : "";
  while (!dirs.empty()) {
    const std::size_t colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    dirs = colon == std::string_view::npos ? std::string_view() : dirs.substr(colon + 1);
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) {
      return candidate;
    }
  }
  return std::nullopt;
}

void plot_samples_svg(const std::filesystem::path& samples, AtomicFile& output,
                      std::string_view title, std::size_t axes) {
  const std::filesystem::path& svg = output.target();
  const std::optional<std::filesystem::path> gnuplot = find_gnuplot();
  if (!gnuplot) {
    throw CliError(fmt::format("{}: cannot plot: gnuplot not found in PATH (install gnuplot-nox)",
                               svg.string()));
  }
  output.close_stream();  // gnuplot writes the temporary file itself

  AtomicFile script(std::filesystem::path(svg).concat(".gp"));
  std::ostream& gp = script.stream();
  // noenhanced: the case names contain underscores, which would become subscripts.
  fmt::print(gp, "set terminal svg size 900,1000 dynamic noenhanced font 'sans,11'\n");
  fmt::print(gp, "set output {}\n", gnuplot_string(output.temp_path().string()));
  fmt::print(gp, "set datafile separator ','\nset grid\nset lmargin 12\nset autoscale xfix\n");
  fmt::print(gp, "set multiplot layout 4,1 title {}\n", gnuplot_string(title));
  const std::array<std::string_view, 4> rows = {"p", "v", "a", "j"};
  for (std::size_t row = 0; row < rows.size(); ++row) {
    const bool jerk = row + 1 == rows.size();
    if (jerk) fmt::print(gp, "set xlabel 't [s]'\n");
    // Jerk is piecewise constant: draw it as steps.
    const std::string_view style = jerk ? "steps" : "lines";
    if (axes <= 1) {
      fmt::print(gp, "set ylabel '{}'\nplot {} skip 1 using 1:{} with {} lw 2 notitle\n", rows[row],
                 gnuplot_string(samples.string()), row + 2, style);
      continue;
    }
    // Axis k's columns are 2 + 4k (p) .. 5 + 4k (j): one curve per axis.
    std::vector<std::string> curves;
    for (std::size_t k = 0; k < axes; ++k) {
      curves.push_back(fmt::format("{} skip 1 using 1:{} with {} lw 2 title 'axis {}'",
                                   gnuplot_string(samples.string()), row + 2 + 4 * k, style, k));
    }
    fmt::print(gp, "set ylabel '{}'\nplot {}\n", rows[row], fmt::join(curves, ", "));
  }
  fmt::print(gp, "unset multiplot\nset output\n");
  script.close_stream();

  const int status = run_program(*gnuplot, {script.temp_path().string()});
  if (status != 0) {
    throw CliError(fmt::format("{}: gnuplot failed (exit status {})", svg.string(), status));
  }
  // The script's AtomicFile is never committed: its destructor removes it.
}

}  // namespace otgen::cli
