// Fig. 3 / Fig. 4 of Beul & Behnke 2017: a target moving at 0.5 m/s along x, replanned every
// 0.2 s. Without prediction every replan treats the target as fixed where it is now, with its
// current velocity (TargetMotion::Fixed, {p(t), 0.5 m/s, 0}): the plan ends where the target
// was, so the flight is suboptimal and only converges by replanning. With prediction the
// target is given as moving (TargetMotion::Moving, its state now): every plan meets it at the
// earliest time, and the successive plans lie on each other.
//
// The MAV follows its commanded trajectory exactly (no plant error), so a replan starts from
// the previous plan's state 0.2 s on. Two axes x, y, each on its own (Synchronization::None:
// each axis' time-optimal plan is unique, so consistent replans must reproduce it); the
// predicted flight is also flown time-synchronized, where only the axis that sets the time
// has a unique plan (the other one takes one of many profiles of that duration). Limits (not
// given in the paper), the same on both axes: v 1.5 m/s, a 1 m/s^2, j 2 m/s^3. Start (0, 0)
// at rest; the target at (2, 1) m moving with (0.5, 0) m/s.
//
// Without prediction the distance converges only algebraically: once a plan is shorter than
// the replanning period, the MAV cruises at the target's velocity v a lag L behind it, and the
// next plan (reach where the target is now, at velocity v) gains only what a rest-to-rest
// move in the target's frame gains in the time T = L' / v: L = v T + j T^3 / 32, so
// L' = L - j (L / v)^3 / 32 per replan and L ~ 4 sqrt(v^3 / (j n)) after n replans. The flight
// without prediction is flown for 60 s and its lag compared with that law.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "examples.hpp"
#include "otgen/otgen.hpp"

