#include "exact_csv.hpp"

#include <cstdio>

#include "exact_reference_file.hpp"

namespace otgen::exact {

namespace {

std::string shortest(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string unsolved_row(const std::string& id, const char* status) {
  return std::string(id).append(",").append(status).append(
      ",nan,nan,nan,,,0,nan,nan,nan,nan,nan,nan,nan\n");
}

}  // namespace

std::string exact_csv_header() {
  std::string out;
  for (std::string_view column : cli::kExactReferenceColumns) {
    if (!out.empty()) out += ",";
    out += column;
  }
  return out + "\n";
}

std::string exact_csv_row(const std::string& id, const ExactSolution& solution) {
  if (solution.status != ExactStatus::Solved) {
    return unsolved_row(id, exact_status_name(solution.status));
  }
  const ExactProfile& p = solution.optimal();
  double hi = 0, lo = 0;
  split_double(p.duration, hi, lo);
  // Field by field (one long chain of string + trips GCC 12's -Wrestrict).
  std::string out = id;
  for (const std::string& field :
       {std::string("ok"), decimal(p.duration, 40), shortest(hi), shortest(lo), p.case_name,
        std::string(p.down ? "down" : "up"), std::to_string(solution.valid.size())}) {
    out.append(",").append(field);
  }
  for (const cln::cl_R& t : p.t) out.append(",").append(decimal(t, 20));
  return out.append("\n");
}

std::string exact_csv_unsupported_row(const std::string& id) {
  return unsolved_row(id, "unsupported");
}

}  // namespace otgen::exact
