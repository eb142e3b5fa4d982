// Real roots of polynomials of degree <= 4 in an interval: the isolating finder. See
// otgen/roots.hpp for the contract. Outline:
//   1. The coefficients are scaled by a power of two (exact) to a largest magnitude in
//      [1, 2); exact zero roots (c_0 = ... = c_{z-1} = 0) are deflated.
//   2. Effective degree: exact-zero leading coefficients are dropped, and so is a leading
//      term that stays below the rounding level everywhere on the interval
//      (|c_n| R^n <= tolerance::kNegligibleLeadingTerm |c_k| R^k for some k < n, R = max |x| on
//      it), or, with an infinite bound, one whose roots would be numerically at infinity. Infinite
//      (and huge) bounds are then replaced by the Fujiwara root bound.
//   3. The interval is split at the critical points, so that p is monotone on each piece:
//      degree 4: the roots of the cubic p', by this same routine; degree 3: the roots of
//      the quadratic p' in closed form; degree 2: the vertex. p is evaluated at the split
//      points; a piece whose ends have strictly opposite signs holds one crossing root:
//      closed form for degree <= 2, safeguarded Newton for 3 and 4.
//   4. Split points where |p| is within the rounding estimate (touching roots, roots at an
//      interval end) are reported as roots; see classify_points for the exact rules.
#include "low_degree_roots.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "otgen/roots.hpp"
#include "tolerances.hpp"

namespace otgen {
namespace {

// Split points: both interval ends and at most kMaxPolynomialDegree critical points (the
// derivative of a degree-4 polynomial may report up to 4 roots in degenerate cases).
constexpr int kMaxPoints = kMaxPolynomialDegree + 2;
// Roots reported by one solve before merging (at most one per split point and per piece).
constexpr int kMaxCandidates = 2 * kMaxPoints;

template <int D>
inline double evaluate(const double* c, double x) noexcept {
  double f = c[D];
  for (int k = D - 1; k >= 0; --k) f = f * x + c[k];
  return f;
}

// sum_k |c_k| |x|^k: the scale of the rounding error of evaluate() at x.
template <int D>
inline double magnitude(const double* c, double x) noexcept {
  const double ax = std::abs(x);
  double s = std::abs(c[D]);
  for (int k = D - 1; k >= 0; --k) s = s * ax + std::abs(c[k]);
  return s;
}

// p(x) and p'(x) together, for the Newton iteration. Degrees 3 and 4 use Estrin's scheme
// (powers x^2 alongside the linear pieces), which does the work of Horner's with about half
// its dependency chain, ~10% of the whole solve; the rounding error bound is of the same
// size (a few eps sum_k |c_k| |x|^k).
template <int D>
inline void evaluate_with_derivative(const double* c, double x, double& f, double& df) noexcept {
  if constexpr (D == 4) {
    const double x2 = x * x;
    f = (c[0] + c[1] * x) + x2 * ((c[2] + c[3] * x) + x2 * c[4]);
    df = (c[1] + (2.0 * c[2]) * x) + x2 * ((3.0 * c[3]) + (4.0 * c[4]) * x);
    return;
  }
  if constexpr (D == 3) {
    const double x2 = x * x;
    f = (c[0] + c[1] * x) + x2 * (c[2] + c[3] * x);
    df = (c[1] + (2.0 * c[2]) * x) + x2 * (3.0 * c[3]);
    return;
  }
  f = c[D];
  df = 0.0;
  for (int k = D - 1; k >= 0; --k) {
    df = df * x + f;
    f = f * x + c[k];
  }
}

inline bool opposite_signs(double a, double b) noexcept {
  return (a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0);
}

// Removes roots closer than tolerance::kSameRoot from ascending r; returns the new count.
inline int merge_close(double* r, int n) noexcept {
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    if (kept > 0) {
      const double prev = r[kept - 1];
      if (r[i] - prev <= tolerance::kSameRoot * std::max(std::abs(r[i]), std::abs(prev))) continue;
    }
    r[kept++] = r[i];
  }
  return kept;
}

// An upper bound of cbrt(r) for r > 0 within a factor of 2, from the exponent bits alone:
// r < 2^e gives cbrt(r) < 2^ceil(e/3). (A libm cbrt call costs as much as a Newton step.)
inline double cube_root_upper_bound(double r) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(r);
  const int biased = static_cast<int>(bits >> 52);
  if (biased == 0 || biased >= 0x7ff) return std::cbrt(r);  // subnormal, inf, NaN: rare
  const int e = biased - 1022;
  const int third = e >= 0 ? (e + 2) / 3 : -((-e) / 3);  // ceil(e / 3)
  return std::bit_cast<double>(static_cast<std::uint64_t>(third + 1023) << 52);
}

