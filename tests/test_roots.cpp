// Tests of otgen::real_roots_in_interval (runtime/src/roots.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "otgen/roots.hpp"

namespace {

using otgen::kMaxPolynomialDegree;
using otgen::real_roots_in_interval;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Reference arithmetic: binary128 where the compiler has it (113-bit mantissa), else long
// double. Only + - * / are used, which need no libquadmath.
#if defined(__SIZEOF_FLOAT128__)
using Wide = __float128;
#else
using Wide = long double;
#endif

// Calls the solver with a guarded output buffer; checks the output invariants (count in
// range, nothing written past the capacity, roots in [lo, hi], strictly ascending).
std::vector<double> Solve(const std::vector<double>& c, double lo, double hi) {
  constexpr double kSentinel = -12345.678;
  double buffer[kMaxPolynomialDegree + 2];
  std::fill(std::begin(buffer), std::end(buffer), kSentinel);
  const int n = real_roots_in_interval(c.data(), static_cast<int>(c.size()) - 1, lo, hi, buffer);
  EXPECT_GE(n, 0);
  EXPECT_LE(n, kMaxPolynomialDegree);
  EXPECT_EQ(buffer[kMaxPolynomialDegree], kSentinel);
  EXPECT_EQ(buffer[kMaxPolynomialDegree + 1], kSentinel);
  std::vector<double> roots(buffer, buffer + std::clamp(n, 0, kMaxPolynomialDegree));
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_GE(roots[i], lo);
    EXPECT_LE(roots[i], hi);
    if (i > 0) {
      EXPECT_LT(roots[i - 1], roots[i]);
    }
  }
  return roots;
}

// Ascending coefficients of lead * prod_i (x - roots[i]), expanded in Wide and rounded once,
// so each coefficient carries at most about half an ulp of error.
std::vector<double> FromRoots(const std::vector<double>& roots, double lead = 1.0) {
  std::vector<Wide> p{static_cast<Wide>(lead)};
  for (double r : roots) {
    std::vector<Wide> next(p.size() + 1, Wide(0));
    for (std::size_t k = 0; k < p.size(); ++k) {
      next[k + 1] += p[k];
      next[k] -= p[k] * static_cast<Wide>(r);
    }
    p = next;
  }
  std::vector<double> c;
  for (Wide x : p) c.push_back(static_cast<double>(x));
  return c;
}

Wide EvaluateWide(const std::vector<double>& c, Wide x) {
  Wide f = 0;
  for (std::size_t k = c.size(); k-- > 0;) f = f * x + static_cast<Wide>(c[k]);
  return f;
}

// p(x) in long double (hardware on x86-64): for the many evaluations of the grid scan.
long double EvaluateLong(const std::vector<double>& c, double x) {
  long double f = 0.0L;
  for (std::size_t k = c.size(); k-- > 0;) f = f * x + c[k];
  return f;
}

// sum_k |c_k| |x|^k, the scale of the rounding error of evaluating p at x.
double Magnitude(const std::vector<double>& c, double x) {
  double s = 0.0;
  for (std::size_t k = c.size(); k-- > 0;) s = s * std::abs(x) + std::abs(c[k]);
  return s;
}

// The root near x0 of the polynomial with exactly the double coefficients c, by Newton in
// Wide: the reference against which the solver's own error is measured (separately from
// the error that rounding the coefficients already causes).
double ReferenceRoot(const std::vector<double>& c, double x0) {
  Wide x = x0;
  for (int i = 0; i < 100; ++i) {
    Wide f = 0;
    Wide df = 0;
    for (std::size_t k = c.size(); k-- > 0;) {
      df = df * x + f;
      f = f * x + static_cast<Wide>(c[k]);
    }
    if (f == 0 || df == 0) break;
    x -= f / df;
  }
  return static_cast<double>(x);
}

// Relative condition number of the simple root roots[i] of lead * prod (x - roots[j]) with
// coefficients c: sum_k |c_k| |r|^k / (|r| |p'(r)|). Relative coefficient perturbations of
// size e (rounding them, or evaluating p in double) move the root by about kappa * e.
double ConditionNumber(const std::vector<double>& c, const std::vector<double>& roots, double lead,
                       std::size_t i) {
  const double r = roots[i];
  Wide derivative = lead;
  for (std::size_t j = 0; j < roots.size(); ++j) {
    if (j != i) derivative *= static_cast<Wide>(r) - static_cast<Wide>(roots[j]);
  }
  const double d = static_cast<double>(derivative);
  return Magnitude(c, r) / (std::abs(r) * std::abs(d));
}

double RelativeError(double x, double truth) {
  return truth == 0.0 ? std::abs(x) : std::abs(x - truth) / std::abs(truth);
}

// Expects exactly the roots `expected` (ascending), each within relative error `tol`.
void ExpectRoots(const std::vector<double>& c, double lo, double hi,
                 const std::vector<double>& expected, double tol) {
  const std::vector<double> roots = Solve(c, lo, hi);
  ASSERT_EQ(roots.size(), expected.size()) << "interval [" << lo << ", " << hi << "]";
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_LE(RelativeError(roots[i], expected[i]), tol)
        << "root " << i << ": got " << roots[i] << ", expected " << expected[i];
  }
}

