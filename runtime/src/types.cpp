#include "otgen/types.hpp"

#include <algorithm>
#include <cmath>

#include "otgen/axis.hpp"
#include "profile_middle.hpp"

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

State Profile::brake_second_start() const noexcept {
  if (brake_j[1] == 0.0 && brake_t[1] > 0.0) return advance(boundary[0], -brake_t[1], 0.0);
  return advance(start, brake_t[0], brake_j[0]);
}

State Profile::at_time(double time, double* jerk) const noexcept {
  if (time <= 0.0) {
    if (jerk) *jerk = brake_t[0] > 0.0 ? brake_j[0] : brake_t[1] > 0.0 ? brake_j[1] : j[0];
    return start;
  }
  if (time > duration) {
    // Past the end the axis continues with its final acceleration (zero jerk).
    const State& f = boundary[kPhases];
    const double dt = time - duration;
    if (jerk) *jerk = 0.0;
    return {f.p + dt * (f.v + dt * f.a / 2), f.v + dt * f.a, f.a};
  }
  const double left = duration - time;  // (exact in the second half of the profile)
  // Inside the brake pre-trajectory.
  if (time < brake_t[0]) {
    if (jerk) *jerk = brake_j[0];
    return advance(start, time, brake_j[0]);
  }
  time -= brake_t[0];
  if (time < brake_t[1]) {
    if (jerk) *jerk = brake_j[1];
    return brake_j[1] == 0.0 ? advance(boundary[0], time - brake_t[1], 0.0)
                             : advance(brake_second_start(), time, brake_j[1]);
  }
  time -= brake_t[1];
  const detail::PhaseMiddle middle = detail::phase_middle(t);
  if (time >= middle.begin) {
    // From the phase holding the middle on, the time is measured back from the end and the
    // state taken back from the phase's end, as the boundaries there were integrated back from
    // the target (profile_builder.cpp, anchor_end_on_target): what
    // remains is the duration less the time to the rounding of the remainder, not of the
    // time elapsed (the axes of a trajectory of 1.6e6 s sampled in its last cycle agree on
    // what is left to 1e-16 s, not to the 2.3e-10 s of that time's ulp, and replanned from
    // there they are synchronized again).
    double after = 0.0;  // the phases after k
    for (std::size_t k = kPhases; k-- > 0;) {
      if (k == middle.phase || (t[k] > 0.0 && left <= after + t[k])) {
        if (jerk) *jerk = j[k];
        return advance(boundary[k + 1], -std::min(left - after, t[k]), j[k]);
      }
      after += t[k];
    }
  }
  // Before it, from the start; a phase before the one ending where it begins from its nearer
  // end.
  double begin = 0.0;
  for (std::size_t k = 0;; ++k) {
    const double end = begin + t[k];
    if (time < end || k == middle.phase) {
      if (jerk) *jerk = j[k];
      const double into = time - begin;
      return k + 1 < middle.phase && into > t[k] / 2 ? advance(boundary[k + 1], into - t[k], j[k])
                                                     : advance(boundary[k], into, j[k]);
    }
    begin = end;
  }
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
