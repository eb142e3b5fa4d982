// Step 2 (fixed duration) of the position interface: the total duration tf is an extra
// equation, so one plateau level becomes free. With a velocity plateau the cruise velocity
// V3 is free (Beul & Behnke's synchronized cases stretch the same plateau); without one, an
// acceleration plateau holds a free level (PLATEAU0: phase 2, PLATEAU1: phase 6) instead of
// a limit; with both peaks free (VEL) the swing between them is the unknown.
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
  CaseDerivation c = position_case("position_step2", 2, udud, spec.name);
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
  c.coefficients = polynomial_coefficients(resolve(total).subs(unknown) - s.tf, s.u, s.inputs());
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(resolve(sub(t[k])).subs(unknown));
  }
  add_linear_duration_bounds(c, s.u);
  return c;
}

// Without a velocity plateau: phase 3 ramps from A1 to A5; each acceleration plateau is
// absent, at its limit, or at a free level. Exactly one free level makes the system square.
enum class Plateau { None, Limit, Free };

struct RampSpec {
  const char* name;
  Plateau first, second;
};

constexpr RampSpec kRampCases[] = {{"ACC0_PLATEAU1", Plateau::Limit, Plateau::Free},
                                   {"PLATEAU0_ACC1", Plateau::Free, Plateau::Limit}};

