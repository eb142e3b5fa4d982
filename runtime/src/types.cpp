#include "otgen/types.hpp"

#include "otgen/axis.hpp"

#include <algorithm>

namespace otgen {

const char* result_name(Result r) noexcept {
  switch (r) {
    case Result::Working: return "ok";
    case Result::Finished: return "finished";
    case Result::ErrorInvalidInput: return "ErrorInvalidInput";
    case Result::ErrorNonFiniteInput: return "ErrorNonFiniteInput";
    case Result::ErrorVelocityLimit: return "ErrorVelocityLimit";
    case Result::ErrorAccelerationLimit: return "ErrorAccelerationLimit";
    case Result::ErrorJerkLimit: return "ErrorJerkLimit";
    case Result::ErrorUnreachableTarget: return "ErrorUnreachableTarget";
    case Result::ErrorStartOutsideLimits: return "ErrorStartOutsideLimits";
    case Result::ErrorNoProfile: return "ErrorNoProfile";
    case Result::ErrorUnsupported: return "unsupported";
  }
  return "unknown";
}

const char* control_signs_name(ControlSigns s) noexcept {
  return s == ControlSigns::UDDU ? "UDDU" : "UDUD";
}

const char* reached_limits_name(ReachedLimits l) noexcept {
  switch (l) {
    case ReachedLimits::ACC0_ACC1_VEL: return "ACC0_ACC1_VEL";
    case ReachedLimits::ACC0_ACC1: return "ACC0_ACC1";
    case ReachedLimits::ACC1_VEL: return "ACC1_VEL";
    case ReachedLimits::ACC0_VEL: return "ACC0_VEL";
    case ReachedLimits::VEL: return "VEL";
    case ReachedLimits::ACC1: return "ACC1";
    case ReachedLimits::ACC0: return "ACC0";
    case ReachedLimits::NONE: return "NONE";
  }
  return "unknown";
}

const char* direction_name(Direction d) noexcept { return d == Direction::Up ? "UP" : "DOWN"; }

State Profile::at_time(double time, double* jerk) const noexcept {
  State s = start;
  double remaining = std::clamp(time, 0.0, duration);
  for (std::size_t k = 0; k < kPhases; ++k) {
    const double h = std::min(t[k], remaining);
    const double jk = j[k];
    if (jerk) *jerk = jk;
    s.p += h * (s.v + h * (s.a / 2 + h * jk / 6));
    s.v += h * (s.a + h * jk / 2);
    s.a += h * jk;
    remaining -= h;
    if (remaining <= 0.0 && k + 1 < kPhases && t[k] > h) break;
  }
  if (time > duration) {
    // Past the end the axis continues with its final acceleration (zero jerk).
    const double dt = time - duration;
    s.p += dt * (s.v + dt * s.a / 2);
    s.v += dt * s.a;
    if (jerk) *jerk = 0.0;
  }
  return s;
}

void CaseOrder::move_to_front(std::uint8_t slot) noexcept {
  std::size_t pos = 0;
  while (pos < kCaseSlots && order[pos] != slot) ++pos;
  if (pos == kCaseSlots) return;
  for (; pos > 0; --pos) order[pos] = order[pos - 1];
  order[0] = slot;
}

}  // namespace otgen
