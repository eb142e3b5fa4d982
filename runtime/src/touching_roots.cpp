#include "touching_roots.hpp"

#include <algorithm>
#include <cmath>

#include "otgen/roots.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

int touching_roots(const double* k, int degree, double lo, double hi, double* roots) noexcept {
  if (degree < 2 || degree > kMaxPolynomialDegree) return 0;
  double derivative[kMaxPolynomialDegree];
  for (int i = 1; i <= degree; ++i) derivative[i - 1] = i * k[i];
  double critical[kMaxPolynomialDegree];
  const int n = real_roots_in_interval(derivative, degree - 1, lo, hi, critical);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const double x = critical[i];
    // The coefficients' rounding, relative to the largest term at max(1, |x|): near zero
    // the constant term alone is no measure of it.
    const double reach = std::max(1.0, std::abs(x));
    double value = 0.0, size = 0.0, power = 1.0;
    for (int j = degree; j >= 0; --j) value = value * x + k[j];
    for (int j = 0; j <= degree; ++j, power *= reach) size = std::max(size, std::abs(k[j]) * power);
    if (std::abs(value) <= tolerance::kTouchingRoot * size) {
      roots[count++] = x;
    }
  }
  return count;
}

}  // namespace otgen::detail
