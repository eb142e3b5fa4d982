#include "otgen/types.hpp"

#include <algorithm>
#include <cmath>

#include "otgen/axis.hpp"

namespace otgen {

const char* result_name(Result r) noexcept {
  switch (r) {
    case Result::Working:
      return "ok";
    case Result::Finished:
      return "finished";
    case Result::ErrorInvalidInput:
      return "ErrorInvalidInput";
    case Result::ErrorNonFiniteInput:
      return "ErrorNonFiniteInput";
    case Result::ErrorMissingLimit:
      return "ErrorMissingLimit";
    case Result::ErrorVelocityLimit:
      return "ErrorVelocityLimit";
    case Result::ErrorAccelerationLimit:
      return "ErrorAccelerationLimit";
    case Result::ErrorJerkLimit:
      return "ErrorJerkLimit";
    case Result::ErrorUnreachableTarget:
      return "ErrorUnreachableTarget";
    case Result::ErrorOutOfRange:
      return "ErrorOutOfRange";
    case Result::ErrorNoProfile:
      return "ErrorNoProfile";
    case Result::ErrorSynchronization:
      return "ErrorSynchronization";
    case Result::ErrorUnsupported:
      return "unsupported";
    case Result::ErrorTargetBeyondLimits:
      return "ErrorTargetBeyondLimits";
    case Result::ErrorTargetNotInterceptable:
      return "ErrorTargetNotInterceptable";
  }
  return "unknown";
}

const char* control_signs_name(ControlSigns s) noexcept {
  return s == ControlSigns::UDDU ? "UDDU" : "UDUD";
}

const char* reached_limits_name(ReachedLimits l) noexcept {
  switch (l) {
    case ReachedLimits::ACC0_ACC1_VEL:
      return "ACC0_ACC1_VEL";
    case ReachedLimits::ACC0_ACC1:
      return "ACC0_ACC1";
    case ReachedLimits::ACC1_VEL:
      return "ACC1_VEL";
    case ReachedLimits::ACC0_VEL:
      return "ACC0_VEL";
    case ReachedLimits::VEL:
      return "VEL";
    case ReachedLimits::ACC1:
      return "ACC1";
    case ReachedLimits::ACC0:
      return "ACC0";
    case ReachedLimits::NONE:
      return "NONE";
  }
  return "unknown";
}

const char* direction_name(Direction d) noexcept { return d == Direction::Up ? "UP" : "DOWN"; }

namespace {
State advance(const State& s, double h, double j) noexcept {
  return {s.p + h * (s.v + h * (s.a / 2 + h * j / 6)), s.v + h * (s.a + h * j / 2), s.a + h * j};
}
}  // namespace

State Profile::at_time(double time, double* jerk) const noexcept {
  if (time <= 0.0) {
    if (jerk) *jerk = brake_t[0] > 0.0 ? brake_j[0] : brake_t[1] > 0.0 ? brake_j[1] : j[0];
    return start;
  }
  // Inside the brake pre-trajectory.
  State s = start;
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    if (time < brake_t[k]) {
      if (jerk) *jerk = brake_j[k];
      return advance(s, time, brake_j[k]);
    }
    s = advance(s, brake_t[k], brake_j[k]);
    time -= brake_t[k];
  }
  double begin = 0.0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    const double end = begin + t[k];
    if (time < end || (k + 1 == kPhases && time <= duration - brake_duration())) {
      if (jerk) *jerk = j[k];
      // From the phase's nearer end (the boundaries after the middle of a profile are
      // integrated back from its target, see fill_profile).
      const double into = std::min(time - begin, t[k]);
      return into <= t[k] / 2 ? advance(boundary[k], into, j[k])
                              : advance(boundary[k + 1], into - t[k], j[k]);
    }
    begin = end;
  }
  // Past the end the axis continues with its final acceleration (zero jerk).
  const State& f = boundary[kPhases];
  const double dt = time - (duration - brake_duration());
  if (jerk) *jerk = 0.0;
  return {f.p + dt * (f.v + dt * f.a / 2), f.v + dt * f.a, f.a};
}

bool Profile::finite() const noexcept {
  double sum = duration;  // NaN or infinite anywhere makes the sum so
  for (std::size_t k = 0; k < kBrakePhases; ++k) sum += 0.0 * (brake_t[k] + brake_j[k]);
  for (std::size_t k = 0; k < kPhases; ++k) sum += 0.0 * (t[k] + j[k]);
  for (const State& s : boundary) sum += 0.0 * (s.p + s.v + s.a);
  return std::isfinite(sum);
}

void CaseOrder::move_to_front(std::uint8_t slot) noexcept {
  std::size_t pos = 0;
  while (pos < kCaseSlots && order[pos] != slot) ++pos;
  if (pos == kCaseSlots) return;
  for (; pos > 0; --pos) order[pos] = order[pos - 1];
  order[0] = slot;
}

}  // namespace otgen
