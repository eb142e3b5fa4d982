// Step 1 (time-optimal) cases with free target components: a final velocity and/or a final
// acceleration that the target leaves open (derive/README.md, "Free target components").
//
// Pontryagin: with H = 1 + lp v + lv a + la j the costates are lp constant, lv linear and la
// quadratic in time, and j = -jMax sign(la) off the limits. A free final component makes its
// costate vanish at the end T (transversality):
// - free a: la(T) = 0, so la = (T - t) (c1 + c2 (T - t)) changes sign at most once in [0, T):
//   one switch, +J then -J (UDDU with the last ramp t7 gone); the profile ends on the level
//   of phase 6 (a hold at aMin, ACC1) or at the end of the ramp before it;
// - free v: lv(T) = 0, so la = la(T) + lp (T - t)^2 / 2 is monotone in T - t: one switch
//   again, and the last ramp ends on the fixed af: UDDU without t6 and t7, the level of phase
//   5 (or of phase 3 without a cruise) being af;
// - free v and a: lv(T) = la(T) = 0, la = lp (T - t)^2 / 2 has one sign: a single ramp and a
//   hold at the acceleration limit, and where the velocity limit is met the ramp down onto
//   the cruise, which lasts to the end (t5, t6, t7 gone);
// - velocity interface, free a: lp = 0, la linear with la(T) = 0: one ramp and a hold at the
//   acceleration limit (t3 gone).
// A velocity-limit arc (the cruise) may make the costates jump, so the counting holds on each
// side of it; what it leaves besides these shapes are profiles that end on a velocity limit,
// which are the fixed-target problem with vf on that limit (the runtime solves those with the
// fixed families, see runtime/src/axis.cpp).
#include "derive/case_derivation.hpp"
#include "derive/phase_integration.hpp"
#include "derive/solve.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;
using GiNaC::numeric;

