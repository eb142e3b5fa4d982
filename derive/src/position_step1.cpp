// Step 1 (time-optimal) cases of the position interface.
//
// Two families of profiles share one template each:
// - with a velocity plateau (VEL reached): phase 3 ends at zero acceleration, phase 4
//   cruises at V3; the acceleration levels are A1 (phase 2) and A5 (phase 6);
// - without (t4 = t5 = 0): phase 3 ramps straight from A1 to A5, which phase 6 holds.
// Each case fixes the reached levels at their limits, sets the other plateaus to zero
// duration, and GiNaC eliminates everything down to explicit durations or one polynomial.
#include <functional>
#include <stdexcept>

#include "derive/case_derivation.hpp"
#include "derive/phase_integration.hpp"
#include "derive/solve.hpp"

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;

namespace {

struct ReachedSpec {
  const char* name;
  bool acc0, vel, acc1;
};

// In the runtime's case-index order (see runtime/include/otgen/types.hpp ReachedLimits).
constexpr ReachedSpec kReachedLimits[] = {
    {"ACC0_ACC1_VEL", true, true, true}, {"ACC0_ACC1", true, false, true},
    {"ACC1_VEL", false, true, true},     {"ACC0_VEL", true, true, false},
    {"VEL", false, true, false},         {"ACC1", false, false, true},
    {"ACC0", true, false, false},        {"NONE", false, false, false},
};

// The acceleration limit that the second plateau (phase 6) reaches: the limit its ramp
// drives toward (phase 5 with a velocity plateau, phase 3 without).
ex second_plateau_limit(const Symbols& s, const std::array<int, 7>& jerk, bool vel_family) {
  const int ramp = vel_family ? jerk[4] : jerk[2];
  return ramp > 0 ? ex(s.aMax) : ex(s.aMin);
}

CaseDerivation derive_velocity_family(const Symbols& s, const ReachedSpec& spec, bool udud) {
  CaseDerivation c;
  c.signs = udud ? "UDUD" : "UDDU";
  c.limits = spec.name;
  c.jerk_signs = control_jerk_signs(udud);
  const std::array<ex, 7> t = {s.t1, s.t2, s.t3, s.t4, s.t5, s.t6, s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);

  // Ramps: the acceleration conditions are linear in t1, t3, t5, t7.
  const ex ramps = GiNaC::lsolve(
      lst{states[0].a == s.A1, states[2].a == 0, states[4].a == s.A5, states[6].a == s.af},
      lst{s.t1, s.t3, s.t5, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  const ex cruise_velocity = sub(states[2].v).subs(s.V3 == s.vMax) - s.vMax;
  const ex final_velocity = sub(states[6].v) - s.vf;

  // First half: a plateau at aMax gives t2 from the cruise velocity; without one
  // (t2 = 0) the same condition fixes the peak A1 >= 0 that phase 3 brings down to zero.
  lst known{s.V3 == s.vMax};
  if (spec.acc0) {
    known.append(s.A1 == s.aMax);
    known.append(s.t2 == solve_linear(cruise_velocity.subs(s.A1 == s.aMax), s.t2));
  } else {
    known.append(s.t2 == 0);
    c.definitions.push_back(
        solve_pure_quadratic(cruise_velocity.subs(s.t2 == 0), s.A1, -c.jerk_signs[2]));
  }
  // Second half, the same with t6, the final velocity and the peak A5 of phase 5.
  const ex second_half = GiNaC::normal(final_velocity.subs(known));
  if (spec.acc1) {
    const ex limit = second_plateau_limit(s, c.jerk_signs, true);
    known.append(s.A5 == limit);
    known.append(s.t6 == solve_linear(second_half.subs(s.A5 == limit), s.t6));
  } else {
    known.append(s.t6 == 0);
    c.definitions.push_back(
        solve_pure_quadratic(second_half.subs(s.t6 == 0), s.A5, c.jerk_signs[4]));
  }
  // The cruise duration from the position; it divides only by vMax.
  auto resolve = [&](const ex& e) { return GiNaC::normal(e.subs(known).subs(known)); };
  known.append(s.t4 == solve_linear(resolve(sub(states[6].p)) - s.dp, s.t4));
  for (std::size_t k = 0; k < 7; ++k) c.durations[k] = resolve(sub(t[k]));
  return c;
}

CaseDerivation derive_ramp_family(const Symbols& s, const ReachedSpec& spec, bool udud) {
  CaseDerivation c;
  c.signs = udud ? "UDUD" : "UDDU";
  c.limits = spec.name;
  c.jerk_signs = control_jerk_signs(udud);
  const ex t2 = spec.acc0 ? ex(s.t2) : ex(0);
  const ex t6 = spec.acc1 ? ex(s.t6) : ex(0);
  const std::array<ex, 7> t = {s.t1, t2, s.t3, 0, 0, t6, s.t7};
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);

  const ex ramps = GiNaC::lsolve(lst{states[0].a == s.A1, states[2].a == s.A5, states[6].a == s.af},
                                 lst{s.t1, s.t3, s.t7});
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(ramps)); };
  ex velocity = sub(states[6].v) - s.vf;
  ex position = sub(states[6].p) - s.dp;

