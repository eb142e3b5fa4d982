// Seeded single-axis problems for the exact-reference test, every start inside the limits:
// - "sync": one axis of the synchronization property problems (support/sync_property.hpp:
//   starts and targets at rest, inside, small, on a velocity or acceleration limit, on the
//   envelope edge; moving targets; asymmetric limits around one length and time scale),
//   degenerated starts drawn again;
// - "range": the numeric range of the runtime (limits 1e-6 to 1e6 each, displacements 1e-9
//   to 1e9, start positions up to 1e9, durations up to about 1e7 s), with the same state
//   kinds;
// - "velocity": velocity-interface axes of the synchronization property problems (start
//   acceleration inside the limits).
// Problem `index` depends on (seed, index) only, so one problem is reproduced alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "otgen/axis.hpp"

namespace otgen::exact {

struct RandomAxisProblem {
  AxisProblem problem;
  std::string kind;  // "sync", "range", "velocity", with the state kinds
};

RandomAxisProblem random_axis_problem(std::uint64_t seed, std::size_t index);

// The problem as a line of the problem-file format of tests/data/README.md (no header),
// every number with 17 significant digits.
std::string problem_line(const std::string& id, const AxisProblem& problem);
inline constexpr const char* kProblemHeader =
    "id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax";

}  // namespace otgen::exact
