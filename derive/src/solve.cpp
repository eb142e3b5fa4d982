#include "derive/solve.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>

namespace otgen::derive {

using GiNaC::ex;

namespace {
std::string str(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}
}  // namespace

ex solve_linear(const ex& zero_expr, const GiNaC::symbol& x) {
  const ex n = GiNaC::expand(GiNaC::numer(GiNaC::normal(zero_expr)));
  if (n.degree(x) != 1) {
    throw std::runtime_error("solve_linear: not linear in " + x.get_name() + ": " + str(n));
  }
  return GiNaC::normal(-n.coeff(x, 0) / n.coeff(x, 1));
}

Definition solve_pure_quadratic(const ex& zero_expr, const GiNaC::symbol& x, int sign) {
  const ex n = GiNaC::expand(GiNaC::numer(GiNaC::normal(zero_expr)));
  if (n.degree(x) != 2 || !n.coeff(x, 1).is_zero()) {
    throw std::runtime_error("solve_pure_quadratic: not c2 x^2 + c0 in " + x.get_name() + ": " +
                             str(n));
  }
  Definition d;
  d.name = x;
  d.value = GiNaC::normal(-n.coeff(x, 0) / n.coeff(x, 2));
  d.is_sqrt = true;
  d.sign = sign >= 0 ? 1 : -1;
  return d;
}

Elimination eliminate(const ex& p, const ex& q, const GiNaC::symbol& x) {
  ex high = GiNaC::expand(GiNaC::numer(GiNaC::normal(p)));
  ex low = GiNaC::expand(GiNaC::numer(GiNaC::normal(q)));
  if (low.degree(x) > high.degree(x)) std::swap(high, low);
  if (low.degree(x) == 1) {
    const ex value = solve_linear(low, x);
    return {GiNaC::expand(GiNaC::numer(GiNaC::normal(high.subs(x == value)))), value};
  }
  if (low.degree(x) != 2) {
    throw std::runtime_error("eliminate: lower degree in " + x.get_name() +
                             " is not 1 or 2: " + str(low));
  }
  // The pseudo-remainder vanishes wherever both do; it is linear in x and gives x back.
  const ex rest = GiNaC::expand(GiNaC::prem(high, low, x));
  if (rest.degree(x) != 1) {
    throw std::runtime_error("eliminate: remainder not linear in " + x.get_name() + ": " +
                             str(rest));
  }
  const ex value = solve_linear(rest, x);
  return {GiNaC::expand(GiNaC::numer(GiNaC::normal(low.subs(x == value)))), value};
}

namespace {
// The numeric coefficient of e's leading term along `order` (e a polynomial in them).
GiNaC::numeric leading_numeric(const ex& e, const std::vector<ex>& order, std::size_t first) {
  for (std::size_t i = first; i < order.size(); ++i) {
    if (!e.has(order[i])) continue;
    return leading_numeric(e.coeff(order[i], e.degree(order[i])), order, i + 1);
  }
  return GiNaC::is_a<GiNaC::numeric>(e) ? GiNaC::ex_to<GiNaC::numeric>(e) : GiNaC::numeric(1);
}
}  // namespace

std::vector<ex> polynomial_coefficients(const ex& zero_expr, const GiNaC::symbol& u,
                                        const std::vector<ex>& order) {
  ex n = GiNaC::expand(GiNaC::numer(GiNaC::normal(zero_expr)));
  while (!n.is_zero() && n.coeff(u, 0).is_zero()) n = GiNaC::expand(n / u);
  if (n.is_zero()) throw std::runtime_error("polynomial_coefficients: identically zero");
  const int degree = n.degree(u);
  if (degree > 6) {
    throw std::runtime_error("polynomial_coefficients: degree " + std::to_string(degree) +
                             " above 6");
  }
  ex scale = n.integer_content();
  const ex lead = GiNaC::expand(n.coeff(u, degree));
  if (GiNaC::is_a<GiNaC::numeric>(lead)) {
    scale = lead;
  } else if (leading_numeric(lead, order, 0).is_negative()) {
    scale = -scale;
  }
  std::vector<ex> c;
  for (int k = 0; k <= degree; ++k) c.push_back(GiNaC::expand(n.coeff(u, k) / scale));
  return c;
}

void add_linear_duration_bounds(CaseDerivation& c, const GiNaC::symbol& u) {
  // Single durations and sums of two: t1 + t7 of the swing case is linear where each
  // alone is not.
  std::vector<ex> sums;
  for (std::size_t i = 0; i < c.durations.size(); ++i) {
    sums.push_back(c.durations[i]);
    for (std::size_t j = i + 1; j < c.durations.size(); ++j) {
      sums.push_back(c.durations[i] + c.durations[j]);
    }
  }
  auto known = [](const std::vector<ex>& list, const ex& b) {
    for (const ex& e : list) {
      if ((e - b).is_zero()) return true;
    }
    return false;
  };
  for (const ex& d : sums) {
    const ex e = GiNaC::expand(GiNaC::normal(d));
    if (GiNaC::normal(e).denom().has(u) || e.degree(u) != 1) continue;
    const ex slope = e.coeff(u, 1);
    if (!GiNaC::is_a<GiNaC::numeric>(slope)) continue;
    const ex bound = GiNaC::normal(-e.coeff(u, 0) / slope);
    auto& list =
        GiNaC::ex_to<GiNaC::numeric>(slope).is_positive() ? c.lower_bounds : c.upper_bounds;
    if (!known(list, bound)) list.push_back(bound);
  }
}

}  // namespace otgen::derive
