// Derive-time self-check of a case with exact rationals: build a profile of the case's
// shape from known durations, integrate it exactly, set the reached limits to its levels,
// then require that the polynomial vanishes at the true unknown and that back-substitution
// returns the true durations exactly.
#pragma once

#include <string>

#include "derive/case_derivation.hpp"

namespace otgen::derive {

// Returns an empty string on success, otherwise what failed.
std::string self_check(const CaseDerivation& c, const Symbols& s);

}  // namespace otgen::derive
