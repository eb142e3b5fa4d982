// Plotting through an external gnuplot (Debian: gnuplot-nox) with its SVG terminal.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace otgen::cli {

// The gnuplot executable found in PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

// Plots p, v, a, j over t from a samples CSV (t,p,v,a,j with a header) into `svg`, which
// appears only if gnuplot succeeds. Throws CliError if gnuplot is missing or fails.
void plot_samples_svg(const std::filesystem::path& samples, const std::filesystem::path& svg,
                      std::string_view title);

}  // namespace otgen::cli
