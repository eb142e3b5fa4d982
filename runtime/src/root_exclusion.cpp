#include "root_exclusion.hpp"

#include <cmath>

#include "tolerances.hpp"

namespace otgen::detail {

namespace {
constexpr int kMax = 5;  // degree <= 4
// kBernstein[n][i][k] = C(i, k) / C(n, k): Bernstein coefficient i from power coefficient k.
constexpr double kBernstein[kMax][kMax][kMax] = {
    {{1}},
    {{1}, {1, 1}},
    {{1}, {1, 0.5}, {1, 1, 1}},
    {{1}, {1, 1.0 / 3}, {1, 2.0 / 3, 1.0 / 3}, {1, 1, 1, 1}},
    {{1}, {1, 0.25}, {1, 0.5, 1.0 / 6}, {1, 0.75, 0.5, 0.25}, {1, 1, 1, 1, 1}},
};

// Degree 4, unrolled: the common case (three of the four polynomial cases).
bool certainly_no_root_quartic(const double* c, double lo, double hi) noexcept {
  // Taylor shift to lo (synthetic division), tracking magnitudes for the rounding bound.
  double r0 = c[0], r1 = c[1], r2 = c[2], r3 = c[3];
  const double r4 = c[4];
  const double a = std::abs(lo);
  double m0 = std::abs(r0), m1 = std::abs(r1), m2 = std::abs(r2), m3 = std::abs(r3);
  const double m4 = std::abs(r4);
  r3 += lo * r4, m3 += a * m4;
  r2 += lo * r3, m2 += a * m3;
  r1 += lo * r2, m1 += a * m2;
  r0 += lo * r1, m0 += a * m1;
  r3 += lo * r4, m3 += a * m4;
  r2 += lo * r3, m2 += a * m3;
  r1 += lo * r2, m1 += a * m2;
  r3 += lo * r4, m3 += a * m4;
  r2 += lo * r3, m2 += a * m3;
  r3 += lo * r4, m3 += a * m4;
  // Scale to [0, 1].
  const double w = hi - lo, w2 = w * w, w3 = w2 * w, w4 = w2 * w2;
  r1 *= w, m1 *= w;
  r2 *= w2, m2 *= w2;
  r3 *= w3, m3 *= w3;
  // Bernstein coefficients and bounds of the magnitudes summed into them.
  const double b[5] = {r0, r0 + 0.25 * r1, r0 + 0.5 * r1 + r2 / 6,
                       r0 + 0.75 * r1 + 0.5 * r2 + 0.25 * r3, r0 + r1 + r2 + r3 + r4 * w4};
  const double bm[5] = {m0, m0 + 0.25 * m1, m0 + 0.5 * m1 + m2 / 6,
                        m0 + 0.75 * m1 + 0.5 * m2 + 0.25 * m3, m0 + m1 + m2 + m3 + m4 * w4};
  const bool positive = b[0] > 0.0;
  for (int i = 0; i < 5; ++i) {
    if (std::abs(b[i]) <= tolerance::kBernsteinRounding * bm[i] || (b[i] > 0.0) != positive)
      return false;
  }
  return true;
}

// Any degree below kMax (D: the degree as a constant, so that the loops unroll; -1: the degree
// given at run time), for an interval checked finite and nonempty.
template <int D>
bool certainly_no_root_general(const double* c, int degree, double lo, double hi) noexcept {
  if constexpr (D >= 0) degree = D;
  // Taylor shift to lo (synthetic division), tracking magnitudes for the rounding bound.
  double r[kMax] = {}, m[kMax] = {};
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
  if (std::abs(r[0]) <= tolerance::kBernsteinRounding * m[0]) return false;
  for (int i = 1; i <= degree; ++i) {
    double b = 0.0, bm = 0.0;
    for (int k = 0; k <= i; ++k) {
      b += factor[i][k] * r[k];
      bm += factor[i][k] * m[k];
    }
    // An uncertain sign or a sign change: there may be a root.
    if (std::abs(b) <= tolerance::kBernsteinRounding * bm || (b > 0.0) != positive) return false;
  }
  return true;
}

}  // namespace

bool certainly_no_root(const double* c, int degree, double lo, double hi) noexcept {
  if (degree == 4 && lo < hi && std::isfinite(lo) && std::isfinite(hi)) {
    return certainly_no_root_quartic(c, lo, hi);
  }
  if (degree < 1 || degree >= kMax || !(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    return false;
  }
  switch (degree) {
    case 2:
      return certainly_no_root_general<2>(c, degree, lo, hi);
    case 3:
      return certainly_no_root_general<3>(c, degree, lo, hi);
    default:
      return certainly_no_root_general<-1>(c, degree, lo, hi);
  }
}

}  // namespace otgen::detail
