// Emits generated/: one header per solver, the case table with its dispatch functions,
// the shared input/output types, and op_counts.json.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "derive/case_derivation.hpp"
#include "generator/program.hpp"

namespace otgen::generator {

struct SolverCounts {
  std::string solver, title;
  int step = 1, degree = 0, candidates = 1;
  OpCounts polynomial, durations, total;
  std::vector<int> per_switching_time;  // 7 entries; the polynomial counts to its root's
};

struct EmittedSolver {
  std::string file_name;  // relative to generated/
  std::string text;
  SolverCounts counts;
};

EmittedSolver emit_solver(const derive::CaseDerivation& c, const derive::Symbols& s);

// All files of generated/ (relative path -> content).
std::map<std::string, std::string> emit_all(const std::vector<derive::CaseDerivation>& cases,
                                            const derive::Symbols& s);

}  // namespace otgen::generator
