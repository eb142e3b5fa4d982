// Fig. 7 of Beul & Behnke 2017: the aerobatic flight through three waypoints, then rest, with
// calculate_waypoints (waypoints.hpp), three axes x, y, z time-synchronized on every leg:
//   1. a waypoint accelerating downward (TargetMotion::Moving, a_z = -0.5 m/s^2: at (2, 1, 3) m
//      with (0, 0, 0.5) m/s when the flight is planned),
//   2. a stationary waypoint at (4, 3, 2) m passed at (1, 1, 0) m/s (TargetMotion::Fixed),
//   3. a waypoint moving with constant velocity (-0.4, 0.3, 0) m/s, at (2, 5, 2.5) m when
//      the flight is planned (TargetMotion::Moving),
// then rest at (0, 4, 1.5) m. Start at rest at (0, 0, 2) m. Limits (not given in the paper),
// the same on every axis: v 2 m/s, a 2 m/s^2, j 4 m/s^3. (With a_z = -1 m/s^2 the first
// waypoint's velocity passes -2 m/s at t = 2.5 s, before the 2.56 s that x needs for its 2 m:
// no synchronized leg can meet it, and calculate_waypoints answers
// ErrorTargetNotInterceptable, which the example checks too.)
#include "otgen/waypoints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "examples.hpp"

