#include "quartic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "low_degree_roots.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

namespace {

// Largest real root of z^3 + b z^2 + c z + d (it is positive for the resolvent here).
double largest_cubic_root(double b, double c, double d) noexcept {
  const double b3 = b / 3;
  const double p = c - b * b3;  // depressed: t^3 + p t + q, z = t - b/3
  const double q = d - b3 * c + 2 * b3 * b3 * b3;
  const double half_q = q / 2, third_p = p / 3;
  const double disc = half_q * half_q + third_p * third_p * third_p;
  double t;
  if (disc > 0) {
    const double s = std::sqrt(disc);
    const double u = std::cbrt(-half_q + (half_q > 0 ? -s : s));
    t = u - third_p / u;
    if (u == 0.0) t = 0.0;
  } else {
    // Three real roots: the largest by the trigonometric form.
    const double r = std::sqrt(-third_p);
    const double cos_arg = std::clamp(-half_q / (r * r * r), -1.0, 1.0);
    t = 2 * r * std::cos(std::acos(cos_arg) / 3);
  }
  double z = t - b3;
  // One Newton step on the cubic itself.
  const double f = ((z + b) * z + c) * z + d, df = (3 * z + 2 * b) * z + c;
  if (df != 0.0) z -= f / df;
  return z;
}

// Real roots of y^2 + b y + c; false when (nearly) a double root.
bool quadratic(double b, double c, double* out, int& n) noexcept {
  const double disc = b * b - 4 * c;
  if (std::abs(disc) <= tolerance::kNearDoubleRoot * (b * b + 4 * std::abs(c))) return false;
  if (disc < 0) return true;
  const double s = std::sqrt(disc);
  const double q = -0.5 * (b + (b >= 0 ? s : -s));
  out[n++] = q;
  if (q != 0.0) out[n++] = c / q;
  return true;
}

bool x_close(double x, double y) noexcept {
  return std::abs(x - y) <= tolerance::kSameRoot * std::max(std::abs(x), std::abs(y));
}

}  // namespace

int quadratic_roots_in_interval(const double* k, double lo, double hi, double* roots) noexcept {
  // The stable form needs no degree test: a small leading coefficient only sends one root
  // far out (and such roots are real solutions where the interval is unbounded).
  const double a = k[2], b = k[1], c = k[0];
  if (a == 0.0) return low_degree_roots(k, 2, lo, hi, roots);
  const double disc = b * b - 4 * a * c;
  if (std::abs(disc) <= tolerance::kNearDoubleRoot * (b * b + 4 * std::abs(a * c))) {
    return low_degree_roots(k, 2, lo, hi, roots);
  }
  if (disc < 0) return 0;
  const double q = -0.5 * (b + (b >= 0 ? std::sqrt(disc) : -std::sqrt(disc)));
  double x[2] = {q / a, q != 0.0 ? c / q : q / a};
  const int n = q != 0.0 ? 2 : 1;
  if (n == 2 && x[1] < x[0]) std::swap(x[0], x[1]);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (x[i] >= lo && x[i] <= hi) roots[count++] = x[i];
  }
  return count;
}

