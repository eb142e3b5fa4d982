// The one entry point of root finding for the case polynomials, shared by Step 1 (axis.cpp)
// and Step 2 (fixed_duration.cpp). It chooses the path by degree, the same for both steps:
//   crossing roots: certainly_no_root first (most cases of a problem have none), then the
//     closed forms for degrees 2 and 4 (quartic.cpp) and the isolating finders otherwise
//     (otgen::real_roots_in_interval);
//   touching roots: the critical points within rounding of zero (touching_roots.hpp).
#pragma once

#include <cstdint>

#include "otgen/roots.hpp"

namespace otgen::detail {

// Which roots a search wants.
enum class RootKind : std::uint8_t {
  Crossing,  // the polynomial's real roots
  Touching,  // double roots that the coefficients' rounding may have lifted off the axis
};

// How the interval [lo, hi] is taken.
enum class IntervalEnds : std::uint8_t {
  // As given (Step 2).
  Exact,
  // Widened by tolerance::kRootIntervalMargin, so that a root on an end (a profile on a case
  // boundary) survives the rounding of the bounds; for crossing roots the ends themselves
  // come first where |p| there is within tolerance::kRootAtEnd (a multiple root, which the
  // finders may split off the axis). Step 1, where every remainder of a replanned profile
  // sits on a case boundary.
  Widened,
};

// Room for every root roots_in_interval reports: the finders' and the two ends.
inline constexpr int kMaxRoots = kMaxPolynomialDegree + 2;

// Roots of the polynomial (coefficients[k] multiplies u^k, 1 <= degree <= kMaxPolynomialDegree)
// in [lo, hi], written to roots (capacity kMaxRoots): the ends (if any) first, then the
// finder's in ascending order. Returns their count. No allocation, no exceptions.
int roots_in_interval(const double* coefficients, int degree, double lo, double hi, RootKind kind,
                      IntervalEnds ends, double* roots) noexcept;

}  // namespace otgen::detail
