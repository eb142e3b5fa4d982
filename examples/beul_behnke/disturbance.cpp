// Fig. 5 / Fig. 6 of Beul & Behnke 2017: a 5 m flight along x from (0, 0) to (5, 0) m at rest,
// replanned every 0.2 s from the measured state, each axis on its own
// (Synchronization::None), under two disturbances of the lateral axis y:
//   gust:  an acceleration disturbance d(t) = 1.2 m/s^2 sin(pi (t - 1 s) / 0.8 s) for
//          1 s <= t <= 1.8 s (a lateral velocity of 0.61 m/s if nothing countered it);
//   noise: zero-mean noise, uniform in [-0.1, 0.1] m/s, on the measured lateral velocity
//          (a new value at each replan; seeded, the same on every platform; the plotted
//          flight and 20 more seeds are checked).
// The plant is a triple integrator (a 1 kHz loop): its acceleration is the commanded one
// plus d(t), integrated exactly for d held over each 1 ms cycle (the commanded motion plus
// the offset d adds). A replan starts from the
// measured position and velocity and from the commanded acceleration (so the command stays
// jerk-limited across replans). Between replans the plan is followed open-loop. Limits (not
// given in the paper), the same on both axes: v 1.5 m/s, a 1 m/s^2, j 2 m/s^3.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "examples.hpp"
#include "otgen/otgen.hpp"

