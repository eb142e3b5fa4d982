// Validation of one candidate profile in the normalized problem: the durations are
// integrated phase by phase (not trusted from the formula), the end state must match the
// target, and the limits must hold at every phase end and at interior velocity extrema.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "generated/case_types.hpp"
#include "normalization.hpp"
#include "otgen/types.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

// The generated durations are the Profile's phases.
static_assert(generated::kPhases == kPhases);

// The jerk of each phase in units of jMax (generated::CaseInfo::jerk_signs).
using JerkSigns = std::array<int, kPhases>;

struct Candidate {
  generated::Durations t;
  std::array<State, kPhases + 1> boundary;  // normalized state at each phase start and at the end
  double duration;
  double position_error;  // integrated end position minus target (normalized)
  // Set by the caller, for a last resort: a velocity may pass a limit by the rounding of the
  // velocity swing alone, not only by what the segments reached so far round to (see
  // integrate_candidate).
  bool beyond_by_swing = false;
};

// validate_candidate past its duration test (any_negative: some duration is below zero).
// `refine`: a candidate whose end position passed only by the timing of a hold is refined by a
// Newton step on that hold where that validates and misses by less.
bool integrate_candidate(const generated::CaseInput& in, const JerkSigns& jerk_signs,
                         const generated::Durations& durations, bool any_negative, Candidate& out,
                         Interface interface, double position_resolution, FreeComponents free = {},
                         bool refine = true) noexcept;

// Clamps rounding-level negative durations to zero. Returns false when the candidate is
// not a valid profile; on success fills `out`.
// With the velocity interface the position is free and velocity limits do not apply; a free
// target component (`free`) is not compared with the target.
// `position_resolution` (normalized) is what the start and target positions themselves
// resolve (a few ulps of their magnitude): a final position within it is on the target even
// where the profile's own path is shorter (a sub-cycle remainder far from the origin), and so
// is one within the timing of a ramp (see validate_candidate). Only for the lone final cases,
// whose position is checked, not solved for (see axis.cpp).
// A start or target on its velocity envelope may lie beyond it by what the input check
// allows; a ramp that meets the limit from there lasts the square root of that excess (jerk
// 1), negative where it lies beyond: that much is rounding too.
inline double envelope_edge_ramp(const generated::CaseInput& in) noexcept {
  return std::sqrt(2 * tolerance::kInputOnLimit * std::max(std::abs(in.vMax), std::abs(in.vMin)));
}

// A final piece's durations (axis.cpp) follow from the state alone: one below zero by more
// than the rounding of the piece's own duration (kNegativeDuration) belongs to the other
// direction's piece. Not the wider allowances of validate_candidate (the magnitudes of the
// velocities, a start on its envelope), which are for the templates' ramps: the validation's
// clamping would hand such a ramp to the one before it, another shape at another level (a
// hold of 7e-10 s at 3e-7 beside a velocity of 1.6, whose timing the positions' resolution
// then forgave, moved the axis 2.3e-9 off its target).
inline bool final_piece_durations(const generated::Durations& t) noexcept {
  double total = 0.0, lowest = 0.0;
  for (double tk : t) {
    total += std::abs(tk);
    lowest = std::min(lowest, tk);
  }
  return !(lowest < -tolerance::kNegativeDuration * total);
}

// A quick look at a candidate whose durations leave its end position to the validation
// (CaseInfo::position_checked): false where the end position, integrated without the
// validation's bookkeeping, misses the target by more than twice the most the validation could
// accept (its final-position tolerance over an upper bound of the path, the positions'
// resolution, the timing of a ramp and of every hold) plus 1e-9 of the motion's magnitudes (the
// validation's snapping of levels, far below that). Bounds hold for a candidate inside the
// limits (the validation rejects the others). True where a duration is negative or NaN (the
// validation's clamping decides those). For the generic states, where such a case's durations are
// no profile: a fraction of a validation's work.
bool may_meet_position(const generated::CaseInput& in, const JerkSigns& jerk_signs,
                       const generated::Durations& t, double position_resolution) noexcept;

// Inline: most candidates fail the duration test, and need not pay for a call that sets up
// the integration.
inline bool validate_candidate(const generated::CaseInput& in, const JerkSigns& jerk_signs,
                               const generated::Durations& t, Candidate& out,
                               Interface interface = Interface::Position,
                               double position_resolution = 0.0,
                               FreeComponents free = {}) noexcept {
  out.position_error = std::numeric_limits<double>::quiet_NaN();  // set once integrated
  // One pass without an early exit: the sum (in order) and the least of the durations, and
  // whether one is NaN or infinite (the same decisions as testing each in turn).
  double total = 0.0, lowest = 0.0;
  bool unbounded = false;
#pragma GCC unroll 7  // (the loop's control cost as much as its body)
  for (double tk : t) {
    unbounded |= !(std::abs(tk) < tolerance::kLargestDuration);
    total += std::abs(tk);
    lowest = std::min(lowest, tk);
  }
  if (unbounded) return false;
  // Rounding of a duration scales with the problem's magnitudes (normalized: O(1), but a
  // velocity far above the acceleration's own scale, 2.6e6 units, leaves its rounding in the
  // differences the durations are made of); the integration judges what is clamped.
  const double magnitude = std::max({total, 1.0, std::abs(in.v0), std::abs(in.vf)});
  if (lowest < -tolerance::kNegativeDuration * magnitude && lowest < -envelope_edge_ramp(in)) {
    return false;
  }
  return integrate_candidate(in, jerk_signs, t, lowest < 0.0, out, interface, position_resolution,
                             free);
}

// A valid candidate's end position is the target's only to the validation's tolerance (1e-10 of
// the path): its durations come from the case's equations, rounded in units of the whole
// motion, so a cruise on a velocity limit after a ramp of 1e-7 s can be 3e-12 of the duration
// off where the exact minimum is known to 1e-15 of it (the exact reference). Its longest cruise
// (a phase at zero jerk and acceleration) is lengthened or shortened by the position it misses
// by over its velocity, where that is at most kCruiseTiming of the duration (a refinement, not
// another shape); the states after it move by that distance. Bounded: one pass.
void time_cruise_on_position(Candidate& c) noexcept;

// The position_resolution of a problem in normalized units.
double position_resolution(const AxisProblem& problem, const Scale& scale) noexcept;

}  // namespace otgen::detail
