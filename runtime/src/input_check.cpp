#include "input_check.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace otgen {

namespace {

// A value on a limit stays valid up to rounding, relative to that limit (the same measure
// the solver's validation uses, with half its tolerance so the profile from there keeps it).
bool outside(double x, double lo, double hi) noexcept {
  return x > hi * (1 + tolerance::kInputOnLimit) || x < lo * (1 + tolerance::kInputOnLimit);
}

// The velocity the axis passes through while its acceleration `a` is ramped to zero with
// maximum jerk (sign = +1: leaving the state; sign = -1: arriving at it).
double velocity_beyond(double v, double a, double jmax, int sign) noexcept {
  return v + sign * a * std::abs(a) / (2 * jmax);
}

}  // namespace

namespace detail {

bool start_outside_limits(const AxisProblem& p) noexcept {
  const Limits& l = p.limits;
  if (outside(p.start.a, l.amin, l.amax)) return true;
  if (p.interface == Interface::Velocity) return false;
  const double envelope = velocity_beyond(p.start.v, p.start.a, l.jmax, +1);
  return outside(p.start.v, l.vmin, l.vmax) || outside(envelope, l.vmin, l.vmax);
}

bool start_beyond_limits(const AxisProblem& p) noexcept {
  const Limits& l = p.limits;
  if (outside(p.start.a, l.amin, l.amax)) return true;
  return p.interface == Interface::Position && outside(p.start.v, l.vmin, l.vmax);
}

}  // namespace detail

Result validate_axis_problem(const AxisProblem& p, const char** message) noexcept {
  const char* unused = nullptr;
  const char*& msg = message ? *message : unused;
  const Limits& l = p.limits;
  for (double x : {p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a, l.vmax,
                   l.vmin, l.amax, l.amin, l.jmax}) {
    if (!std::isfinite(x)) {
      msg = "a state or limit is NaN or infinite";
      return Result::ErrorNonFiniteInput;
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
  if (outside(p.target.a, l.amin, l.amax)) {
    msg = "the target acceleration is outside the acceleration limits";
    return Result::ErrorUnreachableTarget;
  }
  if (p.interface == Interface::Position &&
      (outside(p.target.v, l.vmin, l.vmax) ||
       outside(velocity_beyond(p.target.v, p.target.a, l.jmax, -1), l.vmin, l.vmax))) {
    msg = "the target state cannot be reached without crossing a velocity limit";
    return Result::ErrorUnreachableTarget;
  }
  msg = "ok";
  return Result::Working;
}

}  // namespace otgen
