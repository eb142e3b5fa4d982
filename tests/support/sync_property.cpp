#include "support/sync_property.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing::sync_property {

double Rng::log_uniform(double lo, double hi) {
  return lo * std::exp(std::log(hi / lo) * uniform());
}

namespace {

std::string printf_string(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string printf_string(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

// ---- Problems -------------------------------------------------------------------------------

// Limits around a length and a time scale: within a factor 5 of them, or (an odd axis, one in
// seven) each limit within a factor 100; asymmetric lower limits, exactly symmetric ones
// three times in ten.
Limits random_limits(Rng& rng, double length, double time) {
  const double spread = rng.chance(1.0 / 7.0) ? 100.0 : 5.0;
  Limits l;
  l.vmax = length / time * rng.log_uniform(1.0 / spread, spread);
  l.amax = length / (time * time) * rng.log_uniform(1.0 / spread, spread);
  l.jmax = length / (time * time * time) * rng.log_uniform(1.0 / spread, spread);
  l.vmin = rng.chance(0.3) ? -l.vmax : -l.vmax * rng.log_uniform(0.5, 2.0);
  l.amin = rng.chance(0.3) ? -l.amax : -l.amax * rng.log_uniform(0.5, 2.0);
  return l;
}

// The velocity reached when the acceleration is ramped to zero at maximum jerk: leaving the
// state (sign +1) or arriving at it (sign -1).
double beyond(double v, double a, const Limits& l, int sign) {
  return v + sign * a * std::fabs(a) / (2 * l.jmax);
}

bool in(double x, double lo, double hi) { return x >= lo && x <= hi; }

// Inside the limits, exactly (no tolerance): departure keeps the velocity inside under maximum
// jerk; arrival can be reached from inside.
bool inside(double v, double a, const Limits& l, bool arrival) {
  return in(v, l.vmin, l.vmax) && in(a, l.amin, l.amax) &&
         in(beyond(v, a, l, arrival ? -1 : +1), l.vmin, l.vmax);
}

// A (v, a) uniform in the box and inside the envelope, shrunk by `shrink`; at rest when 20
// tries found none.
void uniform_inside(Rng& rng, const Limits& l, bool arrival, double shrink, State& s) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    const double v = shrink * rng.uniform(l.vmin, l.vmax);
    const double a = shrink * rng.uniform(l.amin, l.amax);
    if (inside(v, a, l, arrival)) {
      s.v = v;
      s.a = a;
      return;
    }
  }
  s.v = s.a = 0.0;
}

// On an acceleration limit with a velocity inside the envelope (rest when there is none).
// Departure at a = amax needs v <= vmax - amax^2 / (2 jmax); arrival at a = amax needs
// v >= vmin + amax^2 / (2 jmax) (mirrored for amin).
void on_acceleration_limit(Rng& rng, const Limits& l, bool arrival, State& s) {
  const bool up = rng.chance(0.5);
  const double a = up ? l.amax : l.amin;
  const double swing = a * a / (2 * l.jmax);
  double lo = l.vmin, hi = l.vmax;
  if (up != arrival) {
    hi = l.vmax - swing;  // departing upward / arriving from above
  } else {
    lo = l.vmin + swing;
  }
  if (!(lo <= hi)) {
    s.v = s.a = 0.0;
    return;
  }
  s.a = a;
  s.v = rng.chance(0.2) ? (rng.chance(0.5) ? lo : hi) : rng.uniform(lo, hi);
}

// On the edge of the envelope: departure a > 0 at v = vmax - a^2 / (2 jmax) (or mirrored),
// arrival a > 0 at v = vmin + a^2 / (2 jmax) (or mirrored), within rounding.
void on_envelope_edge(Rng& rng, const Limits& l, bool arrival, State& s) {
  const bool positive = rng.chance(0.5);
  const double a = positive ? rng.uniform(0.0, l.amax) : rng.uniform(l.amin, 0.0);
  const double swing = a * a / (2 * l.jmax);
  const double v = positive != arrival ? l.vmax - swing : l.vmin + swing;
  if (in(v, l.vmin, l.vmax)) {
    s.v = v;
    s.a = a;
  } else {
    s.v = s.a = 0.0;
  }
}

// Relative excess of a degenerated start beyond the limits (committed velocity included).
double start_excess(double v, double a, const Limits& l) {
  const double w = beyond(v, a, l, +1);
  return std::max({(v - l.vmax) / l.vmax, (l.vmin - v) / -l.vmin, (a - l.amax) / l.amax,
                   (l.amin - a) / -l.amin, (w - l.vmax) / l.vmax, (l.vmin - w) / -l.vmin});
}

// A start outside the limits by at least 1e-6 relative (well beyond the runtime's on-limit
// tolerance), committing the velocity to at most three times a limit: v0 beyond a velocity
// limit, a0 beyond an acceleration limit, or (v0, a0) in the box but beyond the envelope.
const char* degenerated_start(Rng& rng, const Limits& l, State& s) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    const double kind = rng.uniform();
    const char* name;
    if (kind < 0.35) {
      name = "v0 beyond";
      s.v = (rng.chance(0.5) ? l.vmax : l.vmin) * rng.log_uniform(1.0 + 1e-6, 2.0);
      s.a = rng.chance(0.4) ? 0.0 : rng.uniform(l.amin, l.amax);
    } else if (kind < 0.7) {
      name = "a0 beyond";
      s.a = (rng.chance(0.5) ? l.amax : l.amin) * rng.log_uniform(1.0 + 1e-6, 2.0);
      s.v = rng.uniform(l.vmin, l.vmax);
    } else {
      name = "beyond envelope";
      const bool up = rng.chance(0.5);
      s.a = up ? rng.uniform(0.0, l.amax) : rng.uniform(l.amin, 0.0);
      const double swing = s.a * s.a / (2 * l.jmax);
      s.v = up ? l.vmax - swing * rng.uniform() : l.vmin + swing * rng.uniform();
      if (!in(s.v, l.vmin, l.vmax)) continue;
    }
    const double w = beyond(s.v, s.a, l, +1);
    if (start_excess(s.v, s.a, l) >= 1e-6 && w <= 3 * l.vmax && w >= 3 * l.vmin) return name;
  }
  s.v = l.vmax * 1.5;
  s.a = 0.0;
  return "v0 beyond";
}

