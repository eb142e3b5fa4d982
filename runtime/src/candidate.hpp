// Validation of one candidate profile in the normalized problem: the durations are
// integrated phase by phase (not trusted from the formula), the end state must match the
// target, and the limits must hold at every phase end and at interior velocity extrema.
#pragma once

#include <array>

#include "generated/case_types.hpp"
#include "normalization.hpp"
#include "otgen/types.hpp"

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
};

// Clamps rounding-level negative durations to zero. Returns false when the candidate is
// not a valid profile; on success fills `out`.
// With the velocity interface the position is free and velocity limits do not apply.
// `position_resolution` (normalized) is what the start and target positions themselves
// resolve (a few ulps of their magnitude): a final position within it is on the target even
// where the profile's own path is shorter (a sub-cycle remainder far from the origin), and so
// is one within the timing of a ramp (see validate_candidate). Only for the lone final cases,
// whose position is checked, not solved for (see axis.cpp).
bool validate_candidate(const generated::CaseInput& in, const JerkSigns& jerk_signs,
                        const generated::Durations& t, Candidate& out,
                        Interface interface = Interface::Position,
                        double position_resolution = 0.0) noexcept;

// The position_resolution of a problem in normalized units.
double position_resolution(const AxisProblem& problem, const Scale& scale) noexcept;

}  // namespace otgen::detail
