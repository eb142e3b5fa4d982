// Turns a validated normalized candidate into the axis' Profile in physical units.
#pragma once

#include "candidate.hpp"
#include "generated/case_types.hpp"
#include "normalization.hpp"

namespace otgen::detail {

void fill_profile(const Candidate& c, const generated::CaseInfo& info, Direction direction,
                  const AxisProblem& problem, const Scale& scale, Profile& p) noexcept;

// The Profile's name of the limits a generated case reaches.
constexpr ReachedLimits reached_limits(const generated::LimitFlags& f) noexcept {
  if (f.vel) {
    return f.acc0 && f.acc1 ? ReachedLimits::ACC0_ACC1_VEL
           : f.acc1         ? ReachedLimits::ACC1_VEL
           : f.acc0         ? ReachedLimits::ACC0_VEL
                            : ReachedLimits::VEL;
  }
  return f.acc0 && f.acc1 ? ReachedLimits::ACC0_ACC1
         : f.acc1         ? ReachedLimits::ACC1
         : f.acc0         ? ReachedLimits::ACC0
                          : ReachedLimits::NONE;
}

}  // namespace otgen::detail
