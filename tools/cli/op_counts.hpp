// The generator's machine-readable op-count table, generated/op_counts.json: a JSON list
// with one object per generated solver,
//   {"solver": "position_step1_uddu_acc0", "case": "UDDU ACC0", "step": 1, "degree": 4,
//    "candidates": 4, "ops": {"add": .., "mul": .., "div": .., "sqrt": .., "other": ..,
//    "total": ..}, "per_switching_time": {"t1": n, ..., "t7": n}}
// and optionally "polynomial_ops" (same keys as "ops": the part of the operations that
// builds the univariate polynomial's coefficients).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace otgen::cli {

struct OpCounts {
  std::int64_t add = 0;
  std::int64_t mul = 0;
  std::int64_t div = 0;
  std::int64_t sqrt = 0;
  std::int64_t other = 0;
  std::int64_t total = 0;
};

struct SolverOpCounts {
  std::string solver;     // the generated function's name
  std::string case_name;  // e.g. "UDDU ACC0"
  std::int64_t step = 0;  // 1: time-optimal, 2: fixed duration
  std::int64_t degree = 0;
  std::int64_t candidates = 0;
  OpCounts ops;
  std::optional<OpCounts> polynomial_ops;
  std::array<std::int64_t, 7> per_switching_time{};  // t1..t7
};

// Parses the JSON text (with nlohmann-json). Throws CliError "SOURCE:LINE:COLUMN: ..." on a
// syntax error, "SOURCE: key 'x' appears twice ..." for a duplicate key, and
// "SOURCE: entry N ('solver'): ..." when the document does not have exactly the shape above
// (a missing or unknown key, a value that is not a non-negative integer, ...).
std::vector<SolverOpCounts> parse_op_counts(std::string_view json, std::string_view source);

// Reads and parses a file. Throws CliError if it cannot be read.
std::vector<SolverOpCounts> read_op_counts(const std::filesystem::path& path);

}  // namespace otgen::cli