  lst levels;
  if (spec.acc0) levels.append(s.A1 == s.aMax);
  if (spec.acc1) levels.append(s.A5 == second_plateau_limit(s, c.jerk_signs, false));
  velocity = GiNaC::normal(velocity.subs(levels));
  position = GiNaC::normal(position.subs(levels));

  lst back;  // back-substitution of everything in terms of u
  if (spec.acc0 && spec.acc1) {
    c.unknown = "t2 (duration of the first acceleration plateau)";
    c.root_phase = 1;
    back = lst{s.t6 == solve_linear(velocity, s.t6)};
    back.append(s.t2 == s.u);
  } else if (spec.acc0) {
    c.unknown = "A5 (acceleration of the second plateau)";
    c.root_phase = 6;
    back = lst{s.A5 == s.u};
    back.append(s.t2 == solve_linear(velocity, s.t2).subs(s.A5 == s.u));
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
  } else if (spec.acc1) {
    c.unknown = "A1 (peak acceleration of phase 1)";
    c.root_phase = 0;
    back = lst{s.A1 == s.u};
    back.append(s.t6 == solve_linear(velocity, s.t6).subs(s.A1 == s.u));
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
  } else if (!velocity.has(s.A5)) {
    // UDUD: both ramps after the peak point down, so the velocity fixes the peak alone.
    c.unknown = "A5 (acceleration after phase 3)";
    c.root_phase = 6;
    c.definitions.push_back(solve_pure_quadratic(velocity, s.A1, 1));
    back = lst{s.A5 == s.u};
    c.lower_bounds.push_back(s.aMin);
    c.upper_bounds.push_back(s.aMax);
  } else {
    // With both plateaus gone the velocity condition is A1^2 - A5^2 = const: in the
    // swing u = A1 - A5 (= t3) and w = A1 + A5 it is linear in w.
    c.unknown = "t3 = A1 - A5 (acceleration swing of phase 3)";
    c.root_phase = 2;
    const GiNaC::symbol w("w");
    const lst swing{s.A1 == (s.u + w) / 2, s.A5 == (w - s.u) / 2};
    const ex w_of_u = solve_linear(GiNaC::normal(velocity.subs(swing)), w);
    back =
        lst{s.A1 == ((s.u + w) / 2).subs(w == w_of_u), s.A5 == ((w - s.u) / 2).subs(w == w_of_u)};
    c.upper_bounds.push_back(s.aMax - s.aMin);
  }

  for (std::size_t k = 0; k < 7; ++k) {
    c.durations[k] = GiNaC::normal(sub(t[k]).subs(levels).subs(back).subs(back));
  }
  const ex residual = GiNaC::normal(position.subs(back).subs(back));
  if (!residual.has(s.u)) {
    // Two consecutive ramps of the same sign: where they meet is free and the position
    // no longer depends on it. Pin it so that the last ramp vanishes; the candidate then
    // holds only where the inputs satisfy the position condition (validation decides).
    const ex pin = solve_linear(c.durations[6], s.u);
    for (ex& d : c.durations) d = GiNaC::normal(d.subs(s.u == pin));
    c.unknown.clear();
    c.root_phase = -1;
    c.last_ramp_pinned = true;
    c.lower_bounds.clear();
    c.upper_bounds.clear();
    return c;
  }
  c.coefficients = polynomial_coefficients(residual, s.u, s.inputs());
  add_linear_duration_bounds(c, s.u);
  add_input_conditions(c, s);
  return c;
}

