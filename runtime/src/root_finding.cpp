#include "root_finding.hpp"

#include <algorithm>
#include <cmath>

#include "quartic.hpp"
#include "root_exclusion.hpp"
#include "tolerances.hpp"
#include "touching_roots.hpp"

namespace otgen::detail {

namespace {

// The crossing roots in [lo, hi]: the same path per degree for every caller.
int crossing_roots(const double* c, int degree, double lo, double hi, double* roots) noexcept {
  if (certainly_no_root(c, degree, lo, hi)) return 0;
  if (degree == 4) return quartic_roots_in_interval(c, lo, hi, roots);
  if (degree == 2) return quadratic_roots_in_interval(c, lo, hi, roots);
  return real_roots_in_interval(c, degree, lo, hi, roots);
}

}  // namespace

int roots_in_interval(const double* c, int degree, double lo, double hi, RootKind kind,
                      IntervalEnds ends, double* roots) noexcept {
  int n = 0;
  if (ends == IntervalEnds::Widened) {
    const double margin =
        tolerance::kRootIntervalMargin * std::max({1.0, std::abs(lo), std::abs(hi)});
    if (kind == RootKind::Crossing) n = roots_at_ends(c, degree, lo, hi, roots);
    lo -= margin;
    hi += margin;
  }
  if (kind == RootKind::Touching) return n + touching_roots(c, degree, lo, hi, roots + n);
  return n + crossing_roots(c, degree, lo, hi, roots + n);
}

}  // namespace otgen::detail