// Expects exactly the roots of lead * prod (x - true_roots) (simple roots, ascending) that
// lie in [lo, hi], each within 4 kappa eps relative: the limit that rounding the
// coefficients and evaluating p in double impose on any solver (kappa >= 1).
void ExpectSimpleRoots(const std::vector<double>& true_roots, double lead, double lo, double hi) {
  const std::vector<double> c = FromRoots(true_roots, lead);
  std::vector<double> expected;
  std::vector<double> tolerance;
  for (std::size_t i = 0; i < true_roots.size(); ++i) {
    if (true_roots[i] < lo || true_roots[i] > hi) continue;
    expected.push_back(true_roots[i]);
    tolerance.push_back(4.0 * ConditionNumber(c, true_roots, lead, i) * kEps);
  }
  const std::vector<double> roots = Solve(c, lo, hi);
  ASSERT_EQ(roots.size(), expected.size()) << "interval [" << lo << ", " << hi << "]";
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_LE(RelativeError(roots[i], expected[i]), tolerance[i])
        << "root " << i << ": got " << roots[i] << ", expected " << expected[i];
  }
}

TEST(RealRoots, Linear) {
  ExpectRoots({-1.0, 2.0}, -kInf, kInf, {0.5}, 0.0);
  ExpectRoots({-1.0, 2.0}, 0.5, 1.0, {0.5}, 0.0);  // root at the lower end
  ExpectRoots({-1.0, 2.0}, 0.0, 0.5, {0.5}, 0.0);  // root at the upper end
  ExpectRoots({-1.0, 2.0}, 0.6, 1.0, {}, 0.0);
  ExpectRoots({3.0, -1e-6}, -kInf, kInf, {3e6}, kEps);
  ExpectRoots({3.0, -1e-6}, -kInf, 0.0, {}, 0.0);
}

TEST(RealRoots, QuadraticSimpleRootsAndInterval) {
  const std::vector<double> c = FromRoots({1.0, 2.0});
  ExpectRoots(c, 0.0, 3.0, {1.0, 2.0}, 0.0);
  ExpectRoots(c, 1.0, 2.0, {1.0, 2.0}, 0.0);  // both roots at the ends
  ExpectRoots(c, 1.5, 3.0, {2.0}, 0.0);
  ExpectRoots(c, -5.0, 1.5, {1.0}, 0.0);
  ExpectRoots(c, 2.5, 3.0, {}, 0.0);
  ExpectRoots(c, 1.2, 1.8, {}, 0.0);
  ExpectRoots(c, -kInf, kInf, {1.0, 2.0}, 0.0);
  ExpectRoots(c, -kInf, 1.5, {1.0}, 0.0);
  ExpectRoots(c, 1.5, kInf, {2.0}, 0.0);
  ExpectRoots({-2.0, 0.0, 1.0}, -kInf, kInf, {-std::sqrt(2.0), std::sqrt(2.0)}, kEps);
  ExpectRoots({1.0, 0.0, 1.0}, -kInf, kInf, {}, 0.0);     // x^2 + 1
  ExpectRoots({0.0, 0.0, 3.0}, -kInf, kInf, {0.0}, 0.0);  // 3 x^2
  ExpectRoots({0.0, -2.0, 1.0}, -kInf, kInf, {0.0, 2.0}, 0.0);
  ExpectSimpleRoots({-7.25, 0.3}, -0.6, -kInf, kInf);
}

TEST(RealRoots, QuadraticDoubleRoot) {
  ExpectRoots({1.0, -2.0, 1.0}, -kInf, kInf, {1.0}, 0.0);
  ExpectRoots({1.0, -2.0, 1.0}, 1.0, 2.0, {1.0}, 0.0);
  ExpectRoots({1.0, -2.0, 1.0}, 0.0, 1.0, {1.0}, 0.0);
  // Rounded coefficients: the double root becomes a close pair or a complex pair; either
  // way one root or a pair within the double root's rounding width ~sqrt(eps) is reported.
  for (double r : {0.3, -0.7, 1.1, 3.7, 1e-3, 123.456}) {
    const std::vector<double> roots = Solve(FromRoots({r, r}, 2.5), -kInf, kInf);
    ASSERT_GE(roots.size(), 1u) << r;
    ASSERT_LE(roots.size(), 2u) << r;
    for (double x : roots) EXPECT_LE(RelativeError(x, r), 1e-7) << r;
  }
}

