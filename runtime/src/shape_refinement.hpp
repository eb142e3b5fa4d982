// Newton refinement of a fixed-duration (Step 2) candidate on the equations of its shape.
//
// An enumerated shape's polynomial and back-substitution are exact algebra, but with a
// duration many orders above the ramps (a slow axis stretched to a long synchronization
// time) the back-substituted levels lose the digits a long hold multiplies: the candidate
// has the right shape and signs but misses the final position. A few Newton steps on the
// shape's own equations (ramp ends on their levels, total duration, final velocity and
// position) in the phase durations recover them.
#pragma once

#include <array>

#include "generated/case_types.hpp"
#include "otgen/types.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

// Worth refining: finite durations, none clearly negative.
inline bool plausible_shape(const generated::Durations& t, double tf) noexcept {
  for (double d : t) {
    if (!(d >= -tolerance::kRefinableDuration * tf) || !(d < 2 * tf)) return false;
  }
  return true;
}

// Refines t in place on the case's shape (generated::CaseInfo::shape). False where the case
// has no shape, the shape gives no square system or the iteration is singular; the caller
// validates the result either way. With the velocity interface the final position is free:
// no position equation.
bool refine_on_shape(const generated::CaseInput& in, const generated::CaseInfo& info,
                     generated::Durations& t, Interface interface = Interface::Position) noexcept;

}  // namespace otgen::detail
