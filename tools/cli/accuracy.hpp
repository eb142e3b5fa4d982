// The accuracy table of `otgen report`: otgen's results on a reference set against
// Ruckig's reference durations, plus an independent check of every otgen profile.
#pragma once

#include <cstddef>
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "problem_file.hpp"
#include "reference_file.hpp"

namespace otgen::cli {

struct SetAccuracy {
  std::string name;
  std::size_t problems = 0;
  std::size_t ok = 0;
  std::size_t unsupported = 0;
  std::size_t errors = 0;  // other error statuses
  std::size_t reference_ok = 0;
  std::map<std::string, std::size_t> statuses;            // our status word -> count
  std::map<std::string, std::size_t> reference_statuses;  // Ruckig's status word -> count

  // Over the problems that both otgen and the reference solved:
  std::size_t compared = 0;
  std::size_t match = 0;
  std::size_t shorter = 0;  // otgen faster than the reference by more than the tolerance
  std::size_t longer = 0;
  double max_duration_error = 0;  // max |T - Tref| / max(1, Tref)
  std::string worst_duration_id;

  std::size_t ok_reference_failed = 0;
  std::size_t failed_reference_ok = 0;

  // Over every axis of every problem otgen solved (long double integration, brake
  // segments first); the position error only over position-interface axes:
  std::size_t position_checked = 0;  // axes whose final position counts
  long double max_p_error = 0;
  long double max_v_error = 0;
  long double max_a_error = 0;
  std::string worst_final_id;           // largest of the three
  long double max_limit_violation = 0;  // beyond a degenerated start's own excess
  std::string worst_limit_id;
  std::size_t malformed = 0;  // profiles with bad phase durations

  bool all_unsupported() const { return problems > 0 && unsupported == problems; }
};

// Solves the set (untimed) and compares. Throws CliError if the reference file does not
// list the same problem ids in the same order.
SetAccuracy evaluate_reference_set(const std::string& name, const std::vector<Problem>& problems,
                                   const std::vector<ReferenceResult>& reference,
                                   const std::string& reference_source);

void write_accuracy_markdown(std::ostream& os, std::span<const SetAccuracy> sets,
                             const std::string& data_source);

}  // namespace otgen::cli
