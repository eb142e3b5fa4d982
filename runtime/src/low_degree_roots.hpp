// The isolating root finder for degrees 0 to 4 (low_degree_roots.cpp): the interval is split
// at the critical points and each monotone piece with a sign change is solved; split points
// within rounding of zero are touching roots. Every other finder defers to it.
#pragma once

namespace otgen::detail {

// The contract of otgen::real_roots_in_interval for 0 <= degree <= 4, with non-null
// coefficients and roots (real_roots_in_interval checks those and dispatches here).
int low_degree_roots(const double* coefficients, int degree, double lo, double hi,
                     double* roots) noexcept;

}  // namespace otgen::detail
