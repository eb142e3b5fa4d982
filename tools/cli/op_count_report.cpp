#include "op_count_report.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <optional>
#include <string_view>
#include <vector>

namespace otgen::cli {

namespace {

std::string cell(std::optional<std::int64_t> value) {
  return value ? fmt::format("{}", *value) : std::string("?");
}

// "ours / theirs", or just "ours" when there is no published counterpart.
std::string beside(std::int64_t ours, const BeulRow* beul, std::optional<std::int64_t> theirs) {
  if (beul == nullptr) return fmt::format("{}", ours);
  return fmt::format("{} / {}", ours, cell(theirs));
}

std::string_view limits_part(std::string_view case_name) {
  const std::size_t space = case_name.rfind(' ');
  return space == std::string_view::npos ? case_name : case_name.substr(space + 1);
}

bool is_brake_solver(const SolverOpCounts& s) {
  return s.solver.starts_with("position_brake_") || s.case_name.starts_with("brake");
}

bool is_velocity_solver(const SolverOpCounts& s) { return s.solver.starts_with("velocity_"); }

bool is_degenerated_row(const BeulRow& row) { return row.ours.starts_with("degenerated"); }

}  // namespace

const BeulRow* match_beul_row(const SolverOpCounts& solver, std::span<const BeulRow> beul) {
  // Beul & Behnke's table is for the position interface, and their degenerated cases are
  // whole 7-phase profiles, not otgen's brake pre-trajectory: no counterpart for either.
  if (is_brake_solver(solver) || is_velocity_solver(solver)) return nullptr;
  const std::string key = solver.step == 2
                              ? fmt::format("fixed duration {}", limits_part(solver.case_name))
                              : solver.case_name;
  for (const BeulRow& row : beul) {
    if (row.ours == key) return &row;
  }
  return nullptr;
}

void write_op_count_markdown(std::ostream& os, std::span<const SolverOpCounts> solvers,
                             std::span<const BeulRow> beul, const std::string& solvers_source,
                             const std::string& beul_source) {
  fmt::print(os, "# Operation counts of the generated solvers\n\n");
  fmt::print(os,
             "From `{}` (counted by the generator after common-subexpression elimination), "
             "beside Beul & Behnke's Table III (`{}`). Cells read `otgen / Beul & Behnke`; "
             "`?` is a value the paper does not give. Per switching time: the operations "
             "needed for that duration; candidates: the number of candidate solutions "
             "(Beul & Behnke's Neq); polynomial: the part of the total that builds the "
             "univariate polynomial's coefficients (already in the per-switching-time counts)."
             "\n\n",
             solvers_source, beul_source);

  fmt::print(os,
             "| solver | case | step | degree | candidates | t1 | t2 | t3 | t4 | t5 | t6 | t7 "
             "| add | mul | div | sqrt | other | total | polynomial | Beul & Behnke |\n");
  fmt::print(os,
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
             "---:|---:|---:|---:|---|\n");
  std::vector<const BeulRow*> matched;
  std::int64_t total = 0;
  for (const SolverOpCounts& s : solvers) {
    const BeulRow* b = match_beul_row(s, beul);
    if (b != nullptr) matched.push_back(b);
    total += s.ops.total;
    fmt::print(os, "| `{}` | {} | {} | {} | {} |", s.solver, s.case_name, s.step, s.degree,
               beside(s.candidates, b, b ? b->neq : std::nullopt));
    for (std::size_t k = 0; k < 7; ++k) {
      fmt::print(os, " {} |", beside(s.per_switching_time[k], b, b ? b->t[k] : std::nullopt));
    }
    fmt::print(os, " {} | {} | {} | {} | {} | {} | {} | {} |\n", s.ops.add, s.ops.mul, s.ops.div,
               s.ops.sqrt, s.ops.other, beside(s.ops.total, b, b ? b->total : std::nullopt),
               s.polynomial_ops ? fmt::format("{}", s.polynomial_ops->total) : "—",
               b ? fmt::format("{}{}", b->row, b->note.empty() ? "" : " (" + b->note + ")")
                 : std::string("—"));
  }
  fmt::print(os, "\n{} solvers, {} operations in total.\n", solvers.size(), total);
  std::size_t brake_solvers = 0;
  std::size_t velocity_solvers = 0;
  for (const SolverOpCounts& s : solvers) {
    brake_solvers += is_brake_solver(s) ? 1 : 0;
    velocity_solvers += is_velocity_solver(s) ? 1 : 0;
  }
  if (velocity_solvers > 0) {
    fmt::print(os,
               "\nThe {} velocity-interface solver{} (`velocity_*`) reach a target velocity and "
               "acceleration only; Beul & Behnke's table is for the full (position) state, so "
               "they have no counterpart there.\n",
               velocity_solvers, velocity_solvers == 1 ? "" : "s");
  }
  if (brake_solvers > 0) {
    fmt::print(os,
               "\nThe {} brake solver{} (`position_brake_*`) compute the pre-trajectory that "
               "brings a degenerated start back inside the limits (at most two constant-jerk "
               "segments: their t1 and t2 are the brake's two durations); no Beul & Behnke "
               "case corresponds to them (see below).\n",
               brake_solvers, brake_solvers == 1 ? "" : "s");
  }
  fmt::print(os,
             "\nSolvers whose case has no Beul & Behnke row are listed with `—` in the last "
             "column.\n");

  std::vector<const BeulRow*> unmatched;
  for (const BeulRow& row : beul) {
    bool found = false;
    for (const BeulRow* m : matched) found = found || m == &row;
    if (!found) unmatched.push_back(&row);
  }
  if (!unmatched.empty()) {
    fmt::print(os, "\n## Beul & Behnke cases without an otgen solver\n\n");
    fmt::print(os,
               "| Beul & Behnke | case | t1 | t2 | t3 | t4 | t5 | t6 | t7 | Neq | total | "
               "note |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
    for (const BeulRow* b : unmatched) {
      fmt::print(os, "| {} | {} |", b->row, b->ours);
      for (const auto& t : b->t) fmt::print(os, " {} |", cell(t));
      fmt::print(os, " {} | {} | {} |\n", cell(b->neq), cell(b->total), b->note);
    }
    const bool degenerated = std::any_of(unmatched.begin(), unmatched.end(),
                                         [](const BeulRow* b) { return is_degenerated_row(*b); });
    if (degenerated) {
      fmt::print(os,
                 "\nThe Degenerated cases have no otgen solver by design: Beul & Behnke solve a "
                 "degenerated start as one 7-phase profile of its own shape, whereas otgen "
                 "first brings the start back inside the limits with a brake pre-trajectory "
                 "(the `position_brake_*` solvers, when generated) and then solves an ordinary "
                 "case from the state after it. The decompositions differ, so the counts are "
                 "not compared.\n");
    }
  }
}

}  // namespace otgen::cli