// A lone phase of the UDDU template, every other phase of zero duration: the remainder of a
// profile replanned inside its last phase (a sub-cycle remainder). Its duration comes from one
// end condition alone (`end_condition` of the end state, zero when met); the others hold only
// where the start lies on that phase, which the validation judges. The phase integrates from
// the start acceleration `a0`; `known_a0` is that of the self-check's exact profile.
CaseDerivation lone_phase_case(const Symbols& s, const char* limits, std::size_t phase,
                               const GiNaC::symbol& duration, const ex& a0,
                               const std::function<ex(const SymbolicState&)>& end_condition,
                               const ex& known_a0) {
  CaseDerivation c;
  c.signs = "UDDU";
  c.limits = limits;
  c.jerk_signs = control_jerk_signs(false);
  std::array<ex, 7> t{};
  t.fill(0);
  t[phase] = duration;
  const auto states = integrate_profile({0, s.v0, a0}, t, c.jerk_signs);
  c.durations = t;
  c.durations[phase] = solve_linear(end_condition(states[6]), duration);
  std::array<ex, 7> known_t{};
  known_t.fill(0);
  known_t[phase] = GiNaC::numeric(1, 2);
  c.known = CaseDerivation::KnownProfile{known_t, GiNaC::numeric(1, 3), known_a0, 1, -1, 0};
  return c;
}

// Two final ramps of opposite jerk, phases 1 and 3 of the UDDU template (up then down; the
// DOWN direction gives down then up), every other phase of zero duration: the remainder of a
// profile replanned inside the ramp before its last one. The acceleration ties t3 to t1 and the
// position, linear in the velocities, fixes t1 (a cubic); the validation checks the velocity.
// The templates reach the pair only through polynomials that square the velocities, whose
// rounding swamps it where the velocity is far above the acceleration's scale (1e6
// normalized). (The pair from the velocity instead is the pinned UDUD NONE template.)
CaseDerivation ramp_pair_case(const Symbols& s) {
  CaseDerivation c;
  c.signs = "UDDU";
  c.limits = "PAIR_FROM_P";
  c.jerk_signs = control_jerk_signs(false);
  std::array<ex, 7> t{};
  t.fill(0);
  t[0] = s.u;
  t[2] = s.t3;
  t[2] = solve_linear(integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs)[6].a - s.af, s.t3);
  c.durations = t;
  const auto states = integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs);
  // Exact: t1 = 1/2 from a0 = 1/4 up to 3/4, t3 = 3/4 down to af = 0.
  std::array<ex, 7> known_t{};
  known_t.fill(0);
  known_t[0] = GiNaC::numeric(1, 2);
  known_t[2] = GiNaC::numeric(3, 4);
  c.known = CaseDerivation::KnownProfile{known_t, GiNaC::numeric(1, 3), GiNaC::numeric(1, 4), 1,
                                         -1,      GiNaC::numeric(1, 2)};
  c.unknown = "t1 (duration of the first ramp)";
  c.root_phase = 0;
  c.coefficients = polynomial_coefficients(GiNaC::expand(states[6].p - s.dp), s.u, s.inputs());
  add_linear_duration_bounds(c, s.u);
  c.upper_bounds.push_back(s.aMax - s.a0);  // the peak a0 + t1 within its limit
  return c;
}

// A hold at the start's acceleration, then a ramp onto the target acceleration: phases 6 and 7
// of the UDDU template (the ramp up; the DOWN direction gives the ramp down), every other phase
// of zero duration: the remainder of a profile replanned inside the hold before its last ramp
// (a synchronized profile holds a free level there; a time-optimal one a limit). The
// acceleration gives t7 and the velocity, linear in t6, gives t6; the validation checks the
// position. The templates reach it only with a limit held (and there at a multiple root, where
// several durations vanish at once), never at a free level.
CaseDerivation hold_ramp_case(const Symbols& s) {
  CaseDerivation c;
  c.signs = "UDDU";
  c.limits = "HOLD_RAMP";
  c.jerk_signs = control_jerk_signs(false);
  std::array<ex, 7> t{};
  t.fill(0);
  t[5] = s.t6;
  t[6] = s.t7;
  t[6] = solve_linear(integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs)[6].a - s.af, s.t7);
  t[5] = solve_linear(integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs)[6].v - s.vf, s.t6);
  for (ex& d : t) d = GiNaC::normal(d);
  c.durations = t;
  // Exact: a hold of 1/2 at a0 = 1/4, then a ramp of 1/2 up to af = 3/4.
  std::array<ex, 7> known_t{};
  known_t.fill(0);
  known_t[5] = GiNaC::numeric(1, 2);
  known_t[6] = GiNaC::numeric(1, 2);
  c.known =
      CaseDerivation::KnownProfile{known_t, GiNaC::numeric(1, 3), GiNaC::numeric(1, 4), 1, -1, 0};
  return c;
}

