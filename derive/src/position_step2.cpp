// Step 2 (fixed duration) of the position interface, for the cases with a velocity
// plateau: the cruise velocity V3 is free (no longer at vMax) and the total duration is the
// extra equation. (Beul & Behnke's synchronized cases stretch the same plateau; the cases
// without a plateau, and VEL with both peaks free, are future work.)
#include "derive/case_derivation.hpp"
#include "derive/phase_integration.hpp"
#include "derive/solve.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;

namespace {

struct Step2Spec {
  const char* name;
  bool acc0, acc1;
};

constexpr Step2Spec kStep2Cases[] = {
    {"ACC0_ACC1_VEL", true, true}, {"ACC1_VEL", false, true}, {"ACC0_VEL", true, false}};

CaseDerivation derive_fixed_duration(const Symbols& s, const Step2Spec& spec, bool udud) {
  CaseDerivation c;
  c.family = "position_step2";
  c.step = 2;
  c.signs = udud ? "UDUD" : "UDDU";
  c.limits = spec.name;
  c.jerk_signs =
      udud ? std::array<int, 7>{1, 0, -1, 0, 1, 0, -1} : std::array<int, 7>{1, 0, -1, 0, -1, 0, 1};
  const ex t2 = spec.acc0 ? ex(s.t2) : ex(0);
  const ex t6 = spec.acc1 ? ex(s.t6) : ex(0);
  const std::array<ex, 7> t = {s.t1, t2, s.t3, s.t4, s.t5, t6, s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  const ex ramps = GiNaC::lsolve(
      lst{states[0].a == s.A1, states[2].a == 0, states[4].a == s.A5, states[6].a == s.af},
      lst{s.t1, s.t3, s.t5, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  const ex cruise_velocity = sub(states[2].v) - s.V3;
  const ex final_velocity = sub(states[6].v) - s.vf;
  const ex second_limit = c.jerk_signs[4] > 0 ? ex(s.aMax) : ex(s.aMin);

  // The unknown: the cruise velocity when both acceleration plateaus are at their limits,
  // otherwise the free peak, which then fixes the cruise velocity.
  lst known;
  if (spec.acc0) {
    known.append(s.A1 == s.aMax);
    known.append(s.t2 == solve_linear(cruise_velocity.subs(s.A1 == s.aMax), s.t2));
  } else {
    known.append(s.V3 == solve_linear(cruise_velocity, s.V3));
  }
  auto resolve = [&](const ex& e) { return GiNaC::normal(e.subs(known).subs(known).subs(known)); };
  if (spec.acc1) {
    known.append(s.A5 == second_limit);
    known.append(s.t6 == solve_linear(resolve(final_velocity), s.t6));
  } else {
    known.append(s.V3 == solve_linear(resolve(final_velocity), s.V3));
  }
  known.append(s.t4 == solve_linear(resolve(sub(states[6].p)) - s.dp, s.t4));

  lst unknown;
  if (spec.acc0 && spec.acc1) {
    c.unknown = "V3 (cruise velocity)";
    c.root_phase = 3;
    unknown = lst{s.V3 == s.u};
    c.lower_bounds.push_back(s.vMin);
    c.upper_bounds.push_back(s.vMax);
  } else if (spec.acc1) {
    c.unknown = "A1 (peak acceleration of phase 1)";
    c.root_phase = 0;
    unknown = lst{s.A1 == s.u};
    c.lower_bounds.push_back(0);
    c.upper_bounds.push_back(s.aMax);
  } else {
    c.unknown = "A5 (peak acceleration of phase 5)";
    c.root_phase = 6;
    unknown = lst{s.A5 == s.u};
    (udud ? c.lower_bounds : c.upper_bounds).push_back(0);
    (udud ? c.upper_bounds : c.lower_bounds).push_back(udud ? ex(s.aMax) : ex(s.aMin));
  }
  ex total = 0;
  for (const ex& tk : t) total += sub(tk);
  c.coefficients = polynomial_coefficients(resolve(total).subs(unknown) - s.tf, s.u);
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(resolve(sub(t[k])).subs(unknown));
  }
  add_linear_duration_bounds(c, s.u);
  return c;
}

}  // namespace

std::vector<CaseDerivation> derive_position_step2(const Symbols& s) {
  std::vector<CaseDerivation> cases;
  for (bool udud : {false, true}) {
    for (const Step2Spec& spec : kStep2Cases) cases.push_back(derive_fixed_duration(s, spec, udud));
  }
  return cases;
}

}  // namespace otgen::derive
