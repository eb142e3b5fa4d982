#include "op_counts.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "cli_error.hpp"
#include "json_reader.hpp"

namespace otgen::cli {

namespace {

class SchemaChecker {
 public:
  explicit SchemaChecker(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const JsonValue& at, std::string_view message) const {
    throw CliError(fmt::format("{}:{}:{}: {}{}", source_, at.line, at.column, context_, message));
  }
  void set_context(std::string context) { context_ = std::move(context); }

  void expect_kind(const JsonValue& value, JsonValue::Kind kind, std::string_view what) const {
    if (value.kind != kind) {
      fail(value, fmt::format("{}: expected {}, got {}", what, json_kind_name(kind),
                              json_kind_name(value.kind)));
    }
  }

  // An object with all `keys`, and no others than `keys` and `optional_keys` (strict: an
  // unknown key is most likely a typo or a format change that this reader should learn).
  void expect_keys(const JsonValue& object, std::initializer_list<std::string_view> keys,
                   std::string_view what,
                   std::initializer_list<std::string_view> optional_keys = {}) const {
    expect_kind(object, JsonValue::Kind::Object, what);
    for (const std::string_view key : keys) {
      if (object.find(key) == nullptr) fail(object, fmt::format("{}: missing key '{}'", what, key));
    }
    for (const auto& [name, value] : object.object) {
      bool known = false;
      for (const std::string_view key : keys) known = known || name == key;
      for (const std::string_view key : optional_keys) known = known || name == key;
      if (!known) fail(value, fmt::format("{}: unknown key '{}'", what, name));
    }
  }

  OpCounts op_counts(const JsonValue& ops, std::string_view what) const {
    expect_keys(ops, {"add", "mul", "div", "sqrt", "other", "total"}, what);
    return {count(ops, "add"),  count(ops, "mul"),   count(ops, "div"),
            count(ops, "sqrt"), count(ops, "other"), count(ops, "total")};
  }

  std::int64_t count(const JsonValue& object, std::string_view key) const {
    const JsonValue& value = *object.find(key);
    expect_kind(value, JsonValue::Kind::Number, fmt::format("key '{}'", key));
    const double x = value.number;
    if (!(x >= 0.0) || x != std::floor(x) || x > 9.0e15) {
      fail(value, fmt::format("key '{}': expected a non-negative integer, got {}", key, x));
    }
    return static_cast<std::int64_t>(x);
  }

  std::string text(const JsonValue& object, std::string_view key) const {
    const JsonValue& value = *object.find(key);
    expect_kind(value, JsonValue::Kind::String, fmt::format("key '{}'", key));
    if (value.string.empty()) fail(value, fmt::format("key '{}': empty string", key));
    return value.string;
  }

 private:
  std::string_view source_;
  std::string context_;
};

}  // namespace

std::vector<SolverOpCounts> parse_op_counts(std::string_view json, std::string_view source) {
  const JsonValue document = parse_json(json, source);
  SchemaChecker check(source);
  check.expect_kind(document, JsonValue::Kind::Array, "top level");
  std::vector<SolverOpCounts> solvers;
  for (std::size_t i = 0; i < document.array.size(); ++i) {
    const JsonValue& entry = document.array[i];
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

    s.ops = check.op_counts(*entry.find("ops"), "key 'ops'");
    if (const JsonValue* poly = entry.find("polynomial_ops")) {
      s.polynomial_ops = check.op_counts(*poly, "key 'polynomial_ops'");
    }

    const JsonValue& per_t = *entry.find("per_switching_time");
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