int quartic_roots_in_interval(const double* k, double lo, double hi, double* roots) noexcept {
  const double lead = k[4];
  const double scale = std::max({std::abs(k[0]), std::abs(k[1]), std::abs(k[2]), std::abs(k[3])});
  if (!(std::abs(lead) > tolerance::kNegligibleQuarticLead * scale) || !std::isfinite(lo) ||
      !std::isfinite(hi)) {
    return low_degree_roots(k, 4, lo, hi, roots);
  }
  const double a = k[3] / lead, b = k[2] / lead, c = k[1] / lead, d = k[0] / lead;
  // Depressed quartic y^4 + p y^2 + q y + r, x = y - a/4.
  const double a4 = a / 4, aa = a * a;
  const double p = b - 0.375 * aa;
  const double q = c - 0.5 * a * b + 0.125 * aa * a;
  const double r = d - a4 * c + aa * b / 16 - 3 * aa * aa / 256;
  double y[4];
  int n = 0;
  // Biquadratic where |q| <= K size^3, size = |p| + sqrt|r| + cbrt|q|. The cube root (a libm
  // call, most of this test's cost) only where the rest leaves the answer open: the size is at
  // least its first two terms, so the test holds where it holds with those (rounding is
  // monotonic); and where |q| is twice K times their cube (a normal one), or they are zero,
  // cbrt|q| is at least 1.2e-4 of them, so K size^3 is at most half of |q|: the test fails by
  // far more than its rounding. The same decision.
  const double partial = std::abs(p) + std::sqrt(std::abs(r));
  const double partial_bound = tolerance::kBiquadratic * partial * partial * partial;
  bool biquadratic = std::abs(q) <= partial_bound;
  if (!biquadratic && partial != 0.0 &&
      !(partial_bound >= std::numeric_limits<double>::min() && std::abs(q) >= 2 * partial_bound)) {
    const double size = partial + std::cbrt(std::abs(q));
    biquadratic = std::abs(q) <= tolerance::kBiquadratic * size * size * size;
  }
  if (biquadratic) {
    // Biquadratic: y^2 = w for the roots w of w^2 + p w + r.
    double w[2];
    int m = 0;
    if (!quadratic(p, r, w, m)) return low_degree_roots(k, 4, lo, hi, roots);
    for (int i = 0; i < m; ++i) {
      if (w[i] >= 0) {
        y[n++] = std::sqrt(w[i]);
        y[n++] = -std::sqrt(w[i]);
      }
    }
  } else {
    // (y^2 + p/2 + m)^2 = 2m (y - q / (4m))^2 with m > 0 a root of the resolvent cubic.
    const double m = largest_cubic_root(p, p * p / 4 - r, -q * q / 8);
    if (!(m > 0)) return low_degree_roots(k, 4, lo, hi, roots);
    const double s = std::sqrt(2 * m), t = s * q / (4 * m);
    if (!quadratic(-s, p / 2 + m + t, y, n) || !quadratic(s, p / 2 + m - t, y, n)) {
      return low_degree_roots(k, 4, lo, hi, roots);
    }
  }
  // Back to x, polish on the original polynomial, keep those in [lo, hi].
  const double width = hi - lo;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    double x = y[i] - a4;
    if (x < lo - width || x > hi + width) continue;
    double f = 0.0, bound = 0.0;
    for (int step = 0; step < tolerance::kQuarticPolishSteps; ++step) {
      f = (((k[4] * x + k[3]) * x + k[2]) * x + k[1]) * x + k[0];
      const double df = ((4 * k[4] * x + 3 * k[3]) * x + 2 * k[2]) * x + k[1];
      if (f == 0.0 || df == 0.0) break;
      x -= f / df;
    }
    const double ax = std::abs(x);
    f = (((k[4] * x + k[3]) * x + k[2]) * x + k[1]) * x + k[0];
    bound = (((std::abs(k[4]) * ax + std::abs(k[3])) * ax + std::abs(k[2])) * ax + std::abs(k[1])) *
                ax +
            std::abs(k[0]);
    if (std::abs(f) > tolerance::kQuarticResidual * bound) {
      return low_degree_roots(k, 4, lo, hi, roots);  // did not polish: be careful
    }
    if (x < lo || x > hi) continue;
    roots[count++] = x;
  }
  std::sort(roots, roots + count);
  int distinct = 0;
  for (int i = 0; i < count; ++i) {
    if (distinct > 0 && x_close(roots[distinct - 1], roots[i])) continue;
    roots[distinct++] = roots[i];
  }
  // A sign change over [lo, hi] means an odd number of roots there, none an even number:
  // where the closed form disagrees, cancellation (coefficients over many decades) cost it a
  // root (u^4 + 3.4e6 u^2 - 4.8e6 u: the root 1.39 beside 0 is lost). A double root or one on
  // an end also breaks the parity; the isolating finder then decides.
  const auto value = [&](double x) {
    return (((k[4] * x + k[3]) * x + k[2]) * x + k[1]) * x + k[0];
  };
  const bool sign_change = value(lo) * value(hi) < 0.0;
  if ((distinct % 2 == 1) != sign_change) return low_degree_roots(k, 4, lo, hi, roots);
  return distinct;
}

}  // namespace otgen::detail
