// What the Beul & Behnke examples share: their checks and how they are printed, the staged
// output directory (nothing is left behind by a run that cannot finish), gnuplot, and a few
// numeric helpers. Errors are thrown as std::runtime_error with a message for the user.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "otgen/types.hpp"
#include "staged_plots.hpp"

namespace beul_behnke {

struct Check {
  std::string name;
  bool ok = false;
  std::string detail;
};

// "  PASS name: detail" lines; whether all passed.
std::string describe_checks(const std::vector<Check>& checks);
bool all_passed(const std::vector<Check>& checks);

// The staged output directory and gnuplot (examples/support).
using otgen::examples::find_gnuplot;
using otgen::examples::gp_header;
using otgen::examples::gp_string;
using otgen::examples::run_gnuplot;
using otgen::examples::StagedOutput;
using otgen::examples::write_text;

// Writes `script` as `name`.gp into the staging directory, plots it there, and registers both
// the script and `name`.svg (which the script must write) for commit.
void plot(const std::filesystem::path& gnuplot, StagedOutput& output, const std::string& name,
          const std::string& script);

// The largest |x| / limit over v, a and j of a state and its jerk, relative to the limits
// (1 = on a limit): what a commanded sample uses of them.
struct LimitUsage {
  double v = 0.0;
  double a = 0.0;
  double j = 0.0;
  void add(const otgen::State& s, double jerk, const otgen::Limits& l);
  double worst() const;
};

// A portable seeded generator (splitmix64): the same numbers on every platform and library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform(double lo, double hi);  // [lo, hi)
 private:
  std::uint64_t state_;
};

}  // namespace beul_behnke