// 2^e as a double, for -1022 <= e <= 1023.
inline double power_of_two(int e) noexcept {
  return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
}

// Scales c[0..n] by a power of two (exactly, up to underflow of coefficients below 2^-1022
// times the largest, which are negligible) so that the largest magnitude lands in [1, 2):
// the roots do not change, and neither evaluation nor sum_k |c_k| |x|^k overflows or
// underflows for coefficients anywhere in the double range. `largest` = max |c[k]| > 0.
inline void normalize(double* c, int n, double largest) noexcept {
  int e = static_cast<int>(std::bit_cast<std::uint64_t>(largest) >> 52) - 1023;
  if (e == -1023) {  // subnormal: largest = m 2^-1074 with an integer m < 2^52
    e = static_cast<int>(std::bit_cast<std::uint64_t>(largest * 0x1p64) >> 52) - 1023 - 64;
  }
  if (e == 0) return;
  const double first = power_of_two(-e / 2);  // two factors keep each in the normal range
  const double second = power_of_two(-e - (-e / 2));
  for (int k = 0; k <= n; ++k) c[k] = c[k] * first * second;
}

// Fujiwara bound: every complex root z of c[0] + ... + c[n] x^n (c[n] != 0, n >= 1)
// satisfies |z| <= 2 max(|c[n-1]/c[n]|, |c[n-2]/c[n]|^(1/2), ..., |c[0]/(2 c[n])|^(1/n)).
// The cube root is over-estimated by up to a factor of 2, which keeps it a bound.
inline double fujiwara_bound(const double* c, int n) noexcept {
  const double inv = 1.0 / std::abs(c[n]);
  double b = 0.0;
  for (int j = 1; j <= n; ++j) {
    double r = std::abs(c[n - j]) * inv;
    if (j == n) r *= 0.5;
    if (r == 0.0) continue;
    double root = r;
    if (j == 2) {
      root = std::sqrt(r);
    } else if (j == 3) {
      root = cube_root_upper_bound(r);
    } else if (j == 4) {
      root = std::sqrt(std::sqrt(r));
    }
    b = std::max(b, root);
  }
  return 2.0 * b;
}

// True if the leading term c[n] x^n (c[n] != 0) is at most `tolerance` times some nonzero
// lower term c[k] x^k for all |x| <= scale. The ratio |c[n]/c[k]| |x|^(n-k) grows with |x|,
// so checking at |x| = scale covers the whole range.
inline bool leading_term_negligible(const double* c, int n, double scale,
                                    double tolerance) noexcept {
  double t = std::abs(c[n]);  // |c[n]| scale^(n-k)
  for (int k = n - 1; k >= 0; --k) {
    t *= scale;
    if (c[k] != 0.0 && t <= tolerance * std::abs(c[k])) return true;
  }
  return false;
}

// p''(x).
template <int D>
inline double second_derivative(const double* c, double x) noexcept {
  double f = D * (D - 1) * c[D];
  for (int k = D - 1; k >= 2; --k) f = f * x + k * (k - 1) * c[k];
  return f;
}

// First guess for the root in (a, b): at a critical end e (p'(e) = 0), p(x) ~ p(e) +
// p''(e) (x - e)^2 / 2, whose root is a good start when the root is near e and lands on the
// convex side (beyond the root) on an outermost piece, where p grows faster than that
// parabola. The end with the smaller |p| is used; otherwise, or if the parabola has no
// root inside, the secant point.
template <int D>
double first_guess(const double* c, double a, double b, double fa, double fb, bool a_critical,
                   bool b_critical) noexcept {
  double x = a + (b - a) * (fa / (fa - fb));
  const bool use_a = a_critical && (!b_critical || std::abs(fa) <= std::abs(fb));
  if (use_a || b_critical) {
    const double e = use_a ? a : b;
    const double fe = use_a ? fa : fb;
    const double ratio = -2.0 * fe / second_derivative<D>(c, e);  // > 0 if the root is near
    if (ratio > 0.0) {
      const double offset = std::sqrt(ratio);
      const double t = use_a ? a + offset : b - offset;
      if (t > a && t < b) x = t;
    }
  }
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  return x;
}

