// What the plotting examples (kroeger/, beul_behnke/) share: a staged output directory (every
// file is written into a staging directory inside it and renamed into place only by commit(),
// so a run that cannot finish leaves nothing behind), and running gnuplot on a script there.
// Errors are thrown as std::runtime_error with a message for the user.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace otgen::examples {

class StagedOutput {
 public:
  // Creates `dir` (and parents) and a staging directory `.NAME.tmp.PID` inside it.
  StagedOutput(std::filesystem::path dir, std::string_view name);
  ~StagedOutput();  // removes the staging directory (and whatever was not committed)
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Where file `name` is written until commit(); registers it for commit().
  std::filesystem::path add(const std::string& name);
  // Renames every registered file from the staging directory into dir().
  void commit();

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::string> names_;
};

void write_text(const std::filesystem::path& path, std::string_view text);

// The gnuplot executable in PATH (tools/cli/gnuplot.hpp), if any.
std::optional<std::filesystem::path> find_gnuplot();
// Runs gnuplot on `script` inside `dir` (where its data files are). Throws on failure.
void run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                 const std::filesystem::path& script);

// A gnuplot single-quoted string literal ('' is an escaped quote).
std::string gp_string(std::string_view text);
// set terminal svg ..., set output, CSV separator, grid.
std::string gp_header(const std::string& svg, int width, int height);

}  // namespace otgen::examples
