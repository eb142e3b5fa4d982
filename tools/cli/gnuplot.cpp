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

namespace {

struct Panel {
  std::string_view ylabel;
  bool steps;  // jerk is piecewise constant
};

// The limit lines of one panel (row 0: position, none), as plot items after the curves.
std::vector<std::string> limit_lines(std::size_t row, const PlotLabels& labels) {
  std::vector<std::string> items;
  bool titled = false;
  for (std::size_t k = 0; k < labels.limits.size(); ++k) {
    const Limits& lim = labels.limits[k];
    std::vector<double> lines;
    if (row == 1 && labels.velocity_limited[k]) lines = {lim.vmax, lim.vmin};
    if (row == 2) lines = {lim.amax, lim.amin};
    if (row == 3) lines = {lim.jmax, -lim.jmax};
    for (const double value : lines) {
      // One legend entry per panel is enough: the dash says what the line is.
      const std::string title =
          titled ? "notitle"
                 : fmt::format("title {}", gnuplot_string(row == 1   ? "limits vmax, vmin"
                                                          : row == 2 ? "limits amax, amin"
                                                                     : "limit +-jmax"));
      titled = true;
      items.push_back(fmt::format("{:.17g} with lines dt 2 lw 1 lc {} {}", value, k + 1, title));
    }
  }
  return items;
}

}  // namespace

void plot_samples_svg(const std::filesystem::path& samples, AtomicFile& output,
                      const PlotLabels& labels) {
  const std::filesystem::path& svg = output.target();
  const std::optional<std::filesystem::path> gnuplot = find_gnuplot();
  if (!gnuplot) {
    throw CliError(fmt::format("{}: cannot plot: gnuplot not found in PATH (install gnuplot-nox)",
                               svg.string()));
  }
  output.close_stream();  // gnuplot writes the temporary file itself
  const std::size_t axes = labels.limits.size();

  AtomicFile script(std::filesystem::path(svg).concat(".gp"));
  std::ostream& gp = script.stream();
  // noenhanced: the case names contain underscores, which would become subscripts.
  fmt::print(gp, "set terminal svg size 1000,1000 dynamic noenhanced font 'sans,11'\n");
  fmt::print(gp, "set output {}\n", gnuplot_string(output.temp_path().string()));
  fmt::print(gp, "set datafile separator ','\nset grid\nset autoscale xfix\n");
  // Fixed margins: the time axes of all panels line up whatever the legends' widths.
  fmt::print(gp, "set lmargin at screen 0.1\nset rmargin at screen 0.78\n");
  // Outside the panels, on the right: a legend there never hides a curve.
  fmt::print(gp, "set key outside right top vertical Left reverse\n");
  // Limit lines must be visible even when the motion stays far from them.
  fmt::print(gp, "set offsets 0, 0, graph 0.05, graph 0.05\n");
  fmt::print(gp, "set multiplot layout 4,1 title {}\n",
             gnuplot_string(labels.title + " (u: the length unit of the input)"));
  const std::array<Panel, 4> panels = {{{"position p [u]", false},
                                        {"velocity v [u/s]", false},
                                        {"acceleration a [u/s^2]", false},
                                        {"jerk j [u/s^3]", true}}};
  for (std::size_t row = 0; row < panels.size(); ++row) {
    fmt::print(gp, "set xlabel 'time t [s]' offset 0,0.5\n");
    const std::string_view style = panels[row].steps ? "steps" : "lines";
    std::vector<std::string> items;
    // Axis k's columns are 2 + 4k (p) .. 5 + 4k (j): one curve per axis.
    for (std::size_t k = 0; k < axes; ++k) {
      items.push_back(fmt::format(
          "{} skip 1 using 1:{} with {} lw 2 lc {} title {}", gnuplot_string(samples.string()),
          row + 2 + 4 * k, style, k + 1,
          gnuplot_string(axes == 1 ? std::string(1, "pvaj"[row]) : fmt::format("axis {}", k))));
    }
    const std::vector<std::string> limits = limit_lines(row, labels);
    items.insert(items.end(), limits.begin(), limits.end());
    fmt::print(gp, "set ylabel {}\nplot {}\n", gnuplot_string(panels[row].ylabel),
               fmt::join(items, ", "));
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
