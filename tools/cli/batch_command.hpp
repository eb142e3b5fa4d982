// otgen batch PROBLEMS.csv -o RESULTS.csv [--segments SEGMENTS.csv]
#pragma once

#include <ostream>
#include <span>
#include <string>

namespace otgen::cli {

// Solves every problem of the file and writes id,status,duration,calc_us[,per_dof_min_durations]
// (and optionally every axis' constant-jerk segments). Returns the exit code; throws
// CliError for bad command lines and bad input files, leaving no output file behind.
int run_batch(std::span<const std::string> args, std::ostream& out);

}  // namespace otgen::cli
