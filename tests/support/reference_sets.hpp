// Loader for the reference problem sets in tests/data (format: tests/data/README.md).
//
// NAME.problems.csv holds one line per axis, consecutive lines with the same id forming one
// problem; NAME.reference.csv one line per problem with Ruckig's status and duration. Both are
// read from OTGEN_TEST_DATA_DIR. Numbers are parsed with std::from_chars, which rounds
// correctly, so the shortest-round-trip values in the files come back bit-exact.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "otgen/types.hpp"

namespace otgen::testing {

struct ReferenceAxis {
  int dof = 0;
  State start;
  State target;
  Limits limits;
};

struct ReferenceProblem {
  std::string id;
  std::string sync;       // "time", "phase" or "none"
  std::string interface;  // "position" or "velocity"
  std::vector<ReferenceAxis> axes;
};

struct ReferenceResult {
  std::string id;
  std::string status;                         // "ok" or Ruckig's error name
  double duration = 0.0;                      // NaN on errors
  std::vector<double> per_dof_min_durations;  // empty when the set has none, or on errors
  bool has_line_dev = false;
  double line_dev = 0.0;

  bool is_ok() const { return status == "ok"; }
};

struct ReferenceSet {
  std::string name;
  std::vector<ReferenceProblem> problems;
  std::vector<ReferenceResult> results;  // results[i] belongs to problems[i] (same id)
  std::size_t size() const { return problems.size(); }
};

// The data directory (OTGEN_TEST_DATA_DIR) and the path of one of its files.
std::string test_data_dir();
std::string test_data_path(const std::string& file_name);

// Loads NAME.problems.csv and NAME.reference.csv and pairs them by id. Throws
// std::runtime_error (file, line and reason in the message) on a missing file, a malformed
// line, or problems and results that do not pair up one to one in the same order.
ReferenceSet load_reference_set(const std::string& name);

// Loads NAME.problems.csv alone (a set of problems without Ruckig's results). Throws as above.
std::vector<ReferenceProblem> load_problem_set(const std::string& name);

// The same, loaded once per test binary.
const ReferenceSet& reference_set(const std::string& name);

// The reference generator failed or hit its duration cap on a problem that is valid
// (tests/data/README.md): ErrorExecutionTimeCalculation, ...Synchronization..., ...Duration.
bool is_ruckig_failure(const std::string& status);

// "p0=... v0=... a0=... pf=... vf=... af=... vmax=... vmin=... amax=... amin=... jmax=..."
// with every value printed round-trip exactly (%.17g), for failure messages.
std::string describe_axis(const ReferenceAxis& axis);
std::string describe_axis(const State& start, const State& target, const Limits& limits);

}  // namespace otgen::testing