// Bisection point of the bracket (a, b): its midpoint, or, when the bracket spans more than
// two binades (where a root near its small end would take dozens of halvings), 0 if that
// is inside, else the geometric mean, which halves the binades instead.
inline double split_point(double a, double b) noexcept {
  if (a < 0.0 && b > 0.0) return 0.0;
  const double small = std::min(std::abs(a), std::abs(b));
  const double large = std::max(std::abs(a), std::abs(b));
  if (small >= tolerance::kGeometricSplitRatio * large) return a + 0.5 * (b - a);
  const double mean = std::sqrt(std::max(small, large * tolerance::kGeometricSplitFloor) * large);
  return b <= 0.0 ? -mean : mean;
}

// Root of p in (a, b), where p is monotone on [a, b] and fa = p(a), fb = p(b) have strictly
// opposite signs: Newton from first_guess, falling back to bisection (split_point) when a
// step leaves the bracket or is too slow (tolerance::kNewtonProgress). Once the step is
// below sqrt(eps) relative, it stops (returning that last Newton step) when the quadratic
// convergence predicts full precision, or when |p| is within rounding, i.e. inside the
// rounding noise of the root. Flat regions near a touching point have |p| within rounding
// too, but there p' is small and the step large, so they do not stop the iteration. Inside
// the noise of a very ill-conditioned root, bisection shrinks the bracket to adjacent
// doubles.
template <int D>
double solve_monotone(const double* c, double a, double b, double fa, double fb, bool a_critical,
                      bool b_critical) noexcept {
  const bool negative_at_a = fa < 0.0;
  double x = first_guess<D>(c, a, b, fa, fb, a_critical, b_critical);
  double step_before_last = b - a;
  double last_step = step_before_last;
  for (int iteration = 0; iteration < tolerance::kNewtonIterations; ++iteration) {
    double f;
    double df;
    evaluate_with_derivative<D>(c, x, f, df);
    if (f == 0.0) return x;
    if ((f < 0.0) == negative_at_a) {
      a = x;
    } else {
      b = x;
    }
    const double step = f / df;  // +-inf or NaN if df == 0: fails every test below
    const double newton = x - step;
    const double size = std::abs(step);
    if (size <= tolerance::kNewtonNoiseStep * std::abs(x)) {
      // Quadratic convergence: the error after this step is about K step^2 with
      // K ~ |step| / |last_step|^2, i.e. size * ratio^2.
      const double ratio = size / std::abs(last_step);
      if (size * ratio * ratio <= tolerance::kNewtonConverged * std::abs(x) ||
          std::abs(f) <= tolerance::kPolynomialZero * magnitude<D>(c, x)) {
        return newton >= a && newton <= b ? newton : x;
      }
    }
    if (newton > a && newton < b &&
        tolerance::kNewtonProgress * size <= std::abs(step_before_last)) {
      step_before_last = last_step;
      last_step = step;
      x = newton;
    } else {
      const double mid = split_point(a, b);
      if (!(mid > a && mid < b)) return x;  // a and b are adjacent doubles
      step_before_last = last_step;
      last_step = 0.5 * (b - a);
      x = mid;
    }
  }
  return x;
}

// The closed-form roots of c[0] + c[1] x + c[2] x^2 (c[2] != 0), smaller one first. With a
// negative discriminant (a near-double root that rounding pushed off the real line) both
// are the vertex.
inline void quadratic_roots(const double* c, double& smaller, double& larger) noexcept {
  const double a = c[2];
  const double b = c[1];
  const double bb = b * b;
  const double four_ac = (4.0 * a) * c[0];
  double disc = bb - four_ac;
  if (std::abs(disc) < tolerance::kCancellingDiscriminant * bb) {
    // Close roots: b^2 and 4ac cancel. Add the rounding errors of both products (exact by
    // fma; 4a is exact), which recovers the discriminant to nearly full relative precision.
    disc += std::fma(b, b, -bb) - std::fma(4.0 * a, c[0], -four_ac);
  }
  if (disc <= 0.0) {
    smaller = larger = -b / (2.0 * a);
    return;
  }
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
  const double r1 = q / a;
  const double r2 = q != 0.0 ? c[0] / q : r1;
  smaller = std::min(r1, r2);
  larger = std::max(r1, r2);
}

