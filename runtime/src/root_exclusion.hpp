// A cheap test that a polynomial has no root in a finite interval, run before the root
// finder: most cases of a problem have none, and the test costs a fraction of a search.
//
// The polynomial is rewritten on [lo, hi] in the Bernstein basis; the number of sign changes
// of its Bernstein coefficients bounds the number of roots inside (Descartes' rule for the
// interval). A coefficient within rounding of zero counts as either sign, so the test only
// ever answers "no root" when that is certain up to the coefficients' own rounding.
#pragma once

namespace otgen::detail {

// coefficients[k] multiplies x^k, degree <= 4, lo < hi finite.
bool certainly_no_root(const double* coefficients, int degree, double lo, double hi) noexcept;

}  // namespace otgen::detail
