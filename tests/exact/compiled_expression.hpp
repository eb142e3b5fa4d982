// A derived GiNaC expression compiled once into a flat program that evaluates with CLN
// reals: exactly (rationals) while every operand is rational, in floats once one is a
// float (a root, a square root). GiNaC's subs + evalf would take milliseconds per problem
// for the hundreds of expressions of the 16 Step-1 slots; this evaluates the very same
// expression trees in microseconds.
#pragma once

#include <cln/float.h>
#include <cln/real.h>
#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <vector>

namespace otgen::exact {

// Slot numbers of the symbols expressions may use, shared by every compiled expression of
// one solver (a GiNaC symbol is identified by identity, not by name).
class VariableTable {
 public:
  int slot(const GiNaC::ex& symbol);  // adds the symbol on first use
  int size() const { return static_cast<int>(slots_.size()); }

 private:
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> slots_;
};

// Values of the slots; a slot not set yet makes evaluation throw (a definition used before
// it is computed is a bug of the caller, not a property of the problem).
struct Environment {
  explicit Environment(int slots) : value(slots), known(slots, false) {}
  void set(int slot, const cln::cl_R& x) {
    value[slot] = x;
    known[slot] = true;
  }
  void clear(int slot) { known[slot] = false; }
  std::vector<cln::cl_R> value;
  std::vector<bool> known;
};

class CompiledExpression {
 public:
  CompiledExpression() = default;
  // Throws std::invalid_argument for anything but sums, products, numbers, symbols and
  // powers with integer or half-integer exponents.
  CompiledExpression(const GiNaC::ex& e, VariableTable& table);

  // The value, or nullopt where the expression is undefined for these values: a division by
  // an exact zero or a square root of a negative number. Square roots are taken in `format`.
  std::optional<cln::cl_R> evaluate(const Environment& env, cln::float_format_t format) const;

  bool uses(int slot) const;

 private:
  enum class Kind { Constant, Variable, Sum, Product, Power };
  struct Node {
    Kind kind = Kind::Constant;
    int slot = -1;                      // Variable
    int first_child = 0, children = 0;  // Sum, Product: into children_
    int base = -1;                      // Power
    long exponent_halves = 0;           // Power: the exponent times 2
    cln::cl_R constant = 0;             // Constant
  };
  int compile(const GiNaC::ex& e, VariableTable& table);

  std::vector<Node> nodes_;  // children before parents; the root is last
  std::vector<int> children_;
};

}  // namespace otgen::exact
