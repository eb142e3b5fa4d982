// The two files `otgen batch` writes, as text on any stream (the command writes them to
// staged files, the fuzz target to memory).
#pragma once

#include <ostream>
#include <vector>

#include "problem_file.hpp"
#include "problem_solver.hpp"

namespace otgen::cli {

// id,status,duration,calc_us, plus per_dof_min_durations,sync_applied when any problem
// has several axes; one row per problem, "nan" for the duration of an error.
void write_results(std::ostream& os, const std::vector<Problem>& problems,
                   const std::vector<ProblemResult>& results);

// id,dof,seg,t,j: each solved axis' non-zero constant-jerk segments, brake first.
void write_segments(std::ostream& os, const std::vector<Problem>& problems,
                    const std::vector<ProblemResult>& results);

}  // namespace otgen::cli
