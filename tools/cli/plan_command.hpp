// otgen plan --start P,V,A --target P,V,A --limits VMAX,VMIN,AMAX,AMIN,JMAX
//            [--interface position|velocity] [--samples FILE.csv] [--plot FILE.svg]
#pragma once

#include <ostream>
#include <span>
#include <string>

namespace otgen::cli {

// Solves one axis and prints the brake pre-trajectory (when there is one), the case, the
// seven phase durations and jerks, and T.
// Returns the exit code (non-zero if the problem has no solution); throws CliError for a
// bad command line or when the plot cannot be made.
int run_plan(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace otgen::cli
