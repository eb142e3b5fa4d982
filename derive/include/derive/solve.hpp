// Small elimination steps the case derivations are built from.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "derive/case_derivation.hpp"
#include "derive/symbols.hpp"

namespace otgen::derive {

// The x that makes zero_expr vanish; zero_expr must be linear in x (throws otherwise).
GiNaC::ex solve_linear(const GiNaC::ex& zero_expr, const GiNaC::symbol& x);

// For zero_expr = c2 x^2 + c0 (no linear term, checked): the definition x = sign sqrt(-c0/c2).
Definition solve_pure_quadratic(const GiNaC::ex& zero_expr, const GiNaC::symbol& x, int sign);

// Ascending coefficients of the numerator of zero_expr in u, with common factors u^k and
// numeric content removed (a numeric leading coefficient becomes 1). The overall sign is made
// canonical (GiNaC's numer() sign depends on term order): the leading coefficient's first
// term along `order` is positive. Throws above degree 6.
std::vector<GiNaC::ex> polynomial_coefficients(const GiNaC::ex& zero_expr, const GiNaC::symbol& u,
                                               const std::vector<GiNaC::ex>& order);

// Two polynomial equations in x and the unknown, with x eliminated: `polynomial` is free of x
// (their resultant up to factors free of the unknown) and x follows from the remainder of the
// higher-degree equation by the lower one, which is linear in x: x = value.
struct Elimination {
  GiNaC::ex polynomial;
  GiNaC::ex value;
};
// p and q vanish together; the lower of their degrees in x must be 1 or 2 (throws otherwise).
Elimination eliminate(const GiNaC::ex& p, const GiNaC::ex& q, const GiNaC::symbol& x);

// Every duration that is linear in u with a numeric slope bounds u (durations are >= 0).
void add_linear_duration_bounds(CaseDerivation& c, const GiNaC::symbol& u);

// The case's input conditions (CaseDerivation::input_conditions): of each duration, and each
// acceleration level's margin to the limit its ramp heads for, that is a polynomial of degree 1
// or 2 in u over a positive denominator (c u with the interval at u >= 0, c aMax or -c aMin;
// 0 < |c| <= 4), the largest value over u: a downward parabola's at its vertex, otherwise at the
// ends of an interval of accelerations that contains the case's. Throws where one is not a
// velocity (weight 2).
void add_input_conditions(CaseDerivation& c, const Symbols& s);

}  // namespace otgen::derive
