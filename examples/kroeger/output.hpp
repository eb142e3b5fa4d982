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
#include "staged_plots.hpp"

namespace kroeger {

// The staged output directory and gnuplot (examples/support).
using otgen::examples::find_gnuplot;
using otgen::examples::run_gnuplot;
using otgen::examples::StagedOutput;
using otgen::examples::write_text;

// t, then p, v, a, j of every axis, then the segment, the cycle's result, the applied
// synchronization and phase fallback, and whether the segment's target is moving.
void write_csv(const Run& run, const std::filesystem::path& path);

// gnuplot scripts that read the CSV files by name from their own directory.
// p, v, a, j over t of one run (x, y solid, z grey, rotations dashed; switches dotted).
std::string pvaj_script(const Run& run, const std::string& csv, const std::string& svg);
// The XY paths of several runs in one figure, with start, targets and switch points.
std::string xy_script(const std::vector<const Run*>& runs, const std::vector<std::string>& csvs,
                      const std::string& svg);

}  // namespace kroeger
