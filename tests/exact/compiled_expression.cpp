#include "compiled_expression.hpp"

#include <cln/rational.h>
#include <cln/rational_ring.h>

#include <sstream>
#include <stdexcept>

namespace otgen::exact {

namespace {

bool is_rational(const cln::cl_R& x) { return cln:: instanceof (x, cln::cl_RA_ring); }

std::string text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// sqrt(x)^halves for odd `halves`: exact when x is the square of a rational.
std::optional<cln::cl_R> odd_half_power(const cln::cl_R& x, long halves,
                                        cln::float_format_t format) {
  if (cln::minusp(x) || (halves < 0 && cln::zerop(x))) return std::nullopt;
  cln::cl_R root;
  cln::cl_RA exact_root;
  if (is_rational(x) && cln::sqrtp(cln::the<cln::cl_RA>(x), &exact_root)) {
    root = exact_root;
  } else if (is_rational(x)) {
    root = cln::sqrt(cln::cl_float(cln::the<cln::cl_RA>(x), format));
  } else {
    root = cln::sqrt(x);
  }
  return cln::expt(root, halves);
}

}  // namespace

int VariableTable::slot(const GiNaC::ex& symbol) {
  const auto [it, added] = slots_.try_emplace(symbol, static_cast<int>(slots_.size()));
  return it->second;
}

CompiledExpression::CompiledExpression(const GiNaC::ex& e, VariableTable& table) {
  compile(e, table);
}

int CompiledExpression::compile(const GiNaC::ex& e, VariableTable& table) {
  Node node;
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_rational()) throw std::invalid_argument("not a rational constant: " + text(e));
    node.kind = Kind::Constant;
    node.constant = cln::the<cln::cl_R>(n.to_cl_N());
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    node.kind = Kind::Variable;
    node.slot = table.slot(e);
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    node.kind = GiNaC::is_a<GiNaC::add>(e) ? Kind::Sum : Kind::Product;
    std::vector<int> ids;
    for (std::size_t i = 0; i < e.nops(); ++i) ids.push_back(compile(e.op(i), table));
    node.first_child = static_cast<int>(children_.size());
    node.children = static_cast<int>(ids.size());
    children_.insert(children_.end(), ids.begin(), ids.end());
  } else if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
    const GiNaC::numeric halves = GiNaC::ex_to<GiNaC::numeric>(e.op(1)) * 2;
    if (!halves.is_integer()) throw std::invalid_argument("unsupported exponent: " + text(e));
    node.kind = Kind::Power;
    node.exponent_halves = halves.to_long();
    node.base = compile(e.op(0), table);
  } else {
    throw std::invalid_argument("unsupported expression: " + text(e));
  }
  nodes_.push_back(node);
  return static_cast<int>(nodes_.size()) - 1;
}

std::optional<cln::cl_R> CompiledExpression::evaluate(const Environment& env,
                                                      cln::float_format_t format) const {
  if (nodes_.empty()) throw std::logic_error("evaluating an empty CompiledExpression");
  // Every node feeds the root, so an undefined node makes the whole expression undefined.
  std::vector<cln::cl_R> value(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    switch (n.kind) {
      case Kind::Constant:
        value[i] = n.constant;
        break;
      case Kind::Variable:
        if (!env.known[n.slot]) throw std::logic_error("a variable is used before it is set");
        value[i] = env.value[n.slot];
        break;
      case Kind::Sum: {
        cln::cl_R sum = 0;
        for (int c = 0; c < n.children; ++c) sum = sum + value[children_[n.first_child + c]];
        value[i] = sum;
        break;
      }
      case Kind::Product: {
        cln::cl_R product = 1;
        for (int c = 0; c < n.children; ++c) {
          product = product * value[children_[n.first_child + c]];
        }
        value[i] = product;
        break;
      }
      case Kind::Power: {
        const cln::cl_R& base = value[n.base];
        if (n.exponent_halves % 2 == 0) {
          if (n.exponent_halves < 0 && cln::zerop(base)) return std::nullopt;
          value[i] = cln::expt(base, n.exponent_halves / 2);
        } else {
          const std::optional<cln::cl_R> p = odd_half_power(base, n.exponent_halves, format);
          if (!p) return std::nullopt;
          value[i] = *p;
        }
        break;
      }
    }
  }
  return value.back();
}

bool CompiledExpression::uses(int slot) const {
  for (const Node& n : nodes_) {
    if (n.kind == Kind::Variable && n.slot == slot) return true;
  }
  return false;
}

}  // namespace otgen::exact
