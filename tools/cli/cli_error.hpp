// The one exception type of the CLI: a message meant for the user, already formatted
// (usually "file:line: field 'x': ..."), and the process exit code it implies.
// Exceptions are fine here: the CLI is not the real-time path.
#pragma once

#include <stdexcept>
#include <string>

namespace otgen::cli {

// Exit codes of the otgen tool.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // bad input file, solver error, I/O failure
inline constexpr int kExitUsage = 2;    // bad command line

class CliError : public std::runtime_error {
 public:
  explicit CliError(const std::string& message, int exit_code = kExitFailure)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const noexcept { return exit_code_; }

 private:
  int exit_code_;
};

}  // namespace otgen::cli
