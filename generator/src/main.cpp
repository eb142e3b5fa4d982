// otgen-generate OUTDIR: derives every case, self-checks it, and writes OUTDIR/generated/.
// The directory is written next to its final place and renamed at the end, so a failed
// run never leaves a half-written generated/ behind.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "derive/self_check.hpp"
#include "generator/emit.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: otgen-generate OUTDIR   (writes OUTDIR/generated/)\n";
    return 2;
  }
  const fs::path out = fs::path(argv[1]) / "generated";
  const fs::path staging = fs::path(argv[1]) / "generated.partial";
  try {
    const otgen::derive::Symbols s;
    const auto cases = otgen::derive::derive_all(s);
    for (const auto& c : cases) {
      const std::string problem = otgen::derive::self_check(c, s);
      if (!problem.empty()) {
        std::cerr << "otgen-generate: self-check of " << c.solver_name() << " failed: " << problem
                  << "\n";
        return 1;
      }
    }
    const auto files = otgen::generator::emit_all(cases, s);
    fs::remove_all(staging);
    fs::create_directories(staging);
    for (const auto& [name, text] : files) {
      std::ofstream f(staging / name, std::ios::binary);
      f << text;
      if (!f) throw std::runtime_error("cannot write " + (staging / name).string());
    }
    fs::remove_all(out);
    fs::rename(staging, out);
    std::cout << "otgen-generate: " << files.size() << " files in " << out.string() << "\n";
  } catch (const std::exception& e) {
    fs::remove_all(staging);
    std::cerr << "otgen-generate: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
