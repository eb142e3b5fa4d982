// Independent check of a solved profile: integrates it segment by segment in long double
// from the problem's own start state — the brake pre-trajectory first, then the 7 phases —
// (not the runtime's at_time or its validation), and measures the final-state error and how
// far the limits are exceeded.
#pragma once

#include "otgen/axis.hpp"

namespace otgen::cli {

struct ProfileCheck {
  // Whether the target position counts: false for the velocity interface (position free;
  // final_p_error is then 0).
  bool position_checked = true;
  long double final_p_error = 0;  // |p(T) - pf|, absolute
  long double final_v_error = 0;
  long double final_a_error = 0;
  // Largest limit excess relative to that limit, e.g. (v - vmax') / vmax, over segment ends
  // and the velocity extrema inside segments; 0 when every limit holds. The velocity
  // limits are not checked for the velocity interface. A degenerated start exceeds a limit
  // whatever the profile does, so the bound that counts on each side is the larger of the
  // limit and the start's unavoidable value: vmax' = max(vmax, v0, v0 + a0|a0| / (2 jmax))
  // (the velocity where a0 is brought to zero at full jerk), amax' = max(amax, a0), and
  // likewise below. For a start inside the limits that is the limit itself.
  long double limit_violation = 0;
  // The start's own (unavoidable) relative excess, e.g. (vmax' - vmax) / vmax; 0 for a
  // start inside the limits. Not part of limit_violation.
  long double start_excess = 0;
  // A segment duration that is negative or not finite, or durations (brake and phases)
  // that do not sum to the profile's duration (within 1e-9 * max(1, T)).
  bool malformed = false;
};

ProfileCheck check_profile(const AxisProblem& problem, const Profile& profile);

}  // namespace otgen::cli