// A ramp onto the acceleration limit, a hold there, then a ramp onto the target acceleration:
// phases 1 to 3 of the UDDU template (up to aMax; the DOWN direction gives down to aMin), every
// other phase of zero duration: the remainder of a profile replanned inside its ramp onto a
// held limit before its last ramp. The accelerations give t1 and t3 and the velocity, linear in
// t2, gives t2; the validation checks the position. The ACC0 template has it where t5 and t7
// vanish together, a multiple root that rounding moves (a slower profile with a short pulse).
CaseDerivation ramp_hold_ramp_case(const Symbols& s) {
  CaseDerivation c;
  c.signs = "UDDU";
  c.limits = "RAMP_HOLD_RAMP";
  c.jerk_signs = control_jerk_signs(false);
  std::array<ex, 7> t{};
  t.fill(0);
  t[0] = s.aMax - s.a0;
  t[1] = s.t2;
  t[2] = s.aMax - s.af;
  t[1] = solve_linear(integrate_profile({0, s.v0, s.a0}, t, c.jerk_signs)[6].v - s.vf, s.t2);
  for (ex& d : t) d = GiNaC::normal(d);
  c.durations = t;
  // Exact: from a0 = 1/4 a ramp of 1/2 up to aMax = 3/4, a hold of 1/2, a ramp of 1/2 down
  // to af = 1/4.
  std::array<ex, 7> known_t{};
  known_t.fill(0);
  known_t[0] = GiNaC::numeric(1, 2);
  known_t[1] = GiNaC::numeric(1, 2);
  known_t[2] = GiNaC::numeric(1, 2);
  c.known = CaseDerivation::KnownProfile{
      known_t, GiNaC::numeric(1, 3), GiNaC::numeric(1, 4), GiNaC::numeric(3, 4), -1, 0};
  return c;
}

// The lone final phases. The templates above reach them only where they are ill-conditioned
// or as the limit of vanishing ramps: UDDU NONE at its singular point (zero swing), UDUD NONE
// through a peak acceleration that is the square root of a difference of nearly equal
// velocities (a velocity's rounding of 1e-16 becomes 1e-8 there).
// - RAMP: a ramp onto the target acceleration (a remainder inside its last ramp);
// - HOLD: a hold at the start's acceleration, from the velocity (inside a final hold, as
//   synchronized profiles end at a free level);
// - CRUISE: a cruise at the start's velocity, from the position (inside a final cruise: a
//   target met at its velocity, on a limit or not);
// - PAIR_FROM_P: two ramps, t1 from the position (ramp_pair_case);
// - HOLD_RAMP: a hold, then a ramp (hold_ramp_case);
// - RAMP_HOLD_RAMP: a ramp onto the acceleration limit, a hold there, a ramp
//   (ramp_hold_ramp_case).
std::vector<CaseDerivation> derive_lone_final_phases(const Symbols& s) {
  using GiNaC::numeric;
  return {
      lone_phase_case(
          s, "RAMP", 6, s.t7, s.a0, [&](const SymbolicState& e) { return e.a - s.af; },
          numeric(-1, 4)),
      lone_phase_case(
          s, "HOLD", 1, s.t2, s.a0, [&](const SymbolicState& e) { return e.v - s.vf; },
          numeric(1, 4)),
      lone_phase_case(
          s, "CRUISE", 3, s.t4, 0, [&](const SymbolicState& e) { return e.p - s.dp; }, 0),
      ramp_pair_case(s),
      hold_ramp_case(s),
      ramp_hold_ramp_case(s),
  };
}

}  // namespace

std::vector<CaseDerivation> derive_position_step1(const Symbols& s) {
  std::vector<CaseDerivation> cases;
  for (bool udud : {false, true}) {
    for (const ReachedSpec& spec : kReachedLimits) {
      cases.push_back(spec.vel ? derive_velocity_family(s, spec, udud)
                               : derive_ramp_family(s, spec, udud));
    }
  }
  for (auto& c : derive_lone_final_phases(s)) cases.push_back(c);
  // Which explicit cases leave the position to the validation: their end position, integrated
  // from their durations, is not the target's identically (a square root's square is its
  // argument).
  for (CaseDerivation& c : cases) {
    if (c.has_polynomial()) continue;
    const auto states = integrate_profile({0, s.v0, s.a0}, c.durations, c.jerk_signs);
    GiNaC::ex miss = GiNaC::expand(GiNaC::numer(GiNaC::normal(states[6].p - s.dp)));
    for (const Definition& d : c.definitions) {
      if (d.is_sqrt) {
        miss = GiNaC::expand(
            miss.subs(GiNaC::pow(d.name, 2) == d.value, GiNaC::subs_options::algebraic));
      }
    }
    c.position_checked = !GiNaC::normal(miss).is_zero();
  }
  return cases;
}

}  // namespace otgen::derive
