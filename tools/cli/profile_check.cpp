#include "profile_check.hpp"

#include <algorithm>
#include <cmath>

namespace otgen::cli {

namespace {

// Relative excess of `x` over the interval [low, high], relative to the limits
// limit_low < 0 < limit_high (low <= limit_low, high >= limit_high).
long double excess(long double x, long double low, long double high, long double limit_low,
                   long double limit_high) {
  if (x > high) return (x - high) / limit_high;
  if (x < low) return (x - low) / limit_low;  // both negative: a positive ratio
  return 0;
}

// The interval a profile from `start` has to be allowed: the limits, widened by what the
// start state alone forces (a degenerated start).
struct Bounds {
  long double vmin, vmax, amin, amax;
};

Bounds unavoidable_bounds(const State& start, const Limits& lim) {
  const long double v0 = start.v, a0 = start.a;
  // Bringing a0 to zero at full jerk: the velocity's turning point closest to v0.
  const long double v_turn = v0 + a0 * std::fabs(a0) / (2 * static_cast<long double>(lim.jmax));
  return {std::min({static_cast<long double>(lim.vmin), v0, v_turn}),
          std::max({static_cast<long double>(lim.vmax), v0, v_turn}),
          std::min(static_cast<long double>(lim.amin), a0),
          std::max(static_cast<long double>(lim.amax), a0)};
}

}  // namespace

ProfileCheck check_profile(const AxisProblem& problem, const Profile& profile) {
  ProfileCheck result;
  const bool velocity_interface = problem.interface == Interface::Velocity;
  result.position_checked = !velocity_interface;
  const Limits& lim = problem.limits;
  const long double vmin = lim.vmin, vmax = lim.vmax, amin = lim.amin, amax = lim.amax;
  const Bounds bounds = unavoidable_bounds(problem.start, lim);
  result.start_excess = std::max(excess(bounds.amax, amin, amax, amin, amax),
                                 excess(bounds.amin, amin, amax, amin, amax));
  if (!velocity_interface) {
    result.start_excess =
        std::max({result.start_excess, excess(bounds.vmax, vmin, vmax, vmin, vmax),
                  excess(bounds.vmin, vmin, vmax, vmin, vmax)});
  }

  long double p = problem.start.p, v = problem.start.v, a = problem.start.a;
  long double sum = 0;
  const auto check_state = [&](long double v_at, long double a_at) {
    long double worst = excess(a_at, bounds.amin, bounds.amax, amin, amax);
    if (!velocity_interface) {
      worst = std::max(worst, excess(v_at, bounds.vmin, bounds.vmax, vmin, vmax));
    }
    result.limit_violation = std::max(result.limit_violation, worst);
  };
  const auto integrate = [&](double segment_t, double segment_j) {
    const long double t = segment_t;
    const long double j = segment_j;
    if (!std::isfinite(t) || t < 0 || !std::isfinite(j)) {
      result.malformed = true;
      return;
    }
    sum += t;
    result.limit_violation =
        std::max(result.limit_violation, excess(std::fabs(j), -1.0L, lim.jmax, -1.0L, lim.jmax));
    // The velocity has an extremum inside the segment where the acceleration crosses zero.
    if (j != 0) {
      const long double at_zero = -a / j;
      if (at_zero > 0 && at_zero < t) {
        check_state(v + at_zero * (a + at_zero * j / 2), 0);
      }
    }
    p += t * (v + t * (a / 2 + t * j / 6));
    v += t * (a + t * j / 2);
    a += t * j;
    check_state(v, a);
  };
  // The brake pre-trajectory (zero durations when unused), then the phases.
  for (std::size_t k = 0; k < kBrakePhases; ++k) integrate(profile.brake_t[k], profile.brake_j[k]);
  for (std::size_t k = 0; k < kPhases; ++k) integrate(profile.t[k], profile.j[k]);

  const long double duration = profile.duration;
  if (!std::isfinite(duration) ||
      std::fabs(sum - duration) > 1e-9L * std::max(1.0L, std::fabs(duration))) {
    result.malformed = true;
  }
  result.final_p_error =
      velocity_interface ? 0 : std::fabs(p - static_cast<long double>(problem.target.p));
  result.final_v_error = std::fabs(v - static_cast<long double>(problem.target.v));
  result.final_a_error = std::fabs(a - static_cast<long double>(problem.target.a));
  return result;
}

}  // namespace otgen::cli
