// otgen_kroeger [OUTPUT_DIR]: Kröger's experiment (docs/method.md section 8) with time and with
// phase synchronization. Prints a summary, writes CSV files and SVG plots into OUTPUT_DIR
// and exits non-zero if a check fails (or on an I/O error, or without gnuplot).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "checks.hpp"
#include "experiment.hpp"
#include "output.hpp"

namespace {

using namespace kroeger;

// Sec. V: the sensor events (z crossing 66 mm and 70 mm) happened at these instants.
const std::vector<RunSpec> kRuns = {
    {"time", otgen::Synchronization::Time, {3.168, 7.887}},
    {"phase", otgen::Synchronization::Phase, {2.686, 7.554}},
};

std::string vector_line(const Vector& v) {
  std::string s;
  for (std::size_t k = 0; k < kAxes; ++k) {
    s += fmt::format("  {} {:g} {}", kAxisNames[k], v[k], kAxisUnits[k]);
  }
  return s;
}

std::string describe_setup() {
  const Setup& s = setup();
  std::string text =
      "Kröger's experiment (IEEE T-RO 27(5), 2011, Sec. V): 6 axes, z masked, 1 kHz cycles\n";
  text += fmt::format("  start P_0          {}\n", vector_line(s.start));
  text += fmt::format("  target P_0^trgt    {}\n", vector_line(s.target));
  text += fmt::format("  event-1 target     {}\n", vector_line(s.midpoint));
  text += "                     (midpoint; velocity = -(velocity at the event), acceleration 0)\n";
  text += "  event-2 target     P_0^trgt at rest\n";
  const otgen::Limits& t = s.limits[0];
  const otgen::Limits& r = s.limits[3];
  text += fmt::format(
      "  limits (not given in the paper): x, y, z: v {:g} mm/s, a {:g} mm/s^2, j {:g} mm/s^3;"
      "\n                                   roll, pitch, yaw: v {:g} deg/s, a {:g} deg/s^2, "
      "j {:g} deg/s^3\n",
      t.vmax, t.amax, t.jmax, r.vmax, r.amax, r.jmax);
  return text;
}

std::string describe_run(const Run& run, const std::vector<Check>& checks) {
  std::string text = fmt::format("\n{} synchronization (sensor events at t = {:.3f} s, {:.3f} s)\n",
                                 run.spec.name, run.spec.event_times[0], run.spec.event_times[1]);
  text += fmt::format("  {:<15} {:>9} {:>11} {:>9} {:>9} {:>9} {:>4}  {}\n", "segment", "begin [s]",
                      "planned [s]", "drift [s]", "reached", "end [s]", "ref",
                      "sync applied at the begin");
  for (const Segment& s : run.segments) {
    text += fmt::format("  {:<15} {:>9.3f} {:>11.3f} {:>9.2e} {:>9} {:>9.3f} {:>4}  {}\n",
                        s.trigger, s.t_begin, s.planned_duration, s.arrival_drift,
                        s.reached ? fmt::format("{:.3f}", s.t_reached) : std::string("no"), s.t_end,
                        kAxisNames[s.reference_axis], sync_description(s.sync, s.fallback));
  }
  text +=
      "  (planned: the duration planned at the begin; drift: largest change of the predicted\n"
      "   arrival over the segment's cycles; reached: when the target state was reached)\n";
  if (run.segments.size() > 1) {
    const Segment& s = run.segments[1];
    std::string v;
    for (std::size_t k = 0; k < kAxes; ++k) {
      if (setup().enabled[k]) v += fmt::format(" {} {:.3f}", kAxisNames[k], s.target[k].v);
    }
    text += fmt::format("  event-1 target velocity:{}\n", v);
  }
  // How much of each limit the motion used.
  text += "  limit usage max |v|/vmax, |a|/amax, |j|/jmax (mean jerk per cycle):\n   ";
  for (std::size_t k = 0; k < kAxes; ++k) {
    if (!setup().enabled[k]) continue;
    const otgen::Limits& l = setup().limits[k];
    double v = 0.0, a = 0.0, j = 0.0;
    for (const Row& row : run.rows) {
      v = std::max(v, std::abs(row.state[k].v) / l.vmax);
      a = std::max(a, std::abs(row.state[k].a) / l.amax);
      j = std::max(j, std::abs(row.jerk[k]) / l.jmax);
    }
    text += fmt::format(" {} {:.1f}/{:.1f}/{:.1f}%", kAxisNames[k], 100 * v, 100 * a, 100 * j);
  }
  text += "\n";
  // Synchronization applied, per cycle.
  std::vector<std::pair<std::string, std::size_t>> counts;
  for (const Row& row : run.rows) {
    if (!row.planned) continue;
    const std::string key = sync_description(row.sync, row.fallback);
    auto it = std::find_if(counts.begin(), counts.end(), [&](auto& c) { return c.first == key; });
    if (it == counts.end()) {
      counts.emplace_back(key, 1);
    } else {
      ++it->second;
    }
  }
  text += "  synchronization applied per cycle:";
  for (const auto& [name, count] : counts) text += fmt::format(" {} {},", name, count);
  text.back() = '\n';
  text += "  jerk reversals +-jmax -> -+jmax between consecutive cycles (chattering):";
  const std::array<std::size_t, kAxes> reversals = jerk_reversals(run);
  for (std::size_t k = 0; k < kAxes; ++k) {
    if (setup().enabled[k]) text += fmt::format(" {} {}", kAxisNames[k], reversals[k]);
  }
  text += "\n";
  const LineDeviation d = deviation_from_line(run);
  text += fmt::format(
      "  largest distance from the line P_0 -> P_0^trgt: {:.3g} mm in XY, {:.3g} over all "
      "enabled axes\n",
      d.xy, d.all);
  text += "  checks:\n";
  for (const Check& c : checks) {
    text += fmt::format("    {} {}: {}\n", c.ok ? "PASS" : "FAIL", c.name, c.detail);
  }
  return text;
}

int run_example(const std::filesystem::path& out) {
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) {
    fmt::print(stderr, "otgen_kroeger: gnuplot not found in PATH (install gnuplot-nox)\n");
    return 1;
  }
  StagedOutput output(out, "kroeger");

