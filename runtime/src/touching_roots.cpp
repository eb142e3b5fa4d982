#include "touching_roots.hpp"

#include <algorithm>
#include <cmath>

#include "otgen/roots.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

namespace {

// |p(x)| relative to the size of its terms at max(1, |x|): near zero the constant term alone
// is no measure of the coefficients' rounding.
// (D: the degree as a constant, so that the loops unroll; -1: the degree given at run time.)
template <int D>
double relative_value(const double* k, int degree, double x) noexcept {
  if constexpr (D >= 0) degree = D;
  const double reach = std::max(1.0, std::abs(x));
  double value = 0.0, size = 0.0, power = 1.0;
  for (int j = degree; j >= 0; --j) value = value * x + k[j];
  for (int j = 0; j <= degree; ++j, power *= reach) size = std::max(size, std::abs(k[j]) * power);
  return size > 0.0 ? std::abs(value) / size : 0.0;
}

double relative_value(const double* k, int degree, double x) noexcept {
  switch (degree) {
    case 2:
      return relative_value<2>(k, degree, x);
    case 3:
      return relative_value<3>(k, degree, x);
    case 4:
      return relative_value<4>(k, degree, x);
    default:
      return relative_value<-1>(k, degree, x);
  }
}

}  // namespace

// Whether |p(x)| is within `tolerance` of the size of its terms at max(1, |x|) (relative_value
// without its quotient, for both ends at once; D as there).
template <int D>
int ends_near_zero(const double* k, int degree, double lo, double hi, double* roots) noexcept {
  if constexpr (D >= 0) degree = D;
  int count = 0;
  const double ends[2] = {lo, hi};
  for (const double x : ends) {
    if (!std::isfinite(x) || (count == 1 && x == roots[0])) continue;
    const double reach = std::max(1.0, std::abs(x));
    double value = 0.0, size = 0.0, power = 1.0;
    for (int j = degree; j >= 0; --j) value = value * x + k[j];
    for (int j = 0; j <= degree; ++j, power *= reach) size = std::max(size, std::abs(k[j]) * power);
    if (std::abs(value) <= tolerance::kRootAtEnd * size || size == 0.0) roots[count++] = x;
  }
  return count;
}

int roots_at_ends(const double* k, int degree, double lo, double hi, double* roots) noexcept {
  switch (degree) {
    case 2:
      return ends_near_zero<2>(k, degree, lo, hi, roots);
    case 3:
      return ends_near_zero<3>(k, degree, lo, hi, roots);
    case 4:
      return ends_near_zero<4>(k, degree, lo, hi, roots);
    default:
      return ends_near_zero<-1>(k, degree, lo, hi, roots);
  }
}

int touching_roots(const double* k, int degree, double lo, double hi, double* roots) noexcept {
  if (degree < 2 || degree > kMaxPolynomialDegree) return 0;
  double derivative[kMaxPolynomialDegree];
  for (int i = 1; i <= degree; ++i) derivative[i - 1] = i * k[i];
  double critical[kMaxPolynomialDegree];
  const int n = real_roots_in_interval(derivative, degree - 1, lo, hi, critical);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (relative_value(k, degree, critical[i]) <= tolerance::kTouchingRoot) {
      roots[count++] = critical[i];
    }
  }
  return count;
}

}  // namespace otgen::detail
