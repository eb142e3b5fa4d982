// Plotting through an external gnuplot (Debian: gnuplot-nox) with its SVG terminal.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string_view>

#include "atomic_file.hpp"

namespace otgen::cli {

// The gnuplot executable found in PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

// Plots p, v, a, j over t from a samples CSV (t,p,v,a,j with a header; with `axes` > 1
// t,p_0,v_0,a_0,j_0,p_1,...: one curve per axis in each panel) into the staged `svg` (its
// temporary file; the caller commits it, together with its other outputs). Throws CliError
// if gnuplot is missing or fails.
void plot_samples_svg(const std::filesystem::path& samples, AtomicFile& svg, std::string_view title,
                      std::size_t axes = 1);

}  // namespace otgen::cli
