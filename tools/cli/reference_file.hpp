// Reference results of a reference set, NAME.reference.csv:
//   id,status,duration[,per_dof_min_durations][,line_dev]
// (Ruckig's status word and synchronized duration per problem).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace otgen::cli {

struct ReferenceResult {
  std::string id;
  std::string status;     // "ok" or Ruckig's error name
  double duration = 0.0;  // nan when not ok
  std::size_t line = 0;

  bool ok() const { return status == "ok"; }
};

// Throws CliError naming file, line and field for a malformed file.
std::vector<ReferenceResult> read_reference_file(const std::filesystem::path& path);

}  // namespace otgen::cli
