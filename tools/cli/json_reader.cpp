#include "json_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <utility>

#include "cli_error.hpp"

namespace otgen::cli {

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [name, value] : object) {
    if (name == key) return &value;
  }
  return nullptr;
}

std::string_view json_kind_name(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::Null:
      return "null";
    case JsonValue::Kind::Bool:
      return "a boolean";
    case JsonValue::Kind::Number:
      return "a number";
    case JsonValue::Kind::String:
      return "a string";
    case JsonValue::Kind::Array:
      return "an array";
    case JsonValue::Kind::Object:
      return "an object";
  }
  return "?";
}

namespace {

// Nesting limit: the files are flat; this only stops runaway recursion on garbage.
constexpr int kMaxDepth = 64;

class Parser {
 public:
  Parser(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  JsonValue document() {
    skip_blanks();
    JsonValue value = parse_value(0);
    skip_blanks();
    if (pos_ != text_.size()) fail("unexpected text after the JSON value");
    return value;
  }

 private:
  [[noreturn]] void fail(std::string_view message) const {
    throw CliError(fmt::format("{}:{}:{}: {}", source_, line_, pos_ - line_start_ + 1, message));
  }

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }

  void skip_blanks() {
    while (!at_end()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        line_start_ = pos_ + 1;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return;
      }
      ++pos_;
    }
  }

  void expect(char c) {
    if (peek() != c) {
      fail(at_end() ? fmt::format("expected '{}', got the end of the file", c)
                    : fmt::format("expected '{}', got '{}'", c, peek()));
    }
    ++pos_;
  }

  JsonValue parse_value(int depth) {
    if (depth > kMaxDepth) fail("nesting too deep");
    JsonValue value;
    value.line = line_;
    value.column = pos_ - line_start_ + 1;
    const char c = peek();
    if (c == '{') {
      value.kind = JsonValue::Kind::Object;
      parse_object(value, depth);
    } else if (c == '[') {
      value.kind = JsonValue::Kind::Array;
      parse_array(value, depth);
    } else if (c == '"') {
      value.kind = JsonValue::Kind::String;
      value.string = parse_string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      value.kind = JsonValue::Kind::Number;
      value.number = parse_number();
    } else if (literal("true")) {
      value.kind = JsonValue::Kind::Bool;
      value.boolean = true;
    } else if (literal("false")) {
      value.kind = JsonValue::Kind::Bool;
    } else if (literal("null")) {
      value.kind = JsonValue::Kind::Null;
    } else {
      fail(at_end() ? std::string("expected a value, got the end of the file")
                    : fmt::format("expected a value, got '{}'", c));
    }
    return value;
  }

  bool literal(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }

  void parse_object(JsonValue& value, int depth) {
    expect('{');
    skip_blanks();
    if (peek() == '}') {
      ++pos_;
      return;
    }
    while (true) {
      skip_blanks();
      if (peek() != '"') fail("expected a string key");
      std::string key = parse_string();
      if (value.find(key) != nullptr) fail(fmt::format("duplicate key '{}'", key));
      skip_blanks();
      expect(':');
      skip_blanks();
      JsonValue member = parse_value(depth + 1);
      value.object.push_back(JsonMember{std::move(key), std::move(member)});
      skip_blanks();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect('}');
      return;
    }
  }

  void parse_array(JsonValue& value, int depth) {
    expect('[');
    skip_blanks();
    if (peek() == ']') {
      ++pos_;
      return;
    }
    while (true) {
      skip_blanks();
      value.array.push_back(parse_value(depth + 1));
      skip_blanks();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect(']');
      return;
    }
  }

  unsigned hex4() {
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = peek();
      unsigned digit = 0;
      if (c >= '0' && c <= '9') {
        digit = static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        digit = static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        digit = static_cast<unsigned>(c - 'A' + 10);
      } else {
        fail("bad \\u escape: expected 4 hex digits");
      }
      code = code * 16 + digit;
      ++pos_;
    }
    return code;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::string parse_string() {
    expect('"');
    std::string out;
    while (true) {
      if (at_end()) fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = peek();
      ++pos_;
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xD800 && code < 0xDC00) {  // a surrogate pair
            if (!literal("\\u")) fail("unpaired surrogate in \\u escape");
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("bad low surrogate in \\u escape");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            fail("unpaired surrogate in \\u escape");
          }
          append_utf8(out, code);
          break;
        }
        default:
          --pos_;
          fail("bad escape in a string");
      }
    }
  }

  double parse_number() {
    // Check the JSON grammar first (from_chars alone would accept "01", "1." or "inf").
    const std::size_t begin = pos_;
    const auto digits = [&] {
      const std::size_t from = pos_;
      while (peek() >= '0' && peek() <= '9') ++pos_;
      return pos_ - from;
    };
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
    } else if (digits() == 0) {
      fail("bad number: expected a digit");
    }
    if (peek() == '.') {
      ++pos_;
      if (digits() == 0) fail("bad number: expected a digit after '.'");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (digits() == 0) fail("bad number: expected a digit in the exponent");
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(text_.data() + begin, text_.data() + pos_, value);
    if (error != std::errc() || end != text_.data() + pos_ || !std::isfinite(value)) {
      pos_ = begin;
      fail("number out of range");
    }
    return value;
  }

  std::string_view text_;
  std::string_view source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t line_start_ = 0;
};

}  // namespace

JsonValue parse_json(std::string_view text, std::string_view source) {
  return Parser(text, source).document();
}

}  // namespace otgen::cli
