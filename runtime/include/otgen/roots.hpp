// Real roots of univariate polynomials of degree <= 6 inside an interval (degrees 5 and 6,
// from the fixed-duration cases, need a finite interval).
// Closed form for degree <= 2; for degree 3 and 4 the interval is split at the real roots
// of the derivative (found recursively), and each monotone piece with a sign change is
// solved by safeguarded Newton / bisection. Touching roots (double roots) are accepted
// where |p| at a critical point is within rounding of zero.
#pragma once

#include <cstddef>

namespace otgen {

constexpr int kMaxPolynomialDegree = 6;  // 5 and 6: finite intervals only

// coefficients[k] multiplies x^k (ascending order), degree <= kMaxPolynomialDegree.
// Leading coefficients that are zero (or negligible against the others) lower the degree.
// Writes the distinct real roots in [lo, hi] in ascending order to roots (capacity
// kMaxPolynomialDegree) and returns their count. Infinite bounds are allowed.
// No allocation, no exceptions.
//
// Details (runtime/src/tolerances.hpp has the named tolerances):
//  - "Within rounding of zero" means |p(x)| <= 8 eps sum_k |c_k| |x|^k. A split point (an
//    interval end or a critical point of p) within rounding is a root: an end always (so a
//    root just outside [lo, hi] may be reported as the end), a critical point when no sign
//    change next to it already gives the root (touching / double roots).
//  - Two simple roots closer than the rounding width are reported as two roots if the
//    computed p changes sign between them, otherwise as one touching root; a multiple root
//    may likewise come out as a few roots within its rounding width. Reported roots are at
//    least a few ulps apart.
//  - Degree drop: on a finite interval, a leading term at most 8 eps times a lower term
//    everywhere on [lo, hi] is dropped. With an infinite bound, a leading term is dropped
//    when the roots it adds would be ~5e14 times farther out than both the other roots and
//    1 (nondimensional units), i.e. numerically at infinity.
//  - Accuracy: roots are found to about their condition number times eps (the limit set by
//    evaluating p in double), a few ulps for well-separated roots.
//  - Returns 0 for the zero polynomial, a constant, lo > hi, NaN bounds, degree outside
//    [0, kMaxPolynomialDegree], null pointers or non-finite coefficients.
int real_roots_in_interval(const double* coefficients, int degree, double lo, double hi,
                           double* roots) noexcept;

}  // namespace otgen
