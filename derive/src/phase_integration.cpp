#include "derive/phase_integration.hpp"

namespace otgen::derive {

SymbolicState integrate_phase(const SymbolicState& s, const GiNaC::ex& t, const GiNaC::ex& j) {
  using GiNaC::numeric;
  using GiNaC::pow;
  return {s.p + s.v * t + s.a * pow(t, 2) / 2 + j * pow(t, 3) / 6,
          s.v + s.a * t + j * pow(t, 2) / 2, s.a + j * t};
}

std::array<SymbolicState, 7> integrate_profile(const SymbolicState& start,
                                               const std::array<GiNaC::ex, 7>& t,
                                               const std::array<int, 7>& jerk_signs) {
  std::array<SymbolicState, 7> states;
  SymbolicState s = start;
  for (std::size_t k = 0; k < 7; ++k) {
    s = integrate_phase(s, t[k], jerk_signs[k]);
    states[k] = s;
  }
  return states;
}

}  // namespace otgen::derive
