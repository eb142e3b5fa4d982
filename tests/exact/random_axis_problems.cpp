#include "random_axis_problems.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/sync_property.hpp"

namespace otgen::exact {

namespace {

using testing::sync_property::Rng;

constexpr double kLimitLow = 1e-6, kLimitHigh = 1e6;
constexpr double kDistanceLow = 1e-9, kDistanceHigh = 1e9;
constexpr double kMaxDuration = 1e7;

double clamp_limit(double x) { return std::clamp(x, kLimitLow, kLimitHigh); }

// Departure: maximum jerk keeps the velocity inside from (v, a); arrival: (v, a) can be
// reached from inside (exactly in doubles; the envelope edge below may round outside).
bool inside(double v, double a, const Limits& l, bool arrival) {
  if (!(v <= l.vmax && v >= l.vmin && a <= l.amax && a >= l.amin)) return false;
  const double w = v + (arrival ? -1 : 1) * a * std::fabs(a) / (2 * l.jmax);
  return w <= l.vmax && w >= l.vmin;
}

// At rest, uniform inside, small, on a velocity limit, on an acceleration limit, or on the
// envelope edge (v = vmax - a^2 / (2 jmax) for a departure with a > 0, and so on).
const char* random_state(Rng& rng, const Limits& l, bool arrival, State& s) {
  s.v = s.a = 0.0;
  const double kind = rng.uniform();
  if (kind < 0.25) return "rest";
  if (kind < 0.70) {
    const double shrink = kind < 0.6 ? 1.0 : rng.log_uniform(1e-6, 1.0);
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double v = shrink * rng.uniform(l.vmin, l.vmax);
      const double a = shrink * rng.uniform(l.amin, l.amax);
      if (inside(v, a, l, arrival)) {
        s.v = v;
        s.a = a;
        return shrink < 1.0 ? "small" : "inside";
      }
    }
    return "rest";
  }
  if (kind < 0.80) {
    s.v = rng.chance(0.5) ? l.vmax : l.vmin;
    return "on v limit";
  }
  const bool positive = rng.chance(0.5);
  const double a = kind < 0.9 ? (positive ? l.amax : l.amin)
                              : (positive ? rng.uniform(0.0, l.amax) : rng.uniform(l.amin, 0.0));
  const double swing = a * a / (2 * l.jmax);
  const double v = positive != arrival ? l.vmax - swing : l.vmin + swing;
  if (!(v <= l.vmax && v >= l.vmin)) return "rest";
  s.v = v;
  s.a = a;
  return kind < 0.9 ? "on a limit" : "on envelope edge";
}

double duration_estimate(const AxisProblem& p) {
  const Limits& l = p.limits;
  const double a_hi = std::max(l.amax, -l.amin), a_lo = std::min(l.amax, -l.amin);
  const double v_hi = std::max(l.vmax, -l.vmin), v_lo = std::min(l.vmax, -l.vmin);
  return std::fabs(p.target.p - p.start.p) / v_lo + 4 * v_hi / a_lo + 4 * a_hi / l.jmax;
}

RandomAxisProblem wide_range_problem(Rng& rng) {
  for (;;) {
    RandomAxisProblem r;
    Limits& l = r.problem.limits;
    l.jmax = rng.log_uniform(kLimitLow, kLimitHigh);
    l.amax = rng.log_uniform(kLimitLow, kLimitHigh);
    l.amin = -clamp_limit(l.amax * rng.log_uniform(0.1, 10.0));
    l.vmax = rng.log_uniform(kLimitLow, kLimitHigh);
    l.vmin = -clamp_limit(l.vmax * rng.log_uniform(0.1, 10.0));
    const char* start = random_state(rng, l, false, r.problem.start);
    const char* target = random_state(rng, l, true, r.problem.target);
    const double d =
        rng.chance(0.1) ? 0.0 : rng.sign() * rng.log_uniform(kDistanceLow, kDistanceHigh);
    r.problem.start.p =
        rng.chance(0.4) ? 0.0 : rng.sign() * rng.log_uniform(kDistanceLow, kDistanceHigh);
    r.problem.target.p = r.problem.start.p + d;
    if (is_error(validate_axis_problem(r.problem, nullptr))) continue;
    if (duration_estimate(r.problem) > kMaxDuration) continue;
    r.kind = std::string("range: ") + start + " -> " + target;
    return r;
  }
}

}  // namespace

RandomAxisProblem random_axis_problem(std::uint64_t seed, std::size_t index) {
  Rng rng(testing::sync_property::problem_seed(seed, 1, index));
  const double family = rng.uniform();
  if (family < 0.35) return wide_range_problem(rng);
  const bool velocity = family >= 0.8;
  // Draw again (from further seeds of this index) until the start is inside the limits.
  for (;;) {
    const testing::sync_property::SyncProblem p =
        testing::sync_property::random_problem(rng.bits(), 1, index, velocity ? 1.0 : 0.0);
    const testing::sync_property::AxisCase& c = p.axis[0];
    if (c.degenerated || is_error(validate_axis_problem(c.problem, nullptr))) continue;
    return {c.problem, std::string(velocity ? "velocity: " : "sync: ") + c.start_kind + " -> " +
                           c.target_kind};
  }
}

std::string problem_line(const std::string& id, const AxisProblem& p) {
  const bool velocity = p.interface == Interface::Velocity;
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "%s,none,%s,0,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g",
                id.c_str(), velocity ? "velocity" : "position", p.start.p, p.start.v, p.start.a,
                velocity ? p.start.p : p.target.p, p.target.v, p.target.a, p.limits.vmax,
                p.limits.vmin, p.limits.amax, p.limits.amin, p.limits.jmax);
  return buffer;
}

}  // namespace otgen::exact
