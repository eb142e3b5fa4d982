// Command-line option parsing shared by the otgen subcommands: a fixed table of options
// per command, "--name value" and "--name=value", positional arguments, strict errors.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace otgen::cli {

struct OptionSpec {
  std::string_view key;         // canonical name used for lookups, e.g. "output"
  std::string_view long_name;   // e.g. "--output"
  std::string_view short_name;  // e.g. "-o", or empty
  bool takes_value = true;
  bool repeatable = false;  // may be given several times (see ParsedArgs::values)
};

class ParsedArgs {
 public:
  std::vector<std::string> positional;

  bool has(std::string_view key) const { return values_.count(std::string(key)) != 0; }
  // The first value given for `key`.
  std::optional<std::string> value(std::string_view key) const;
  // Every value given for `key`, in command-line order (empty if not given).
  std::vector<std::string> values(std::string_view key) const;
  void set(std::string_view key, std::string value) { values_[std::string(key)] = {value}; }
  void add(std::string_view key, std::string value) { values_[std::string(key)].push_back(value); }

 private:
  std::map<std::string, std::vector<std::string>> values_;  // flags map to {""}
};

// Parses `args` (the words after the subcommand). Throws CliError (exit code 2) naming the
// command and the option for an unknown option, a missing option argument or an option
// given twice (unless it is repeatable). "-h"/"--help" is always accepted and reported as the key
// "help".
ParsedArgs parse_args(std::string_view command, std::span<const std::string> args,
                      std::span<const OptionSpec> specs);

// Throws CliError (exit code 2) "otgen COMMAND: missing required option NAME".
[[noreturn]] void fail_missing_option(std::string_view command, std::string_view name);

}  // namespace otgen::cli
