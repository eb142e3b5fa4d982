// The brake pre-trajectory (docs/method.md section 3): from a start outside the limits, maximum
// jerk toward the allowed range, possibly a hold of the acceleration it reaches, until the
// state is back inside. The piece durations come from generated/position_brake.hpp; this
// file only decides which piece applies.
#pragma once

#include <array>

#include "otgen/axis.hpp"

namespace otgen::detail {

struct Brake {
  std::array<double, kBrakePhases> t{};  // seconds
  std::array<double, kBrakePhases> j{};
  State end{};  // the state after the brake (inside the limits)
};

// Fills `brake` for a start outside the limits (see start_outside_limits).
void compute_brake(const AxisProblem& problem, Brake& brake) noexcept;

}  // namespace otgen::detail
