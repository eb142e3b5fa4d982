#include "output.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "gnuplot.hpp"  // tools/cli: finding gnuplot in PATH

extern char** environ;

namespace kroeger {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

// A gnuplot single-quoted string literal ('' is an escaped quote).
std::string gp_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// x, y solid, z grey (masked), rotations dashed, as in the paper's Fig. 6.
constexpr std::array<std::string_view, kAxes> kColors = {"#1f77b4", "#d62728", "#999999",
                                                         "#2ca02c", "#9467bd", "#ff7f0e"};

std::string axis_style(std::size_t k) {
  return fmt::format("lw {} lc rgb '{}'{}", k == kZ ? 1 : 2, kColors[k], k >= 3 ? " dt 2" : "");
}

std::string header(const std::string& svg, int width, int height) {
  return fmt::format(
      "set encoding utf8\n"
      "set terminal svg size {},{} dynamic noenhanced font 'sans,11'\n"
      "set output {}\n"
      "set datafile separator ','\n"
      "set grid\n",
      width, height, gp_string(svg));
}

}  // namespace

StagedOutput::StagedOutput(fs::path dir) : dir_(std::move(dir)) {
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error) {
    fail(
        fmt::format("cannot create the output directory '{}': {}", dir_.string(), error.message()));
  }
  staging_ = dir_ / fmt::format(".kroeger.tmp.{}", ::getpid());
  fs::remove_all(staging_, error);  // a leftover of a killed run with the same pid
  if (!fs::create_directory(staging_, error) || error) {
    fail(fmt::format("cannot write into the output directory '{}': {}", dir_.string(),
                     error ? error.message() : "exists"));
  }
}

StagedOutput::~StagedOutput() {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

fs::path StagedOutput::add(const std::string& name) {
  names_.push_back(name);
  return staging_ / name;
}

void StagedOutput::commit() {
  for (const std::string& name : names_) {
    std::error_code error;
    fs::rename(staging_ / name, dir_ / name, error);
    if (error) {
      fail(fmt::format("cannot move '{}' into '{}': {}", name, dir_.string(), error.message()));
    }
  }
}

void write_text(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(fmt::format("cannot create '{}': {}", path.string(), std::strerror(errno)));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) fail(fmt::format("write error on '{}'", path.string()));
}

void write_csv(const Run& run, const fs::path& path) {
  std::string text = "t";
  for (std::string_view name : kAxisNames) {
    text += fmt::format(",{0}_p,{0}_v,{0}_a,{0}_j", name);
  }
  text += ",segment,result,sync,phase_fallback,planned_duration,target_moving\n";
  for (const Row& row : run.rows) {
    text += fmt::format("{:.3f}", row.t);
    for (std::size_t k = 0; k < kAxes; ++k) {
      const otgen::State& s = row.state[k];
      text += fmt::format(",{:.12g},{:.12g},{:.12g},{:.12g}", s.p, s.v, s.a, row.jerk[k]);
    }
    text += fmt::format(",{},{},{},{},{:.12g},{}\n", row.segment, otgen::result_name(row.result),
                        row.planned ? otgen::synchronization_name(row.sync) : "-",
                        row.planned ? otgen::phase_fallback_name(row.fallback) : "-",
                        row.planned_duration, row.target_moving ? 1 : 0);
  }
  write_text(path, text);
}

std::optional<fs::path> find_gnuplot() { return otgen::cli::find_gnuplot(); }

