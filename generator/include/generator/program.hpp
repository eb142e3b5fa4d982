// The generator's straight-line IR: a hash-consed expression DAG (common subexpressions
// are shared by construction) with named outputs, independent of GiNaC's term order.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace otgen::generator {

enum class Kind { Constant, Input, Sum, Product, Quotient, SquareRoot, Maximum, Minimum };

struct Term {
  int node;
  bool negative;
};

struct Node {
  Kind kind;
  double value = 0.0;       // Constant
  std::string name;         // Input: the C++ expression that reads it, e.g. "in.dp"
  std::vector<Term> terms;  // Sum
  std::vector<int> args;    // Product factors, Quotient {num, den}, SquareRoot {arg}, Max/Min
};

struct OpCounts {
  int add = 0, mul = 0, div = 0, sqrt = 0, other = 0;
  int total() const { return add + mul + div + sqrt + other; }
  OpCounts& operator+=(const OpCounts& o);
};

class Program {
 public:
  int constant(double value);
  int input(const std::string& name);
  int sum(std::vector<Term> terms);
  int product(std::vector<int> factors);
  int quotient(int numerator, int denominator);
  int square_root(int arg);  // of max(arg, 0): rounding must not turn a zero into NaN
  int maximum(std::vector<int> args);
  int minimum(std::vector<int> args);
  int power(int base, int exponent);  // exponent >= 1, by shared squaring chains

  const Node& node(int id) const { return nodes_[id]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  bool is_constant(int id, double value) const {
    return nodes_[id].kind == Kind::Constant && nodes_[id].value == value;
  }

  // Operations of one node (leaves cost nothing).
  OpCounts cost(int id) const;
  // Nodes reachable from `roots`, in creation (= topological) order.
  std::vector<int> cone(const std::vector<int>& roots) const;

 private:
  int intern(Node n);
  std::vector<Node> nodes_;
  std::map<std::string, int> index_;
};

}  // namespace otgen::generator
