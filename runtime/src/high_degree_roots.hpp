// Real roots of degree-5 and -6 polynomials (the fixed-duration cases) in a finite interval:
// the interval is split at the roots of the derivative (found one degree lower), and each
// monotone piece with a sign change is solved by safeguarded Newton; a critical point where
// the polynomial is within rounding of zero is a touching root.
#pragma once

namespace otgen::detail {

// 1 <= degree <= 6 (up to 4 it is low_degree_roots), lo <= hi finite; else returns 0.
int high_degree_roots(const double* coefficients, int degree, double lo, double hi,
                      double* roots) noexcept;

}  // namespace otgen::detail
