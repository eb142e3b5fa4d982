// otgen: command line front end of the otgen trajectory generator.
#include <fmt/format.h>

#include <exception>
#include <iostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "batch_command.hpp"
#include "cli_error.hpp"
#include "plan_command.hpp"
#include "report_command.hpp"

namespace {

constexpr std::string_view kUsage =
    "usage: otgen COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  batch PROBLEMS.csv -o RESULTS.csv [--segments SEGMENTS.csv]\n"
    "                      solve a problem file (reference-set format)\n"
    "  plan --start P,V,A --target P,V,A --limits VMAX,VMIN,AMAX,AMIN,JMAX\n"
    "       [--interface position|velocity] [--samples FILE.csv] [--plot FILE.svg]\n"
    "                      plan one axis and print its profile\n"
    "  report [--out DIR] [--generated DIR] [--data DIR]\n"
    "                      write op-count and accuracy tables (Markdown)\n"
    "\n"
    "'otgen COMMAND --help' describes a command.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace otgen::cli;
  const std::vector<std::string> words(argv + (argc > 0 ? 1 : 0), argv + argc);
  if (words.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string& command = words[0];
  const std::span<const std::string> args(words.begin() + 1, words.end());
  try {
    if (command == "batch") return run_batch(args, std::cout);
    if (command == "plan") return run_plan(args, std::cout, std::cerr);
    if (command == "report") return run_report(args, std::cout);
    if (command == "-h" || command == "--help" || command == "help") {
      std::cout << kUsage;
      return kExitOk;
    }
    std::cerr << fmt::format("otgen: unknown command '{}'\n\n", command) << kUsage;
    return kExitUsage;
  } catch (const CliError& error) {
    std::cout.flush();
    std::cerr << error.what() << '\n';
    return error.exit_code();
  } catch (const std::exception& error) {
    std::cout.flush();
    std::cerr << "otgen " << command << ": " << error.what() << '\n';
    return kExitFailure;
  }
}
