// The example's checks of a run: no failed cycle, every enabled axis inside its limits, the
// masked axis still, the final target reached, and (phase synchronization) straight lines.
#pragma once

#include <string>
#include <vector>

#include "experiment.hpp"

namespace kroeger {

struct Check {
  std::string name;
  bool ok = false;
  std::string detail;
};

// Largest distance of a run's positions from the straight line P_0 -> P_0^trgt: in the XY
// plane [mm] and over all enabled axes (mm and degrees as they are).
struct LineDeviation {
  double xy = 0.0;
  double all = 0.0;
};
LineDeviation deviation_from_line(const Run& run);

// Per axis, how often the mean jerk jumps between +jmax and -jmax (both beyond 90 %) from one
// cycle to the next. A time-optimal profile has a handful of such switches; hundreds mean the
// generator alternates between different plans from cycle to cycle (chattering jerk).
std::array<std::size_t, kAxes> jerk_reversals(const Run& run);

std::vector<Check> check_run(const Run& run);

}  // namespace kroeger
