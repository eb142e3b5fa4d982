#include "derive/solve.hpp"

#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace otgen::derive {

using GiNaC::ex;
using GiNaC::lst;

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

namespace {

// The dimension of an expression in normalized time (jMax = 1: accelerations and durations 1,
// velocities 2, positions 3; u an acceleration or a duration); -1 where it is not homogeneous.
int time_weight(const ex& e, const Symbols& s) {
  const GiNaC::symbol lambda("lambda");
  const ex l2 = GiNaC::pow(lambda, 2), l3 = GiNaC::pow(lambda, 3);
  const lst scaled{s.dp == s.dp * l3,     s.v0 == s.v0 * l2,         s.a0 == s.a0 * lambda,
                   s.vf == s.vf * l2,     s.af == s.af * lambda,     s.vMax == s.vMax * l2,
                   s.vMin == s.vMin * l2, s.aMax == s.aMax * lambda, s.aMin == s.aMin * lambda,
                   s.tf == s.tf * lambda, s.u == s.u * lambda};
  const ex ratio = GiNaC::normal(e.subs(scaled) / e);
  for (int w = 0; w <= 8; ++w) {
    if (GiNaC::normal(ratio - GiNaC::pow(lambda, w)).is_zero()) return w;
  }
  return -1;
}

}  // namespace

void add_input_conditions(CaseDerivation& c, const Symbols& s) {
  if (!c.has_polynomial() || !c.definitions.empty()) return;
  const GiNaC::symbol& u = s.u;
  // An interval that contains the case's (a lower and an upper bound of it), of accelerations
  // within the span the runtime's margin takes (see axis.cpp); whether it lies at u >= 0, where a
  // denominator c u is positive.
  const auto acceleration = [&](const ex& b) { return b.is_zero() || time_weight(b, s) == 1; };
  // A denominator c u needs the interval within [0, aMax - aMin] (the runtime's margin takes the
  // denominator at most 4 accelerations).
  std::optional<ex> lo, hi;
  bool u_nonnegative = false, u_within_span = false;
  for (const ex& b : c.lower_bounds) {
    u_nonnegative = u_nonnegative || b.is_zero();
    if (!lo && acceleration(b)) lo = b;
  }
  for (const ex& b : c.upper_bounds) {
    u_within_span = u_within_span || GiNaC::normal(b - (s.aMax - s.aMin)).is_zero();
    if (!hi && acceleration(b)) hi = b;
  }
  if (u_nonnegative) lo = ex(0);
  const bool u_denominator_positive = u_nonnegative && u_within_span;
  // Each >= 0 for a valid candidate. Of the levels only the side a ramp heads for: a ramp up ends
  // above where it starts, so its level's margin to aMin follows from the one before (the start's
  // is the input's, inside the limits).
  std::vector<ex> margins;
  ex a = s.a0;
  for (std::size_t k = 0; k < 7; ++k) {
    margins.push_back(c.durations[k]);
    a = a + c.jerk_signs[k] * c.durations[k];
    if (k + 1 < 7 && c.jerk_signs[k] > 0) margins.push_back(s.aMax - a);
    if (k + 1 < 7 && c.jerk_signs[k] < 0) margins.push_back(a - s.aMin);
  }
  for (const ex& margin : margins) {
    const ex r = GiNaC::normal(margin);
    if (!r.has(u)) continue;
    ex numerator = GiNaC::expand(GiNaC::numer(r)), denominator = GiNaC::expand(GiNaC::denom(r));
    // The denominator: c u (u in [0, aMax - aMin]), c aMax or c (-aMin), with a number
    // 0 < |c| <= 4.
    const int m = denominator.degree(u), i = denominator.degree(s.aMax);
    const int j = denominator.degree(s.aMin);
    if (m != denominator.ldegree(u) || i != denominator.ldegree(s.aMax) ||
        j != denominator.ldegree(s.aMin) || m + i + j != 1 || (m == 1 && !u_denominator_positive)) {
      continue;
    }
    const ex factor = GiNaC::normal(
        denominator / (GiNaC::pow(u, m) * GiNaC::pow(s.aMax, i) * GiNaC::pow(-s.aMin, j)));
    if (!GiNaC::is_a<GiNaC::numeric>(factor) || factor.is_zero()) continue;
    if (GiNaC::ex_to<GiNaC::numeric>(factor).is_negative()) numerator = -numerator;
    if (abs(GiNaC::ex_to<GiNaC::numeric>(factor)) > 4) continue;
    const int degree = numerator.degree(u);
    if (degree < 1 || degree > 2 || numerator.ldegree(u) < 0) continue;
    const ex c2 = numerator.coeff(u, 2), c1 = numerator.coeff(u, 1), c0 = numerator.coeff(u, 0);
    if (degree == 2 && !GiNaC::is_a<GiNaC::numeric>(c2)) continue;
    // The largest value over u: a downward parabola's at its vertex, anywhere; otherwise at one
    // of the interval's ends.
    std::vector<ex> values;
    if (degree == 2 && GiNaC::ex_to<GiNaC::numeric>(c2).is_negative()) {
      values.push_back(GiNaC::normal(c0 - c1 * c1 / (4 * c2)));
    } else if (lo && hi) {
      values.push_back(GiNaC::normal(numerator.subs(u == *lo)));
      values.push_back(GiNaC::normal(numerator.subs(u == *hi)));
    } else {
      continue;
    }
    for (const ex& v : values) {
      if (!v.is_zero() && time_weight(v, s) != 2) {
        throw std::runtime_error("add_input_conditions: a condition of " + c.solver_name() +
                                 " is not a velocity");
      }
    }
    // (A condition that holds whatever the inputs, or one known already, is left out.)
    bool trivial = false;
    for (const ex& v : values) {
      trivial = trivial ||
                (GiNaC::is_a<GiNaC::numeric>(v) && !GiNaC::ex_to<GiNaC::numeric>(v).is_negative());
    }
    bool known = false;
    for (const auto& other : c.input_conditions) {
      bool same = other.size() == values.size();
      for (std::size_t k = 0; same && k < values.size(); ++k) {
        const ex ratio = GiNaC::normal(values[k] / other[k]);
        same =
            GiNaC::is_a<GiNaC::numeric>(ratio) && GiNaC::ex_to<GiNaC::numeric>(ratio).is_positive();
      }
      known = known || same;
    }
    if (!trivial && !known) c.input_conditions.push_back(values);
  }
}

}  // namespace otgen::derive
