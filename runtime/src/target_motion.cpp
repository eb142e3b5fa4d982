#include "otgen/target_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tolerances.hpp"

namespace otgen {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool finite(const State& s) noexcept {
  return std::isfinite(s.p) && std::isfinite(s.v) && std::isfinite(s.a);
}

// Velocity extremes of one constant-jerk piece from `s` lasting h, within the limits?
bool piece_keeps(const State& s, double h, double jerk, double v_hi, double v_lo) noexcept {
  const auto inside = [&](double v) { return v <= v_hi && v >= v_lo; };
  if (!inside(s.v) || !inside(s.v + h * (s.a + h * jerk / 2))) return false;
  if (jerk == 0.0) return true;
  const double turn = -s.a / jerk;  // where the acceleration crosses zero
  return !(turn > 0.0 && turn < h) || inside(s.v - s.a * s.a / (2 * jerk));
}

}  // namespace

State target_state_at(const State& target, double t) noexcept {
  return {target.p + t * (target.v + t * target.a / 2), target.v + t * target.a, target.a};
}

TimeWindow target_velocity_window(const State& target, const Limits& limits) noexcept {
  const double v = target.v, a = target.a;
  if (a == 0.0) {
    return v < limits.vmax && v > limits.vmin ? TimeWindow{0.0, kInfinity} : TimeWindow{1.0, 0.0};
  }
  // The velocity v + a t runs through the band [vmin, vmax] once.
  const double enter = ((a > 0.0 ? limits.vmin : limits.vmax) - v) / a;
  const double leave = ((a > 0.0 ? limits.vmax : limits.vmin) - v) / a;
  return {std::max(enter, 0.0), leave};
}

Result check_target_motion(const AxisProblem& absolute, TimeWindow& window) noexcept {
  const State& target = absolute.target;
  if (!finite(target)) return Result::ErrorNonFiniteInput;
  const Limits& l = absolute.limits;
  if (!(target.a < l.amax && target.a > l.amin)) return Result::ErrorTargetBeyondLimits;
  // The velocity interface is not constrained by the velocity limits.
  window = absolute.interface == Interface::Velocity ? TimeWindow{0.0, kInfinity}
                                                     : target_velocity_window(target, l);
  return window.empty() ? Result::ErrorTargetBeyondLimits : Result::Working;
}

RelativeProblem relative_problem(const AxisProblem& absolute, const TimeWindow& window) noexcept {
  const State& target = absolute.target;
  RelativeProblem out;
  AxisProblem& rel = out.problem;
  rel = absolute;
  rel.start = {absolute.start.p - target.p, absolute.start.v - target.v,
               absolute.start.a - target.a};
  rel.target = {};
  rel.limits.amax = absolute.limits.amax - target.a;
  rel.limits.amin = absolute.limits.amin - target.a;
  // The velocity interface's velocity limits do not constrain it: kept as they are, exact.
  if (absolute.interface == Interface::Velocity) return out;
  if (target.a == 0.0) {
    rel.limits.vmax = absolute.limits.vmax - target.v;
    rel.limits.vmin = absolute.limits.vmin - target.v;
    return out;
  }
  // Every time up to the meeting lies in [0, window.end]: there the target's velocity runs
  // between its values at the two ends, and each relative velocity the absolute limits allow
  // at some such time is allowed.
  const double v_end = target_state_at(target, window.end).v;
  rel.limits.vmax = absolute.limits.vmax - std::min(target.v, v_end);
  rel.limits.vmin = absolute.limits.vmin - std::max(target.v, v_end);
  out.exact = false;
  return out;
}

void add_target_motion(Profile& profile, const State& start, const State& target) noexcept {
  const auto add = [&](State& s, double t) {
    const State m = target_state_at(target, t);
    s = {s.p + m.p, s.v + m.v, s.a + m.a};
  };
  double t = profile.brake_duration();
  for (std::size_t k = 0; k <= kPhases; ++k) {
    add(profile.boundary[k], t);
    if (k < kPhases) t += profile.t[k];
  }
  // The profile starts at the axis' own state, bit for bit (not at its difference from the
  // target's, added back).
  profile.start = start;
  if (profile.brake_duration() == 0.0) profile.boundary[0] = start;
}

bool keeps_velocity_limits(const Profile& profile, const Limits& limits) noexcept {
  const double v_hi = limits.vmax * (1 + tolerance::kLimit);
  const double v_lo = limits.vmin * (1 + tolerance::kLimit);
  State s = profile.start;
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    if (!piece_keeps(s, profile.brake_t[k], profile.brake_j[k], v_hi, v_lo)) return false;
    const double h = profile.brake_t[k], j = profile.brake_j[k];
    s = {s.p + h * (s.v + h * (s.a / 2 + h * j / 6)), s.v + h * (s.a + h * j / 2), s.a + h * j};
  }
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (!piece_keeps(profile.boundary[k], profile.t[k], profile.j[k], v_hi, v_lo)) return false;
  }
  return true;
}

}  // namespace otgen
