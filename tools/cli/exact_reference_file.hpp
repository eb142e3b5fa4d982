// The exact reference durations of a reference set, tests/data/exact/NAME.exact.csv,
// written by tests/exact/otgen_exact (GiNaC/CLN at 60 digits over the derived case
// equations; see tests/data/exact/README.md). One row per problem, in the problem file's
// order:
//   id,status,duration,duration_hi,duration_lo,case,direction,valid_profiles,t1,...,t7
// status: ok, or why the exact reference has no answer (start_outside, target_outside,
// no_profile, invalid_input, unsupported for more than one axis). duration: the minimum
// duration in seconds to 40 significant digits; duration_hi + duration_lo: the same as a
// pair of doubles (hi the nearest double, lo the rest: about 32 digits), which is what
// otgen report computes ulps from. case and direction: the optimal profile's case (e.g.
// "UDDU ACC0_VEL", "zero") and up/down; valid_profiles: how many valid profiles of distinct
// duration the problem has; t1..t7: the optimal profile's phase durations to 20 digits.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace otgen::cli {

inline constexpr std::array<std::string_view, 15> kExactReferenceColumns = {
    "id", "status", "duration", "duration_hi", "duration_lo", "case", "direction", "valid_profiles",
    "t1", "t2",     "t3",       "t4",          "t5",          "t6",   "t7"};

struct ExactReference {
  std::string id;
  std::string status;
  double duration_hi = 0.0;  // nan unless ok
  double duration_lo = 0.0;
  std::string case_name;
  std::string direction;
  std::size_t valid_profiles = 0;
  std::array<double, 7> t{};  // rounded to doubles
  std::size_t line = 0;

  bool ok() const { return status == "ok"; }
};

// Throws CliError naming file, line and field for a malformed file.
std::vector<ExactReference> read_exact_reference_file(const std::filesystem::path& path);

}  // namespace otgen::cli
