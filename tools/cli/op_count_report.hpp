// The op-count table of `otgen report`: one row per generated solver beside Beul &
// Behnke's published counts for the same case.
#pragma once

#include <ostream>
#include <span>
#include <string>

#include "beul_table.hpp"
#include "op_counts.hpp"

namespace otgen::cli {

// The Beul & Behnke row for a solver, or nullptr: step 1 solvers match `ours` exactly
// ("UDDU ACC0"); step 2 solvers match "fixed duration LIMITS" (their synchronized cases
// are stated for the reached limits only). A case without a row ("UD ACC0", ...) gives
// nullptr; so do the velocity-interface solvers (`velocity_*`: the table is for the
// position interface) and the brake solvers (`position_brake_*`, case "brake ..."): otgen's
// brake is a pre-trajectory, not one of Beul & Behnke's degenerated 7-phase profiles.
const BeulRow* match_beul_row(const SolverOpCounts& solver, std::span<const BeulRow> beul);

// Writes the Markdown document (title, notes, tables).
void write_op_count_markdown(std::ostream& os, std::span<const SolverOpCounts> solvers,
                             std::span<const BeulRow> beul, const std::string& solvers_source,
                             const std::string& beul_source);

}  // namespace otgen::cli