// Chooses which split points are reported as roots, given their values v, whether they are
// zero within rounding, and which pieces hold a crossing (a strict sign change between
// ends not already reported as interval-end roots). Each maximal run of consecutive
// "zero" points is one numerically flat region:
//   - if a crossing lies in or next to the run, the crossings are the roots of the region;
//     of the run's points only interval ends and exact zeros are reported as well (a zero
//     interval end is the root of its monotone piece, which is then not searched);
//   - otherwise the region is one touching root: an exact zero if there is one, else an
//     interval end, else the point with the smallest |p|.
inline void classify_points(const double* v, const bool* zero, const bool* crossing, int last,
                            bool* report) noexcept {
  int i = 0;
  while (i <= last) {
    report[i] = false;
    if (!zero[i]) {
      ++i;
      continue;
    }
    const int first = i;
    while (i <= last && zero[i]) report[i++] = false;
    const int end = i - 1;  // run first..end
    bool has_crossing = false;
    for (int j = std::max(first - 1, 0); j <= std::min(end, last - 1); ++j) {
      has_crossing = has_crossing || crossing[j];
    }
    if (has_crossing) {
      for (int k = first; k <= end; ++k) report[k] = k == 0 || k == last || v[k] == 0.0;
      continue;
    }
    int best = -1;
    for (int k = first; k <= end && best < 0; ++k) {
      if (v[k] == 0.0) best = k;
    }
    if (best < 0 && first == 0) best = 0;
    if (best < 0 && end == last) best = last;
    if (best < 0) {
      best = first;
      for (int k = first + 1; k <= end; ++k) {
        if (std::abs(v[k]) < std::abs(v[best])) best = k;
      }
    }
    report[best] = true;
  }
}

// Distinct roots of c[0] + ... + c[D] x^D (c[D] != 0) in the finite interval [lo, hi],
// ascending. Returns the count (at most kMaxCandidates, normally at most D).
template <int D>
int isolated_roots(const double* c, double lo, double hi, double* out) noexcept {
  static_assert(D >= 1 && D <= kMaxPolynomialDegree);
  double x[kMaxPoints] = {};
  int m = 0;
  x[m++] = lo;
  if (lo < hi) {
    if constexpr (D == 2) {
      const double vertex = -c[1] / (2.0 * c[2]);
      if (vertex > lo && vertex < hi) x[m++] = vertex;
    } else if constexpr (D == 3) {
      // The roots of the quadratic p' in closed form, or its vertex if they are complex or
      // double (splitting a monotone piece at a point that is not critical is harmless).
      const double derivative[3] = {c[1], 2.0 * c[2], 3.0 * c[3]};
      double smaller;
      double larger;
      quadratic_roots(derivative, smaller, larger);
      if (smaller > lo && smaller < hi) x[m++] = smaller;
      if (larger > smaller && larger > lo && larger < hi) x[m++] = larger;
    } else if constexpr (D == 4) {
      double derivative[D];
      for (int k = 0; k < D; ++k) derivative[k] = (k + 1) * c[k + 1];
      double critical[kMaxCandidates];
      const int count = isolated_roots<D - 1>(derivative, lo, hi, critical);
      for (int i = 0; i < count && m < kMaxPoints - 1; ++i) {
        if (critical[i] > lo && critical[i] < hi) x[m++] = critical[i];
      }
    }
    x[m++] = hi;
  }
  const int last = m - 1;

  double v[kMaxPoints] = {};
  bool zero[kMaxPoints] = {};
  for (int i = 0; i < m; ++i) {
    v[i] = evaluate<D>(c, x[i]);
    zero[i] = std::abs(v[i]) <= tolerance::kPolynomialZero * magnitude<D>(c, x[i]);
  }
  bool crossing[kMaxPoints] = {};
  for (int j = 0; j < last; ++j) {
    crossing[j] =
        opposite_signs(v[j], v[j + 1]) && !(j == 0 && zero[0]) && !(j + 1 == last && zero[last]);
  }
  bool report[kMaxPoints] = {};
  classify_points(v, zero, crossing, last, report);

  [[maybe_unused]] double smaller = 0.0;  // closed-form roots, computed on first use
  [[maybe_unused]] double larger = 0.0;
  [[maybe_unused]] bool have_closed_form = false;
  int n = 0;
  for (int j = 0; j <= last; ++j) {
    if (report[j]) out[n++] = x[j];
    if (j == last || !crossing[j]) continue;
    const double a = x[j];
    const double b = x[j + 1];
    double r;
    if constexpr (D == 1) {
      r = -c[0] / c[1];
    } else if constexpr (D == 2) {
      if (!have_closed_form) {
        quadratic_roots(c, smaller, larger);
        have_closed_form = true;
      }
      r = 0.5 * (a + b) < -c[1] / (2.0 * c[2]) ? smaller : larger;
    } else {
      r = solve_monotone<D>(c, a, b, v[j], v[j + 1], j > 0, j + 1 < last);
    }
    out[n++] = std::clamp(r, a, b);
  }
  return merge_close(out, n);
}

