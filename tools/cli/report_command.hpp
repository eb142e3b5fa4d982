// otgen report [--out DIR] [--generated DIR] [--data DIR]
#pragma once

#include <ostream>
#include <span>
#include <string>

namespace otgen::cli {

// Writes DIR/op_counts.md (generated/op_counts.json beside Beul & Behnke's Table III) and
// DIR/accuracy.md (every reference set in the data directory), and a summary to `out`.
int run_report(std::span<const std::string> args, std::ostream& out);

}  // namespace otgen::cli
