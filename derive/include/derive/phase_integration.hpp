// Exact integration of a 7-phase constant-jerk profile (the triple integrator).
#pragma once

#include <ginac/ginac.h>

#include <array>

namespace otgen::derive {

struct SymbolicState {
  GiNaC::ex p, v, a;
};

// State after a phase of duration t with constant jerk j, starting from s.
SymbolicState integrate_phase(const SymbolicState& s, const GiNaC::ex& t, const GiNaC::ex& j);

// States after each of the 7 phases (index k = state at the end of phase k+1).
std::array<SymbolicState, 7> integrate_profile(const SymbolicState& start,
                                               const std::array<GiNaC::ex, 7>& t,
                                               const std::array<int, 7>& jerk_signs);

}  // namespace otgen::derive