std::string pvaj_script(const Run& run, const std::string& csv, const std::string& svg) {
  std::string gp = header(svg, 1000, 1100);
  gp += "set lmargin 12\nset rmargin 14\nset autoscale xfix\n";
  gp += fmt::format("set multiplot layout 4,1 title {}\n",
                    gp_string(fmt::format("Kröger's experiment, {} synchronization: p, v, a, j "
                                          "(x, y, z in mm; roll, pitch, yaw in deg)",
                                          run.spec.name)));
  for (std::size_t e = 0; e < run.spec.event_times.size(); ++e) {
    gp += fmt::format("set arrow {} from {}, graph 0 to {}, graph 1 nohead dt 3 lc 'black'\n",
                      e + 1, run.spec.event_times[e], run.spec.event_times[e]);
  }
  gp += "set key outside right top\n";
  constexpr std::array<std::string_view, 4> kNames = {"p", "v", "a", "j"};
  constexpr std::array<std::string_view, 4> kUnits = {"", "/s", "/s^2", "/s^3"};
  for (std::size_t d = 0; d < 4; ++d) {
    if (d == 1) gp += "unset key\n";
    if (d == 3) gp += "set xlabel 't [s]   (dotted: sensor events)'\n";
    gp += fmt::format("set ylabel '{} [mm{}, deg{}]'\nplot ", kNames[d], kUnits[d], kUnits[d]);
    for (std::size_t k = 0; k < kAxes; ++k) {
      // Jerk is piecewise constant: steps of every cycle; p, v, a are smooth: every 5th cycle
      // is plenty (and keeps the SVG small).
      gp += fmt::format("{}{} skip 1 every {} using 1:{} with {} {} title '{}'", k == 0 ? "" : ", ",
                        gp_string(csv), d == 3 ? 1 : 5, 2 + 4 * k + d, d == 3 ? "steps" : "lines",
                        axis_style(k), kAxisNames[k]);
    }
    gp += "\n";
  }
  gp += "unset multiplot\nset output\n";
  return gp;
}

std::string xy_script(const std::vector<const Run*>& runs, const std::vector<std::string>& csvs,
                      const std::string& svg) {
  const Setup& s = setup();
  std::string gp = header(svg, 800, 1000);
  gp += "set size ratio -1\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset key below\n";
  gp += "set offsets graph 0.1, graph 0.1, graph 0.05, graph 0.05\n";
  gp += "set title \"Kröger's experiment: XY path, time vs phase synchronization\"\n";
  gp += fmt::format("$targets << EOD\n{},{}\n{},{}\n{},{}\nEOD\n", s.start[0], s.start[1],
                    s.target[0], s.target[1], s.midpoint[0], s.midpoint[1]);
  gp += fmt::format("set label 'P_0 (start)' at {},{} offset 1,0\n", s.start[0], s.start[1]);
  gp += fmt::format("set label 'final target P_0^trgt' at {},{} offset 1,0\n", s.target[0],
                    s.target[1]);
  gp += fmt::format("set label 'target of event 1' at {},{} offset -16,0\n", s.midpoint[0],
                    s.midpoint[1]);
  constexpr std::array<std::string_view, 3> kRunColors = {"#d62728", "#1f77b4", "#2ca02c"};
  for (std::size_t r = 0; r < runs.size(); ++r) {
    gp += fmt::format("$switches{} << EOD\n", r);
    for (std::size_t i = 1; i < runs[r]->segments.size(); ++i) {
      for (const Row& row : runs[r]->rows) {
        if (row.segment == i) {
          gp += fmt::format("{:.12g},{:.12g}\n", row.state[0].p, row.state[1].p);
          break;
        }
      }
    }
    gp += "EOD\n";
  }
  gp += "plot ";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    gp +=
        fmt::format("{} skip 1 using 2:6 with lines lw 2 lc rgb '{}' title '{} synchronization', ",
                    gp_string(csvs[r]), kRunColors[r % kRunColors.size()], runs[r]->spec.name);
    gp += fmt::format(
        "$switches{} using 1:2 with points pt 6 ps 2 lc rgb '{}' title '{}: sensor events', ", r,
        kRunColors[r % kRunColors.size()], runs[r]->spec.name);
  }
  gp += "$targets using 1:2 with points pt 7 ps 1.5 lc 'black' title 'start, targets'\n";
  gp += "set output\n";
  return gp;
}

void run_gnuplot(const fs::path& gnuplot, const fs::path& dir, const fs::path& script) {
  std::string program = gnuplot.string();
  std::string e = "-e";
  std::string cd = fmt::format("cd {}", gp_string(dir.string()));
  std::string file = script.string();
  std::array<char*, 5> argv = {program.data(), e.data(), cd.data(), file.data(), nullptr};
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) fail(fmt::format("cannot run {}: {}", program, std::strerror(error)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) fail(fmt::format("waiting for {} failed", program));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fail(fmt::format("gnuplot failed on '{}' ({})", script.filename().string(),
                     WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                       : fmt::format("signal {}", WTERMSIG(status))));
  }
}

}  // namespace kroeger