namespace beul_behnke {
namespace {

constexpr std::size_t kAxes = 2;
constexpr double kReplan = 0.2;       // s between replans
constexpr double kSample = 0.01;      // s between the samples of the plots and the limit checks
constexpr double kEnd = 10.0;         // s of flight with prediction (and of the plots)
constexpr double kEndWithout = 60.0;  // s of flight without prediction
const otgen::Limits kLimits{1.5, -1.5, 1.0, -1.0, 2.0};
const std::array<otgen::State, kAxes> kStart = {otgen::State{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
const std::array<otgen::State, kAxes> kTarget0 = {otgen::State{2.0, 0.5, 0.0}, {1.0, 0.0, 0.0}};
// Matched within this (m, m/s): the MAV is at the target.
constexpr double kAtTarget = 1e-6;

using States = std::array<otgen::State, kAxes>;

States target_at(double t) {
  States s{};
  for (std::size_t k = 0; k < kAxes; ++k) s[k] = otgen::target_state_at(kTarget0[k], t);
  return s;
}

struct Plan {
  double begin = 0.0;  // s, when it was calculated
  otgen::Trajectory<kAxes> trajectory;
};

struct Flight {
  std::string name;
  bool predicted = false;
  otgen::Synchronization sync = otgen::Synchronization::None;
  double end = kEnd;
  std::vector<Plan> plans;
  otgen::Result error = otgen::Result::Working;  // the first error of a replan, if any
  int failed_replan = -1;
};

Flight fly(bool predicted, otgen::Synchronization sync) {
  Flight f;
  f.name = predicted ? "with prediction" : "without prediction";
  if (sync == otgen::Synchronization::Time) f.name += ", time-synchronized";
  f.predicted = predicted;
  f.sync = sync;
  f.end = predicted ? kEnd : kEndWithout;
  otgen::Generator<kAxes> generator(kSample);
  otgen::InputParameter<kAxes> input;
  input.limits.fill(kLimits);
  input.synchronization = sync;
  input.current = kStart;
  const int replans = static_cast<int>(std::lround(f.end / kReplan));
  for (int r = 0; r < replans; ++r) {
    const double t = r * kReplan;
    if (r > 0) f.plans.back().trajectory.at_time(t - f.plans.back().begin, input.current);
    input.target = target_at(t);
    input.target_motion.fill(predicted ? otgen::TargetMotion::Moving : otgen::TargetMotion::Fixed);
    Plan plan;
    plan.begin = t;
    const otgen::Result result = generator.calculate(input, plan.trajectory);
    if (otgen::is_error(result)) {
      f.error = result;
      f.failed_replan = r;
      break;
    }
    f.plans.push_back(plan);
  }
  return f;
}

// The flown state at time t: the plan in force then.
const Plan& plan_at(const Flight& f, double t) {
  std::size_t i = 0;
  while (i + 1 < f.plans.size() && t >= f.plans[i + 1].begin - 1e-12) ++i;
  return f.plans[i];
}

States flown(const Flight& f, double t, std::array<double, kAxes>* jerk = nullptr) {
  const Plan& p = plan_at(f, t);
  States s{};
  for (std::size_t k = 0; k < kAxes; ++k) {
    s[k] = p.trajectory.profile(k).at_time(t - p.begin, jerk ? &(*jerk)[k] : nullptr);
  }
  return s;
}

// Largest distance from the target (position, m) and velocity difference (m/s) over the axes.
std::pair<double, double> error_to_target(const States& s, double t) {
  const States g = target_at(t);
  double dp = 0.0, dv = 0.0;
  for (std::size_t k = 0; k < kAxes; ++k) {
    dp = std::max(dp, std::abs(s[k].p - g[k].p));
    dv = std::max(dv, std::abs(s[k].v - g[k].v));
  }
  return {dp, dv};
}

// From when on (sampled every kSample, to the flight's end) the MAV stays at the target; the
// end if never.
double time_at_target(const Flight& f) {
  double since = f.end;
  for (int i = static_cast<int>(std::lround(f.end / kSample)); i >= 0; --i) {
    const double t = i * kSample;
    const auto [dp, dv] = error_to_target(flown(f, t), t);
    if (dp > kAtTarget || dv > kAtTarget) break;
    since = t;
  }
  return since;
}

std::string csv_flight(const Flight& f) {
  std::string text = "t,x,y,vx,vy,ax,ay,jx,jy,target_x,target_y,error\n";
  for (int i = 0; i * kSample <= f.end + 1e-9; ++i) {
    const double t = i * kSample;
    std::array<double, kAxes> j{};
    const States s = flown(f, t, &j);
    const States g = target_at(t);
    text += fmt::format(
        "{:.2f},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},"
        "{:.12g},{:.12g},{:.6g}\n",
        t, s[0].p, s[1].p, s[0].v, s[1].v, s[0].a, s[1].a, j[0], j[1], g[0].p, g[1].p,
        std::hypot(s[0].p - g[0].p, s[1].p - g[1].p));
  }
  return text;
}

// Every plan from its calculation to its end (and 0.3 s past it), blocks separated by blank
// lines: t, x, y, plan index.
std::string csv_plans(const Flight& f) {
  std::string text = "t,x,y,plan\n";
  for (std::size_t r = 0; r < f.plans.size(); ++r) {
    const Plan& p = f.plans[r];
    if (p.begin >= kEnd) break;  // (plotted to kEnd)
    const double until = std::min(p.trajectory.duration() + 0.3, kEnd - p.begin);
    States s{};
    for (int i = 0;; ++i) {
      const double tau = std::min(i * kSample, until);
      p.trajectory.at_time(tau, s);
      text += fmt::format("{:.4f},{:.12g},{:.12g},{}\n", p.begin + tau, s[0].p, s[1].p, r);
      if (tau >= until) break;
    }
    text += "\n";
  }
  return text;
}

// The largest scaled difference of two states (position relative to `scale_p`, velocity to
// vmax, acceleration to amax).
double scaled(const otgen::State& x, const otgen::State& y, double scale_p) {
  return std::max({std::abs(x.p - y.p) / scale_p, std::abs(x.v - y.v) / kLimits.vmax,
                   std::abs(x.a - y.a) / kLimits.amax});
}

// With prediction: each replan's remaining trajectory against the previous plan's
// continuation and the first plan's (every kSample up to the replan's end and 0.5 s past it,
// per axis), and each axis' arrival against the first plan's, for the replans before it.
struct Consistency {
  std::array<double, kAxes> previous{};  // largest scaled difference, per axis
  std::array<double, kAxes> first{};
  double arrival = 0.0;        // largest relative difference of an axis' arrival
  double after_arrival = 0.0;  // longest plan of an axis already at its target
};

Consistency consistency(const Flight& f) {
  Consistency c;
  const Plan& first = f.plans.front();
  double scale_p = 1e-300;
  for (std::size_t k = 0; k < kAxes; ++k) {
    const otgen::PositionExtrema e = first.trajectory.position_extrema(k);
    scale_p = std::max(scale_p, e.max - e.min);
  }
  for (std::size_t r = 1; r < f.plans.size(); ++r) {
    const Plan& p = f.plans[r];
    const Plan& q = f.plans[r - 1];
    for (std::size_t k = 0; k < kAxes; ++k) {
      const otgen::Profile& pk = p.trajectory.profile(k);
      const double arrival = first.trajectory.profile(k).duration;
      if (p.begin < arrival) {
        c.arrival = std::max(c.arrival, std::abs(p.begin + pk.duration - arrival) / arrival);
      } else {
        c.after_arrival = std::max(c.after_arrival, pk.duration);
      }
      for (double tau = 0.0; tau <= pk.duration + 0.5; tau += kSample) {
        const otgen::State a = pk.at_time(tau);
        const otgen::State b = q.trajectory.profile(k).at_time(p.begin - q.begin + tau);
        const otgen::State d = first.trajectory.profile(k).at_time(p.begin + tau);
        c.previous[k] = std::max(c.previous[k], scaled(a, b, scale_p));
        c.first[k] = std::max(c.first[k], scaled(a, d, scale_p));
      }
    }
  }
  return c;
}

std::vector<Check> check_flights(const Flight& without, const Flight& with, const Flight& timed,
                                 std::string& text) {
  std::vector<Check> checks;
  for (const Flight* f : {&without, &with, &timed}) {
    checks.push_back({fmt::format("{}: every replan ok", f->name), f->failed_replan < 0,
                      f->failed_replan < 0
                          ? fmt::format("{} replans over {:g} s", f->plans.size(), f->end)
                          : fmt::format("replan {} at t = {:.1f} s: {}", f->failed_replan,
                                        f->failed_replan * kReplan, otgen::result_name(f->error))});
  }
  if (!all_passed(checks)) return checks;

  const Consistency c = consistency(with);
  const double arrival = with.plans.front().trajectory.duration();
  const double worst_previous = std::max(c.previous[0], c.previous[1]);
  const double worst_first = std::max(c.first[0], c.first[1]);
  checks.push_back(
      {"with prediction: each replan is the previous plan's continuation", worst_previous <= 1e-9,
       fmt::format("largest scaled difference {:.2e} (allowed 1e-9)", worst_previous)});
  checks.push_back({"with prediction: each replan is the first plan's continuation",
                    worst_first <= 1e-9,
                    fmt::format("largest scaled difference {:.2e} (allowed 1e-9)", worst_first)});
  checks.push_back(
      {"with prediction: each replan arrives when the first plan does", c.arrival <= 1e-9,
       fmt::format("first plan: x {:.6f} s, y {:.6f} s; largest relative difference {:.2e} "
                   "(allowed 1e-9); replans of an axis already at the target last up to {:.1e} s",
                   with.plans.front().trajectory.profile(0).duration,
                   with.plans.front().trajectory.profile(1).duration, c.arrival, c.after_arrival)});
  const double with_at = time_at_target(with);
  checks.push_back({"with prediction: at the target from the first plan's arrival on",
                    with_at <= arrival + kSample,
                    fmt::format("within {:g} m, m/s from t = {:.2f} s", kAtTarget, with_at)});

  // Time-synchronized: the arrival and the axis that sets the time (x) are consistent; the
  // synchronized axis y is shown, not checked (see the header).
  const Consistency ct = consistency(timed);
  checks.push_back(
      {"with prediction, time-synchronized: each replan arrives when the first plan does, and x "
       "is the previous plan's continuation",
       ct.arrival <= 1e-9 && ct.previous[0] <= 1e-9,
       fmt::format("arrival {:.6f} s, largest relative difference {:.2e}; x: largest scaled "
                   "difference {:.2e} (allowed 1e-9)",
                   timed.plans.front().trajectory.duration(), ct.arrival, ct.previous[0])});
  text += fmt::format(
      "  time-synchronized, with prediction: the synchronized axis y changes its profile of the "
      "common duration between replans\n  (largest scaled difference to the previous plan "
      "{:.2e}, to the first {:.2e}): not unique, not checked\n",
      ct.previous[1], ct.first[1]);

  // Without prediction: later than the predicted plan, and converging.
  const double first_fixed = without.plans.front().trajectory.duration();
  States first_end{};
  without.plans.front().trajectory.at_time(first_fixed, first_end);
  const double dp_first = error_to_target(first_end, first_fixed).first;
  const double lag_at_arrival = error_to_target(flown(without, arrival), arrival).first;
  checks.push_back(
      {"without prediction: suboptimal", lag_at_arrival > 1e-3,
       fmt::format("its first plan ends at {:.3f} s {:.3f} m behind the target; when the "
                   "predicted plan arrives ({:.3f} s) it is {:.3f} m behind",
                   first_fixed, dp_first, arrival, lag_at_arrival)});
  // The lag at every replan from the first one shorter than a replanning period on.
  std::vector<double> lags;
  std::size_t from = 0;
  for (std::size_t r = 0; r < without.plans.size(); ++r) {
    if (from == 0 && without.plans[r].trajectory.duration() < kReplan) from = r;
    if (from == 0) continue;
    const double t = without.plans[r].begin;
    lags.push_back(error_to_target(flown(without, t), t).first);
  }
  bool decreasing = !lags.empty();
  for (std::size_t i = 1; i < lags.size(); ++i) decreasing = decreasing && lags[i] < lags[i - 1];
  const double v = kTarget0[0].v, j = kLimits.jmax;
  double law = lags.empty() ? 0.0 : lags.front();
  for (std::size_t i = 1; i < lags.size(); ++i) law -= j * std::pow(law / v, 3) / 32;
  const double last = lags.empty() ? 0.0 : lags.back();
  const auto [dp_end, dv_end] = error_to_target(flown(without, without.end), without.end);
  const double initial = std::hypot(kTarget0[0].p - kStart[0].p, kTarget0[1].p - kStart[1].p);
  checks.push_back(
      {"without prediction: converges by replanning",
       decreasing && std::abs(last - law) <= 0.05 * law && dp_end < 0.05 * initial,
       fmt::format("from t = {:.1f} s (lag {:.3f} m) the lag shrinks at each of the {} replans, "
                   "to {:.4f} m at {:g} s ({:.2e} m/s); the law L' = L - j (L/v)^3 / 32 gives "
                   "{:.4f} m (allowed: within 5%, and below 5% of the {:.3f} m at the start)",
                   from * kReplan, lags.empty() ? 0.0 : lags.front(), lags.size(), dp_end,
                   without.end, dv_end, law, initial)});

  // Limits of everything commanded.
  for (const Flight* f : {&without, &with, &timed}) {
    LimitUsage usage;
    for (int i = 0; i * kSample <= f->end + 1e-9; ++i) {
      std::array<double, kAxes> jerk{};
      const States s = flown(*f, i * kSample, &jerk);
      for (std::size_t k = 0; k < kAxes; ++k) usage.add(s[k], jerk[k], kLimits);
    }
    checks.push_back({fmt::format("{}: limits hold", f->name), usage.worst() <= 1.0 + 1e-12,
                      fmt::format("max |v|, |a|, |j| {:.1f}%, {:.1f}%, {:.1f}% of the limits",
                                  100 * usage.v, 100 * usage.a, 100 * usage.j)});
  }

  // The distance to the target, for the summary.
  const std::array<double, 11> times = {0, 1, 2, 3, 4, 5, 6, 10, 20, 40, 60};
  text += "  distance to the target [m] at t [s] =";
  for (double t : times) text += fmt::format(" {:>7g}", t);
  for (const Flight* f : {&without, &with, &timed}) {
    text += fmt::format("\n  {:<37}", f->name);
    for (double t : times) {
      if (t > f->end) break;
      const States st = flown(*f, t);
      const States g = target_at(t);
      text += fmt::format(" {:7.1e}", std::hypot(st[0].p - g[0].p, st[1].p - g[1].p));
    }
  }
  text += "\n";
  return checks;
}

std::string x_script(const Flight& without, const Flight& with) {
  std::string gp = gp_header("moving_target_x.svg", 1000, 900);
  gp += "set lmargin 10\nset rmargin 4\nset key left top\n";
  gp += fmt::format(
      "set multiplot layout 2,1 title {}\n",
      gp_string("Fig. 3 / 4: a target moving at 0.5 m/s, replanned every 0.2 s (x over t)"));
  gp += "set xrange [0:" + fmt::format("{}", kEnd) + "]\nset ylabel 'x [m]'\n";
  for (const Flight* f : {&without, &with}) {
    const std::string base = f->predicted ? "moving_target_with" : "moving_target_without";
    if (f->predicted) gp += "set xlabel 't [s]'\n";
    gp += fmt::format(
        "set title {}\n",
        gp_string(f->name + (f->predicted ? " (TargetMotion::Moving)" : " (TargetMotion::Fixed)")));
    gp += fmt::format(
        "plot {0} skip 1 using 1:2 with lines lw 1 lc rgb '#9ecae1' title 'replanned "
        "trajectories', {1} skip 1 using 1:2 with lines lw 2.5 lc rgb '#d62728' title 'flown', "
        "{1} skip 1 using 1:10 with lines lw 1.5 dt 2 lc 'black' title 'target'\n",
        gp_string(base + "_plans.csv"), gp_string(base + ".csv"));
  }
  gp += "unset multiplot\nset output\n";
  return gp;
}

std::string path_script() {
  std::string gp = gp_header("moving_target_path.svg", 1100, 520);
  gp +=
      "set size ratio -1\nset key outside below maxrows 3\nset xlabel 'x [m]'\n"
      "set ylabel 'y [m]'\nset xrange [-0.2:7.2]\nset yrange [-0.1:1.3]\n";
  gp += fmt::format("set title {}\n",
                    gp_string("Fig. 3 / 4: the path to 10 s, replanned every 0.2 s (points: every "
                              "second; start (0, 0), target from (2, 1) at (0.5, 0) m/s)"));
  const std::string w = gp_string("moving_target_with.csv"),
                    wo = gp_string("moving_target_without.csv"),
                    wp = gp_string("moving_target_with_plans.csv"),
                    wop = gp_string("moving_target_without_plans.csv");
  gp += fmt::format(
      "plot {2} skip 1 using 2:3 with lines lw 1 lc rgb '#fcbba1' title 'replanned, without "
      "prediction', {3} skip 1 using 2:3 with lines lw 1 lc rgb '#9ecae1' title 'replanned, with "
      "prediction', {1} skip 1 every ::0::1000 using 2:3 with lines lw 2.5 lc rgb '#d62728' "
      "title 'flown without prediction', {0} skip 1 every ::0::1000 using 2:3 with lines lw 2 "
      "lc rgb '#1f77b4' title 'flown with prediction', {0} skip 1 every ::0::1000 using 10:11 "
      "with lines lw 1.5 dt 2 lc 'black' title 'target', {1} skip 1 every 100::0::1000 using "
      "2:3 with points pt 7 ps 1 lc rgb '#d62728' notitle, {0} skip 1 every 100::0::1000 using "
      "2:3 with points pt 6 ps 1.5 lc rgb '#1f77b4' notitle, {0} skip 1 every 100::0::1000 "
      "using 10:11 with points pt 2 ps 1 lc 'black' notitle\n",
      w, wo, wop, wp);
  gp += "set output\n";
  return gp;
}

// The distance to the target over the whole flights, log scale.
std::string error_script() {
  std::string gp = gp_header("moving_target_error.svg", 1000, 500);
  gp += "set logscale y\nset format y '10^{%L}'\nset yrange [1e-4:5]\nset key top right\n";
  gp += "set xlabel 't [s]'\nset ylabel 'distance to the target [m]'\n";
  gp += "set title 'Fig. 3 / 4: distance to the target (with prediction: 0 from 4.25 s on)'\n";
  gp +=
      "plot 'moving_target_without.csv' skip 1 using 1:12 with lines lw 2 lc rgb '#d62728' "
      "title 'without prediction', 'moving_target_with.csv' skip 1 using 1:($12 > 0 ? $12 : "
      "1/0) with lines lw 2 lc rgb '#1f77b4' title 'with prediction', "
      "4 * sqrt(0.125 / (2 * x / 0.2)) with lines dt 2 lc 'black' title "
      "'4 sqrt(v^3 / (j n)), n = t / 0.2 s'\n";
  gp += "set output\n";
  return gp;
}

}  // namespace

bool run_moving_target(const std::filesystem::path& gnuplot, StagedOutput& output,
                       std::string& summary) {
  summary +=
      "Fig. 3 / Fig. 4 (Beul & Behnke 2017): a target moving at 0.5 m/s, replanned every 0.2 s\n"
      "  axes x, y, each on its own (Synchronization::None; the predicted flight also "
      "time-synchronized)\n"
      "  limits (not given in the paper) v 1.5 m/s, a 1 m/s^2, j 2 m/s^3\n"
      "  start (0, 0) m at rest; target from (2, 1) m with (0.5, 0) m/s\n"
      "  without prediction: each replan's target Fixed at the target's state now "
      "(p, 0.5 m/s, 0), 60 s\n"
      "  with prediction:    each replan's target Moving from the target's state now, 10 s\n";
  const Flight without = fly(false, otgen::Synchronization::None);
  const Flight with = fly(true, otgen::Synchronization::None);
  const Flight timed = fly(true, otgen::Synchronization::Time);
  std::string text;
  const std::vector<Check> checks = check_flights(without, with, timed, text);
  summary += text + describe_checks(checks);
  if (!without.plans.empty() && !with.plans.empty()) {
    for (const Flight* f : {&without, &with}) {
      const std::string base = f->predicted ? "moving_target_with" : "moving_target_without";
      write_text(output.add(base + ".csv"), csv_flight(*f));
      write_text(output.add(base + "_plans.csv"), csv_plans(*f));
    }
    plot(gnuplot, output, "moving_target_x", x_script(without, with));
    plot(gnuplot, output, "moving_target_path", path_script());
    plot(gnuplot, output, "moving_target_error", error_script());
  }
  return all_passed(checks);
}

}  // namespace beul_behnke
