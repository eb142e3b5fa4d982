// Beul & Behnke's published op counts (their Table III), as transcribed in
// tests/data/beul_table3.csv:
//   row,ours,t1,t2,t3,t4,t5,t6,t7,neq,total,note
// '#' lines are comments; empty cells are values the paper does not give (or garbled);
// `ours` names the case in our vocabulary ("UDDU ACC0_ACC1_VEL", "fixed duration VEL", ...).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace otgen::cli {

struct BeulRow {
  std::string row;   // their name, e.g. "Case 1"
  std::string ours;  // our case name
  std::array<std::optional<std::int64_t>, 7> t;
  std::optional<std::int64_t> neq;
  std::optional<std::int64_t> total;
  std::string note;
};

// Throws CliError naming file, line and field for a malformed file.
std::vector<BeulRow> read_beul_table(const std::filesystem::path& path);

}  // namespace otgen::cli
