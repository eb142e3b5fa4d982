// Integration of a 7-phase constant-jerk profile in CLN reals (exact for rational
// durations) and the validation of a candidate profile against its problem.
#pragma once

#include <cln/real.h>

#include <array>

namespace otgen::exact {

struct ExactState {
  cln::cl_R p = 0, v = 0, a = 0;
};

// The state after a phase of duration t with constant jerk j.
ExactState integrate_phase(const ExactState& s, const cln::cl_R& t, const cln::cl_R& j);

struct ExactLimits {
  cln::cl_R vmax, vmin, amax, amin;
  bool velocity_limits = true;  // false for the velocity interface
};

// What a profile has to meet, relative to the magnitudes involved (see validate_profile).
struct ValidationTolerances {
  double duration = 1e-30;     // a phase may be that much negative, relative to the total
  double final_state = 1e-25;  // end state against the target
  double limit = 1e-25;        // excess over a limit, relative to the limit
};

struct Validation {
  bool valid = false;
  cln::cl_R duration = 0;
  // The worst relative values found (for diagnostics); each is compared with its tolerance.
  cln::cl_R negative_duration = 0, final_error = 0, limit_excess = 0;
};

// Integrates phases t[k] with jerk[k] from `start` and checks: every t[k] >= -tol *
// sum|t|; the end state equals `target` (the position only with `check_position`) to tol
// relative to the largest term of the integration (|p|, |v| t, |a| t^2 / 2, |j| t^3 / 6 at
// any phase for the position; likewise for v and a); v (with limits.velocity_limits) and a
// within the limits at every phase boundary and v at the extremum inside a phase where a
// crosses zero, to tol relative to the limit.
Validation validate_profile(const ExactState& start, const ExactState& target, bool check_position,
                            const std::array<cln::cl_R, 7>& t, const std::array<cln::cl_R, 7>& jerk,
                            const ExactLimits& limits, const ValidationTolerances& tol = {});

}  // namespace otgen::exact