namespace beul_behnke {
namespace {

constexpr std::size_t kAxes = 2;
constexpr double kCycle = 0.001;    // s: the plant's cycle
constexpr int kReplanCycles = 200;  // 0.2 s
constexpr int kCycles = 10000;      // 10 s of flight
const otgen::Limits kLimits{1.5, -1.5, 1.0, -1.0, 2.0};
const std::array<otgen::State, kAxes> kStart = {otgen::State{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
const std::array<otgen::State, kAxes> kTarget = {otgen::State{5.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
constexpr double kGustBegin = 1.0, kGustLength = 0.8, kGustPeak = 1.2;  // s, s, m/s^2
constexpr double kNoise = 0.1;                                          // m/s
constexpr std::uint64_t kSeed = 20170601;                               // the plotted noise flight
constexpr int kNoiseSeeds = 20;                                         // noise flights checked
using States = std::array<otgen::State, kAxes>;

enum class Kind { Gust, Noise };

double gust(double t) {
  if (t < kGustBegin || t > kGustBegin + kGustLength) return 0.0;
  return kGustPeak * std::sin(std::numbers::pi * (t - kGustBegin) / kGustLength);
}

struct Sample {
  double t = 0.0;
  States actual{};     // the plant's state (its acceleration: commanded + disturbance)
  States commanded{};  // the trajectory's state
  std::array<double, kAxes> jerk{};
  double disturbance = 0.0;  // lateral acceleration (gust) or measured velocity error (noise)
};

struct Plan {
  double begin = 0.0;
  States measured{};
  otgen::Trajectory<kAxes> trajectory;
};

struct Flight {
  Kind kind = Kind::Gust;
  std::string name;
  std::vector<Sample> samples;  // every cycle
  std::vector<Plan> plans;
  otgen::Result error = otgen::Result::Working;
  double error_time = -1.0;
  double worst_acceleration_jump = 0.0;  // of the command, across replans
};

Flight fly(Kind kind, std::uint64_t seed = kSeed) {
  Flight f;
  f.kind = kind;
  f.name = kind == Kind::Gust ? "gust" : "noise";
  otgen::Generator<kAxes> generator(kCycle);
  otgen::InputParameter<kAxes> input;
  input.limits.fill(kLimits);
  input.synchronization = otgen::Synchronization::None;
  input.target = kTarget;
  Rng rng(seed);
  // The plant's state minus the commanded one (p, v): what the disturbance and the measuring
  // error added since the last replan.
  States offset{};
  double noise = 0.0;
  f.plans.reserve(kCycles / kReplanCycles + 1);
  for (int c = 0; c <= kCycles; ++c) {
    const double t = c * kCycle;
    if (c % kReplanCycles == 0) {
      Plan plan;
      plan.begin = t;
      noise = kind == Kind::Noise ? rng.uniform(-kNoise, kNoise) : 0.0;
      for (std::size_t k = 0; k < kAxes; ++k) {
        // The plant's position and velocity (the latter measured with the noise) and the
        // commanded acceleration: the previous plan's, now.
        otgen::State actual = kStart[k];
        if (!f.plans.empty()) {
          const Plan& q = f.plans.back();
          const otgen::State cmd = q.trajectory.profile(k).at_time(t - q.begin);
          actual = {cmd.p + offset[k].p, cmd.v + offset[k].v, cmd.a};
        }
        input.current[k] = {actual.p, actual.v + (k == 1 ? noise : 0.0), actual.a};
        // The new plan starts at the measured state: the plant is off it by -noise in v.
        offset[k] = {0.0, k == 1 ? -noise : 0.0, 0.0};
      }
      plan.measured = input.current;
      const otgen::Result r = generator.calculate(input, plan.trajectory);
      if (otgen::is_error(r)) {
        f.error = r;
        f.error_time = t;
        return f;
      }
      f.plans.push_back(plan);
    }
    const Plan& p = f.plans.back();
    Sample s;
    s.t = t;
    for (std::size_t k = 0; k < kAxes; ++k) {
      s.commanded[k] = p.trajectory.profile(k).at_time(t - p.begin, &s.jerk[k]);
    }
    if (c % kReplanCycles == 0 && f.plans.size() > 1) {
      const Plan& q = f.plans[f.plans.size() - 2];
      for (std::size_t k = 0; k < kAxes; ++k) {
        f.worst_acceleration_jump =
            std::max(f.worst_acceleration_jump,
                     std::abs(s.commanded[k].a - q.trajectory.profile(k).at_time(t - q.begin).a));
      }
    }
    const double d = kind == Kind::Gust ? gust(t + kCycle / 2) : 0.0;  // held over the cycle
    s.disturbance = kind == Kind::Gust ? d : noise;
    for (std::size_t k = 0; k < kAxes; ++k) {
      s.actual[k] = {s.commanded[k].p + offset[k].p, s.commanded[k].v + offset[k].v,
                     s.commanded[k].a + (k == 1 ? d : 0.0)};
    }
    f.samples.push_back(s);
    // The plant over this cycle: the commanded motion plus what d adds (exact for d held).
    const double h = kCycle;
    offset[1].p += h * (offset[1].v + h * d / 2);
    offset[1].v += h * d;
  }
  return f;
}

// The lateral error over the last 3 s of a flight: largest |y|, |vy| and the rms of y.
struct LateError {
  double y = 0.0;
  double vy = 0.0;
  double rms = 0.0;
};

LateError late_error(const Flight& f) {
  LateError e;
  double sum = 0.0;
  int count = 0;
  for (const Sample& s : f.samples) {
    if (s.t < kCycles * kCycle - 3.0) continue;
    e.y = std::max(e.y, std::abs(s.actual[1].p));
    e.vy = std::max(e.vy, std::abs(s.actual[1].v));
    sum += s.actual[1].p * s.actual[1].p;
    ++count;
  }
  e.rms = std::sqrt(sum / std::max(count, 1));
  return e;
}

std::vector<Check> check_flight(const Flight& f, std::string& text) {
  std::vector<Check> checks;
  checks.push_back({fmt::format("{}: every replan ok", f.name), f.error_time < 0,
                    f.error_time < 0 ? fmt::format("{} replans", f.plans.size())
                                     : fmt::format("at t = {:.1f} s: {}", f.error_time,
                                                   otgen::result_name(f.error))});
  if (f.error_time >= 0) return checks;
  LimitUsage usage;
  double worst_y = 0.0, worst_vy = 0.0;
  for (const Sample& s : f.samples) {
    for (std::size_t k = 0; k < kAxes; ++k) usage.add(s.commanded[k], s.jerk[k], kLimits);
    worst_y = std::max(worst_y, std::abs(s.actual[1].p));
    worst_vy = std::max(worst_vy, std::abs(s.actual[1].v));
  }
  checks.push_back(
      {fmt::format("{}: limits hold for the commanded trajectory", f.name),
       usage.worst() <= 1.0 + 1e-12,
       fmt::format("max |v|, |a|, |j| {:.1f}%, {:.1f}%, {:.1f}% of the limits (every cycle)",
                   100 * usage.v, 100 * usage.a, 100 * usage.j)});
  checks.push_back({fmt::format("{}: commanded acceleration continuous across replans", f.name),
                    f.worst_acceleration_jump <= 1e-12,
                    fmt::format("largest jump {:.1e} m/s^2", f.worst_acceleration_jump)});
  const Sample& end = f.samples.back();
  const double ex = std::abs(end.actual[0].p - kTarget[0].p);
  const double evx = std::abs(end.actual[0].v);
  const double ey = std::abs(end.actual[1].p - kTarget[1].p);
  const double evy = std::abs(end.actual[1].v);
  // The first time from which x stays within 1 mm of the target.
  double x_within = 0.0;
  for (auto it = f.samples.rbegin(); it != f.samples.rend(); ++it) {
    if (std::abs(it->actual[0].p - kTarget[0].p) > 1e-3) {
      x_within = it->t + kCycle;
      break;
    }
  }
  text += fmt::format(
      "  {}: first plan {:.3f} s; x within 1 mm of the target from t = {:.3f} s; largest "
      "lateral deviation {:.3f} m, lateral speed {:.3f} m/s\n",
      f.name, f.plans.front().trajectory.duration(), x_within, worst_y, worst_vy);
  text += fmt::format(
      "  {}: at t = {:.0f} s: x error {:.1e} m, {:.1e} m/s; y error {:.1e} m, {:.1e} m/s\n", f.name,
      end.t, ex, evx, ey, evy);
  // x is not disturbed: it follows its first plan exactly (Bellman consistency of the
  // replans), so it arrives to the solver's tolerance (1e-10 of the 5 m).
  checks.push_back({fmt::format("{}: x reaches the target", f.name), ex <= 1e-9 && evx <= 1e-9,
                    fmt::format("{:.1e} m, {:.1e} m/s (allowed 1e-9)", ex, evx)});
  if (f.kind == Kind::Gust) {
    // After the gust the plant follows its command exactly, so the replans converge to the
    // target to the solver's tolerance as well (allowed: 1e-9 m, m/s).
    checks.push_back({"gust: y back on the target", ey <= 1e-9 && evy <= 1e-9,
                      fmt::format("{:.1e} m, {:.1e} m/s (allowed 1e-9)", ey, evy)});
  } else {
    // Each replan starts from a lateral velocity off by the noise n (|n| <= 0.1 m/s): the
    // plant moves with the plan's velocity minus n until the next replan, 0.2 s later, which
    // starts from the true position and again a wrong velocity. Near the target a plan thus
    // corrects velocities of about |n| to 2 |n| and the positions they produce (|n| 0.2 s =
    // 0.02 m per period, plus a jerk-limited stop from 0.2 m/s: 0.063 m). Allowed over the
    // last 3 s: |y| <= 0.15 m and |vy| <= 0.4 m/s; 200 seeds gave at most 0.105 m and
    // 0.286 m/s (the margin is 1.4). Checked for this flight and kNoiseSeeds more.
    double worst_y = 0.0, worst_vy = 0.0, rms_sum = 0.0;
    int flights = 0;
    for (int i = 0; i <= kNoiseSeeds; ++i) {
      const Flight other = i == 0 ? Flight{} : fly(Kind::Noise, kSeed + i);
      const Flight& g = i == 0 ? f : other;
      if (g.error_time >= 0) {
        worst_y = std::numeric_limits<double>::infinity();
        break;
      }
      const LateError e = late_error(g);
      worst_y = std::max(worst_y, e.y);
      worst_vy = std::max(worst_vy, e.vy);
      rms_sum += e.rms;
      ++flights;
      if (i == 0) {
        text += fmt::format(
            "  noise: over the last 3 s: largest |y| {:.4f} m, |vy| {:.4f} m/s, "
            "rms y {:.4f} m\n",
            e.y, e.vy, e.rms);
      }
    }
    checks.push_back(
        {fmt::format("noise: y stays near the target over the last 3 s ({} seeds)", flights),
         worst_y <= 0.15 && worst_vy <= 0.4,
         fmt::format("largest |y| {:.4f} m (allowed 0.15), |vy| {:.4f} m/s (allowed 0.4); mean "
                     "rms y {:.4f} m",
                     worst_y, worst_vy, rms_sum / std::max(flights, 1))});
  }
  return checks;
}

std::string csv_flight(const Flight& f) {
  std::string text =
      "t,x,y,vx,vy,ax,ay,cmd_x,cmd_y,cmd_vx,cmd_vy,cmd_ax,cmd_ay,cmd_jx,cmd_jy,disturbance\n";
  for (std::size_t i = 0; i < f.samples.size(); i += 10) {
    const Sample& s = f.samples[i];
    text += fmt::format("{:.3f}", s.t);
    for (double v :
         {s.actual[0].p, s.actual[1].p, s.actual[0].v, s.actual[1].v, s.actual[0].a, s.actual[1].a,
          s.commanded[0].p, s.commanded[1].p, s.commanded[0].v, s.commanded[1].v, s.commanded[0].a,
          s.commanded[1].a, s.jerk[0], s.jerk[1], s.disturbance}) {
      text += fmt::format(",{:.10g}", v);
    }
    text += "\n";
  }
  return text;
}

// Each plan from its calculation to its end (at most 3 s), blocks: t, x, y, vy, plan.
std::string csv_plans(const Flight& f) {
  std::string text = "t,x,y,vy,plan\n";
  for (std::size_t r = 0; r < f.plans.size(); ++r) {
    const Plan& p = f.plans[r];
    const double until = std::min({p.trajectory.duration(), 3.0, kCycles * kCycle - p.begin});
    States s{};
    for (int i = 0;; ++i) {
      const double tau = std::min(i * 0.01, until);
      p.trajectory.at_time(tau, s);
      text += fmt::format("{:.3f},{:.10g},{:.10g},{:.10g},{}\n", p.begin + tau, s[0].p, s[1].p,
                          s[1].v, r);
      if (tau >= until) break;
    }
    text += "\n";
  }
  return text;
}

std::string script(const Flight& f) {
  const std::string base = "disturbance_" + f.name;
  std::string gp = gp_header(base + ".svg", 1000, 1200);
  gp += "set lmargin 12\nset rmargin 4\nset key inside right top opaque box\n";
  gp += fmt::format(
      "set multiplot layout 4,1 title {}\n",
      gp_string(f.kind == Kind::Gust
                    ? "Fig. 5: a 5 m flight, lateral gust (1 s to 1.8 s), replanned every 0.2 s "
                      "(Synchronization::None)"
                    : "Fig. 6: a 5 m flight, noise on the measured lateral velocity, replanned "
                      "every 0.2 s (Synchronization::None)"));
  const std::string csv = gp_string(base + ".csv"), plans = gp_string(base + "_plans.csv");
  gp += "set xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  gp += fmt::format(
      "plot {1} skip 1 using 2:3 with lines lw 1 lc rgb '#9ecae1' title 'replanned pieces', "
      "{0} skip 1 using 2:3 with lines lw 2.5 lc rgb '#d62728' title 'flown'\n",
      csv, plans);
  gp += "set xlabel 't [s]'\nset xrange [0:10]\n";
  gp += fmt::format(
      "plot {1} skip 1 using 1:3 with lines lw 1 lc rgb '#9ecae1' title 'replanned pieces', "
      "{0} skip 1 using 1:3 with lines lw 2.5 lc rgb '#d62728' title 'flown y'\n",
      csv, plans);
  gp += "set ylabel 'v_y [m/s]'\n";
  gp += fmt::format(
      "plot {1} skip 1 using 1:4 with lines lw 1 lc rgb '#9ecae1' title 'replanned pieces', "
      "{0} skip 1 using 1:5 with lines lw 2.5 lc rgb '#d62728' title 'flown v_y', {0} skip 1 "
      "using 1:11 with lines lw 1 lc 'black' title 'commanded v_y'\n",
      csv, plans);
  gp += f.kind == Kind::Gust ? "set ylabel 'a_y [m/s^2]'\n" : "set ylabel 'a_y [m/s^2], n [m/s]'\n";
  gp += "set yrange [-1.5:1.5]\n";
  gp += fmt::format(
      "plot {0} skip 1 using 1:13 with lines lw 1.5 lc 'black' title 'commanded a_y', {0} skip "
      "1 using 1:16 with steps lw 1.5 lc rgb '#ff7f0e' title '{1}', 1 with lines dt 2 lc 'grey' "
      "title 'a limits', -1 with lines dt 2 lc 'grey' notitle\n",
      csv, f.kind == Kind::Gust ? "gust acceleration" : "velocity noise");
  gp += "unset multiplot\nset output\n";
  return gp;
}

}  // namespace

bool run_disturbance(const std::filesystem::path& gnuplot, StagedOutput& output,
                     std::string& summary) {
  summary +=
      "Fig. 5 / Fig. 6 (Beul & Behnke 2017): a 5 m flight replanned every 0.2 s from the "
      "measured state, Synchronization::None\n"
      "  axes x, y; limits (not given in the paper) v 1.5 m/s, a 1 m/s^2, j 2 m/s^3; 1 kHz "
      "plant (triple integrator), 10 s\n"
      "  gust:  lateral acceleration 1.2 m/s^2 sin(pi (t - 1) / 0.8) for 1 s <= t <= 1.8 s\n"
      "  noise: measured lateral velocity + uniform noise in [-0.1, 0.1] m/s at each replan\n";
  std::vector<Check> checks;
  std::string text;
  for (Kind kind : {Kind::Gust, Kind::Noise}) {
    const Flight f = fly(kind);
    const std::vector<Check> c = check_flight(f, text);
    checks.insert(checks.end(), c.begin(), c.end());
    if (f.error_time >= 0) continue;
    const std::string base = "disturbance_" + f.name;
    write_text(output.add(base + ".csv"), csv_flight(f));
    write_text(output.add(base + "_plans.csv"), csv_plans(f));
    plot(gnuplot, output, base, script(f));
  }
  summary += text + describe_checks(checks);
  return all_passed(checks);
}

}  // namespace beul_behnke
