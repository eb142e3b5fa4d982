#include "profile_check.hpp"

#include <algorithm>
#include <cmath>

namespace otgen::cli {

namespace {

// Relative excess of `x` over the interval [low, high] (low < 0 < high).
long double excess(long double x, long double low, long double high) {
  if (x > high) return (x - high) / high;
  if (x < low) return (x - low) / low;  // both negative: a positive ratio
  return 0;
}

}  // namespace

ProfileCheck check_profile(const AxisProblem& problem, const Profile& profile) {
  ProfileCheck result;
  const Limits& lim = problem.limits;
  const long double vmin = lim.vmin, vmax = lim.vmax, amin = lim.amin, amax = lim.amax;
  long double p = problem.start.p, v = problem.start.v, a = problem.start.a;
  long double sum = 0;
  const auto check_state = [&](long double v_at, long double a_at) {
    result.limit_violation =
        std::max({result.limit_violation, excess(v_at, vmin, vmax), excess(a_at, amin, amax)});
  };
  for (std::size_t k = 0; k < kPhases; ++k) {
    const long double t = profile.t[k];
    const long double j = profile.j[k];
    if (!std::isfinite(t) || t < 0 || !std::isfinite(j)) {
      result.malformed = true;
      continue;
    }
    sum += t;
    result.limit_violation =
        std::max(result.limit_violation, excess(std::fabs(j), -1.0L, lim.jmax));
    // The velocity has an extremum inside the phase where the acceleration crosses zero.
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
  }
  const long double duration = profile.duration;
  if (!std::isfinite(duration) ||
      std::fabs(sum - duration) > 1e-9L * std::max(1.0L, std::fabs(duration))) {
    result.malformed = true;
  }
  result.final_p_error = std::fabs(p - static_cast<long double>(problem.target.p));
  result.final_v_error = std::fabs(v - static_cast<long double>(problem.target.v));
  result.final_a_error = std::fabs(a - static_cast<long double>(problem.target.a));
  return result;
}

}  // namespace otgen::cli