const char* random_start(Rng& rng, const Limits& l, State& s, bool* degenerated) {
  *degenerated = false;
  s.v = s.a = 0.0;
  const double kind = rng.uniform();
  if (kind < 0.20) return "rest";
  if (kind < 0.55) {
    uniform_inside(rng, l, false, 1.0, s);
    return "inside";
  }
  if (kind < 0.62) {
    uniform_inside(rng, l, false, rng.log_uniform(1e-6, 1.0), s);
    return "small";
  }
  if (kind < 0.70) {
    s.v = rng.chance(0.5) ? l.vmax : l.vmin;
    return "on v limit";
  }
  if (kind < 0.77) {
    on_acceleration_limit(rng, l, false, s);
    return "on a limit";
  }
  if (kind < 0.85) {
    on_envelope_edge(rng, l, false, s);
    return "on envelope edge";
  }
  *degenerated = true;
  return degenerated_start(rng, l, s);
}

const char* random_target(Rng& rng, const Limits& l, State& s) {
  s.v = s.a = 0.0;
  const double kind = rng.uniform();
  if (kind < 0.35) return "rest";
  if (kind < 0.45) {
    s.v = rng.uniform(l.vmin, l.vmax);
    return "moving, af = 0";
  }
  if (kind < 0.75) {
    uniform_inside(rng, l, true, 1.0, s);
    return "moving";
  }
  if (kind < 0.80) {
    uniform_inside(rng, l, true, rng.log_uniform(1e-6, 1.0), s);
    return "small";
  }
  if (kind < 0.87) {
    s.v = rng.chance(0.5) ? l.vmax : l.vmin;
    return "on v limit";
  }
  if (kind < 0.94) {
    on_acceleration_limit(rng, l, true, s);
    return "on a limit";
  }
  on_envelope_edge(rng, l, true, s);
  return "on envelope edge";
}

