// Prints a Program's nodes as numbered C++ temporaries, SymForce style.
#pragma once

#include <string>
#include <vector>

#include "generator/program.hpp"

namespace otgen::generator {

struct Assignment {
  std::string target;  // e.g. "t[0]" or "poly.c[2]"
  int node;
};

// Body lines (indented by two spaces) computing `assignments`. With guard_divisions, a
// division by a value that may vanish returns `false` first (for bool functions).
std::string print_body(const Program& program, const std::vector<Assignment>& assignments,
                       bool guard_divisions);

// A double literal that parses back to exactly `value`.
std::string literal(double value);

}  // namespace otgen::generator
