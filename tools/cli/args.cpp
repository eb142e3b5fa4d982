#include "args.hpp"

#include <fmt/format.h>

#include "cli_error.hpp"

namespace otgen::cli {

std::optional<std::string> ParsedArgs::value(std::string_view key) const {
  const auto it = values_.find(std::string(key));
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.front();
}

std::vector<std::string> ParsedArgs::values(std::string_view key) const {
  const auto it = values_.find(std::string(key));
  return it == values_.end() ? std::vector<std::string>() : it->second;
}

namespace {

[[noreturn]] void fail_usage(std::string_view command, const std::string& message) {
  throw CliError(fmt::format("otgen {}: {} (see 'otgen {} --help')", command, message, command),
                 kExitUsage);
}

const OptionSpec* find_option(std::span<const OptionSpec> specs, std::string_view name) {
  for (const OptionSpec& spec : specs) {
    if (name == spec.long_name || (!spec.short_name.empty() && name == spec.short_name)) {
      return &spec;
    }
  }
  return nullptr;
}

}  // namespace

ParsedArgs parse_args(std::string_view command, std::span<const std::string> args,
                      std::span<const OptionSpec> specs) {
  ParsedArgs parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == "-h" || word == "--help") {
      parsed.set("help", "");
      continue;
    }
    // A lone "-" or anything not starting with '-' is a positional argument (a file name).
    if (word.size() < 2 || word[0] != '-') {
      parsed.positional.push_back(word);
      continue;
    }
    std::string_view name = word;
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); name.starts_with("--") && eq != std::string_view::npos) {
      inline_value = std::string(name.substr(eq + 1));
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = find_option(specs, name);
    if (spec == nullptr) fail_usage(command, fmt::format("unknown option '{}'", name));
    if (parsed.has(spec->key) && !spec->repeatable)
      fail_usage(command, fmt::format("option '{}' given twice", name));
    if (!spec->takes_value) {
      if (inline_value) fail_usage(command, fmt::format("option '{}' takes no argument", name));
      parsed.set(spec->key, "");
      continue;
    }
    if (inline_value) {
      parsed.add(spec->key, *inline_value);
    } else if (i + 1 < args.size()) {
      // The next word is the value even if it starts with '-' (e.g. "--start -1,0,0").
      parsed.add(spec->key, args[++i]);
    } else {
      fail_usage(command, fmt::format("option '{}' needs an argument", name));
    }
  }
  return parsed;
}

void fail_missing_option(std::string_view command, std::string_view name) {
  fail_usage(command, fmt::format("missing required option {}", name));
}

}  // namespace otgen::cli