TEST(RealRoots, QuadraticCloseAndWidelyScaledRoots) {
  // Rounding the coefficients of (x - 1)(x - 1 - 1e-7) already moves the roots by ~1e-9
  // (condition number ~4e7); against the exact roots of the rounded polynomial, the closed
  // form with the compensated discriminant is accurate to a few ulps.
  const std::vector<double> c = FromRoots({1.0, 1.0 + 1e-7});
  const std::vector<double> roots = Solve(c, 0.0, 2.0);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_LE(RelativeError(roots[0], ReferenceRoot(c, 1.0)), 2 * kEps);
  EXPECT_LE(RelativeError(roots[1], ReferenceRoot(c, 1.0 + 1e-7)), 2 * kEps);
  EXPECT_LE(RelativeError(roots[0], 1.0), 1e-8);
  EXPECT_LE(RelativeError(roots[1], 1.0 + 1e-7), 1e-8);

  ExpectSimpleRoots({1e-4, 1e4}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({-1e-4, 1e4}, 1e-6, 0.0, kInf);
  ExpectSimpleRoots({-2e6, -3e-6}, 7e5, -kInf, kInf);
}

TEST(RealRoots, CubicKnownRoots) {
  ExpectSimpleRoots({1.0, 2.0, 3.0}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({1.0, 2.0, 3.0}, 1.0, 1.0, 3.0);
  ExpectSimpleRoots({1.0, 2.0, 3.0}, 1.0, 1.5, 2.5);
  ExpectSimpleRoots({-5.0, 0.25, 7.5}, -3.0, -kInf, kInf);
  ExpectSimpleRoots({1e-4, 1.0, 1e4}, 1.0, -kInf, kInf);
  ExpectRoots({-1.0, 0.0, 0.0, 1.0}, -kInf, kInf, {1.0}, kEps);    // x^3 - 1
  ExpectRoots({0.0, 1.0, 0.0, 1.0}, -kInf, kInf, {0.0}, 0.0);      // x (x^2 + 1)
  ExpectRoots({0.0, 0.0, 0.0, 1.0}, -kInf, kInf, {0.0}, 0.0);      // x^3
  ExpectRoots({-8.0, 12.0, -6.0, 1.0}, -kInf, kInf, {2.0}, 1e-5);  // (x - 2)^3
  ExpectRoots(FromRoots({1.0, 1.0, -2.0}), -kInf, kInf, {-2.0, 1.0}, 2 * kEps);
}

TEST(RealRoots, QuarticKnownRoots) {
  ExpectSimpleRoots({1.0, 2.0, 3.0, 4.0}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({1.0, 2.0, 3.0, 4.0}, 1.0, 1.0, 4.0);
  ExpectSimpleRoots({1.0, 2.0, 3.0, 4.0}, 1.0, 1.5, 3.5);
  ExpectSimpleRoots({1.0, 2.0, 3.0, 4.0}, 1.0, 4.5, kInf);
  ExpectSimpleRoots({-9.0, -0.5, 0.125, 6.0}, 0.01, -kInf, kInf);
  ExpectSimpleRoots({-9.0, -0.5, 0.125, 6.0}, -40.0, -1.0, 1.0);
  // x^4 + 1 and (x^2 + 1)(x^2 + 4): no real roots.
  ExpectRoots({1.0, 0.0, 0.0, 0.0, 1.0}, -kInf, kInf, {}, 0.0);
  ExpectRoots({4.0, 0.0, 5.0, 0.0, 1.0}, -kInf, kInf, {}, 0.0);
  // (x^2 - 2)(x^2 + 1): two real roots.
  ExpectRoots({-2.0, 0.0, -1.0, 0.0, 1.0}, -kInf, kInf, {-std::sqrt(2.0), std::sqrt(2.0)},
              2 * kEps);
}

TEST(RealRoots, QuarticDoubleRoots) {
  // (x - 1)^2 (x + 2)(x - 3) = x^4 - 3x^3 - 3x^2 + 11x - 6, exact coefficients.
  const std::vector<double> c{-6.0, 11.0, -3.0, -3.0, 1.0};
  ExpectRoots(c, -kInf, kInf, {-2.0, 1.0, 3.0}, 2 * kEps);
  ExpectRoots(c, 1.0, 3.0, {1.0, 3.0}, 2 * kEps);
  ExpectRoots(c, 0.0, 1.0, {1.0}, 2 * kEps);
  ExpectRoots(c, 1.0, 2.0, {1.0}, 2 * kEps);
  ExpectRoots(c, 1.5, 2.5, {}, 0.0);
  // (x - 1)^2 (x - 3)^2 and (x + 0.5)^2 (x - 2.25)^2: two touching roots, exact coefficients.
  ExpectRoots(FromRoots({1.0, 1.0, 3.0, 3.0}), -kInf, kInf, {1.0, 3.0}, 2 * kEps);
  ExpectRoots(FromRoots({-0.5, -0.5, 2.25, 2.25}), -kInf, kInf, {-0.5, 2.25}, 2 * kEps);
  // Rounded coefficients: the double root is reported once, or as a close pair when
  // rounding split it, within its rounding width ~sqrt(eps).
  const std::vector<double> roots = Solve(FromRoots({-1.7, 0.3, 0.3, 2.9}, -1.3), -kInf, kInf);
  ASSERT_GE(roots.size(), 3u);
  ASSERT_LE(roots.size(), 4u);
  EXPECT_LE(RelativeError(roots.front(), -1.7), 1e-14);
  EXPECT_LE(RelativeError(roots.back(), 2.9), 1e-14);
  for (std::size_t i = 1; i + 1 < roots.size(); ++i) {
    EXPECT_LE(RelativeError(roots[i], 0.3), 1e-7);
  }
}

TEST(RealRoots, TripleAndQuadrupleRoots) {
  // (x - 1)^3 (x + 2) and (x - 1)^4, (x - 0.5)^4, (x + 3)^4 with exact coefficients.
  ExpectRoots(FromRoots({1.0, 1.0, 1.0, -2.0}), -kInf, kInf, {-2.0, 1.0}, 1e-5);
  ExpectRoots(FromRoots({1.0, 1.0, 1.0, 1.0}), -kInf, kInf, {1.0}, 1e-4);
  ExpectRoots(FromRoots({1.0, 1.0, 1.0, 1.0}), 0.0, 1.0, {1.0}, 1e-4);
  ExpectRoots(FromRoots({1.0, 1.0, 1.0, 1.0}), 1.0, 1.0, {1.0}, 0.0);
  ExpectRoots(FromRoots({1.0, 1.0, 1.0, 1.0}), 0.99999, 1.00001, {1.0}, 1e-4);
  ExpectRoots(FromRoots({0.5, 0.5, 0.5, 0.5}), -kInf, kInf, {0.5}, 1e-4);
  ExpectRoots(FromRoots({-3.0, -3.0, -3.0, -3.0}, 2.0), -kInf, kInf, {-3.0}, 1e-4);
  ExpectRoots({0.0, 0.0, 0.0, 0.0, -4.0}, -kInf, kInf, {0.0}, 0.0);  // -4 x^4
  // Rounded coefficients: a quadruple root is only defined to about eps^(1/4) ~ 1e-4; the
  // solver reports one to three roots in that cluster and nothing else.
  for (double r : {0.3, 1.7, -2.2}) {
    const std::vector<double> roots = Solve(FromRoots({r, r, r, r}, 0.7), -kInf, kInf);
    ASSERT_GE(roots.size(), 1u) << r;
    ASSERT_LE(roots.size(), 3u) << r;
    for (double x : roots) EXPECT_LE(RelativeError(x, r), 1e-3) << r;
  }
}

TEST(RealRoots, QuarticCloseRoots) {
  // 1 and 1 + 1e-7 next to -2 and 3: the close pair has condition number ~1e8, which limits
  // it to ~1e-8 relative in double precision (any method evaluating p in double); the
  // well-separated roots keep full precision.
  const std::vector<double> c = FromRoots({-2.0, 1.0, 1.0 + 1e-7, 3.0});
  const std::vector<double> roots = Solve(c, -kInf, kInf);
  ASSERT_EQ(roots.size(), 4u);
  EXPECT_LE(RelativeError(roots[0], -2.0), 2 * kEps);
  EXPECT_LE(RelativeError(roots[1], 1.0), 1e-8);
  EXPECT_LE(RelativeError(roots[2], 1.0 + 1e-7), 1e-8);
  EXPECT_LE(RelativeError(roots[3], 3.0), 2 * kEps);
  // The same pair with the interval starting at the smaller root.
  const std::vector<double> upper = Solve(c, 1.0, 2.0);
  ASSERT_EQ(upper.size(), 2u);
  EXPECT_LE(RelativeError(upper[0], 1.0), 1e-8);
  EXPECT_LE(RelativeError(upper[1], 1.0 + 1e-7), 1e-8);
  // Pairs 1e-3 and 1e-5 apart, at their conditioning limit.
  ExpectSimpleRoots({-4.0, 0.5, 0.501, 2.0}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({-4.0, 0.5, 0.50001, 2.0}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({-4.0, 0.5, 0.50001, 2.0}, 1.0, 0.5, 0.50001);
}

TEST(RealRoots, WidelyScaledRoots) {
  ExpectSimpleRoots({1e-4, 1e-2, 1e2, 1e4}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({-1e4, 1e-4, 1.0, 1e4}, 3e-5, -kInf, kInf);
  ExpectSimpleRoots({-1e4, 1e-4, 1.0, 1e4}, 3e-5, 0.0, 10.0);
  ExpectSimpleRoots({-1e4, -1e-4, 1e-4, 1e4}, -2.0, -kInf, kInf);
  // All roots at the same small or large scale: the result is scale invariant.
  for (double scale : {1e-6, 1e-3, 1e3, 1e6}) {
    const std::vector<double> r{-2.0 * scale, -0.5 * scale, 1.5 * scale, 3.0 * scale};
    ExpectSimpleRoots(r, 1.0 / scale, -kInf, kInf);
    ExpectSimpleRoots(r, std::pow(scale, -4.0), -scale, scale);
    ExpectSimpleRoots(r, 1.0, 0.0, kInf);
  }
}

TEST(RealRoots, RootsAtTheIntervalEnds) {
  const std::vector<double> r{-1.25, 0.5, 2.0, 3.5};
  const std::vector<double> c = FromRoots(r);
  ExpectSimpleRoots(r, 1.0, -1.25, 3.5);
  ExpectSimpleRoots(r, 1.0, 0.5, 2.0);
  ExpectSimpleRoots(r, 1.0, -kInf, -1.25);
  ExpectSimpleRoots(r, 1.0, 3.5, kInf);
  ExpectRoots(c, 2.0, 2.0, {2.0}, 0.0);  // point interval at a root
  ExpectRoots(c, 1.0, 1.0, {}, 0.0);     // point interval elsewhere
  // An end one ulp before a root: the root (or the end) once, never both.
  const std::vector<double> near = Solve(c, std::nextafter(2.0, 0.0), 3.0);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_LE(RelativeError(near[0], 2.0), 2 * kEps);
  // 2 itself is outside [2 + ulp, 3], but p(2 + ulp) is within rounding of 0: the end is
  // reported. A genuine gap excludes it.
  ExpectRoots(c, std::nextafter(2.0, 3.0), 3.0, {std::nextafter(2.0, 3.0)}, 0.0);
  ExpectRoots(c, 2.0 + 1e-9, 3.0, {}, 0.0);
  ExpectRoots(c, 0.0, 2.0 - 1e-9, {0.5}, 2 * kEps);
}

TEST(RealRoots, RootsOutsideTheIntervalAreExcluded) {
  const std::vector<double> r{-7.0, -1.0, 4.0, 9.0};
  const std::vector<double> c = FromRoots(r, -0.5);
  ExpectRoots(c, -0.999, 3.999, {}, 0.0);
  ExpectSimpleRoots(r, -0.5, -6.5, 8.5);
  ExpectRoots(c, 9.001, 1e6, {}, 0.0);
  ExpectRoots(c, -kInf, -7.001, {}, 0.0);
  ExpectRoots(c, 10.0, kInf, {}, 0.0);
  ExpectRoots(c, kInf, kInf, {}, 0.0);
  ExpectRoots(c, -kInf, -kInf, {}, 0.0);
}

TEST(RealRoots, LeadingZeroCoefficientsLowerTheDegree) {
  // (x - 1)(x - 2) given as a quartic and a cubic with exact zero leading coefficients.
  ExpectRoots({2.0, -3.0, 1.0, 0.0, 0.0}, -kInf, kInf, {1.0, 2.0}, 0.0);
  ExpectRoots({2.0, -3.0, 1.0, 0.0}, -kInf, kInf, {1.0, 2.0}, 0.0);
  ExpectRoots({-3.0, 2.0, 0.0, 0.0, 0.0}, -kInf, kInf, {1.5}, 0.0);
  // Leading coefficients at rounding-noise level next to O(1) ones are dropped: the result
  // is that of the quadratic, with no spurious root near -1e18 (or anywhere else).
  ExpectRoots({2.0, -3.0, 1.0, 1e-18}, -kInf, kInf, {1.0, 2.0}, 0.0);
  ExpectRoots({2.0, -3.0, 1.0, 1e-18, 1e-18}, -10.0, 10.0, {1.0, 2.0}, 0.0);
  // With an infinite bound, x^4 1e-18 next to x^2 (x^3 dropped) would add roots only ~1e9
  // out (complex here), so it is kept; the real roots stay at full precision.
  ExpectRoots({2.0, -3.0, 1.0, -3e-17, 1e-18}, -kInf, kInf, {1.0, 2.0}, 4 * kEps);
  ExpectRoots({2.0, -3.0, 1.0, 1e-18, 1e-18}, 0.0, kInf, {1.0, 2.0}, 4 * kEps);
  ExpectRoots({2.0, -3.0, 1.0, 1e-18}, -10.0, 10.0, {1.0, 2.0}, 0.0);
  ExpectRoots({2.0, -3.0, 1.0, 1e-18}, 0.0, kInf, {1.0, 2.0}, 0.0);
  ExpectRoots({0.0, 2.0, -3.0, 1.0, 1e-18}, -kInf, kInf, {0.0, 1.0, 2.0}, 0.0);
  ExpectRoots({1.0, 1e-18}, -kInf, kInf, {}, 0.0);
  // The roots +-1e5 of 1e-20 x^4 - 1 are only 1e5 out: genuine, kept. Roots 1e16 times
  // farther out than the others are numerically at infinity and dropped.
  ExpectRoots({-1.0, 0.0, 0.0, 0.0, 1e-20}, -kInf, kInf, {-1e5, 1e5}, 2 * kEps);
  ExpectRoots({1.0, -1.0 - 1e-16, 1e-16}, -kInf, kInf, {1.0}, 2 * kEps);
  ExpectSimpleRoots({1.0, 1e14}, 1e-14, -kInf, kInf);
  // A genuinely small leading coefficient is kept: x^2 - 1 + 1e-6 x^3 has a third root
  // near -1e6, (x - 1)(x - 2)(x - 3)(x - 1e4) 1e-12 keeps its root 1e4.
  const std::vector<double> cubic{-1.0, 0.0, 1.0, 1e-6};
  const std::vector<double> roots = Solve(cubic, -kInf, kInf);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_LE(RelativeError(roots[0], ReferenceRoot(cubic, -1e6)), 4 * kEps);
  EXPECT_LE(RelativeError(roots[1], ReferenceRoot(cubic, -1.0)), 4 * kEps);
  EXPECT_LE(RelativeError(roots[2], ReferenceRoot(cubic, 1.0)), 4 * kEps);
  ExpectSimpleRoots({1.0, 2.0, 3.0, 1e4}, 1e-12, -kInf, kInf);
  ExpectSimpleRoots({1.0, 2.0, 3.0, 1e4}, 1e-12, 0.0, 10.0);
  // Roots near 1e4 make the leading coefficient 1e-16 of the largest one: it is kept.
  ExpectSimpleRoots({1e4, 2e4, 3e4, 4e4}, 1.0, -kInf, kInf);
  ExpectSimpleRoots({1e4, 2e4, 3e4, 4e4}, 1.0, 0.0, 5e4);
  // A small leading coefficient whose term matters on a large interval is kept there
  // (root near -1e12 in [-2e12, 0]) and dropped on a small one.
  ExpectRoots({-1.0, 1.0, 1e-12}, -2e12, 0.0, {ReferenceRoot({-1.0, 1.0, 1e-12}, -1e12)}, 2 * kEps);
  ExpectRoots({-1.0, 1.0, 1e-18}, -10.0, 10.0, {1.0}, 0.0);
}

TEST(RealRoots, ExtremeCoefficientScales) {
  // The coefficients are normalized by a power of two: any common scale gives the same roots.
  for (double scale : {1e-300, 1e-200, 1e-20, 1e20, 1e200, 1e300}) {
    std::vector<double> c{24.0, -50.0, 35.0, -10.0, 1.0};  // roots 1, 2, 3, 4
    for (double& x : c) x *= scale;
    ExpectRoots(c, -kInf, kInf, {1.0, 2.0, 3.0, 4.0}, 1e-13);
    ExpectRoots(c, 1.5, 3.5, {2.0, 3.0}, 1e-13);
  }
  const double max = std::numeric_limits<double>::max();
  ExpectRoots({-max, 0.0, max}, -kInf, kInf, {-1.0, 1.0}, 0.0);
  ExpectRoots({-max, max, -max, max}, -kInf, kInf, {1.0}, 2 * kEps);  // (x - 1)(x^2 + 1)
  // Subnormal coefficients carry few significant bits, which limits the roots.
  std::vector<double> tiny{24.0, -50.0, 35.0, -10.0, 1.0};
  for (double& x : tiny) x *= 1e-310;
  ExpectRoots(tiny, -kInf, kInf, {1.0, 2.0, 3.0, 4.0}, 1e-9);
  // Huge finite intervals are clamped to the root bound, so p cannot overflow at the ends.
  ExpectRoots({24.0, -50.0, 35.0, -10.0, 1.0}, -1e300, 1e300, {1.0, 2.0, 3.0, 4.0}, 1e-13);
  ExpectRoots({24.0, -50.0, 35.0, -10.0, 1.0}, 2.5, 1e300, {3.0, 4.0}, 1e-13);
  // An O(1) root is kept next to a tiny one: x (x + 1)(x^2 + 1) + 1e-18.
  ExpectRoots({1e-18, 1.0, 1.0, 1.0, 1.0}, -kInf, kInf, {-1.0, -1e-18}, 4 * kEps);
  ExpectRoots({1e-18, 1.0, 1.0, 1.0, 1.0}, -2.0, 2.0, {-1.0, -1e-18}, 4 * kEps);
}

TEST(RealRoots, DegenerateInput) {
  double roots[kMaxPolynomialDegree];
  const double zero[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int degree = 0; degree <= 4; ++degree) {
    EXPECT_EQ(real_roots_in_interval(zero, degree, -kInf, kInf, roots), 0);
    EXPECT_EQ(real_roots_in_interval(zero, degree, -1.0, 1.0, roots), 0);
    EXPECT_EQ(real_roots_in_interval(zero, degree, 0.0, 0.0, roots), 0);
  }
  const double constant[1] = {3.0};
  EXPECT_EQ(real_roots_in_interval(constant, 0, -kInf, kInf, roots), 0);
  const double c[5] = {2.0, -3.0, 1.0, 0.0, 0.0};
  EXPECT_EQ(real_roots_in_interval(c, 2, 3.0, 0.0, roots), 0);  // lo > hi
  EXPECT_EQ(real_roots_in_interval(c, 2, std::nan(""), 3.0, roots), 0);
  EXPECT_EQ(real_roots_in_interval(c, 2, 0.0, std::nan(""), roots), 0);
  EXPECT_EQ(real_roots_in_interval(c, kMaxPolynomialDegree + 1, -kInf, kInf, roots), 0);
  EXPECT_EQ(real_roots_in_interval(c, -1, -kInf, kInf, roots), 0);
  EXPECT_EQ(real_roots_in_interval(nullptr, 2, -kInf, kInf, roots), 0);
  EXPECT_EQ(real_roots_in_interval(c, 2, -kInf, kInf, nullptr), 0);
  const double bad[3] = {1.0, std::nan(""), 1.0};
  EXPECT_EQ(real_roots_in_interval(bad, 2, -kInf, kInf, roots), 0);
  const double infinite[3] = {1.0, kInf, 1.0};
  EXPECT_EQ(real_roots_in_interval(infinite, 2, -kInf, kInf, roots), 0);
  EXPECT_EQ(real_roots_in_interval(c, 2, -kInf, kInf, roots), 2);
}

struct RandomStats {
  int polynomials = 0;
  int roots_checked = 0;
  int well_separated = 0;
  int reported = 0;
  int touching_or_merged = 0;
  int counts_checked = 0;  // polynomials whose exact root count was asserted
  double worst_relative_error = 0.0;
  double worst_well_separated_error = 0.0;
  double worst_error_over_condition = 0.0;  // relative error / (kappa eps)
};

std::string Describe(const std::vector<double>& roots, double lead, double lo, double hi) {
  std::ostringstream out;
  out.precision(17);
  out << lead << " * prod (x - r), r =";
  for (double r : roots) out << " " << r;
  out << ", on [" << lo << ", " << hi << "]";
  return out.str();
}

// Solves lead * prod (x - true_roots) on [lo, hi] and checks:
//  - every true root in [lo, hi] is found within 16 kappa eps relative (the first-order
//    effect of rounding the coefficients and of evaluating p in double, with margin);
//    well-separated roots within 1e-12 relative;
//  - every reported root is such a match or a point where |p| is within rounding of 0;
//  - when all roots are resolvable (tolerances well below the gaps) and none lies just
//    outside the interval, exactly the roots in [lo, hi] are reported.
void CheckRandom(const std::vector<double>& true_roots, double lead, double lo, double hi,
                 RandomStats& stats) {
  const std::vector<double> c = FromRoots(true_roots, lead);
  const std::vector<double> roots = Solve(c, lo, hi);
  ++stats.polynomials;
  stats.reported += static_cast<int>(roots.size());
  const std::size_t n = true_roots.size();
  std::vector<double> kappa(n);
  std::vector<double> tolerance(n);
  bool resolvable = true;
  for (std::size_t i = 0; i < n; ++i) {
    kappa[i] = ConditionNumber(c, true_roots, lead, i);
    tolerance[i] = 16.0 * kappa[i] * kEps * std::abs(true_roots[i]);
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && tolerance[i] >= 0.25 * std::abs(true_roots[j] - true_roots[i])) {
        resolvable = false;
      }
    }
    const double r = true_roots[i];
    if ((r < lo && lo - r <= tolerance[i]) || (r > hi && r - hi <= tolerance[i])) {
      resolvable = false;  // may legitimately be reported as the interval end
    }
  }
  int expected_inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = true_roots[i];
    if (r < lo || r > hi) continue;
    ++expected_inside;
    double error = kInf;
    for (double x : roots) error = std::min(error, std::abs(x - r));
    EXPECT_LE(error, tolerance[i]) << "root " << r << " of " << Describe(true_roots, lead, lo, hi);
    const double relative = error / std::abs(r);
    // Well separated: every other root differs by at least 10% of |r| + |r_j| (which
    // bounds kappa by 2 * 10^3).
    bool well_separated = true;
    for (std::size_t j = 0; j < n; ++j) {
      const double gap = std::abs(true_roots[j] - r);
      if (j != i && gap < 0.1 * (std::abs(r) + std::abs(true_roots[j]))) well_separated = false;
    }
    ++stats.roots_checked;
    stats.worst_relative_error = std::max(stats.worst_relative_error, relative);
    if (well_separated) {
      ++stats.well_separated;
      stats.worst_well_separated_error = std::max(stats.worst_well_separated_error, relative);
      EXPECT_LE(relative, 1e-12) << "root " << r << " of " << Describe(true_roots, lead, lo, hi);
    }
    stats.worst_error_over_condition =
        std::max(stats.worst_error_over_condition, relative / (kappa[i] * kEps));
  }
  if (static_cast<int>(roots.size()) != expected_inside) ++stats.touching_or_merged;
  if (resolvable) {
    ++stats.counts_checked;
    EXPECT_EQ(static_cast<int>(roots.size()), expected_inside)
        << Describe(true_roots, lead, lo, hi);
  }
  for (double x : roots) {
    bool near_true_root = false;
    for (std::size_t i = 0; i < n; ++i) {
      near_true_root = near_true_root || std::abs(x - true_roots[i]) <= tolerance[i];
    }
    const double residual = std::abs(static_cast<double>(EvaluateWide(c, x)));
    EXPECT_TRUE(near_true_root || residual <= 16.0 * kEps * Magnitude(c, x))
        << "spurious root " << x << " of " << Describe(true_roots, lead, lo, hi);
  }
}

void Print(const char* name, const RandomStats& s) {
  std::printf(
      "[ %s ] %d polynomials (exact count asserted for %d), %d roots checked (%d well "
      "separated), %d reported, %d with a merged/touching cluster; worst relative error %.3g "
      "(well separated %.3g), worst error / (kappa eps) %.3g\n",
      name, s.polynomials, s.counts_checked, s.roots_checked, s.well_separated, s.reported,
      s.touching_or_merged, s.worst_relative_error, s.worst_well_separated_error,
      s.worst_error_over_condition);
}

TEST(RealRoots, RandomQuartics) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> root(-10.0, 10.0);
  std::uniform_real_distribution<double> exponent(-3.0, 3.0);
  std::uniform_real_distribution<double> end(-12.0, 12.0);
  RandomStats stats;
  for (int n = 0; n < 20000; ++n) {
    std::vector<double> r{root(rng), root(rng), root(rng), root(rng)};
    std::sort(r.begin(), r.end());
    const double lead = (rng() & 1 ? 1.0 : -1.0) * std::pow(10.0, exponent(rng));
    double lo = -kInf;
    double hi = kInf;
    switch (n % 4) {
      case 0:
        break;
      case 1:
        lo = -10.0, hi = 10.0;
        break;
      case 2:
        lo = 0.0;
        break;
      default:
        lo = end(rng), hi = end(rng);
        if (lo > hi) std::swap(lo, hi);
    }
    CheckRandom(r, lead, lo, hi, stats);
    if (HasFailure()) break;
  }
  Print("RandomQuartics", stats);
  EXPECT_LE(stats.worst_relative_error, 1e-9);
}

// Quartics with a close pair (gap 1e-8 .. 1e-2 relative) and a scale factor on all roots:
// exercises the touching/merging rules and scale invariance.
TEST(RealRoots, RandomQuarticsWithClosePairs) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> root(-10.0, 10.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomStats stats;
  for (int n = 0; n < 5000; ++n) {
    const double scale = std::pow(10.0, -4.0 + 8.0 * unit(rng));
    const double pair = root(rng);
    const double gap = std::abs(pair) * std::pow(10.0, -8.0 + 6.0 * unit(rng));
    std::vector<double> r{pair * scale, (pair + gap) * scale, root(rng) * scale, root(rng) * scale};
    std::sort(r.begin(), r.end());
    CheckRandom(r, 1.0 / (scale * scale), -kInf, kInf, stats);
    if (HasFailure()) break;
  }
  Print("RandomQuarticsWithClosePairs", stats);
}

TEST(RealRoots, RandomCubicsAndQuadratics) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> root(-10.0, 10.0);
  std::uniform_real_distribution<double> exponent(-3.0, 3.0);
  std::uniform_real_distribution<double> end(-12.0, 12.0);
  RandomStats stats;
  for (int n = 0; n < 20000; ++n) {
    std::vector<double> r(2 + n % 2);
    for (double& x : r) x = root(rng);
    std::sort(r.begin(), r.end());
    const double lead = (rng() & 1 ? 1.0 : -1.0) * std::pow(10.0, exponent(rng));
    double lo = -kInf;
    double hi = kInf;
    if (n % 3 == 1) {
      lo = end(rng), hi = end(rng);
      if (lo > hi) std::swap(lo, hi);
    }
    CheckRandom(r, lead, lo, hi, stats);
    if (HasFailure()) break;
  }
  Print("RandomCubicsAndQuadratics", stats);
  EXPECT_LE(stats.worst_relative_error, 1e-9);
}

// Random coefficients (real and complex roots, widely scaled coefficients, random degree
// and interval): every reported root has a residual within rounding, and every sign change
// of p (evaluated in long double) on a fine grid over the interval has a reported root in it.
TEST(RealRoots, RandomCoefficients) {
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int polynomials = 0;
  int sign_changes = 0;
  int reported = 0;
  for (int n = 0; n < 4000; ++n) {
    const int degree = 1 + n % 4;
    std::vector<double> c(degree + 1);
    for (double& x : c) x = normal(rng) * (n % 2 ? std::pow(10.0, 12.0 * unit(rng) - 6.0) : 1.0);
    double lo = -kInf;
    double hi = kInf;
    if (n % 3 != 0) {
      lo = 10.0 * normal(rng), hi = 10.0 * normal(rng);
      if (lo > hi) std::swap(lo, hi);
    }
    const std::vector<double> roots = Solve(c, lo, hi);
    ++polynomials;
    reported += static_cast<int>(roots.size());
    for (double x : roots) {
      const double residual = std::abs(static_cast<double>(EvaluateWide(c, x)));
      EXPECT_LE(residual, 16.0 * kEps * Magnitude(c, x))
          << "root " << x << " of " << ::testing::PrintToString(c) << " on [" << lo << ", " << hi
          << "]";
    }
    // The grid spans the interval, or the region of all roots (Cauchy bound) if infinite.
    double bound = 0.0;
    for (int k = 0; k < degree; ++k) bound = std::max(bound, std::abs(c[k] / c[degree]));
    const double a = std::max(lo, -1.0 - bound);
    const double b = std::min(hi, 1.0 + bound);
    if (!(a < b)) continue;
    constexpr int kGrid = 2000;
    double previous_x = a;
    long double previous = EvaluateLong(c, a);
    for (int g = 1; g <= kGrid; ++g) {
      const double x = a + (b - a) * g / kGrid;
      const long double value = EvaluateLong(c, x);
      if ((previous < 0 && value > 0) || (previous > 0 && value < 0)) {
        ++sign_changes;
        bool found = false;
        for (double r : roots) found = found || (r >= previous_x && r <= x);
        EXPECT_TRUE(found) << "sign change in [" << previous_x << ", " << x << "], degree "
                           << degree;
      }
      previous = value;
      previous_x = x;
    }
    if (HasFailure()) break;
  }
  std::printf(
      "[ RandomCoefficients ] %d polynomials, %d roots reported, %d grid sign changes "
      "all matched\n",
      polynomials, reported, sign_changes);
}

}  // namespace

// Degrees 5 and 6 serve the fixed-duration cases (the quintic of VEL with free peaks).
TEST(RealRoots, QuinticAndSexticFromFactors) {
  // (x - 1)(x - 2)(x + 3)(x - 0.5)(x + 0.25), expanded by repeated multiplication.
  const double factors[] = {1.0, 2.0, -3.0, 0.5, -0.25, 4.0};
  for (int degree : {5, 6}) {
    double c[7] = {1.0};
    for (int f = 0; f < degree; ++f) {
      for (int k = f + 1; k >= 1; --k) c[k] = c[k - 1] - factors[f] * c[k];
      c[0] = -factors[f] * c[0];
    }
    double roots[kMaxPolynomialDegree];
    const int n = real_roots_in_interval(c, degree, -10.0, 10.0, roots);
    ASSERT_EQ(n, degree);
    std::vector<double> want(factors, factors + degree);
    std::sort(want.begin(), want.end());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(roots[i], want[i], 1e-12) << "degree " << degree;
  }
}
