#include "op_counts.hpp"

#include <fmt/format.h>

#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "cli_error.hpp"

namespace otgen::cli {

namespace {

using Json = nlohmann::json;

// "LINE:COLUMN" of a byte offset (1-based, as editors count).
std::string line_and_column(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return fmt::format("{}:{}", line, column);
}

// The text of nlohmann's message after its "[json.exception...] parse error at ...: " prefix.
std::string_view parse_error_reason(std::string_view message) {
  const std::size_t column = message.find("column ");
  const std::size_t colon = message.find(": ", column == std::string_view::npos ? 0 : column);
  return colon == std::string_view::npos ? message : message.substr(colon + 2);
}

// Parses strictly: nlohmann keeps the last of two equal keys, which would hide a generator
// bug, so the parser callback rejects a key seen before in the same object.
Json parse_strict(std::string_view text, std::string_view source) {
  std::vector<std::set<std::string>> keys_per_object;
  std::string duplicate;
  const Json::parser_callback_t reject_duplicates = [&](int, Json::parse_event_t event,
                                                        Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys_per_object.emplace_back();
    if (event == Json::parse_event_t::object_end && !keys_per_object.empty()) {
      keys_per_object.pop_back();
    }
    if (event == Json::parse_event_t::key && !keys_per_object.empty() &&
        !keys_per_object.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  Json document;
  try {
    document = Json::parse(text.begin(), text.end(), reject_duplicates);
  } catch (const Json::parse_error& error) {
    throw CliError(fmt::format("{}:{}: {}", source, line_and_column(text, error.byte),
                               parse_error_reason(error.what())));
  }
  if (!duplicate.empty()) {
    throw CliError(fmt::format("{}: key '{}' appears twice in one object", source, duplicate));
  }
  return document;
}

// Checks the document's shape, naming where ("entry 3 ('solver'): key 'ops': ...").
class SchemaChecker {
 public:
  explicit SchemaChecker(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(std::string_view message) const {
    throw CliError(fmt::format("{}: {}{}", source_, context_, message));
  }
  void set_context(std::string context) { context_ = std::move(context); }

  // An object with all `keys`, and no others than `keys` and `optional_keys` (strict: an
  // unknown key is most likely a typo or a format change that this reader should learn).
  void expect_keys(const Json& object, std::initializer_list<std::string_view> keys,
                   std::string_view what,
                   std::initializer_list<std::string_view> optional_keys = {}) const {
    if (!object.is_object())
      fail(fmt::format("{}: expected an object, got {}", what, object.type_name()));
    for (const std::string_view key : keys) {
      if (!object.contains(key)) fail(fmt::format("{}: missing key '{}'", what, key));
    }
    for (const auto& [name, value] : object.items()) {
      bool known = false;
      for (const std::string_view key : keys) known = known || name == key;
      for (const std::string_view key : optional_keys) known = known || name == key;
      if (!known) fail(fmt::format("{}: unknown key '{}'", what, name));
    }
  }

  OpCounts op_counts(const Json& ops, std::string_view what) const {
    expect_keys(ops, {"add", "mul", "div", "sqrt", "other", "total"}, what);
    return {count(ops, "add"),  count(ops, "mul"),   count(ops, "div"),
            count(ops, "sqrt"), count(ops, "other"), count(ops, "total")};
  }

  std::int64_t count(const Json& object, std::string_view key) const {
    const Json& value = object.at(key);
    if (!value.is_number_unsigned()) {
      fail(fmt::format("key '{}': expected a non-negative integer, got {}", key, value.dump()));
    }
    const auto x = value.get<std::uint64_t>();
    if (x > static_cast<std::uint64_t>(INT64_MAX)) {
      fail(fmt::format("key '{}': {} is too large", key, x));
    }
    return static_cast<std::int64_t>(x);
  }

  std::string text(const Json& object, std::string_view key) const {
    const Json& value = object.at(key);
    if (!value.is_string()) {
      fail(fmt::format("key '{}': expected a string, got {}", key, value.type_name()));
    }
    const std::string& s = value.get_ref<const std::string&>();
    if (s.empty()) fail(fmt::format("key '{}': empty string", key));
    return s;
  }

 private:
  std::string_view source_;
  std::string context_;
};

}  // namespace

std::vector<SolverOpCounts> parse_op_counts(std::string_view json, std::string_view source) {
  const Json document = parse_strict(json, source);
  SchemaChecker check(source);
  if (!document.is_array()) {
    check.fail(fmt::format("top level: expected an array, got {}", document.type_name()));
  }
  std::vector<SolverOpCounts> solvers;
  for (std::size_t i = 0; i < document.size(); ++i) {
    const Json& entry = document[i];
    check.set_context(fmt::format("entry {}: ", i));
    check.expect_keys(
        entry, {"solver", "case", "step", "degree", "candidates", "ops", "per_switching_time"},
        "solver entry", {"polynomial_ops"});
    SolverOpCounts s;
    s.solver = check.text(entry, "solver");
    check.set_context(fmt::format("entry {} ('{}'): ", i, s.solver));
    s.case_name = check.text(entry, "case");
    s.step = check.count(entry, "step");
    s.degree = check.count(entry, "degree");
    s.candidates = check.count(entry, "candidates");

    s.ops = check.op_counts(entry.at("ops"), "key 'ops'");
    if (entry.contains("polynomial_ops")) {
      s.polynomial_ops = check.op_counts(entry.at("polynomial_ops"), "key 'polynomial_ops'");
    }

    const Json& per_t = entry.at("per_switching_time");
    check.expect_keys(per_t, {"t1", "t2", "t3", "t4", "t5", "t6", "t7"},
                      "key 'per_switching_time'");
    for (std::size_t k = 0; k < 7; ++k) {
      s.per_switching_time[k] = check.count(per_t, fmt::format("t{}", k + 1));
    }
    solvers.push_back(std::move(s));
  }
  return solvers;
}

std::vector<SolverOpCounts> read_op_counts(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CliError(fmt::format("{}: cannot open: no such file", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_op_counts(text.str(), path.string());
}

}  // namespace otgen::cli
