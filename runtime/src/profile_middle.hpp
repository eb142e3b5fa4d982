#pragma once

#include <array>
#include <cstddef>

#include "otgen/types.hpp"

namespace otgen::detail {

// The phase that holds the middle of a profile's phases, and that middle (half their summed
// durations): the boundary states before that phase are integrated forward from the start, the
// ones from its start on back from the target (profile_builder.cpp, anchor_end_on_target), and
// Profile::at_time measures the time the same way, from the start before that phase and back
// from the end in it and after it.
struct PhaseMiddle {
  std::size_t phase = 0;
  double half = 0.0;
  double begin = 0.0;  // where that phase begins
};

inline PhaseMiddle phase_middle(const std::array<double, kPhases>& t) noexcept {
  PhaseMiddle m;
  for (double h : t) m.half += h / 2;
  for (; m.phase + 1 < kPhases && m.begin + t[m.phase] < m.half; ++m.phase) m.begin += t[m.phase];
  return m;
}

}  // namespace otgen::detail
