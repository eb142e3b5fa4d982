// The example's files: CSV of every cycle, gnuplot scripts and their SVG plots. Everything
// is written into a staging directory inside the output directory and renamed into place
// only when all of it has been written, so a failed run leaves no partial output behind.
// Errors are thrown as std::runtime_error with a message for the user.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiment.hpp"

namespace kroeger {

class StagedOutput {
 public:
  // Creates `dir` (and parents) and a staging directory inside it.
  explicit StagedOutput(std::filesystem::path dir);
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

// t, then p, v, a, j of every axis, then the segment, the cycle's result, the applied
// synchronization and phase fallback, and whether the segment's target is moving.
void write_csv(const Run& run, const std::filesystem::path& path);

// The gnuplot executable in PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

// gnuplot scripts that read the CSV files by name from their own directory.
// p, v, a, j over t of one run (x, y solid, z grey, rotations dashed; switches dotted).
std::string pvaj_script(const Run& run, const std::string& csv, const std::string& svg);
// The XY paths of several runs in one figure, with start, targets and switch points.
std::string xy_script(const std::vector<const Run*>& runs, const std::vector<std::string>& csvs,
                      const std::string& svg);

// Runs gnuplot on `script` inside `dir` (where its data files are). Throws on failure.
void run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                 const std::filesystem::path& script);

}  // namespace kroeger
