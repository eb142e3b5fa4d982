// Real roots of univariate polynomials of degree <= 4 inside an interval.
// Closed form for degree <= 2; for degree 3 and 4 the interval is split at the real roots
// of the derivative (found recursively), and each monotone piece with a sign change is
// solved by safeguarded Newton / bisection. Touching roots (double roots) are accepted
// where |p| at a critical point is within rounding of zero.
#pragma once

#include <cstddef>

namespace otgen {

constexpr int kMaxPolynomialDegree = 4;

// coefficients[k] multiplies x^k (ascending order), degree <= kMaxPolynomialDegree.
// Leading coefficients that are zero (or negligible against the others) lower the degree.
// Writes the distinct real roots in [lo, hi] in ascending order to roots (capacity
// kMaxPolynomialDegree) and returns their count. Infinite bounds are allowed.
// No allocation, no exceptions.
int real_roots_in_interval(const double* coefficients, int degree, double lo, double hi,
                           double* roots) noexcept;

}  // namespace otgen
