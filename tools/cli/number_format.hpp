// How the CLI writes numbers: shortest-round-trip-safe %.17g, with negative zero written
// as 0 (a mirrored profile's zero jerk is -0.0, which would read as noise in a file).
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace otgen::cli {

inline std::string format_double(double x) { return fmt::format("{:.17g}", x == 0.0 ? 0.0 : x); }

// The numbers of `values`, formatted as above, joined with `separator`.
template <typename Range>
std::string join_doubles(const Range& values, std::string_view separator) {
  std::string out;
  for (const double x : values) {
    if (!out.empty()) out += separator;
    out += format_double(x);
  }
  return out;
}

}  // namespace otgen::cli
