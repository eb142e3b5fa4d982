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

namespace beul_behnke {

struct Check {
  std::string name;
  bool ok = false;
  std::string detail;
};

// "  PASS name: detail" lines; whether all passed.
std::string describe_checks(const std::vector<Check>& checks);
bool all_passed(const std::vector<Check>& checks);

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

// The gnuplot executable in PATH (tools/cli/gnuplot.hpp), if any.
std::optional<std::filesystem::path> find_gnuplot();
// Runs gnuplot on `script` inside `dir` (where its data files are). Throws on failure.
void run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                 const std::filesystem::path& script);
// Writes `script` as `name`.gp into the staging directory, plots it there, and registers both
// the script and `name`.svg (which the script must write) for commit.
void plot(const std::filesystem::path& gnuplot, StagedOutput& output, const std::string& name,
          const std::string& script);

// A gnuplot single-quoted string literal ('' is an escaped quote).
std::string gp_string(std::string_view text);
// set terminal svg ..., set output, CSV separator, grid.
std::string gp_header(const std::string& svg, int width, int height);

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
