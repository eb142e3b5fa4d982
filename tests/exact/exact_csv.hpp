// Rows of the exact reference file (format: tools/cli/exact_reference_file.hpp, which
// reads them back for otgen report).
#pragma once

#include <string>

#include "exact_solver.hpp"

namespace otgen::exact {

std::string exact_csv_header();  // with the trailing newline
// The row of one problem; an unsolved one has status != ok and nan durations.
std::string exact_csv_row(const std::string& id, const ExactSolution& solution);
std::string exact_csv_unsupported_row(const std::string& id);  // more than one axis

}  // namespace otgen::exact
