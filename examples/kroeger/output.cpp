#include "output.hpp"

#include <fmt/format.h>

#include <array>

namespace kroeger {

using otgen::examples::gp_header;
using otgen::examples::gp_string;

namespace fs = std::filesystem;

namespace {

// x, y solid, z grey (masked), rotations dashed, as in the paper's Fig. 6.
constexpr std::array<std::string_view, kAxes> kColors = {"#1f77b4", "#d62728", "#999999",
                                                         "#2ca02c", "#9467bd", "#ff7f0e"};

std::string axis_style(std::size_t k) {
  return fmt::format("lw {} lc rgb '{}'{}", k == kZ ? 1 : 2, kColors[k], k >= 3 ? " dt 2" : "");
}

}  // namespace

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

std::string pvaj_script(const Run& run, const std::string& csv, const std::string& svg) {
  std::string gp = gp_header(svg, 1000, 1100);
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
  std::string gp = gp_header(svg, 800, 1000);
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

}  // namespace kroeger
