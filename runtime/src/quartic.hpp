// Fast paths for the quadratics and quartics of the generated cases: Ferrari's closed form, each
// real root polished by Newton on the original polynomial. Where the closed form is unreliable (a
// near-double root, a negligible leading coefficient, a root that does not polish to
// rounding level) it defers to the isolating finder, low_degree_roots.
#pragma once

namespace otgen::detail {

// Same contract as otgen::real_roots_in_interval for degree 2 (closed form; the isolating
// finder takes near-double roots and negligible leading coefficients).
int quadratic_roots_in_interval(const double* coefficients, double lo, double hi,
                                double* roots) noexcept;

// Same contract as otgen::real_roots_in_interval for degree 4.
int quartic_roots_in_interval(const double* coefficients, double lo, double hi,
                              double* roots) noexcept;

}  // namespace otgen::detail
