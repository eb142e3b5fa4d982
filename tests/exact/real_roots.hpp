// Every real root of a univariate polynomial with exact rational coefficients, isolated
// exactly (square-free part, Sturm sequence, bisection at rational points) and refined to
// the precision of a float format (Newton steps kept inside the exact bracket, bisection
// where a step leaves it). Rational roots met on the way are returned exactly.
#pragma once

#include <cln/float.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <vector>

namespace otgen::exact {

struct RealRoots {
  std::vector<cln::cl_R> roots;   // distinct, ascending
  bool identically_zero = false;  // every coefficient is zero: every u is a root
};

// coefficients[k] multiplies u^k.
RealRoots real_roots(std::vector<cln::cl_RA> coefficients, cln::float_format_t format);

}  // namespace otgen::exact
