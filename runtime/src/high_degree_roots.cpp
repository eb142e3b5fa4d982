#include "high_degree_roots.hpp"

#include <algorithm>
#include <cmath>

#include "low_degree_roots.hpp"
#include "otgen/roots.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

namespace {

void evaluate(const double* c, int n, double x, double& p, double& dp, double& mag) noexcept {
  p = c[n];
  dp = 0.0;
  mag = std::abs(c[n]);
  const double ax = std::abs(x);
  for (int k = n - 1; k >= 0; --k) {
    dp = dp * x + p;
    p = p * x + c[k];
    mag = mag * ax + std::abs(c[k]);
  }
}

// The root in [a, b] where p changes sign (p(a) = pa, p(b) = pb, opposite signs).
double solve_piece(const double* c, int n, double a, double b, double pa) noexcept {
  double x = 0.5 * (a + b);
  for (int i = 0; i < tolerance::kNewtonIterations; ++i) {
    double p, dp, mag;
    evaluate(c, n, x, p, dp, mag);
    if (p == 0.0) return x;
    if ((p > 0.0) == (pa > 0.0)) {
      a = x;
    } else {
      b = x;
    }
    double next = dp != 0.0 ? x - p / dp : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);  // Newton left the bracket
    if (std::abs(next - x) <=
            tolerance::kHighDegreeConverged * std::max(std::abs(x), std::abs(next)) ||
        b - a <= tolerance::kHighDegreeConverged * std::max(std::abs(a), std::abs(b))) {
      return next;
    }
    x = next;
  }
  return x;
}

}  // namespace

int high_degree_roots(const double* c, int degree, double lo, double hi, double* roots) noexcept {
  if (degree < 1 || degree > kMaxPolynomialDegree || !(lo <= hi) || !std::isfinite(lo) ||
      !std::isfinite(hi)) {
    return 0;
  }
  // A zero leading coefficient lowers the degree (by one: the finder below drops more).
  const int effective = c[degree] == 0.0 ? degree - 1 : degree;
  if (effective <= 4) return low_degree_roots(c, effective, lo, hi, roots);
  if (effective < degree) return high_degree_roots(c, effective, lo, hi, roots);
  double derivative[kMaxPolynomialDegree];
  for (int k = 0; k < degree; ++k) derivative[k] = (k + 1) * c[k + 1];
  double points[kMaxPolynomialDegree + 2];
  int m = 0;
  points[m++] = lo;
  double critical[kMaxPolynomialDegree];
  const int nc = high_degree_roots(derivative, degree - 1, lo, hi, critical);
  for (int i = 0; i < nc; ++i) {
    if (critical[i] > lo && critical[i] < hi) points[m++] = critical[i];
  }
  points[m++] = hi;
  double values[kMaxPolynomialDegree + 2];
  bool zero[kMaxPolynomialDegree + 2];
  for (int i = 0; i < m; ++i) {
    double dp, mag;
    evaluate(c, degree, points[i], values[i], dp, mag);
    zero[i] = std::abs(values[i]) <= tolerance::kHighDegreeZero * mag;
  }
  int n = 0;
  for (int i = 0; i < m && n < kMaxPolynomialDegree; ++i) {
    if (zero[i]) {
      roots[n++] = points[i];  // a touching root, or a root at an end
    } else if (i + 1 < m && !zero[i + 1] && (values[i] > 0.0) != (values[i + 1] > 0.0)) {
      roots[n++] = solve_piece(c, degree, points[i], points[i + 1], values[i]);
    }
  }
  // Distinct, ascending (pieces come in order; merge roots a few ulps apart).
  int distinct = 0;
  for (int i = 0; i < n; ++i) {
    if (distinct > 0 && std::abs(roots[i] - roots[distinct - 1]) <=
                            tolerance::kSameRoot * std::max(1.0, std::abs(roots[i]))) {
      continue;
    }
    roots[distinct++] = roots[i];
  }
  return distinct;
}

}  // namespace otgen::detail
