// Step 1 of the velocity interface: the target fixes velocity and acceleration only, so
// the profile is one ramp up to a peak A1, an optional plateau at aMax, and one ramp down.
// Without the plateau the final velocity fixes A1 up to its sign: A1 = +sqrt(...) where the
// peak lies above zero, and A1 = -sqrt(...) where start and target accelerate below it (a0 and
// af both at most -sqrt(...): the ramp up to a negative peak and down again, NONE_NEGATIVE_PEAK).
// Both can be valid at once (a0 = -37, af = -44 normalized to the start's scale: a short ramp up
// to -36.5 and down, or a long one up to +36.5 and down), and the short one is the profile a
// synchronized axis follows: without it the durations between them looked inoperative.
#include "derive/case_derivation.hpp"
#include "derive/phase_integration.hpp"
#include "derive/solve.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;

std::vector<CaseDerivation> derive_velocity_step1(const Symbols& s) {
  std::vector<CaseDerivation> cases;
  struct Variant {
    bool acc0;
    int peak_sign;  // of A1 = +-sqrt(...) without the plateau
    const char* limits;
  };
  for (const Variant& variant : {Variant{true, 1, "ACC0"}, Variant{false, 1, "NONE"},
                                 Variant{false, -1, "NONE_NEGATIVE_PEAK"}}) {
    const bool acc0 = variant.acc0;
    CaseDerivation c;
    c.family = "velocity_step1";
    c.signs = "UD";
    c.limits = variant.limits;
    c.jerk_signs = {1, 0, -1, 0, 0, 0, 0};
    const ex t2 = acc0 ? ex(s.t2) : ex(0);
    const std::array<ex, 7> t = {s.t1, t2, s.t3, 0, 0, 0, 0};
    const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
    const ex ramps = GiNaC::lsolve(lst{states[0].a == s.A1, states[6].a == s.af}, lst{s.t1, s.t3});
    const ex velocity = GiNaC::normal(states[6].v.subs(ramps)) - s.vf;
    lst known;
    if (acc0) {
      known.append(s.A1 == s.aMax);
      known.append(s.t2 == solve_linear(velocity.subs(s.A1 == s.aMax), s.t2));
    } else {
      // Without a plateau the final velocity fixes the peak up to its sign (see above).
      c.definitions.push_back(solve_pure_quadratic(velocity, s.A1, variant.peak_sign));
    }
    for (std::size_t k = 0; k < 7; ++k) {
      c.durations[k] = GiNaC::normal(t[k].subs(ramps).subs(known).subs(known));
    }
    cases.push_back(c);
  }
  return cases;
}

}  // namespace otgen::derive
