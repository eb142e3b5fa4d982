#include "generator/program.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace otgen::generator {

OpCounts& OpCounts::operator+=(const OpCounts& o) {
  add += o.add;
  mul += o.mul;
  div += o.div;
  sqrt += o.sqrt;
  other += o.other;
  return *this;
}

namespace {
std::string key_of(const Node& n) {
  char buf[64];
  std::string key = std::to_string(static_cast<int>(n.kind)) + ":";
  switch (n.kind) {
    case Kind::Constant:
      std::snprintf(buf, sizeof buf, "%a", n.value);
      return key + buf;
    case Kind::Input:
      return key + n.name;
    case Kind::Sum:
      for (const Term& t : n.terms) {
        key.push_back(t.negative ? '-' : '+');
        key.append(std::to_string(t.node));
      }
      return key;
    default:
      for (int a : n.args) {
        key.append(std::to_string(a));
        key.push_back(',');
      }
      return key;
  }
}
}  // namespace

int Program::intern(Node n) {
  const std::string key = key_of(n);
  const auto it = index_.find(key);
  if (it != index_.end()) return it->second;
  nodes_.push_back(std::move(n));
  const int id = static_cast<int>(nodes_.size()) - 1;
  index_.emplace(key, id);
  return id;
}

int Program::constant(double value) {
  if (value == 0.0) value = 0.0;  // no negative zero literals
  return intern({Kind::Constant, value, {}, {}, {}});
}

int Program::input(const std::string& name) { return intern({Kind::Input, 0.0, name, {}, {}}); }

int Program::sum(std::vector<Term> terms) {
  // Fold negative constant factors into the sign of the term, drop zeros.
  std::vector<Term> folded;
  for (Term t : terms) {
    const Node& n = nodes_[t.node];
    if (n.kind == Kind::Constant && n.value == 0.0) continue;
    if (n.kind == Kind::Constant && n.value < 0.0) {
      t = {constant(-n.value), !t.negative};
    } else if (n.kind == Kind::Product && nodes_[n.args[0]].kind == Kind::Constant &&
               nodes_[n.args[0]].value < 0.0) {
      std::vector<int> f = n.args;
      f[0] = constant(-nodes_[f[0]].value);
      t = {product(f), !t.negative};
    }
    folded.push_back(t);
  }
  if (folded.empty()) return constant(0.0);
  if (folded.size() == 1 && !folded[0].negative) return folded[0].node;
  // A positive term first so the printed sum needs no leading negation.
  std::stable_partition(folded.begin(), folded.end(), [](const Term& t) { return !t.negative; });
  if (folded[0].negative) {
    // Every term negative: the negation of the positive sum.
    for (Term& t : folded) t.negative = false;
    const int positive =
        folded.size() == 1 ? folded[0].node : intern({Kind::Sum, 0.0, {}, folded, {}});
    return product({constant(-1.0), positive});
  }
  return intern({Kind::Sum, 0.0, {}, folded, {}});
}

int Program::product(std::vector<int> factors) {
  double c = 1.0;
  std::vector<int> rest;
  for (int f : factors) {
    const Node& n = nodes_[f];
    if (n.kind == Kind::Constant) {
      c *= n.value;
    } else if (n.kind == Kind::Product && nodes_[n.args[0]].kind == Kind::Constant) {
      // Pull the constant out but keep the rest as one shared node (x*x stays a square).
      c *= nodes_[n.args[0]].value;
      std::vector<int> inner(n.args.begin() + 1, n.args.end());
      rest.push_back(inner.size() == 1 ? inner[0] : intern({Kind::Product, 0.0, {}, {}, inner}));
    } else {
      rest.push_back(f);
    }
  }
  if (c == 0.0) return constant(0.0);
  if (rest.empty()) return constant(c);
  std::sort(rest.begin(), rest.end());  // commutative: one canonical order shares more
  if (c == 1.0 && rest.size() == 1) return rest[0];
  std::vector<int> args;
  if (c != 1.0) args.push_back(constant(c));
  args.insert(args.end(), rest.begin(), rest.end());
  return intern({Kind::Product, 0.0, {}, {}, args});
}

int Program::quotient(int numerator, int denominator) {
  if (is_constant(denominator, 1.0)) return numerator;
  return intern({Kind::Quotient, 0.0, {}, {}, {numerator, denominator}});
}

int Program::square_root(int arg) { return intern({Kind::SquareRoot, 0.0, {}, {}, {arg}}); }

int Program::maximum(std::vector<int> args) {
  if (args.size() == 1) return args[0];
  return intern({Kind::Maximum, 0.0, {}, {}, args});
}

int Program::minimum(std::vector<int> args) {
  if (args.size() == 1) return args[0];
  return intern({Kind::Minimum, 0.0, {}, {}, args});
}

int Program::power(int base, int exponent) {
  if (exponent < 1) throw std::logic_error("power: exponent < 1");
  if (exponent == 1) return base;
  const int half = power(base, exponent / 2);
  const int square = intern({Kind::Product, 0.0, {}, {}, {half, half}});
  return exponent % 2 ? intern({Kind::Product, 0.0, {}, {}, {square, base}}) : square;
}

OpCounts Program::cost(int id) const {
  OpCounts c;
  const Node& n = nodes_[id];
  const int args = static_cast<int>(n.args.size());
  switch (n.kind) {
    case Kind::Constant:
    case Kind::Input:
      break;
    case Kind::Sum:
      c.add = static_cast<int>(n.terms.size()) - 1;
      break;
    case Kind::Product:
      if (is_constant(n.args[0], -1.0)) {
        c.other = 1;  // negation
        c.mul = args - 2;
      } else {
        c.mul = args - 1;
      }
      break;
    case Kind::Quotient:
      c.div = 1;
      break;
    case Kind::SquareRoot:
      c.sqrt = 1;
      c.other = 1;  // the clamp at zero
      break;
    case Kind::Maximum:
    case Kind::Minimum:
      c.other = args - 1;
      break;
  }
  return c;
}

std::vector<int> Program::cone(const std::vector<int>& roots) const {
  std::vector<bool> seen(nodes_.size(), false);
  std::vector<int> stack = roots;
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (seen[id]) continue;
    seen[id] = true;
    for (const Term& t : nodes_[id].terms) stack.push_back(t.node);
    for (int a : nodes_[id].args) stack.push_back(a);
  }
  std::vector<int> order;
  for (int id = 0; id < size(); ++id) {
    if (seen[id]) order.push_back(id);
  }
  return order;
}

}  // namespace otgen::generator
