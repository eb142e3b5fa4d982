// What the derivation of one case yields: explicit durations, or a univariate polynomial
// in one unknown plus back-substitution for the durations.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "derive/symbols.hpp"

namespace otgen::derive {

// A named intermediate, evaluated in order before the durations:
// name = value, or name = sign * sqrt(value) when is_sqrt.
struct Definition {
  GiNaC::ex name;  // the symbol (held as ex: copying a realsymbol by value slices it)
  GiNaC::ex value;
  bool is_sqrt = false;
  int sign = 1;
};

struct CaseDerivation {
  std::string family = "position_step1";  // also "velocity_step1", "position_brake"
  std::string signs;   // "UDDU", "UDUD"; "UD" for the velocity interface; "" for brakes
  std::string limits;  // "ACC0_ACC1_VEL" ... "NONE"; for brakes what the brake reaches
  // The target components a free-target case leaves open ("a", "v", "v, a"); "" otherwise.
  std::string free;
  int step = 1;
  std::array<int, 7> jerk_signs{};  // jerk of each phase in units of jMax (UP direction)
  // Enumerated Step-2 shapes: per phase '.' (no duration), 'R' (ramp), or the level of a
  // hold: 'F' (free), 'L' (at the limit its ramp heads for), 'Z' (zero). The runtime refines
  // a candidate on the shape's own equations with it. Empty for other cases.
  std::string shape;

  // Polynomial cases: coefficients[k] multiplies u^k; the roots of interest lie in
  // [max(lower_bounds), min(upper_bounds)].
  std::vector<GiNaC::ex> coefficients;
  std::vector<GiNaC::ex> lower_bounds, upper_bounds;
  // Necessary conditions on the inputs alone (Step-1 polynomial cases; add_input_conditions):
  // wherever the case has a valid candidate, one of the values of each condition is >= 0.
  // Velocities (weight 2 in normalized time).
  std::vector<std::vector<GiNaC::ex>> input_conditions;
  std::string unknown;  // what u stands for, e.g. "A5 (acceleration of phase 6)"
  int root_phase = -1;  // switching time (0-based) the polynomial solves for; -1: a level

  // Degenerate template (two ramps of one sign in a row): their meeting point was pinned
  // so that the last ramp has zero duration.
  bool last_ramp_pinned = false;

  // Explicit Step-1 cases whose durations leave the end position open (they follow from the
  // other end conditions; the pinned templates, the lone final ramp and hold, the hold and ramp,
  // the ramp, hold and ramp): the validation checks it, and a candidate far from the target is
  // none. False where the position is one of the case's equations.
  bool position_checked = false;

  std::vector<Definition> definitions;
  std::array<GiNaC::ex, 7> durations;  // in the inputs, the definitions and u

  // A profile of the case's own shape with exact durations and the root u it has, for the
  // self-check. Cases enumerated from a shape description carry one; the others get theirs
  // from the self-check's reading of their reached limits.
  struct KnownProfile {
    std::array<GiNaC::ex, 7> t;
    GiNaC::ex v0, a0, aMax, aMin, u;
    GiNaC::ex vMax = 50;  // the cruise level of a case that reaches vMax
    GiNaC::ex A5 = 0;     // the second acceleration level (what a definition of A5 gives)
  };
  std::optional<KnownProfile> known;

  bool has_polynomial() const { return !coefficients.empty(); }
  int degree() const { return has_polynomial() ? static_cast<int>(coefficients.size()) - 1 : 0; }
  int candidates() const { return has_polynomial() ? degree() : 1; }
  std::string solver_name() const;  // e.g. position_step1_uddu_acc0_vel
  std::string title() const {
    return (free.empty() ? "" : "free " + free + ": ") + (signs.empty() ? "brake" : signs) + " " +
           limits;
  }
};

// Jerk of each phase in units of jMax for the control-sign pattern (UP direction).
inline std::array<int, 7> control_jerk_signs(bool udud) {
  if (udud) return {1, 0, -1, 0, 1, 0, -1};
  return {1, 0, -1, 0, -1, 0, 1};
}

// A position case of the given family, control signs and reached limits, without results.
CaseDerivation position_case(const std::string& family, int step, bool udud,
                             const std::string& limits);

// All Step-1 (time-optimal) cases of the position interface: both control-sign patterns
// times the eight reached-limit cases, then the lone final ramp, hold and cruise and the final ramp
// pairs, in the runtime's case-index order.
std::vector<CaseDerivation> derive_position_step1(const Symbols& s);

// Step-1 cases of the velocity interface (target v and a only): one ramp up, an optional
// plateau, one ramp down (UD; the runtime mirrors it for DU).
std::vector<CaseDerivation> derive_velocity_step1(const Symbols& s);

// The brake pre-trajectory's pieces for a start outside the limits (UP form: the state is
// too fast or accelerating too much; the runtime mirrors the other side). Each is a ramp
// with jerk -jMax (t1) and possibly a hold (t2).
std::vector<CaseDerivation> derive_position_brake(const Symbols& s);

// Step 2 (fixed duration tf) of the position interface: every square shape of the 7-phase
// template (active phases x hold levels: free, at a limit, zero for the cruise), the ones
// with a reached-limit name first.
std::vector<CaseDerivation> derive_position_step2(const Symbols& s);

// Step 2 of the velocity interface (target v and a only): every square shape of the same
// template with the duration and the final velocity as equations.
std::vector<CaseDerivation> derive_velocity_step2(const Symbols& s);

// Step 1 with free target components (position_free_a, position_free_v, position_free_va,
// velocity_free_a): the time-optimal profiles end early, see derive/src/free_step1.cpp.
std::vector<CaseDerivation> derive_free_step1(const Symbols& s);

// Every family, in the order generated/ lists them.
std::vector<CaseDerivation> derive_all(const Symbols& s);

}  // namespace otgen::derive