int roots_by_degree(const double* c, int degree, double lo, double hi, double* out) noexcept {
  switch (degree) {
    case 1:
      return isolated_roots<1>(c, lo, hi, out);
    case 2:
      return isolated_roots<2>(c, lo, hi, out);
    case 3:
      return isolated_roots<3>(c, lo, hi, out);
    case 4:
      return isolated_roots<4>(c, lo, hi, out);
    default:
      return 0;
  }
}

}  // namespace

int detail::low_degree_roots(const double* coefficients, int degree, double lo, double hi,
                             double* roots) noexcept {
  if (!(lo <= hi)) return 0;  // also rejects NaN bounds
  double c[kMaxPolynomialDegree + 1];
  double largest = 0.0;
  for (int k = 0; k <= degree; ++k) {
    c[k] = coefficients[k];
    if (!std::isfinite(c[k])) return 0;
    largest = std::max(largest, std::abs(c[k]));
  }
  if (largest == 0.0) return 0;  // the zero polynomial: no isolated roots
  normalize(c, degree, largest);

  int n = degree;
  while (c[n] == 0.0) --n;
  if (n == 0) return 0;  // a nonzero constant

  // Deflate the exact roots at zero: p(x) = x^z q(x) with q(0) != 0.
  int z = 0;
  while (c[z] == 0.0) ++z;  // stops at n at the latest
  const double* q = c + z;

  // Effective degree of q: its highest coefficient whose term is not negligible.
  //  - Finite interval, scale R = max |x| on it: the leading term is dropped if it is at
  //    most tolerance::kNegligibleLeadingTerm times another term everywhere on the interval; it
  //    then changes p there by less than the rounding of evaluating p.
  //  - Infinite bound: the leading term is dropped if it stays below another term for all
  //    |x| <= R / tolerance::kNegligibleLeadingTerm, R = max(1 (the nondimensional unit), |finite
  //    end|, root bound of the part of q found significant so far, by degree from 0 up).
  //    The roots it would add are then more than ~1 / tolerance::kNegligibleLeadingTerm (~5e14)
  //    times farther out than all others and the unit: numerically at infinity. So 1e-18 x^3 + x^2
  //    - 1 has the roots -1 and 1 only, while the roots 1e-4 and 1e4 of (x^2 - 1e-8)(x^2 - 1e8) all
  //    stay, and so does -1 next to -1e-18 in x (x + 1)(x^2 + 1) + 1e-18. Going up from the low
  //    degrees keeps noise-level top coefficients from inflating each other's scale.
  const bool infinite = std::isinf(lo) || std::isinf(hi);
  double finite_scale = 0.0;
  if (std::isfinite(lo)) finite_scale = std::abs(lo);
  if (std::isfinite(hi)) finite_scale = std::max(finite_scale, std::abs(hi));
  int q_degree = n - z;
  double bound = 0.0;  // Fujiwara bound of q truncated to q_degree, when computed
  if (!infinite) {
    while (q_degree > 0 &&
           leading_term_negligible(q, q_degree, finite_scale, tolerance::kNegligibleLeadingTerm)) {
      --q_degree;
      while (q_degree > 0 && q[q_degree] == 0.0) --q_degree;
    }
  } else {
    const int top = q_degree;
    q_degree = 0;
    for (int k = 1; k <= top; ++k) {
      if (q[k] == 0.0) continue;
      const double scale = std::max(std::max(finite_scale, 1.0), bound);
      if (leading_term_negligible(q, k, scale / tolerance::kNegligibleLeadingTerm, 1.0)) continue;
      q_degree = k;
      bound = fujiwara_bound(q, k);
    }
  }

  double found[kMaxCandidates + 1];
  int count = 0;
  if (q_degree > 0) {
    // Infinite (and huge finite) bounds are replaced by the root bound: the solve needs a
    // finite interval, and p must not overflow at its ends.
    double a = lo;
    double b = hi;
    if (infinite || finite_scale > tolerance::kLargeInterval) {
      if (!infinite) bound = fujiwara_bound(q, q_degree);
      a = std::max(a, -tolerance::kRootBoundMargin * bound);
      b = std::min(b, tolerance::kRootBoundMargin * bound);
    }
    if (a <= b) count = roots_by_degree(q, q_degree, a, b, found);
  }
  if (z > 0 && lo <= 0.0 && 0.0 <= hi) {
    int i = count;
    while (i > 0 && found[i - 1] > 0.0) {
      found[i] = found[i - 1];
      --i;
    }
    found[i] = 0.0;
    ++count;
    count = merge_close(found, count);
  }
  count = std::min(count, kMaxPolynomialDegree);
  for (int i = 0; i < count; ++i) roots[i] = found[i];
  return count;
}

}  // namespace otgen
