#include "generator/from_ginac.hpp"

#include <sstream>
#include <stdexcept>

namespace otgen::generator {

using GiNaC::ex;
using GiNaC::numeric;

int Lowering::rational(const ex& e) {
  const ex nd = GiNaC::normal(e).numer_denom();
  ex num = GiNaC::expand(nd.op(0)), den = GiNaC::expand(nd.op(1));
  // numer_denom is unique only up to a constant factor: fix it by making the denominator's
  // leading coefficient (in our variable order) one.
  const numeric lead = leading_coefficient(den, 0);
  num = GiNaC::expand(num / lead);
  den = GiNaC::expand(den / lead);
  if (GiNaC::is_a<numeric>(den)) return horner(GiNaC::expand(num / den), 0);
  return program_.quotient(horner(num, 0), horner(den, 0));
}

numeric Lowering::leading_coefficient(const ex& p, std::size_t first) const {
  for (std::size_t i = first; i < variables_.size(); ++i) {
    const ex& x = variables_[i].symbol;
    if (!p.has(x)) continue;
    return leading_coefficient(p.coeff(x, p.degree(x)), i + 1);
  }
  if (!GiNaC::is_a<numeric>(p)) {
    std::ostringstream os;
    os << "leading_coefficient: not a polynomial in the known variables: " << p;
    throw std::runtime_error(os.str());
  }
  return GiNaC::ex_to<numeric>(p);
}

int Lowering::horner(const ex& p, std::size_t first) {
  for (std::size_t i = first; i < variables_.size(); ++i) {
    const ex& x = variables_[i].symbol;
    if (!p.has(x)) continue;
    const int degree = p.degree(x);
    if (p.ldegree(x) < 0) throw std::runtime_error("horner: negative power");
    // ((c_d x^g + c_k) x^g' + ...): gaps between non-zero coefficients become powers.
    int result = horner(p.coeff(x, degree), i + 1);
    int pending = 0;  // power of x still to multiply into result
    for (int k = degree - 1; k >= 0; --k) {
      ++pending;
      const ex c = p.coeff(x, k);
      if (c.is_zero()) continue;
      const int scaled = program_.product({result, program_.power(variables_[i].node, pending)});
      result = program_.sum({{scaled, false}, {horner(c, i + 1), false}});
      pending = 0;
    }
    if (pending > 0)
      result = program_.product({result, program_.power(variables_[i].node, pending)});
    return result;
  }
  if (!GiNaC::is_a<numeric>(p) || !GiNaC::ex_to<numeric>(p).is_rational()) {
    std::ostringstream os;
    os << "horner: leftover that is not a rational number: " << p;
    throw std::runtime_error(os.str());
  }
  return program_.constant(GiNaC::ex_to<numeric>(p).to_double());
}

}  // namespace otgen::generator