// A velocity-interface axis: velocities anywhere (the velocity limits do not apply), the start
// acceleration beyond a limit one time in seven.
void random_velocity_axis(Rng& rng, AxisCase& c) {
  const Limits& l = c.problem.limits;
  State& s = c.problem.start;
  State& t = c.problem.target;
  c.problem.interface = Interface::Velocity;
  s.v = rng.chance(0.15) ? 0.0 : rng.uniform(2 * l.vmin, 2 * l.vmax);
  const double kind = rng.uniform();
  c.degenerated = false;
  if (kind < 0.2) {
    s.a = 0.0;
    c.start_kind = "velocity: a0 = 0";
  } else if (kind < 0.3) {
    s.a = rng.chance(0.5) ? l.amax : l.amin;
    c.start_kind = "velocity: on a limit";
  } else if (kind < 0.85) {
    s.a = rng.uniform(l.amin, l.amax);
    c.start_kind = "velocity: inside";
  } else {
    s.a = (rng.chance(0.5) ? l.amax : l.amin) * rng.log_uniform(1.0 + 1e-6, 2.0);
    c.degenerated = true;
    c.start_kind = "velocity: a0 beyond";
  }
  t.p = s.p;  // ignored
  t.v = rng.chance(0.3) ? 0.0 : rng.uniform(2 * l.vmin, 2 * l.vmax);
  const double tk = rng.uniform();
  t.a = tk < 0.5   ? 0.0
        : tk < 0.6 ? (rng.chance(0.5) ? l.amax : l.amin)
                   : rng.uniform(l.amin, l.amax);
  c.target_kind = t.a == 0.0 ? "velocity: af = 0" : "velocity: af != 0";
  if (rng.chance(0.03)) {  // already there
    t.v = s.v;
    if (!c.degenerated) t.a = s.a;
  }
}

void random_position_axis(Rng& rng, double length, AxisCase& c) {
  AxisProblem& p = c.problem;
  p.interface = Interface::Position;
  c.start_kind = random_start(rng, p.limits, p.start, &c.degenerated);
  c.target_kind = random_target(rng, p.limits, p.target);
  if (is_error(validate_axis_problem(p, nullptr))) {
    p.target.v = p.target.a = 0.0;
    c.target_kind = "rest";
  }
  p.start.p = rng.chance(0.4) ? 0.0 : rng.uniform(-1.0, 1.0) * length * rng.log_uniform(1e-2, 1e2);
  const double d = rng.chance(0.1) ? 0.0 : rng.sign() * length * rng.log_uniform(1e-3, 10.0);
  p.target.p = p.start.p + d;
  if (!c.degenerated && rng.chance(0.03)) {
    AxisProblem same = p;
    same.target = p.start;
    if (!is_error(validate_axis_problem(same, nullptr))) {
      p.target = p.start;
      c.target_kind = "start";
    }
  }
}

}  // namespace