namespace beul_behnke {
namespace {

constexpr std::size_t kAxes = 3;
constexpr std::array<const char*, kAxes> kNames = {"x", "y", "z"};
constexpr double kSample = 0.001;  // s: the limit checks and the plots' samples (every 10th)
const otgen::Limits kLimits{2.0, -2.0, 2.0, -2.0, 4.0};
using States = std::array<otgen::State, kAxes>;
using Waypoint = otgen::Waypoint<kAxes>;
using Chain = otgen::WaypointTrajectory<kAxes, 4>;
const States kStart = {otgen::State{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
const States kRest = {otgen::State{0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, {1.5, 0.0, 0.0}};
// Matched within this, relative to the scales (largest position swing, vmax, amax).
constexpr double kTolerance = 1e-9;

struct WaypointSpec {
  const char* description;
  Waypoint waypoint;
};

std::vector<WaypointSpec> waypoints() {
  std::vector<WaypointSpec> w(3);
  w[0].description = "accelerating downward (Moving, a_z = -0.5 m/s^2)";
  w[0].waypoint.state = {otgen::State{2.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {3.0, 0.5, -0.5}};
  w[0].waypoint.motion.fill(otgen::TargetMotion::Moving);
  w[1].description = "stationary, passed at (1, 1, 0) m/s (Fixed)";
  w[1].waypoint.state = {otgen::State{4.0, 1.0, 0.0}, {3.0, 1.0, 0.0}, {2.0, 0.0, 0.0}};
  w[2].description = "moving with constant velocity (Moving)";
  w[2].waypoint.state = {otgen::State{2.0, -0.4, 0.0}, {5.0, 0.3, 0.0}, {2.5, 0.0, 0.0}};
  w[2].waypoint.motion.fill(otgen::TargetMotion::Moving);
  return w;
}

// The waypoint's state at time t of the flight.
States waypoint_at(const Waypoint& w, double t) {
  States s{};
  for (std::size_t k = 0; k < kAxes; ++k) {
    s[k] = w.motion[k] == otgen::TargetMotion::Moving ? otgen::target_state_at(w.state[k], t)
                                                      : w.state[k];
  }
  return s;
}

std::string triple(const States& s, double otgen::State::*m) {
  return fmt::format("({:7.4f}, {:7.4f}, {:7.4f})", s[0].*m, s[1].*m, s[2].*m);
}

std::string csv_flight(const Chain& chain) {
  std::string text = "t,x_p,x_v,x_a,x_j,y_p,y_v,y_a,y_j,z_p,z_v,z_a,z_j,leg\n";
  const double end = chain.duration();
  for (int i = 0;; ++i) {
    const double t = std::min(i * 10 * kSample, end);
    std::size_t leg = 0;
    while (leg + 1 < chain.leg_count() && t >= chain.leg_begin(leg + 1, 0)) ++leg;
    text += fmt::format("{:.4f}", t);
    for (std::size_t k = 0; k < kAxes; ++k) {
      double j = 0.0;
      const otgen::State s = chain.profile(leg, k).at_time(t - chain.leg_begin(leg, k), &j);
      text += fmt::format(",{:.12g},{:.12g},{:.12g},{:.12g}", s.p, s.v, s.a, j);
    }
    text += fmt::format(",{}\n", leg);
    if (t >= end) break;
  }
  return text;
}

// The moving waypoints from the calculation until they are met (blocks), and the points
// where each waypoint was met (last block): x, y, z.
std::string csv_waypoints(const std::vector<WaypointSpec>& w, const Chain& chain) {
  std::string text = "x,y,z,waypoint\n";
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double met = chain.leg_begin(i + 1, 0);
    for (int s = 0; s <= 100; ++s) {
      const States p = waypoint_at(w[i].waypoint, met * s / 100.0);
      text += fmt::format("{:.12g},{:.12g},{:.12g},{}\n", p[0].p, p[1].p, p[2].p, i + 1);
    }
    text += "\n\n";
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    const States p = waypoint_at(w[i].waypoint, chain.leg_begin(i + 1, 0));
    text += fmt::format("{:.12g},{:.12g},{:.12g},{}\n", p[0].p, p[1].p, p[2].p, i + 1);
  }
  return text;
}

std::string path_script() {
  std::string gp = gp_header("waypoints_path.svg", 1100, 1000);
  gp += "set key below\n";
  gp += fmt::format(
      "set multiplot layout 2,2 title {}\n",
      gp_string("Fig. 7: the aerobatic flight through three waypoints (projections and 3D)"));
  const auto panel = [](int a, int b, const char* xa, const char* ya) {
    return fmt::format(
        "set xlabel '{2} [m]'\nset ylabel '{3} [m]'\nset size ratio -1\n"
        "plot 'waypoints.csv' skip 1 using {0}:{1} with lines lw 2 lc rgb '#1f77b4' title "
        "'flight', 'waypoints_moving.csv' skip 1 index 0 using {4}:{5} with lines lw 1.5 dt 2 "
        "lc rgb '#d62728' title 'waypoint 1 until met', 'waypoints_moving.csv' skip 1 index 2 "
        "using {4}:{5} with lines lw 1.5 dt 2 lc rgb '#2ca02c' title 'waypoint 3 until met', "
        "'waypoints_moving.csv' skip 1 index 3 using {4}:{5}:4 with labels point pt 7 ps 1.2 "
        "offset 1,1 notitle\n",
        a, b, xa, ya, (a - 2) / 4 + 1, (b - 2) / 4 + 1);
  };
  gp += panel(2, 6, "x", "y");
  gp += "unset key\n";
  gp += panel(2, 10, "x", "z");
  gp += panel(6, 10, "y", "z");
  gp +=
      "set size noratio\nset xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z [m]'\n"
      "set view 60, 30\nset ticslevel 0\n"
      "splot 'waypoints.csv' skip 1 using 2:6:10 with lines lw 2 lc rgb '#1f77b4', "
      "'waypoints_moving.csv' skip 1 index 0 using 1:2:3 with lines dt 2 lc rgb '#d62728', "
      "'waypoints_moving.csv' skip 1 index 2 using 1:2:3 with lines dt 2 lc rgb '#2ca02c', "
      "'waypoints_moving.csv' skip 1 index 3 using 1:2:3 with points pt 7 ps 1.2 lc 'black'\n";
  gp += "unset multiplot\nset output\n";
  return gp;
}

std::string pvaj_script(const Chain& chain) {
  std::string gp = gp_header("waypoints_pvaj.svg", 1000, 1100);
  gp += "set lmargin 12\nset rmargin 14\nset autoscale xfix\n";
  gp += fmt::format("set multiplot layout 4,1 title {}\n",
                    gp_string("Fig. 7: p, v, a, j per axis (dotted: waypoints met; dashed: "
                              "limits)"));
  for (std::size_t i = 1; i < chain.leg_count(); ++i) {
    const double t = chain.leg_begin(i, 0);
    gp += fmt::format("set arrow {} from {}, graph 0 to {}, graph 1 nohead dt 3 lc 'black'\n", i, t,
                      t);
  }
  gp += "set key outside right top\n";
  constexpr std::array<const char*, 4> kQ = {"p [m]", "v [m/s]", "a [m/s^2]", "j [m/s^3]"};
  constexpr std::array<double, 4> kLimit = {0.0, 2.0, 2.0, 4.0};
  constexpr std::array<const char*, kAxes> kColors = {"#1f77b4", "#d62728", "#2ca02c"};
  for (std::size_t d = 0; d < 4; ++d) {
    if (d == 3) gp += "set xlabel 't [s]'\n";
    gp += fmt::format("set ylabel '{}'\nplot ", kQ[d]);
    for (std::size_t k = 0; k < kAxes; ++k) {
      gp += fmt::format("{}'waypoints.csv' skip 1 using 1:{} with {} lw 2 lc rgb '{}' title '{}'",
                        k == 0 ? "" : ", ", 2 + 4 * k + d, d == 3 ? "steps" : "lines", kColors[k],
                        kNames[k]);
    }
    if (d > 0) {
      gp += fmt::format(
          ", {0} with lines dt 2 lc 'grey' title 'limits', -{0} with lines dt 2 "
          "lc 'grey' notitle",
          kLimit[d]);
    }
    gp += "\n";
    if (d == 0) gp += "unset key\n";
  }
  gp += "unset multiplot\nset output\n";
  return gp;
}

}  // namespace

bool run_waypoints(const std::filesystem::path& gnuplot, StagedOutput& output,
                   std::string& summary) {
  const std::vector<WaypointSpec> specs = waypoints();
  summary +=
      "Fig. 7 (Beul & Behnke 2017): the aerobatic flight through three waypoints, then rest\n"
      "  axes x, y, z, time-synchronized legs (calculate_waypoints); limits (not given in the "
      "paper) v 2 m/s, a 2 m/s^2, j 4 m/s^3\n"
      "  start (0, 0, 2) m at rest; rest at (0, 4, 1.5) m at the end\n";
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const Waypoint& w = specs[i].waypoint;
    const States s = waypoint_at(w, 0.0);
    summary += fmt::format("  waypoint {}: {}; at t = 0: p {} m, v {} m/s, a {} m/s^2\n", i + 1,
                           specs[i].description, triple(s, &otgen::State::p),
                           triple(s, &otgen::State::v), triple(s, &otgen::State::a));
  }

  otgen::Generator<kAxes> generator(kSample);
  auto input = std::make_unique<otgen::InputParameter<kAxes>>();
  input->limits.fill(kLimits);
  input->synchronization = otgen::Synchronization::Time;
  input->current = kStart;
  input->target = kRest;
  std::vector<Waypoint> list;
  for (const WaypointSpec& s : specs) list.push_back(s.waypoint);
  auto chain = std::make_unique<Chain>();
  auto chain2 = std::make_unique<Chain>();
  auto scratch = std::make_unique<otgen::InputParameter<kAxes>>();
  auto leg = std::make_unique<otgen::Trajectory<kAxes>>();
  const otgen::Result result =
      otgen::calculate_waypoints(generator, *input, list, *chain, *scratch, *leg);
  std::vector<Check> checks;
  checks.push_back({"calculate_waypoints", !otgen::is_error(result),
                    fmt::format("{}, {} legs, {:.4f} s", otgen::result_name(result),
                                chain->leg_count(), chain->duration())});
  if (otgen::is_error(result)) {
    summary += describe_checks(checks);
    return false;
  }

  // Scales: the largest position swing of the flight, vmax, amax.
  double scale_p = 0.0;
  LimitUsage usage;
  double worst_joint = 0.0;
  {
    std::array<double, kAxes> lo{}, hi{};
    lo.fill(1e300);
    hi.fill(-1e300);
    const double end = chain->duration();
    for (int i = 0; i * kSample <= end + kSample; ++i) {
      const double t = std::min(i * kSample, end);
      std::size_t l = 0;
      while (l + 1 < chain->leg_count() && t >= chain->leg_begin(l + 1, 0)) ++l;
      for (std::size_t k = 0; k < kAxes; ++k) {
        double j = 0.0;
        const otgen::State s = chain->profile(l, k).at_time(t - chain->leg_begin(l, k), &j);
        usage.add(s, j, kLimits);
        lo[k] = std::min(lo[k], s.p);
        hi[k] = std::max(hi[k], s.p);
      }
    }
    for (std::size_t k = 0; k < kAxes; ++k) scale_p = std::max(scale_p, hi[k] - lo[k]);
  }
  const auto scaled = [&](const otgen::State& x, const otgen::State& y) {
    return std::max({std::abs(x.p - y.p) / scale_p, std::abs(x.v - y.v) / kLimits.vmax,
                     std::abs(x.a - y.a) / kLimits.amax});
  };

  summary += fmt::format("  {:<3} {:>8}  {:<28} {:<28} {:<28} {}\n", "wp", "met [s]",
                         "position [m]", "velocity [m/s]", "acceleration [m/s^2]",
                         "scaled error to the waypoint's state then");
  double worst_met = 0.0;
  bool synchronized = true;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const double met = chain->leg_begin(i + 1, 0);
    States end{}, sampled{};
    for (std::size_t k = 0; k < kAxes; ++k) {
      synchronized = synchronized && chain->leg_begin(i + 1, k) == met;
      end[k] = chain->profile(i, k).at_time(met - chain->leg_begin(i, k));
    }
    chain->at_time(met, sampled);
    const States goal = waypoint_at(specs[i].waypoint, met);
    double error = 0.0;
    for (std::size_t k = 0; k < kAxes; ++k) {
      error = std::max(error, scaled(end[k], goal[k]));
      worst_joint = std::max(worst_joint, scaled(end[k], sampled[k]));
    }
    worst_met = std::max(worst_met, error);
    summary += fmt::format("  {:<3} {:>8.4f}  {:<28} {:<28} {:<28} {:.2e}\n", i + 1, met,
                           triple(end, &otgen::State::p), triple(end, &otgen::State::v),
                           triple(end, &otgen::State::a), error);
    summary += fmt::format("  {:<3} {:>8}  {:<28} {:<28} {:<28} (the waypoint then)\n", "", "",
                           triple(goal, &otgen::State::p), triple(goal, &otgen::State::v),
                           triple(goal, &otgen::State::a));
  }
  States last{};
  chain->at_time(chain->duration(), last);
  double rest_error = 0.0;
  for (std::size_t k = 0; k < kAxes; ++k)
    rest_error = std::max(rest_error, scaled(last[k], kRest[k]));
  summary += fmt::format("  end {:>8.4f}  {:<28} {:<28} {:<28} {:.2e}\n", chain->duration(),
                         triple(last, &otgen::State::p), triple(last, &otgen::State::v),
                         triple(last, &otgen::State::a), rest_error);
  summary += "  leg durations [s]:";
  for (std::size_t i = 0; i < chain->leg_count(); ++i) {
    summary += fmt::format(" {:.4f}", chain->profile(i, 0).duration);
  }
  summary += "\n";

  checks.push_back({"the axes meet every waypoint together (time-synchronized legs)", synchronized,
                    synchronized ? "every leg begins at the same time on x, y, z"
                                 : "some leg begins at different times"});
  checks.push_back(
      {"each waypoint met in its state at the time it is met", worst_met <= kTolerance,
       fmt::format("largest scaled error {:.2e} (allowed {:g}; scales {:.3f} m, vmax, amax)",
                   worst_met, kTolerance, scale_p)});
  checks.push_back({"the legs join (sampled trajectory at each meeting = the leg's end)",
                    worst_joint <= kTolerance,
                    fmt::format("largest scaled difference {:.2e}", worst_joint)});
  checks.push_back({"rest at the final target", rest_error <= kTolerance,
                    fmt::format("scaled error {:.2e}", rest_error)});
  checks.push_back({"limits hold", usage.worst() <= 1.0 + 1e-12,
                    fmt::format("max |v|, |a|, |j| {:.1f}%, {:.1f}%, {:.1f}% of the limits "
                                "(sampled every {:g} s)",
                                100 * usage.v, 100 * usage.a, 100 * usage.j, kSample)});
  // The same flight with the first waypoint falling faster cannot be flown.
  {
    std::vector<Waypoint> too_fast = list;
    too_fast[0].state[2].a = -1.0;
    const otgen::Result r =
        otgen::calculate_waypoints(generator, *input, too_fast, *chain2, *scratch, *leg);
    checks.push_back({"waypoint 1 with a_z = -1 m/s^2 is refused",
                      r == otgen::Result::ErrorTargetNotInterceptable,
                      fmt::format("{} (its v_z passes -2 m/s at 2.5 s; x needs 2.56 s)",
                                  otgen::result_name(r))});
  }
  summary += describe_checks(checks);

  write_text(output.add("waypoints.csv"), csv_flight(*chain));
  write_text(output.add("waypoints_moving.csv"), csv_waypoints(specs, *chain));
  plot(gnuplot, output, "waypoints_path", path_script());
  plot(gnuplot, output, "waypoints_pvaj", pvaj_script(*chain));
  return all_passed(checks);
}

}  // namespace beul_behnke
