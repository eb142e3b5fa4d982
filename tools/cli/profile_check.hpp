// Independent check of a solved profile: integrates it phase by phase in long double from
// the problem's own start state (not the runtime's at_time or its validation), and
// measures the final-state error and how far the limits are exceeded.
#pragma once

#include "otgen/axis.hpp"

namespace otgen::cli {

struct ProfileCheck {
  long double final_p_error = 0;  // |p(T) - pf|, absolute
  long double final_v_error = 0;
  long double final_a_error = 0;
  // Largest limit excess relative to that limit, e.g. (v - vmax) / vmax, over phase ends
  // and the velocity extrema inside phases; 0 when every limit holds.
  long double limit_violation = 0;
  // A phase duration that is negative or not finite, or durations that do not sum to the
  // profile's duration (within 1e-9 * max(1, T)).
  bool malformed = false;
};

ProfileCheck check_profile(const AxisProblem& problem, const Profile& profile);

}  // namespace otgen::cli