std::uint64_t problem_seed(std::uint64_t base_seed, std::size_t axes, std::size_t index) {
  // splitmix64 of the three, so neighbouring indices get unrelated engines.
  std::uint64_t z = base_seed ^ (static_cast<std::uint64_t>(axes) << 56) ^
                    (static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

SyncProblem random_problem(std::uint64_t base_seed, std::size_t axes, std::size_t index,
                           double velocity_share) {
  SyncProblem problem;
  problem.seed = problem_seed(base_seed, axes, index);
  problem.index = index;
  problem.axes = std::min(axes, kMaxAxes);
  Rng rng(problem.seed);
  const double length = rng.log_uniform(1e-2, 1e2);
  const double time = rng.log_uniform(1e-1, 1e1);
  bool any_velocity = false;
  for (std::size_t k = 0; k < problem.axes; ++k) {
    AxisCase& c = problem.axis[k];
    c.problem.limits = random_limits(rng, length, time);
    const bool last = k + 1 == problem.axes;
    if (velocity_share > 0.0 && (rng.chance(velocity_share) || (last && !any_velocity))) {
      random_velocity_axis(rng, c);
      any_velocity = true;
    } else {
      random_position_axis(rng, length, c);
    }
  }
  return problem;
}

// ---- Checks ---------------------------------------------------------------------------------

namespace {

// A profile lasts its duration to this, relative (segments summed in long double).
constexpr double kDurationAgreement = 1e-9;
// Durations computed the same way agree to this, relative.
constexpr double kSame = 1e-12;

bool same(double a, double b, double rel) {
  return std::fabs(a - b) <= rel * std::max(std::fabs(a), std::fabs(b));
}

bool finite_profile(const Profile& p) {
  bool finite = std::isfinite(p.duration);
  for (double x : p.t) finite = finite && std::isfinite(x);
  for (double x : p.j) finite = finite && std::isfinite(x);
  for (double x : p.brake_t) finite = finite && std::isfinite(x);
  for (double x : p.brake_j) finite = finite && std::isfinite(x);
  return finite;
}

// Verifies one axis' profile, which must last `duration`. "" when it passes.
std::string verify_axis(const AxisCase& c, const Profile& profile, double duration) {
  if (!finite_profile(profile)) return "profile has non-finite values";
  const AxisProblem& p = c.problem;
  const VerifyReport report = verify_segments(profile, p.target, p.limits);
  Tolerances tol;
  tol.allow_start_excess = c.degenerated;
  if (p.interface == Interface::Velocity) {
    tol.compare_position = false;
    tol.check_velocity_limits = false;
  }
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  if (!ok(report, tol))
    add("not verified: " + failures(report, tol) + " [" + describe(report) + "]");
  // (Step 2 may settle a moving start's acceleration first: one ramp at maximum jerk onto
  // zero acceleration, see solve_fixed_duration.)
  const bool settling = profile.brake_t[1] == 0.0 && profile.boundary[0].a == 0.0 &&
                        std::fabs(profile.brake_j[0]) == p.limits.jmax &&
                        profile.brake_j[0] * profile.start.a < 0.0;
  if (!c.degenerated && profile.brake_duration() != 0.0 && !settling) {
    add(printf_string("a brake of %.17g s for a start inside the limits",
                      profile.brake_duration()));
  }
  const double sum = static_cast<double>(report.duration);
  if (!(std::fabs(sum - duration) <= kDurationAgreement * duration)) {
    add(printf_string("segments last %.17g s, expected %.17g s", sum, duration));
  }
  if (!(std::fabs(profile.duration - duration) <= kSame * duration)) {
    add(printf_string("profile.duration %.17g s, expected %.17g s", profile.duration, duration));
  }
  return out;
}

struct Output {
  Result result = Result::Working;
  double duration = 0.0;
  std::array<Profile, kMaxAxes> profiles{};
  std::array<double, kMaxAxes> min_durations{};
};

// One Generator per axis count, kept across problems: its case orders are warm, which must
// not change any result (the reference solves are cold).
template <std::size_t N>
void run(const SyncProblem& problem, Synchronization sync, Output& out) {
  static Generator<N> generator(0.001);
  InputParameter<N> input;
  for (std::size_t k = 0; k < N; ++k) {
    input.current[k] = problem.axis[k].problem.start;
    input.target[k] = problem.axis[k].problem.target;
    input.limits[k] = problem.axis[k].problem.limits;
    input.interface[k] = problem.axis[k].problem.interface;
  }
  input.synchronization = sync;
  Trajectory<N> trajectory;
  out.result = generator.calculate(input, trajectory);
  out.duration = trajectory.duration();
  for (std::size_t k = 0; k < N; ++k) {
    out.profiles[k] = trajectory.profile(k);
    out.min_durations[k] = trajectory.independent_min_durations()[k];
  }
}

void run_generator(const SyncProblem& problem, Synchronization sync, Output& out) {
  switch (problem.axes) {
    case 1:
      return run<1>(problem, sync, out);
    case 2:
      return run<2>(problem, sync, out);
    case 3:
      return run<3>(problem, sync, out);
    case 4:
      return run<4>(problem, sync, out);
    case 5:
      return run<5>(problem, sync, out);
    case 6:
      return run<6>(problem, sync, out);
    default:
      return run<7>(problem, sync, out);
  }
}

std::string axis_label(std::size_t k) { return "axis " + std::to_string(k) + ": "; }

}  // namespace

Check check_problem(const SyncProblem& problem, Synchronization sync) {
  Check check;
  check.sync = sync;
  const std::size_t n = problem.axes;
  // The reference: cold, independent Step-1 solves.
  static std::array<AxisSolution, kMaxAxes> solutions;
  std::array<AxisDurations, kMaxAxes> reachable{};
  bool all_solved = true;
  double slowest = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Result r = solve_axis(problem.axis[k].problem, solutions[k], nullptr);
    if (is_error(r)) {
      check.failures.push_back(axis_label(k) + "solve_axis returned " + result_name(r));
      all_solved = false;
      continue;
    }
    reachable[k] = reachable_durations(solutions[k]);
    if (problem.axis[k].problem.interface == Interface::Position &&
        solutions[k].valid_count % 2 == 0 && solutions[k].optimal.duration > 0.0) {
      ++check.even_valid_axes;
    }
    slowest = std::max(slowest, solutions[k].optimal.duration);
  }
  const bool time_sync = sync == Synchronization::Time && n > 1;
  const double expected = !all_solved ? NAN
                          : time_sync ? synchronization_time({reachable.data(), n})
                                      : slowest;
  check.duration = expected;

  Output out;
  run_generator(problem, sync, out);
  check.result = out.result;
  if (is_error(out.result)) {
    if (out.result != Result::ErrorSynchronization || !time_sync || !all_solved) return check;
    // Which axes have no profile of the synchronization time, neither a valid Step-1 profile
    // nor a fixed-duration one?
    for (std::size_t k = 0; k < n; ++k) {
      const AxisSolution& s = solutions[k];
      bool found = false;
      for (std::size_t i = 0; i < s.valid_count && !found; ++i) {
        found = std::fabs(s.valid[i].duration - expected) <= kSame * std::max(1.0, expected);
      }
      if (found) continue;
      Profile fixed;
      const Result r =
          solve_fixed_duration(problem.axis[k].problem, expected, fixed, s.optimal.direction);
      if (!is_error(r)) continue;
      FailingAxis f;
      f.axis = k;
      f.step1 = s.optimal;
      f.t_min = s.optimal.duration;
      f.duration = expected;
      f.fixed = r;
      f.valid_count = s.valid_count;
      for (std::size_t i = 0; i < s.valid_count; ++i) f.valid[i] = s.valid[i].duration;
      check.failing_axes.push_back(f);
    }
    return check;
  }

  if (!all_solved) return check;  // already a failure; nothing to compare with
  // The runtime takes the slowest axis' minimum even where the valid Step-1 profiles put it in
  // an inoperative interval, when every axis has a validated profile of it (a sliver between
  // two valid profiles that rounding split off one tangent root, or durations the velocity
  // interface's few Step-1 cases say nothing about): then the verification below decides.
  const bool slowest_taken = time_sync && expected > slowest && same(out.duration, slowest, 1e-10);
  check.slowest_in_interval = slowest_taken;
  if (!slowest_taken && !(std::fabs(out.duration - expected) <= kSame * expected)) {
    check.failures.push_back(printf_string(
        "duration %.17g s, expected %.17g s (%s)", out.duration, expected,
        time_sync ? "smallest duration outside every inoperative interval" : "slowest axis"));
  }
  const double T = out.duration;
  for (std::size_t k = 0; k < n; ++k) {
    const AxisSolution& s = solutions[k];
    const double t_min = s.optimal.duration;
    if (!same(out.min_durations[k], t_min, kSame)) {
      check.failures.push_back(axis_label(k) + printf_string("independent minimum %.17g s, "
                                                             "solve_axis %.17g s",
                                                             out.min_durations[k], t_min));
    }
    if (time_sync && !slowest_taken) {
      if (T < t_min * (1 - kSame)) {
        check.failures.push_back(
            axis_label(k) + printf_string("duration %.17g s below its minimum %.17g s", T, t_min));
      }
      for (std::size_t i = 0; i < reachable[k].interval_count; ++i) {
        const Interval& z = reachable[k].inoperative[i];
        if (T > z.begin * (1 + kSame) && T < z.end * (1 - kSame)) {
          check.failures.push_back(axis_label(k) +
                                   printf_string("duration %.17g s inside the inoperative "
                                                 "interval (%.17g, %.17g)",
                                                 T, z.begin, z.end));
        }
      }
    }
    const std::string v = verify_axis(problem.axis[k], out.profiles[k], time_sync ? T : t_min);
    if (!v.empty()) {
      check.failures.push_back(axis_label(k) + v);
      check.unverified_axes.push_back(k);
    }
  }
  return check;
}

// ---- Output ---------------------------------------------------------------------------------

std::string problem_csv(const SyncProblem& problem, Synchronization sync) {
  const char* s = sync == Synchronization::Time   ? "time"
                  : sync == Synchronization::None ? "none"
                                                  : "phase";
  std::string out = "id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax\n";
  for (std::size_t k = 0; k < problem.axes; ++k) {
    const AxisProblem& p = problem.axis[k].problem;
    const bool velocity = p.interface == Interface::Velocity;
    out += printf_string(
        "s%016llx,%s,%s,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
        static_cast<unsigned long long>(problem.seed), s, velocity ? "velocity" : "position", k,
        p.start.p, p.start.v, p.start.a, velocity ? p.start.p : p.target.p, p.target.v, p.target.a,
        p.limits.vmax, p.limits.vmin, p.limits.amax, p.limits.amin, p.limits.jmax);
  }
  return out;
}

std::string fixed_duration_call(const AxisProblem& p, double duration, Direction first) {
  return printf_string(
      "otgen::solve_fixed_duration({{%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}, "
      "{%.17g, %.17g, %.17g, %.17g, %.17g}}, %.17g, profile, otgen::Direction::%s)",
      p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a, p.limits.vmax,
      p.limits.vmin, p.limits.amax, p.limits.amin, p.limits.jmax, duration,
      first == Direction::Up ? "Up" : "Down");
}

std::string solve_axis_call(const AxisProblem& p) {
  return printf_string(
      "otgen::solve_axis({{%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}, "
      "{%.17g, %.17g, %.17g, %.17g, %.17g}, otgen::Interface::%s}, solution)",
      p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a, p.limits.vmax,
      p.limits.vmin, p.limits.amax, p.limits.amin, p.limits.jmax,
      p.interface == Interface::Velocity ? "Velocity" : "Position");
}

std::string case_name(const Profile& profile) {
  return std::string(control_signs_name(profile.signs)) + "/" +
         reached_limits_name(profile.limits) + "/" + direction_name(profile.direction);
}

namespace {

const char* ratio_bucket(double t_min, double duration) {
  if (t_min == 0.0) return "t_min = 0 (start == target)";
  const double ratio = duration / t_min;
  if (ratio < 1.0 + 1e-9) return "T/t_min < 1 + 1e-9";
  if (ratio < 1.01) return "T/t_min in [1 + 1e-9, 1.01)";
  if (ratio < 1.1) return "T/t_min in [1.01, 1.1)";
  if (ratio < 2.0) return "T/t_min in [1.1, 2)";
  if (ratio < 10.0) return "T/t_min in [2, 10)";
  if (ratio < 1e3) return "T/t_min in [10, 1e3)";
  return "T/t_min >= 1e3";
}

std::string durations_list(const FailingAxis& f) {
  std::string out;
  for (std::size_t i = 0; i < f.valid_count; ++i) out += printf_string(" %.17g", f.valid[i]);
  return out;
}

// The direction synchronize_time tries first: that of the axis' own optimum.
Direction solutions_direction(const AxisProblem& p) {
  AxisSolution s;
  return is_error(solve_axis(p, s)) ? Direction::Up : s.optimal.direction;
}

// A failed check without its numbers and details: "axis #: not verified: degenerated start:
// committed vmax excess grows from # to #".
std::string failure_kind(const std::string& failure) {
  std::string kind;
  bool in_number = false;
  for (char ch : failure) {
    if (ch == '(' || ch == '[' || ch == ';') break;
    const bool digit = (ch >= '0' && ch <= '9') ||
                       ((ch == '.' || ch == 'e' || ch == '-' || ch == '+') && in_number);
    if (digit) {
      if (!in_number) kind += '#';
      in_number = true;
      continue;
    }
    in_number = false;
    kind += ch;
  }
  while (!kind.empty() && kind.back() == ' ') kind.pop_back();
  return kind;
}

const char* sync_name(Synchronization s) {
  return s == Synchronization::Time ? "Time" : s == Synchronization::None ? "None" : "Phase";
}

void print_map(std::FILE* out, const char* title, const std::map<std::string, std::size_t>& m,
               std::size_t total) {
  if (m.empty()) return;
  std::vector<std::pair<std::string, std::size_t>> rows(m.begin(), m.end());
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::fprintf(out, "  %s:\n", title);
  for (const auto& [key, count] : rows) {
    std::fprintf(out, "    %8zu  %5.1f%%  %s\n", count,
                 total ? 100.0 * static_cast<double>(count) / static_cast<double>(total) : 0.0,
                 key.c_str());
  }
}

}  // namespace

void Census::add(const SyncProblem& problem, const Check& check) {
  Row& row = rows_[std::min(problem.axes, kMaxAxes)];
  ++row.problems;
  axes_ += problem.axes;
  even_valid_axes_ += check.even_valid_axes;
  slowest_in_interval_ += check.slowest_in_interval ? 1 : 0;
  std::string what;
  std::size_t category = 0;  // of the examples: ErrorSynchronization, other errors, checks
  if (check.result == Result::ErrorSynchronization) {
    ++row.sync_error;
    what = "ErrorSynchronization";
    if (check.failing_axes.empty()) ++undiagnosed_;
  } else if (is_error(check.result)) {
    ++row.other_error;
    ++other_errors_[result_name(check.result)];
    what = result_name(check.result);
    category = 1;
  } else if (!check.failures.empty()) {
    ++row.check_failed;
    what = "check failed";
    category = 2;
  } else {
    ++row.ok;
    return;
  }
  for (const std::string& f : check.failures) ++failed_checks_[failure_kind(f)];
  for (const FailingAxis& f : check.failing_axes) {
    ++failing_axes_;
    const AxisCase& c = problem.axis[f.axis];
    // A start equal to its target has the zero-duration profile: name that instead of its
    // (all-zero) case.
    // Moving (v0 != 0, a0 = 0), the axis must reverse its velocity and come back: that takes
    // at least 4 sqrt(|v0| / jmax), so shorter durations are unreachable, an inoperative
    // interval that reachable_durations cannot report (the axis' only valid profile is the
    // zero-duration one).
    const State& s0 = c.problem.start;
    const bool moving = s0.v != 0.0 || s0.a != 0.0;
    const bool loop_too_short =
        s0.a == 0.0 && f.duration < 4 * std::sqrt(std::fabs(s0.v) / c.problem.limits.jmax);
    const std::string name =
        f.t_min > 0.0    ? case_name(f.step1)
        : !moving        ? "zero duration, at rest (start == target)"
        : loop_too_short ? "zero duration, moving (start == target), T < 4 sqrt(|v0| / jmax): "
                           "unreachable"
                         : "zero duration, moving (start == target), T possibly reachable";
    ++failing_cases_[name];
    ++failing_starts_[c.start_kind];
    ++failing_targets_[c.target_kind];
    ++failing_ratios_[ratio_bucket(f.t_min, f.duration)];
    ++failing_fixed_results_[result_name(f.fixed)];
    ++failing_valid_counts_[std::to_string(f.valid_count) +
                            (f.valid_count % 2 == 0 && f.t_min > 0.0
                                 ? " (even: an interval bound missing or duplicated)"
                                 : "")];
    // Per case the example closest to the axis' own minimum (the first of equal ratios).
    const double ratio = f.t_min > 0.0 ? f.duration / f.t_min : INFINITY;
    auto it = fixed_examples_.find(name);
    if (it == fixed_examples_.end() || ratio < it->second.first) {
      fixed_examples_[name] = {
          ratio,
          printf_string("%s: t_min %.17g s, T = %.17g s (T/t_min %.6g), start %s, target "
                        "%s:\n      ",
                        name.c_str(), f.t_min, f.duration, ratio, c.start_kind, c.target_kind) +
              fixed_duration_call(c.problem, f.duration, f.step1.direction) +
              "\n      valid Step-1 durations:" + durations_list(f)};
    }
  }
  if (example_counts_[category] >= max_examples_) return;
  ++example_counts_[category];
  std::string e =
      printf_string("problem %zu (seed 0x%016llx), %zu axes, Synchronization::%s: ", problem.index,
                    static_cast<unsigned long long>(problem.seed), problem.axes,
                    sync_name(check.sync)) +
      what + printf_string(" (duration %.17g s)\n", check.duration);
  for (const std::string& f : check.failures) e += "  " + f + "\n";
  for (const FailingAxis& f : check.failing_axes) {
    e += printf_string(
             "  axis %zu has no profile of %.17g s (Step-1 case %s, t_min %.17g s, %s, "
             "start %s, target %s; valid Step-1 durations:",
             f.axis, f.duration, case_name(f.step1).c_str(), f.t_min, result_name(f.fixed),
             problem.axis[f.axis].start_kind, problem.axis[f.axis].target_kind) +
         durations_list(f) + ")\n" + printf_string("  axis %zu alone: ", f.axis) +
         fixed_duration_call(problem.axis[f.axis].problem, f.duration, f.step1.direction) + "\n";
  }
  const bool time_sync = check.sync == Synchronization::Time && problem.axes > 1;
  for (std::size_t k : check.unverified_axes) {
    const AxisProblem& p = problem.axis[k].problem;
    e += printf_string("  axis %zu alone: ", k) +
         (time_sync ? fixed_duration_call(p, check.duration, solutions_direction(p))
                    : solve_axis_call(p)) +
         "\n";
  }
  e += problem_csv(problem, check.sync);
  examples_.push_back(e);
}

std::size_t Census::problems() const {
  std::size_t n = 0;
  for (const Row& r : rows_) n += r.problems;
  return n;
}

std::size_t Census::failures() const {
  std::size_t n = 0;
  for (const Row& r : rows_) n += r.problems - r.ok;
  return n;
}

std::size_t Census::sync_errors() const {
  std::size_t n = 0;
  for (const Row& r : rows_) n += r.sync_error;
  return n;
}

void Census::print(std::FILE* out, const std::string& title, bool with_problems) const {
  const std::size_t total = problems(), failed = failures();
  std::fprintf(
      out, "[ %s ] %zu problems: %zu ok (%.2f%%), %zu failed\n", title.c_str(), total,
      total - failed,
      total ? 100.0 * static_cast<double>(total - failed) / static_cast<double>(total) : 0.0,
      failed);
  std::fprintf(out,
               "  axes  problems        ok  ErrorSynchronization  other errors  check failures\n");
  for (std::size_t k = 1; k <= kMaxAxes; ++k) {
    const Row& r = rows_[k];
    if (r.problems == 0) continue;
    std::fprintf(out, "  %4zu  %8zu  %8zu  %10zu (%5.1f%%)  %12zu  %14zu\n", k, r.problems, r.ok,
                 r.sync_error, 100.0 * static_cast<double>(r.sync_error) / r.problems,
                 r.other_error, r.check_failed);
  }
  print_map(out, "other errors", other_errors_, failed);
  std::size_t checks = 0;
  for (const auto& [kind, count] : failed_checks_) checks += count;
  print_map(out, "failed checks (of solved problems, or solve_axis errors)", failed_checks_,
            checks);
  if (failing_axes_ > 0 || undiagnosed_ > 0) {
    std::fprintf(out,
                 "  ErrorSynchronization: %zu axes without a profile of the synchronization time "
                 "(%zu problems where every axis had one on its own)\n",
                 failing_axes_, undiagnosed_);
  }
  print_map(out, "failing axes by Step-1 case (signs/limits/direction)", failing_cases_,
            failing_axes_);
  print_map(out, "failing axes by start kind", failing_starts_, failing_axes_);
  print_map(out, "failing axes by target kind", failing_targets_, failing_axes_);
  print_map(out, "failing axes by T / t_min", failing_ratios_, failing_axes_);
  print_map(out, "solve_fixed_duration answered", failing_fixed_results_, failing_axes_);
  print_map(out, "failing axes by number of valid Step-1 profiles", failing_valid_counts_,
            failing_axes_);
  std::fprintf(out,
               "  axes with an even number of valid Step-1 profiles, start != target (t_min "
               "and pairs of interval bounds make an odd number: a bound is missing or "
               "duplicated; counted, not failed): %zu of %zu axes\n",
               even_valid_axes_, axes_);
  std::fprintf(out,
               "  time synchronization at the slowest minimum, which the valid Step-1 profiles "
               "put in an inoperative interval (every profile verified): %zu problems\n",
               slowest_in_interval_);
  if (!fixed_examples_.empty()) {
    std::fprintf(out,
                 "  single-axis fixed-duration failures, per Step-1 case the one with the "
                 "smallest T / t_min:\n");
    for (const auto& [name, example] : fixed_examples_) {
      std::fprintf(out, "    %s\n", example.second.c_str());
    }
  }
  if (with_problems && !examples_.empty()) {
    std::fprintf(out,
                 "  first %zu failing problems, up to %zu of each kind (problem-file lines for "
                 "`otgen batch`):\n",
                 examples_.size(), max_examples_);
    for (const std::string& e : examples_) std::fprintf(out, "%s", e.c_str());
  }
  std::fflush(out);
}

}  // namespace otgen::testing::sync_property
