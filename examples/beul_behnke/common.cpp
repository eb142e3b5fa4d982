#include "common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace beul_behnke {

namespace fs = std::filesystem;

std::string describe_checks(const std::vector<Check>& checks) {
  std::string text = "  checks:\n";
  for (const Check& c : checks) {
    text += fmt::format("    {} {}: {}\n", c.ok ? "PASS" : "FAIL", c.name, c.detail);
  }
  return text;
}

bool all_passed(const std::vector<Check>& checks) {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.ok; });
}

void plot(const fs::path& gnuplot, StagedOutput& output, const std::string& name,
          const std::string& script) {
  write_text(output.add(name + ".gp"), script);
  run_gnuplot(gnuplot, output.staging(), output.staging() / (name + ".gp"));
  output.add(name + ".svg");
}

void LimitUsage::add(const otgen::State& s, double jerk, const otgen::Limits& l) {
  v = std::max(v, s.v >= 0 ? s.v / l.vmax : s.v / l.vmin);
  a = std::max(a, s.a >= 0 ? s.a / l.amax : s.a / l.amin);
  j = std::max(j, std::abs(jerk) / l.jmax);
}

double LimitUsage::worst() const { return std::max({v, a, j}); }

std::uint64_t Rng::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Rng::uniform(double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
}

}  // namespace beul_behnke
