// What an otgen profile delivers, checked exactly (in rationals). A profile is sampled from
// its phase-boundary states (Profile::at_time advances boundary[k] by the phase's (t, j)),
// which pin plateau accelerations to their levels: integrating the (t, j) segments alone
// would drift over a long cruise by rounding of the ramps (README.md, "Numeric range and
// tolerances"), which is not what a user of the profile gets. So:
// - target: boundary[7] (the final state) against the target;
// - continuity: each phase integrated exactly from its boundary state (the brake from the
//   start) against the next boundary state, the largest jump.
// Both in ulps of the quantity's magnitude m_x (cli::motion_magnitudes, the same as
// `otgen report`'s): the spacing of the doubles the motion passes through. The position
// of the target is not counted for the velocity interface.
#pragma once

#include "exact_accuracy.hpp"
#include "otgen/axis.hpp"

namespace otgen::exact {

struct StateUlps {
  double p = 0, v = 0, a = 0;
  double worst() const { return p > v ? (p > a ? p : a) : (v > a ? v : a); }
};

struct ProfileUlps {
  StateUlps target;
  StateUlps continuity;
  double worst() const {
    return target.worst() > continuity.worst() ? target.worst() : continuity.worst();
  }
};

ProfileUlps profile_ulps(const AxisProblem& problem, const Profile& profile);

// The spacing of the doubles at |x| (ulp(0) is the smallest subnormal): the report's.
using cli::ulp;

}  // namespace otgen::exact