namespace {

enum class Free { A, V, VA };

const char* family_of(Free f) {
  switch (f) {
    case Free::A:
      return "position_free_a";
    case Free::V:
      return "position_free_v";
    default:
      return "position_free_va";
  }
}

const char* free_name(Free f) {
  switch (f) {
    case Free::A:
      return "a";
    case Free::V:
      return "v";
    default:
      return "v, a";
  }
}

CaseDerivation base_case(const std::string& family, const std::string& free, const char* signs,
                         const std::string& limits, const std::array<int, 7>& jerk) {
  CaseDerivation c;
  c.family = family;
  c.free = free;
  c.signs = signs;
  c.limits = limits;
  c.jerk_signs = jerk;
  return c;
}

// The exact profile of the self-check: durations `t` from v0 = -1/3, a0 = 1/4; the limits a
// case reaches take the profile's levels, the others sit well away.
CaseDerivation::KnownProfile known_profile(const CaseDerivation& c, const std::array<ex, 7>& t,
                                           bool acc0, bool acc1, bool vel, const ex& u_of_a1_a5,
                                           const GiNaC::symbol& A1, const GiNaC::symbol& A5) {
  const ex a0 = numeric(1, 4), v0 = numeric(-1, 3);
  const auto states = integrate_profile({0, v0, a0}, t, c.jerk_signs);
  const ex a1 = states[0].a;
  // The second level: after phase 5 with a cruise, after phase 3 without.
  const ex a5 = vel ? states[4].a : states[2].a;
  const numeric n1 = GiNaC::ex_to<numeric>(a1), n5 = GiNaC::ex_to<numeric>(a5);
  ex aMax = ex(n1 > n5 ? n1 : n5) + 1, aMin = ex(n1 < n5 ? n1 : n5) - 1;
  if (acc0) aMax = a1;
  if (acc1) aMin = a5;
  CaseDerivation::KnownProfile k{t, v0, a0, aMax, aMin, 0};
  k.vMax = vel ? states[2].v : ex(50);
  k.A5 = a5;
  k.u = u_of_a1_a5.subs(lst{A1 == a1, A5 == a5});
  return k;
}

// With a velocity plateau: phase 3 ends at zero acceleration on vMax (from A1 or the plateau
// at aMax), phase 4 cruises, and what follows depends on the free components.
CaseDerivation plateau_case(const Symbols& s, Free f, bool acc0, bool acc1) {
  const std::string limits =
      std::string(acc0 ? "ACC0_" : "") + (acc1 ? "ACC1_" : "") + std::string("VEL");
  CaseDerivation c =
      base_case(family_of(f), free_name(f), "UDDU", limits, control_jerk_signs(false));
  const bool second_ramp = f != Free::VA;  // phase 5 (down to A5, or to af)
  std::array<ex, 7> t = {s.t1, acc0 ? ex(s.t2) : ex(0),        s.t3,
                         s.t4, second_ramp ? ex(s.t5) : ex(0), acc1 ? ex(s.t6) : ex(0),
                         0};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  lst conditions{states[0].a == s.A1, states[2].a == 0};
  lst unknowns{s.t1, s.t3};
  if (second_ramp) {
    conditions.append(states[4].a == (f == Free::V ? ex(s.af) : ex(s.A5)));
    unknowns.append(s.t5);
  }
  const ex ramps = GiNaC::lsolve(conditions, unknowns);
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  const ex cruise_velocity = sub(states[2].v) - s.vMax;
  lst known;
  if (acc0) {
    known.append(s.A1 == s.aMax);
    known.append(s.t2 == solve_linear(cruise_velocity.subs(s.A1 == s.aMax), s.t2));
  } else {
    c.definitions.push_back(solve_pure_quadratic(cruise_velocity, s.A1, 1));
  }
  if (f == Free::A) {
    // The final velocity fixes the second level: aMin with a hold, else the ramp's end.
    const ex final_velocity = GiNaC::normal(sub(states[6].v).subs(known)) - s.vf;
    if (acc1) {
      known.append(s.A5 == s.aMin);
      known.append(s.t6 == solve_linear(final_velocity.subs(s.A5 == s.aMin), s.t6));
    } else {
      c.definitions.push_back(solve_pure_quadratic(final_velocity, s.A5, -1));
    }
  }
  auto resolve = [&](const ex& e) { return GiNaC::normal(e.subs(known).subs(known)); };
  known.append(s.t4 == solve_linear(resolve(sub(states[6].p)) - s.dp, s.t4));
  for (std::size_t k = 0; k < 7; ++k) c.durations[k] = resolve(sub(t[k]));

  // Exact profile: t1 = 1/2 to A1 = 3/4, down to zero, a cruise of 2/5, then per family.
  std::array<ex, 7> kt = {numeric(1, 2),
                          acc0 ? ex(numeric(1, 3)) : ex(0),
                          numeric(3, 4),
                          numeric(2, 5),
                          second_ramp ? ex(numeric(1, 2)) : ex(0),
                          acc1 ? ex(numeric(1, 4)) : ex(0),
                          0};
  c.known = known_profile(c, kt, acc0, acc1, true, 0, s.A1, s.A5);
  return c;
}

// Without a velocity plateau: a ramp up to A1 (or the plateau at aMax), a ramp down (to A5,
// or to af), and with free a possibly a final hold at aMin. `alt` (free a, NONE only): the
// other level as the unknown (which of the two is well conditioned depends on the problem:
// near A5 = a0 the back-substitution of A1 from the remainder loses its digits, that of A5
// near A1 = a0, and so on; 1 of 500 k random problems had no profile with A5 alone).
CaseDerivation ramp_case(const Symbols& s, Free f, bool acc0, bool acc1, bool alt = false) {
  std::string limits =
      std::string(acc0 ? "ACC0" : "") + (acc0 && acc1 ? "_" : "") + std::string(acc1 ? "ACC1" : "");
  if (limits.empty()) limits = alt ? "NONE_ALT" : "NONE";
  CaseDerivation c =
      base_case(family_of(f), free_name(f), "UDDU", limits, control_jerk_signs(false));
  const bool down_ramp = f != Free::VA;
  std::array<ex, 7> t = {
      s.t1, acc0 ? ex(s.t2) : ex(0), down_ramp ? ex(s.t3) : ex(0), 0, 0, acc1 ? ex(s.t6) : ex(0),
      0};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  lst conditions{states[0].a == s.A1};
  lst unknowns{s.t1};
  if (down_ramp) {
    conditions.append(states[2].a == (f == Free::V ? ex(s.af) : ex(s.A5)));
    unknowns.append(s.t3);
  }
  const ex ramps = GiNaC::lsolve(conditions, unknowns);
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  lst levels;
  if (acc0) levels.append(s.A1 == s.aMax);
  if (acc1) levels.append(s.A5 == s.aMin);
  const ex velocity = GiNaC::normal(sub(states[6].v).subs(levels) - s.vf);
  const ex position = GiNaC::normal(sub(states[6].p).subs(levels) - s.dp);

  lst back;
  ex u_of_levels;  // the true u in A1 and A5 (for the self-check)
  bool has_residual = true;
  ex residual;
  if (f == Free::A && acc0 && acc1) {
    c.unknown = "t2 (duration of the plateau at aMax)";
    c.root_phase = 1;
    back = lst{s.t6 == solve_linear(velocity, s.t6), s.t2 == s.u};
  } else if (f == Free::A && acc0) {
    c.unknown = "A5 (the final acceleration)";
    c.root_phase = 2;
    back = lst{s.A5 == s.u};
    back.append(s.t2 == solve_linear(velocity, s.t2).subs(s.A5 == s.u));
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
    u_of_levels = s.A5;
  } else if (f == Free::A && acc1) {
    c.unknown = "A1 (peak acceleration of phase 1)";
    c.root_phase = 0;
    back = lst{s.A1 == s.u};
    back.append(s.t6 == solve_linear(velocity, s.t6).subs(s.A1 == s.u));
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
    u_of_levels = s.A1;
  } else if (f == Free::A && alt) {
    c.unknown = "A1 (peak acceleration of phase 1)";
    c.root_phase = 0;
    const Elimination e = eliminate(position, velocity, s.A5);
    back = lst{s.A5 == e.value.subs(s.A1 == s.u), s.A1 == s.u};
    residual = e.polynomial.subs(s.A1 == s.u);
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
    u_of_levels = s.A1;
  } else if (f == Free::A) {
    // Two free levels: the velocity is quadratic in both; A1 is eliminated (resultant) and
    // comes back linearly from the remainder.
    c.unknown = "A5 (the final acceleration)";
    c.root_phase = 2;
    const Elimination e = eliminate(position, velocity, s.A1);
    back = lst{s.A1 == e.value.subs(s.A5 == s.u), s.A5 == s.u};
    residual = e.polynomial.subs(s.A5 == s.u);
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
    u_of_levels = s.A5;
  } else if (acc0) {
    c.unknown = "t2 (duration of the plateau at aMax)";
    c.root_phase = 1;
    back = lst{s.t2 == s.u};
  } else {
    c.unknown = "A1 (peak acceleration of phase 1)";
    c.root_phase = 0;
    back = lst{s.A1 == s.u};
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
    u_of_levels = s.A1;
  }
  if (residual.is_zero()) residual = position.subs(back).subs(back);
  (void)has_residual;
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(sub(t[k]).subs(levels).subs(back).subs(back));
  }
  c.coefficients = polynomial_coefficients(GiNaC::normal(residual), s.u, s.inputs());
  add_linear_duration_bounds(c, s.u);

