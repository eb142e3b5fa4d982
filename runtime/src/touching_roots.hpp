// Roots that rounding of the coefficients may have lifted off the axis.
//
// A case's polynomial can have a double root exactly where the profile sits on a case
// boundary (a ramp of zero duration); its coefficients come out of the generated code with
// rounding errors of the order of their own magnitudes, which can turn that double root into
// a complex pair a few 1e-15 away. The closed forms and the isolating finder see no root. A
// critical point of p where |p| is at the coefficients' rounding level is such a lifted root;
// the search tries them only when it found no valid profile otherwise.
#pragma once

namespace otgen::detail {

// Critical points x of the polynomial (coefficients[k] multiplies x^k) in [lo, hi] with
// |p(x)| within tolerance::kTouchingRoot of the coefficients' size. Returns their count.
int touching_roots(const double* coefficients, int degree, double lo, double hi,
                   double* roots) noexcept;

// The ends lo and hi (when finite) where |p| is within tolerance::kRootAtEnd of the
// coefficients' size: a profile on a case boundary, where a duration that is linear in the
// unknown vanishes, has its root there, often a multiple one (a remainder of a profile, with
// several durations zero at once). Returns their count (at most 2).
int roots_at_ends(const double* coefficients, int degree, double lo, double hi,
                  double* roots) noexcept;

}  // namespace otgen::detail