CaseDerivation derive_free_plateau(const Symbols& s, const RampSpec& spec, bool udud) {
  CaseDerivation c = position_case("position_step2", 2, udud, spec.name);
  const ex t2 = spec.first != Plateau::None ? ex(s.t2) : ex(0);
  const ex t6 = spec.second != Plateau::None ? ex(s.t6) : ex(0);
  const std::array<ex, 7> t = {s.t1, t2, s.t3, 0, 0, t6, s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  const ex ramps = GiNaC::lsolve(lst{states[0].a == s.A1, states[2].a == s.A5, states[6].a == s.af},
                                 lst{s.t1, s.t3, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  lst levels;
  if (spec.first == Plateau::Limit) levels.append(s.A1 == s.aMax);
  if (spec.second == Plateau::Limit) levels.append(s.A5 == (c.jerk_signs[2] > 0 ? s.aMax : s.aMin));
  ex total = 0;
  for (const ex& tk : t) total += sub(tk);
  const ex velocity = GiNaC::normal((sub(states[6].v) - s.vf).subs(levels));
  const ex position = GiNaC::normal((sub(states[6].p) - s.dp).subs(levels));
  const ex duration = GiNaC::normal((total - s.tf).subs(levels));

  // The unknown is the free level; both hold durations follow linearly from the duration
  // and the velocity, and the position leaves one polynomial.
  const bool first_free = spec.first == Plateau::Free;
  const GiNaC::symbol& kept = first_free ? s.A1 : s.A5;  // the unknown u
  c.unknown =
      first_free ? "A1 (free level of the first plateau)" : "A5 (free level of the second plateau)";
  c.root_phase = first_free ? 0 : 6;
  lst back;
  // Two holds, linear in both: from the duration and the velocity; the position remains.
  const ex holds = GiNaC::lsolve(lst{duration == 0, velocity == 0}, lst{s.t2, s.t6});
  const ex residual = GiNaC::normal(position.subs(holds));
  back.append(kept == s.u);
  for (std::size_t i = 0; i < holds.nops(); ++i) {
    back.append(holds.op(i).lhs() == holds.op(i).rhs().subs(kept == s.u));
  }
  c.coefficients = polynomial_coefficients(residual.subs(kept == s.u), s.u, s.inputs());
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(sub(t[k]).subs(levels).subs(back).subs(back).subs(back));
  }
  c.lower_bounds.push_back(s.aMin);
  c.upper_bounds.push_back(s.aMax);
  add_linear_duration_bounds(c, s.u);
  return c;
}

// A single free plateau (PLATEAU0: phase 2, PLATEAU1: phase 6) and no other: its hold
// follows linearly from the duration; the velocity and the position leave two equations in
// both levels, and eliminating the other level leaves one polynomial in the free one.
CaseDerivation derive_single_plateau(const Symbols& s, bool first_free, bool udud) {
  CaseDerivation c = position_case("position_step2", 2, udud, first_free ? "PLATEAU0" : "PLATEAU1");
  const GiNaC::symbol& hold = first_free ? s.t2 : s.t6;
  const std::array<ex, 7> t = {s.t1, first_free ? ex(s.t2) : ex(0), s.t3, 0,
                               0,    first_free ? ex(0) : ex(s.t6), s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  const ex ramps = GiNaC::lsolve(lst{states[0].a == s.A1, states[2].a == s.A5, states[6].a == s.af},
                                 lst{s.t1, s.t3, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  ex total = 0;
  for (const ex& tk : t) total += sub(tk);
  const ex hold_value = solve_linear(total - s.tf, hold);
  auto held = [&](const ex& e) { return GiNaC::normal(sub(e).subs(hold == hold_value)); };
  const GiNaC::symbol& kept = first_free ? s.A1 : s.A5;  // the unknown u
  const GiNaC::symbol& other = first_free ? s.A5 : s.A1;
  const Elimination e = eliminate(held(states[6].v) - s.vf, held(states[6].p) - s.dp, other);
  c.unknown =
      first_free ? "A1 (free level of the first plateau)" : "A5 (free level of the second plateau)";
  c.root_phase = first_free ? 0 : 6;
  c.coefficients = polynomial_coefficients(e.polynomial.subs(kept == s.u), s.u, s.inputs());
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(held(t[k]).subs(other == e.value).subs(kept == s.u));
  }
  c.lower_bounds.push_back(s.aMin);
  c.upper_bounds.push_back(s.aMax);
  add_linear_duration_bounds(c, s.u);
  return c;
}

// VEL with both peaks free (UDUD): the cruise velocity is left upward on both sides, so
// A1^2 + A5^2 is fixed (a circle); the cruise follows from the duration, and eliminating A5
// from the circle and the position leaves a polynomial in A1.
CaseDerivation derive_free_peaks_udud(const Symbols& s) {
  CaseDerivation c = position_case("position_step2", 2, true, "VEL");
  const std::array<ex, 7> t = {s.t1, 0, s.t3, s.t4, s.t5, 0, s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  const ex ramps = GiNaC::lsolve(
      lst{states[0].a == s.A1, states[2].a == 0, states[4].a == s.A5, states[6].a == s.af},
      lst{s.t1, s.t3, s.t5, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  ex total = 0;
  for (const ex& tk : t) total += sub(tk);
  const ex cruise = solve_linear(total - s.tf, s.t4);
  auto held = [&](const ex& e) { return GiNaC::normal(sub(e).subs(s.t4 == cruise)); };
  const Elimination e = eliminate(held(states[6].v) - s.vf, held(states[6].p) - s.dp, s.A5);
  c.unknown = "A1 (peak acceleration of phase 1)";
  c.root_phase = 0;
  c.coefficients = polynomial_coefficients(e.polynomial.subs(s.A1 == s.u), s.u, s.inputs());
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(held(t[k]).subs(s.A5 == e.value).subs(s.A1 == s.u));
  }
  c.lower_bounds.push_back(0);
  c.upper_bounds.push_back(s.aMax);
  add_linear_duration_bounds(c, s.u);
  return c;
}

// VEL with both peaks free (UDDU): the cruise velocity is reached from either side, so
// A1^2 - A5^2 is fixed; in the swing u = A1 - A5 and w = A1 + A5 that is linear in w, and
// the duration leaves a quintic in u.
CaseDerivation derive_free_peaks(const Symbols& s) {
  CaseDerivation c;
  c.family = "position_step2";
  c.step = 2;
  c.signs = "UDDU";
  c.limits = "VEL";
  c.jerk_signs = {1, 0, -1, 0, -1, 0, 1};
  const std::array<ex, 7> t = {s.t1, 0, s.t3, s.t4, s.t5, 0, s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  const ex ramps = GiNaC::lsolve(
      lst{states[0].a == s.A1, states[2].a == 0, states[4].a == s.A5, states[6].a == s.af},
      lst{s.t1, s.t3, s.t5, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  lst known{s.V3 == solve_linear(sub(states[2].v) - s.V3, s.V3)};
  const ex relation = GiNaC::normal(sub(states[6].v).subs(known) - s.vf);
  known.append(s.t4 == solve_linear(GiNaC::normal(sub(states[6].p).subs(known)) - s.dp, s.t4));
  const GiNaC::symbol w("w");
  const lst swing{s.A1 == (s.u + w) / 2, s.A5 == (w - s.u) / 2};
  const ex w_of_u = solve_linear(GiNaC::normal(relation.subs(swing)), w);
  const lst back{s.A1 == ((s.u + w) / 2).subs(w == w_of_u),
                 s.A5 == ((w - s.u) / 2).subs(w == w_of_u)};
  ex total = 0;
  for (const ex& tk : t) total += sub(tk);
  const ex duration = GiNaC::normal(total.subs(known).subs(known)) - s.tf;
  c.unknown = "A1 - A5 (acceleration swing of the two peaks)";
  c.root_phase = 4;
  c.coefficients = polynomial_coefficients(duration.subs(back), s.u, s.inputs());
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(sub(t[k]).subs(known).subs(known).subs(back));
  }
  c.lower_bounds.push_back(0);
  c.upper_bounds.push_back(s.aMax - s.aMin);
  add_linear_duration_bounds(c, s.u);
  return c;
}

}  // namespace

std::vector<CaseDerivation> derive_position_step2(const Symbols& s) {
  std::vector<CaseDerivation> cases;
  for (bool udud : {false, true}) {
    for (const Step2Spec& spec : kStep2Cases) cases.push_back(derive_fixed_duration(s, spec, udud));
    for (const RampSpec& spec : kRampCases) cases.push_back(derive_free_plateau(s, spec, udud));
    // (UDUD PLATEAU0 ramps down twice in a row after the plateau: two levels fewer than
    // equations, no square system.)
    if (!udud) cases.push_back(derive_single_plateau(s, true, udud));
    cases.push_back(derive_single_plateau(s, false, udud));
  }
  cases.push_back(derive_free_peaks(s));
  cases.push_back(derive_free_peaks_udud(s));
  for (auto& c : derive_position_step2_shapes(s)) cases.push_back(c);
  return cases;
}

}  // namespace otgen::derive
