#include "real_roots.hpp"

#include <algorithm>
#include <stdexcept>

namespace otgen::exact {

namespace {

using Polynomial = std::vector<cln::cl_RA>;  // ascending coefficients, no leading zero

void trim(Polynomial& p) {
  while (!p.empty() && cln::zerop(p.back())) p.pop_back();
}

int degree(const Polynomial& p) { return static_cast<int>(p.size()) - 1; }

template <typename Number>
Number evaluate(const std::vector<Number>& p, const Number& x) {
  Number y = 0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) y = y * x + *it;
  return y;
}

Polynomial derivative(const Polynomial& p) {
  Polynomial d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(p[k] * static_cast<int>(k));
  trim(d);
  return d;
}

// Quotient and remainder of a by b (b non-zero).
void divide(Polynomial a, const Polynomial& b, Polynomial& quotient, Polynomial& remainder) {
  quotient.assign(std::max(0, degree(a) - degree(b) + 1), 0);
  while (!a.empty() && degree(a) >= degree(b)) {
    const int shift = degree(a) - degree(b);
    const cln::cl_RA factor = a.back() / b.back();
    quotient[shift] = factor;
    for (int k = 0; k <= degree(b); ++k) a[shift + k] = a[shift + k] - factor * b[k];
    a.pop_back();  // exactly zero by construction
    trim(a);
  }
  remainder = a;
}

Polynomial monic(Polynomial p) {
  const cln::cl_RA lead = p.back();
  for (cln::cl_RA& c : p) c = c / lead;
  return p;
}

Polynomial gcd(Polynomial a, Polynomial b) {
  while (!b.empty()) {
    Polynomial q, r;
    divide(a, b, q, r);
    a = std::move(b);
    b = std::move(r);
  }
  return monic(a);
}

int sign(const cln::cl_R& x) { return cln::plusp(x) ? 1 : cln::minusp(x) ? -1 : 0; }

class SturmSequence {
 public:
  explicit SturmSequence(const Polynomial& square_free) {
    chain_.push_back(square_free);
    chain_.push_back(derivative(square_free));
    while (!chain_.back().empty() && degree(chain_.back()) > 0) {
      Polynomial q, r;
      divide(chain_[chain_.size() - 2], chain_.back(), q, r);
      if (r.empty()) break;
      for (cln::cl_RA& c : r) c = -c;
      chain_.push_back(r);
    }
  }
  // Sign changes along the sequence at x (zeros skipped).
  int variations(const cln::cl_RA& x) const {
    int changes = 0, last = 0;
    for (const Polynomial& p : chain_) {
      const int s = sign(evaluate(p, x));
      if (s == 0) continue;
      if (last != 0 && s != last) ++changes;
      last = s;
    }
    return changes;
  }
  // Distinct roots in (a, b], a not a root (Sturm's theorem; at a root b the first member
  // vanishes and the rest has the signs just after b).
  int roots_in(const cln::cl_RA& a, const cln::cl_RA& b) const {
    return variations(a) - variations(b);
  }

 private:
  std::vector<Polynomial> chain_;
};

// The root of square-free q in (lo, hi), where q(lo) and q(hi) are non-zero with opposite
// signs and 0 is not inside, to the precision of `format` relative to the root.
cln::cl_R refine(const Polynomial& q, const cln::cl_RA& lo_exact, const cln::cl_RA& hi_exact,
                 cln::float_format_t format) {
  std::vector<cln::cl_R> qf, df;
  for (const cln::cl_RA& c : q) qf.push_back(cln::cl_float(c, format));
  for (const cln::cl_RA& c : derivative(q)) df.push_back(cln::cl_float(c, format));
  const int sign_lo = sign(evaluate(q, lo_exact));
  cln::cl_R lo = cln::cl_float(lo_exact, format), hi = cln::cl_float(hi_exact, format);
  cln::cl_R x = (lo + hi) / 2;
  const cln::cl_R tiny = 16 * cln::float_epsilon(format);
  for (int iteration = 0; iteration < 2000; ++iteration) {
    const cln::cl_R f = evaluate(qf, x);
    if (cln::zerop(f)) return x;
    if (sign(f) == sign_lo) {
      lo = x;
    } else {
      hi = x;
    }
    const cln::cl_R d = evaluate(df, x);
    cln::cl_R next = cln::zerop(d) ? (lo + hi) / 2 : x - f / d;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    const cln::cl_R step = cln::abs(next - x);
    x = next;
    const cln::cl_R scale = cln::abs(x);
    if (step <= tiny * scale || hi - lo <= tiny * scale) return x;
  }
  return x;
}

// Splits (a, b] at a point that is not a root of q, near the middle.
cln::cl_RA split_point(const Polynomial& q, const cln::cl_RA& a, const cln::cl_RA& b) {
  for (int k : {8, 7, 9, 6, 10, 5, 11}) {  // at most degree(q) of them are roots
    const cln::cl_RA m = a + (b - a) * k / 16;
    if (!cln::zerop(evaluate(q, m))) return m;
  }
  throw std::logic_error("real_roots: no split point (degree above 6?)");
}

void isolate(const Polynomial& q, const SturmSequence& sturm, const cln::cl_RA& a,
             const cln::cl_RA& b, int count, cln::float_format_t format,
             std::vector<cln::cl_R>& roots) {
  if (count == 0) return;
  if (count == 1) {
    if (cln::zerop(evaluate(q, b))) {
      roots.push_back(b);
    } else if (cln::minusp(a) && cln::plusp(b)) {
      // Keep 0 out of the bracket, so that the root is refined relative to itself.
      const cln::cl_RA at_zero = evaluate(q, cln::cl_RA(0));
      if (cln::zerop(at_zero)) {
        roots.push_back(cln::cl_RA(0));
      } else if (sign(at_zero) == sign(evaluate(q, b))) {
        roots.push_back(refine(q, a, 0, format));
      } else {
        roots.push_back(refine(q, 0, b, format));
      }
    } else {
      roots.push_back(refine(q, a, b, format));
    }
    return;
  }
  const cln::cl_RA m = split_point(q, a, b);
  const int left = sturm.roots_in(a, m);
  isolate(q, sturm, a, m, left, format, roots);
  isolate(q, sturm, m, b, count - left, format, roots);
}

}  // namespace

RealRoots real_roots(std::vector<cln::cl_RA> coefficients, cln::float_format_t format) {
  RealRoots result;
  Polynomial p = std::move(coefficients);
  trim(p);
  if (p.empty()) {
    result.identically_zero = true;
    return result;
  }
  if (degree(p) == 0) return result;
  // The square-free part has the same roots, each simple: Newton converges quadratically
  // and the sign changes at every root.
  Polynomial quotient, remainder;
  divide(p, gcd(p, derivative(p)), quotient, remainder);
  const Polynomial q = quotient;
  // Cauchy's bound: every root lies strictly inside (-bound, bound).
  cln::cl_RA bound = 0;
  for (int k = 0; k < degree(q); ++k) bound = cln::max(bound, cln::abs(q[k] / q.back()));
  bound = bound + 1;
  const SturmSequence sturm(q);
  isolate(q, sturm, -bound, bound, sturm.roots_in(-bound, bound), format, result.roots);
  return result;
}

}  // namespace otgen::exact
