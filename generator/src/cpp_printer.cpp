#include "generator/cpp_printer.hpp"

#include <cstdio>
#include <map>
#include <set>

namespace otgen::generator {

std::string literal(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  std::string s = buf;
  // Shortest form that round-trips, so the files stay readable.
  for (int digits = 1; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    double back = 0.0;
    std::sscanf(buf, "%lf", &back);
    if (back == value) {
      s = buf;
      break;
    }
  }
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

namespace {

// Denominators that cannot vanish: validated limits (and products of them).
bool never_zero(const Program& program, int id) {
  const Node& n = program.node(id);
  if (n.kind == Kind::Constant) return n.value != 0.0;
  if (n.kind == Kind::Input) {
    return n.name == "in.vMax" || n.name == "in.vMin" || n.name == "in.aMax" || n.name == "in.aMin";
  }
  if (n.kind == Kind::Product) {
    for (int a : n.args) {
      if (!never_zero(program, a)) return false;
    }
    return true;
  }
  return false;
}

class Printer {
 public:
  explicit Printer(const Program& p) : program_(p) {}

  std::string operand(int id) const {
    const Node& n = program_.node(id);
    if (n.kind == Kind::Constant) return literal(n.value);
    if (n.kind == Kind::Input) return n.name;
    return names_.at(id);
  }

  std::string expression(int id) const {
    const Node& n = program_.node(id);
    std::string s;
    switch (n.kind) {
      case Kind::Constant:
      case Kind::Input:
        return operand(id);
      case Kind::Sum:
        for (std::size_t i = 0; i < n.terms.size(); ++i) {
          if (i > 0) s += n.terms[i].negative ? " - " : " + ";
          s += operand(n.terms[i].node);
        }
        return s;
      case Kind::Product: {
        std::size_t first = 0;
        if (program_.is_constant(n.args[0], -1.0)) {
          s = "-";
          first = 1;
          if (n.args.size() > 2) s += "(";
        }
        for (std::size_t i = first; i < n.args.size(); ++i) {
          if (i > first) s += " * ";
          s += operand(n.args[i]);
        }
        if (first == 1 && n.args.size() > 2) s += ")";
        return s;
      }
      case Kind::Quotient:
        return operand(n.args[0]) + " / " + operand(n.args[1]);
      case Kind::SquareRoot:
        return "std::sqrt(std::max(" + operand(n.args[0]) + ", 0.0))";
      case Kind::Maximum:
      case Kind::Minimum: {
        s = n.kind == Kind::Maximum ? "std::max(" : "std::min(";
        if (n.args.size() > 2) s += "{";
        for (std::size_t i = 0; i < n.args.size(); ++i) {
          if (i > 0) s += ", ";
          s += operand(n.args[i]);
        }
        if (n.args.size() > 2) s += "}";
        return s + ")";
      }
    }
    return s;
  }

  std::string body(const std::vector<Assignment>& assignments, bool guard) {
    std::vector<int> roots;
    for (const Assignment& a : assignments) roots.push_back(a.node);
    std::string out;
    for (int id : program_.cone(roots)) {
      const Node& n = program_.node(id);
      if (n.kind == Kind::Constant || n.kind == Kind::Input) continue;
      if (guard && n.kind == Kind::Quotient && !never_zero(program_, n.args[1]) &&
          guarded_.insert(n.args[1]).second) {
        out += "  if (" + operand(n.args[1]) + " == 0.0) return false;\n";
      }
      const std::string name = "_t" + std::to_string(names_.size());
      out += "  const double " + name + " = " + expression(id) + ";\n";
      names_[id] = name;
    }
    for (const Assignment& a : assignments)
      out += "  " + a.target + " = " + operand(a.node) + ";\n";
    return out;
  }

 private:
  const Program& program_;
  std::map<int, std::string> names_;
  std::set<int> guarded_;
};

}  // namespace

std::string print_body(const Program& program, const std::vector<Assignment>& assignments,
                       bool guard_divisions) {
  return Printer(program).body(assignments, guard_divisions);
}

}  // namespace otgen::generator
