// Turns a validated normalized candidate into the axis' Profile in physical units.
#pragma once

#include "candidate.hpp"
#include "generated/case_types.hpp"
#include "normalization.hpp"

namespace otgen::detail {

void fill_profile(const Candidate& c, const generated::CaseInfo& info, Direction direction,
                  const AxisProblem& problem, const Scale& scale, Profile& p) noexcept;

}  // namespace otgen::detail
