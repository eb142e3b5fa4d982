// A small, strict JSON reader (RFC 8259: objects, arrays, strings, numbers, true, false,
// null) for the generator's machine-readable tables. No dependency; every value keeps
// its line and column so that schema errors can point into the file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace otgen::cli {

struct JsonMember;

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<JsonMember> object;  // in file order
  std::size_t line = 0;
  std::size_t column = 0;

  // The member named `key`, or nullptr.
  const JsonValue* find(std::string_view key) const;
};

// A named member of an object. A struct, not std::pair: a pair of the still incomplete
// JsonValue cannot be instantiated (clang with libstdc++ rejects it).
struct JsonMember {
  std::string name;
  JsonValue value;
};

std::string_view json_kind_name(JsonValue::Kind kind);

// Parses a complete JSON document. Throws CliError "SOURCE:LINE:COLUMN: message" on a
// syntax error, a duplicate object key, or trailing garbage.
JsonValue parse_json(std::string_view text, std::string_view source);

}  // namespace otgen::cli
