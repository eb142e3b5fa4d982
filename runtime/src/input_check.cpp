#include "input_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tolerances.hpp"

namespace otgen {

namespace {

// A value on a limit stays valid up to rounding, relative to that limit (the same measure
// the solver's validation uses, with half its tolerance so the profile from there keeps it).
bool outside(double x, double lo, double hi) noexcept {
  return x > hi * (1 + tolerance::kInputOnLimit) || x < lo * (1 + tolerance::kInputOnLimit);
}

// Whether the velocity the axis passes through while its acceleration `a` is ramped to zero
// with maximum jerk (sign = +1: leaving the state; sign = -1: arriving at it) is outside the
// velocity limits, as `outside` judges. That velocity is a sum rounded at the larger of |v| and
// a^2 / (2 jmax), which can be far above a small limit (vmax = 6e-6 beside a swing of 2.7), so
// its rounding is allowed on top.
bool envelope_outside(double v, double a, const Limits& l, int sign) noexcept {
  const double swing = a * a / (2 * l.jmax);
  const double rounding = tolerance::kEnvelopeRoundingUlps *
                          std::numeric_limits<double>::epsilon() * (std::abs(v) + swing);
  const double envelope = v + sign * (a < 0 ? -swing : swing);
  return envelope > l.vmax * (1 + tolerance::kInputOnLimit) + rounding ||
         envelope < l.vmin * (1 + tolerance::kInputOnLimit) - rounding;
}

}  // namespace

namespace detail {

bool start_outside_limits(const AxisProblem& p) noexcept {
  const Limits& l = p.limits;
  if (outside(p.start.a, l.amin, l.amax)) return true;
  if (p.interface == Interface::Velocity) return false;
  return outside(p.start.v, l.vmin, l.vmax) || envelope_outside(p.start.v, p.start.a, l, +1);
}

bool start_beyond_limits(const AxisProblem& p) noexcept {
  const Limits& l = p.limits;
  if (outside(p.start.a, l.amin, l.amax)) return true;
  return p.interface == Interface::Position && outside(p.start.v, l.vmin, l.vmax);
}

}  // namespace detail

Result validate_axis_problem(const AxisProblem& given, const char** message) noexcept {
  // Free target components are not checked (their values are ignored); nor is the target's
  // envelope when its velocity is free (it ends where the motion does).
  const AxisProblem p = detail::without_free_values(given);
  const char* unused = nullptr;
  const char*& msg = message ? *message : unused;
  const Limits& l = p.limits;
  // (The checks below in the order they name a failure; the tables are static, so a problem
  // that passes, the usual one, builds none of them.)
  const double values[] = {p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a,
                           l.vmax,    l.vmin,    l.amax,    l.amin,     l.jmax};
  for (double x : values) {
    if (!std::isfinite(x)) {
      msg = "a state or limit is NaN or infinite";
      return Result::ErrorNonFiniteInput;
    }
  }
  // Beyond the supported magnitudes, named (after the sign checks below would be too late
  // for a limit of 1e300, whose powers overflow).
  static constexpr const char* kStateMessages[] = {
      "p0 is beyond the supported magnitude 1e100", "v0 is beyond the supported magnitude 1e100",
      "a0 is beyond the supported magnitude 1e100", "pf is beyond the supported magnitude 1e100",
      "vf is beyond the supported magnitude 1e100", "af is beyond the supported magnitude 1e100"};
  for (std::size_t i = 0; i < 6; ++i) {
    if (std::abs(values[i]) > kMaxMagnitude) {
      msg = kStateMessages[i];
      return Result::ErrorOutOfRange;
    }
  }
  static constexpr const char* kLimitMessages[] = {
      "vmax is outside the supported magnitudes 1e-100..1e100",
      "vmin is outside the supported magnitudes 1e-100..1e100",
      "amax is outside the supported magnitudes 1e-100..1e100",
      "amin is outside the supported magnitudes 1e-100..1e100",
      "jmax is outside the supported magnitudes 1e-100..1e100"};
  for (std::size_t i = 0; i < 5; ++i) {
    const double m = std::abs(values[6 + i]);
    if (m != 0.0 && (m > kMaxMagnitude || m < 1.0 / kMaxMagnitude)) {
      msg = kLimitMessages[i];
      return Result::ErrorOutOfRange;
    }
  }
  if (!(l.vmax > 0.0) || !(l.vmin < 0.0)) {
    msg = "velocity limits need vmin < 0 < vmax";
    return Result::ErrorVelocityLimit;
  }
  if (!(l.amax > 0.0) || !(l.amin < 0.0)) {
    msg = "acceleration limits need amin < 0 < amax";
    return Result::ErrorAccelerationLimit;
  }
  if (!(l.jmax > 0.0)) {
    msg = "the jerk limit needs jmax > 0";
    return Result::ErrorJerkLimit;
  }
  if (p.interface == Interface::Velocity && p.free.velocity) {
    msg = "the velocity interface cannot leave its target velocity free";
    return Result::ErrorInvalidInput;
  }
  if (outside(p.target.a, l.amin, l.amax)) {
    msg = "the target acceleration is outside the acceleration limits";
    return Result::ErrorUnreachableTarget;
  }
  if (p.interface == Interface::Position &&
      (outside(p.target.v, l.vmin, l.vmax) ||
       (!p.free.velocity && envelope_outside(p.target.v, p.target.a, l, -1)))) {
    msg = "the target state cannot be reached without crossing a velocity limit";
    return Result::ErrorUnreachableTarget;
  }
  // A free velocity with a fixed acceleration: the acceleration must be reachable at some
  // velocity inside the limits (the most favourable one: vmax for af > 0, vmin below).
  if (p.interface == Interface::Position && p.free.velocity && !p.free.acceleration &&
      envelope_outside(p.target.a > 0.0 ? l.vmax : l.vmin, p.target.a, l, -1)) {
    msg = "the target acceleration cannot be reached at any velocity inside the limits";
    return Result::ErrorUnreachableTarget;
  }
  msg = "ok";
  return Result::Working;
}

}  // namespace otgen
