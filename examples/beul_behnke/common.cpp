#include "common.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "gnuplot.hpp"  // tools/cli: finding gnuplot in PATH

extern char** environ;

namespace beul_behnke {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }
}  // namespace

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

StagedOutput::StagedOutput(fs::path dir) : dir_(std::move(dir)) {
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error) {
    fail(
        fmt::format("cannot create the output directory '{}': {}", dir_.string(), error.message()));
  }
  staging_ = dir_ / fmt::format(".beul_behnke.tmp.{}", ::getpid());
  fs::remove_all(staging_, error);  // a leftover of a killed run with the same pid
  if (!fs::create_directory(staging_, error) || error) {
    fail(fmt::format("cannot write into the output directory '{}': {}", dir_.string(),
                     error ? error.message() : "exists"));
  }
}

StagedOutput::~StagedOutput() {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

fs::path StagedOutput::add(const std::string& name) {
  names_.push_back(name);
  return staging_ / name;
}

void StagedOutput::commit() {
  for (const std::string& name : names_) {
    std::error_code error;
    fs::rename(staging_ / name, dir_ / name, error);
    if (error) {
      fail(fmt::format("cannot move '{}' into '{}': {}", name, dir_.string(), error.message()));
    }
  }
}

void write_text(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(fmt::format("cannot create '{}': {}", path.string(), std::strerror(errno)));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) fail(fmt::format("write error on '{}'", path.string()));
}

std::optional<fs::path> find_gnuplot() { return otgen::cli::find_gnuplot(); }

void run_gnuplot(const fs::path& gnuplot, const fs::path& dir, const fs::path& script) {
  std::string program = gnuplot.string();
  std::string e = "-e";
  std::string cd = fmt::format("cd {}", gp_string(dir.string()));
  std::string file = script.string();
  std::array<char*, 5> argv = {program.data(), e.data(), cd.data(), file.data(), nullptr};
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) fail(fmt::format("cannot run {}: {}", program, std::strerror(error)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) fail(fmt::format("waiting for {} failed", program));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fail(fmt::format("gnuplot failed on '{}' ({})", script.filename().string(),
                     WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                       : fmt::format("signal {}", WTERMSIG(status))));
  }
}

void plot(const fs::path& gnuplot, StagedOutput& output, const std::string& name,
          const std::string& script) {
  write_text(output.add(name + ".gp"), script);
  run_gnuplot(gnuplot, output.staging(), output.staging() / (name + ".gp"));
  output.add(name + ".svg");
}

std::string gp_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gp_header(const std::string& svg, int width, int height) {
  return fmt::format(
      "set encoding utf8\n"
      "set terminal svg size {},{} dynamic noenhanced font 'sans,11'\n"
      "set output {}\n"
      "set datafile separator ','\n"
      "set grid\n",
      width, height, gp_string(svg));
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