  std::string summary = describe_setup();
  bool ok = true;
  std::vector<Run> runs;
  for (const RunSpec& spec : kRuns) {
    runs.push_back(run_experiment(spec));
    const std::vector<Check> checks = check_run(runs.back());
    for (const Check& c : checks) ok &= c.ok;
    summary += describe_run(runs.back(), checks);
  }

  std::vector<const Run*> plotted;
  std::vector<std::string> csvs;
  for (const Run& run : runs) {
    const std::string base = fmt::format("kroeger_{}", run.spec.name);
    write_csv(run, output.add(base + ".csv"));
    write_text(output.add(base + "_pvaj.gp"), pvaj_script(run, base + ".csv", base + "_pvaj.svg"));
    run_gnuplot(*gnuplot, output.staging(), output.staging() / (base + "_pvaj.gp"));
    output.add(base + "_pvaj.svg");
    plotted.push_back(&run);
    csvs.push_back(base + ".csv");
  }
  write_text(output.add("kroeger_xy.gp"), xy_script(plotted, csvs, "kroeger_xy.svg"));
  run_gnuplot(*gnuplot, output.staging(), output.staging() / "kroeger_xy.gp");
  output.add("kroeger_xy.svg");

  summary += fmt::format("\n{}: written to {}\n", ok ? "all checks passed" : "CHECKS FAILED",
                         out.string());
  write_text(output.add("summary.txt"), summary);
  output.commit();
  fmt::print("{}", summary);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = OTGEN_KROEGER_DEFAULT_OUT;
  const bool help = argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help");
  if (argc > 2 || help || (argc == 2 && std::string(argv[1]).starts_with("-"))) {
    fmt::print(help ? stdout : stderr,
               "usage: otgen_kroeger [OUTPUT_DIR]\n"
               "  Kröger's experiment with time and phase synchronization; writes CSV files, SVG\n"
               "  plots and summary.txt into OUTPUT_DIR (default {}).\n",
               OTGEN_KROEGER_DEFAULT_OUT);
    return help ? 0 : 2;
  }
  if (argc == 2) out = argv[1];
  try {
    return run_example(out);
  } catch (const std::exception& e) {
    fmt::print(stderr, "otgen_kroeger: {}\n", e.what());
    return 1;
  }
}
