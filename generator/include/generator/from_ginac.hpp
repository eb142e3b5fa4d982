// Lowering of GiNaC rational expressions into the Program IR.
//
// GiNaC's printed term order depends on memory addresses and changes from run to run, so
// nothing here iterates over GiNaC's own operand order: a polynomial is taken apart with
// degree()/coeff() along a fixed variable order, which also yields its Horner form.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "generator/program.hpp"

namespace otgen::generator {

struct Variable {
  GiNaC::ex symbol;
  int node;  // the Program node that holds its value
};

class Lowering {
 public:
  // `variables` in Horner order: the first is the outermost.
  Lowering(Program& program, std::vector<Variable> variables)
      : program_(program), variables_(std::move(variables)) {}

  // A rational function of the variables (numerator / denominator, each in Horner form).
  int rational(const GiNaC::ex& e);
  // A polynomial of the variables with rational coefficients.
  int polynomial(const GiNaC::ex& e) { return horner(GiNaC::expand(e), 0); }

 private:
  int horner(const GiNaC::ex& p, std::size_t first_variable);
  GiNaC::numeric leading_coefficient(const GiNaC::ex& p, std::size_t first_variable) const;

  Program& program_;
  std::vector<Variable> variables_;
};

}  // namespace otgen::generator
