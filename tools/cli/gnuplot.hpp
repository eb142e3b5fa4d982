// Plotting through an external gnuplot (Debian: gnuplot-nox) with its SVG terminal.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "atomic_file.hpp"
#include "otgen/types.hpp"

namespace otgen::cli {

// The gnuplot executable found in PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

// What a plot shows besides the samples: a title, and each axis' limits (drawn as dashed
// lines in the axis' colour; the velocity limits only where they constrain the axis, i.e.
// not for the velocity interface).
struct PlotLabels {
  std::string title;                   // what was planned, in words
  std::vector<Limits> limits;          // one per axis
  std::vector<bool> velocity_limited;  // one per axis
};

// Plots p, v, a, j over t from a samples CSV (t,p,v,a,j with a header; with several axes
// t,p_0,v_0,a_0,j_0,p_1,...: one curve per axis in each panel) into the staged `svg` (its
// temporary file; the caller commits it, together with its other outputs). Every axis of
// the plot says its unit ("u" being the length unit of the input, time in seconds), the
// limits are drawn, and the legend sits outside the panels so that it covers no curve.
// Throws CliError naming the svg file if gnuplot is missing or fails.
void plot_samples_svg(const std::filesystem::path& samples, AtomicFile& svg,
                      const PlotLabels& labels);

}  // namespace otgen::cli
