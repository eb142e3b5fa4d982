// otgen::real_roots_in_interval: the isolating finders by degree (see otgen/roots.hpp).
#include "otgen/roots.hpp"

#include "high_degree_roots.hpp"
#include "low_degree_roots.hpp"

namespace otgen {

int real_roots_in_interval(const double* coefficients, int degree, double lo, double hi,
                           double* roots) noexcept {
  if (coefficients == nullptr || roots == nullptr) return 0;
  if (degree < 0 || degree > kMaxPolynomialDegree) return 0;
  if (degree > 4) return detail::high_degree_roots(coefficients, degree, lo, hi, roots);
  return detail::low_degree_roots(coefficients, degree, lo, hi, roots);
}

}  // namespace otgen