  // Exact profile: t1 = 1/2 up to 3/4, a plateau of 1/3, a ramp down of 5/4, a hold of 1/4.
  std::array<ex, 7> kt = {numeric(1, 2),
                          acc0 ? ex(numeric(1, 3)) : ex(0),
                          down_ramp ? ex(numeric(5, 4)) : ex(0),
                          0,
                          0,
                          acc1 ? ex(numeric(1, 4)) : ex(0),
                          0};
  const bool plateau_u = c.root_phase == 1;
  c.known = known_profile(c, kt, acc0, acc1, false, plateau_u ? ex(0) : u_of_levels, s.A1, s.A5);
  if (plateau_u) c.known->u = kt[1];
  return c;
}

// Velocity interface, free a: one ramp up to A1 (from the velocity) or to aMax and a hold.
CaseDerivation velocity_case(const Symbols& s, bool acc0) {
  CaseDerivation c =
      base_case("velocity_free_a", "a", "UD", acc0 ? "ACC0" : "NONE", {1, 0, -1, 0, 0, 0, 0});
  const std::array<ex, 7> t = {s.t1, acc0 ? ex(s.t2) : ex(0), 0, 0, 0, 0, 0};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  const ex ramp = GiNaC::lsolve(lst{states[0].a == s.A1}, lst{s.t1});
  const ex velocity = GiNaC::normal(states[6].v.subs(ramp)) - s.vf;
  lst known;
  if (acc0) {
    known.append(s.A1 == s.aMax);
    known.append(s.t2 == solve_linear(velocity.subs(s.A1 == s.aMax), s.t2));
  } else {
    c.definitions.push_back(solve_pure_quadratic(velocity, s.A1, 1));
  }
  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(t[k].subs(ramp).subs(known).subs(known));
  }
  std::array<ex, 7> kt = {numeric(1, 2), acc0 ? ex(numeric(1, 3)) : ex(0), 0, 0, 0, 0, 0};
  c.known = known_profile(c, kt, acc0, false, false, 0, s.A1, s.A5);
  c.known->A5 = 0;
  return c;
}

}  // namespace

std::vector<CaseDerivation> derive_free_step1(const Symbols& s) {
  std::vector<CaseDerivation> cases;
  // Free a: the eight reached-limit cases of UDDU without its last ramp.
  for (bool acc0 : {true, false}) {
    for (bool acc1 : {true, false}) cases.push_back(plateau_case(s, Free::A, acc0, acc1));
  }
  for (bool acc0 : {true, false}) {
    for (bool acc1 : {true, false}) cases.push_back(ramp_case(s, Free::A, acc0, acc1));
  }
  cases.push_back(ramp_case(s, Free::A, false, false, true));
  // Free v, and free v and a: the second acceleration level is af (or none): no ACC1.
  for (Free f : {Free::V, Free::VA}) {
    for (bool acc0 : {true, false}) cases.push_back(plateau_case(s, f, acc0, false));
    for (bool acc0 : {true, false}) cases.push_back(ramp_case(s, f, acc0, false));
  }
  for (bool acc0 : {true, false}) cases.push_back(velocity_case(s, acc0));
  return cases;
}

}  // namespace otgen::derive
