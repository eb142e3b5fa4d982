#include "root_exclusion.hpp"

#include <cmath>
#include <limits>

namespace otgen::detail {

namespace {
// Rounding allowance of a computed coefficient, relative to the magnitudes summed into it.
constexpr double kCoefficientRounding = 64 * std::numeric_limits<double>::epsilon();
constexpr int kMax = 5;
// kBernstein[n][i][k] = C(i, k) / C(n, k): Bernstein coefficient i from power coefficient k.
constexpr double kBernstein[kMax][kMax][kMax] = {
    {{1}},
    {{1}, {1, 1}},
    {{1}, {1, 0.5}, {1, 1, 1}},
    {{1}, {1, 1.0 / 3}, {1, 2.0 / 3, 1.0 / 3}, {1, 1, 1, 1}},
    {{1}, {1, 0.25}, {1, 0.5, 1.0 / 6}, {1, 0.75, 0.5, 0.25}, {1, 1, 1, 1, 1}},
};
}  // namespace

bool certainly_no_root(const double* c, int degree, double lo, double hi) noexcept {
  if (degree < 1 || degree >= kMax || !(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    return false;
  }
  // Taylor shift to lo (synthetic division), tracking magnitudes for the rounding bound.
  double r[kMax], m[kMax];
  for (int k = 0; k <= degree; ++k) {
    r[k] = c[k];
    m[k] = std::abs(c[k]);
  }
  const double alo = std::abs(lo);
  for (int i = 0; i < degree; ++i) {
    for (int k = degree - 1; k >= i; --k) {
      r[k] += lo * r[k + 1];
      m[k] += alo * m[k + 1];
    }
  }
  // Scale to [0, 1] (x = lo + (hi - lo) z) and take the Bernstein coefficients.
  const double width = hi - lo;
  double w = width;
  for (int k = 1; k <= degree; ++k, w *= width) {
    r[k] *= w;
    m[k] *= w;
  }
  const auto& factor = kBernstein[degree];
  bool positive = r[0] > 0.0;
  if (std::abs(r[0]) <= kCoefficientRounding * m[0]) return false;
  for (int i = 1; i <= degree; ++i) {
    double b = 0.0, bm = 0.0;
    for (int k = 0; k <= i; ++k) {
      b += factor[i][k] * r[k];
      bm += factor[i][k] * m[k];
    }
    // An uncertain sign or a sign change: there may be a root.
    if (std::abs(b) <= kCoefficientRounding * bm || (b > 0.0) != positive) return false;
  }
  return true;
}

}  // namespace otgen::detail
