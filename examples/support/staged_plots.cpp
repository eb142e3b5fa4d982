#include "staged_plots.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "gnuplot.hpp"  // tools/cli: finding gnuplot in PATH

extern char** environ;

namespace otgen::examples {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }
}  // namespace

StagedOutput::StagedOutput(fs::path dir, std::string_view name) : dir_(std::move(dir)) {
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error) {
    fail(
        fmt::format("cannot create the output directory '{}': {}", dir_.string(), error.message()));
  }
  staging_ = dir_ / fmt::format(".{}.tmp.{}", name, ::getpid());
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

}  // namespace otgen::examples
