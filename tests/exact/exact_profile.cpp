#include "exact_profile.hpp"

namespace otgen::exact {

namespace {

cln::cl_R relative(const cln::cl_R& error, const cln::cl_R& scale) {
  if (cln::zerop(error)) return 0;
  if (cln::zerop(scale)) return 1;  // an error where nothing moves: reject
  return cln::abs(error) / scale;
}

// How far x lies beyond [low, high], relative to the limit it passes.
cln::cl_R excess(const cln::cl_R& x, const cln::cl_R& low, const cln::cl_R& high) {
  if (x > high) return (x - high) / cln::abs(high);
  if (x < low) return (low - x) / cln::abs(low);
  return 0;
}

}  // namespace

ExactState integrate_phase(const ExactState& s, const cln::cl_R& t, const cln::cl_R& j) {
  return {s.p + t * (s.v + t * (s.a / 2 + t * j / 6)), s.v + t * (s.a + t * j / 2), s.a + t * j};
}

Validation validate_profile(const ExactState& start, const ExactState& target, bool check_position,
                            const std::array<cln::cl_R, 7>& t, const std::array<cln::cl_R, 7>& jerk,
                            const ExactLimits& limits, const ValidationTolerances& tol) {
  Validation out;
  cln::cl_R total_abs = 0;
  for (const cln::cl_R& d : t) {
    out.duration = out.duration + d;
    total_abs = total_abs + cln::abs(d);
  }
  for (const cln::cl_R& d : t) {
    if (cln::minusp(d)) out.negative_duration = cln::max(out.negative_duration, -d / total_abs);
  }

  cln::cl_R scale_p = cln::abs(start.p - target.p), scale_v = cln::abs(start.v),
            scale_a = cln::abs(start.a);
  ExactState s = start;
  const auto check_limits = [&](const cln::cl_R& v, const cln::cl_R& a) {
    out.limit_excess = cln::max(out.limit_excess, excess(a, limits.amin, limits.amax));
    if (limits.velocity_limits) {
      out.limit_excess = cln::max(out.limit_excess, excess(v, limits.vmin, limits.vmax));
    }
  };
  check_limits(s.v, s.a);
  for (std::size_t k = 0; k < 7; ++k) {
    const cln::cl_R& d = t[k];
    const cln::cl_R& j = jerk[k];
    const cln::cl_R ad = cln::abs(d);
    scale_p = cln::max(scale_p, cln::max(cln::abs(s.p - start.p), cln::abs(s.v) * ad));
    scale_p =
        cln::max(scale_p, cln::max(cln::abs(s.a) * ad * ad / 2, cln::abs(j) * ad * ad * ad / 6));
    scale_v = cln::max(scale_v, cln::max(cln::abs(s.v), cln::abs(s.a) * ad));
    scale_v = cln::max(scale_v, cln::abs(j) * ad * ad / 2);
    scale_a = cln::max(scale_a, cln::max(cln::abs(s.a), cln::abs(j) * ad));
    // The velocity's extremum inside the phase, where the acceleration crosses zero.
    if (!cln::zerop(j)) {
      const cln::cl_R at_zero = -s.a / j;
      if (cln::plusp(at_zero) && at_zero < d) check_limits(integrate_phase(s, at_zero, j).v, 0);
    }
    s = integrate_phase(s, d, j);
    check_limits(s.v, s.a);
  }
  if (check_position) out.final_error = relative(s.p - target.p, scale_p);
  out.final_error = cln::max(out.final_error, relative(s.v - target.v, scale_v));
  out.final_error = cln::max(out.final_error, relative(s.a - target.a, scale_a));
  out.valid = out.negative_duration <= cln::rational(cln::cl_DF(tol.duration)) &&
              out.final_error <= cln::rational(cln::cl_DF(tol.final_state)) &&
              out.limit_excess <= cln::rational(cln::cl_DF(tol.limit));
  return out;
}

}  // namespace otgen::exact
