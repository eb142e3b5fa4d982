// The problem CSV format of the reference sets (see tests/data/README.md):
//   id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax[,target]
// one row per axis; consecutive rows with the same id form one problem. The optional last
// column `target` is `fixed` or `moving` per axis.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/types.hpp"

namespace otgen::cli {

// `straight_line` (otgen's own, not in the reference sets): Kröger's Sec. VI straight line,
// see otgen/phase_synchronization.hpp.
enum class Sync { Time, Phase, StraightLine, None };
// The interface is the runtime's otgen::Interface (every axis' AxisProblem carries it too).

struct Problem {
  std::string id;
  Sync sync = Sync::Time;
  Interface interface = Interface::Position;
  std::vector<AxisProblem> axes;  // indexed by the `dof` column; each with `interface`
  // Per axis, from the optional `target` column (fixed when absent): a moving target's row
  // gives its state now (pf, vf, af), met at the earliest time (otgen/target_motion.hpp).
  std::vector<TargetMotion> motions;
  std::size_t line = 0;  // line of the problem's first row
};

// Reads and checks a whole problem file. File-level errors (cannot open, empty, wrong
// header, short row, a field that is not a number, an unknown sync/interface word, axis
// rows out of order) throw CliError naming file, line and field. Values that parse but
// are invalid (NaN, inf, bad limits) are kept: they are problem-level errors for the
// solver to report.
// Also errors: an id that comes back after another problem (rows sharing an id must be
// consecutive), an id with a control character, an incomplete number such as "8.".
std::vector<Problem> read_problem_file(const std::filesystem::path& path);
// The same for the contents of a file, `name` standing for its path in messages.
std::vector<Problem> read_problem_text(std::string name, std::string text);

std::string_view sync_name(Sync sync);
std::string_view interface_name(Interface interface);

}  // namespace otgen::cli
