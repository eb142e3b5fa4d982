#include "csv_reader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cli_error.hpp"

namespace otgen::cli {

std::string_view trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

namespace {

bool is_control(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte < 0x20 || byte == 0x7f;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The grammar of CsvReader::number for finite numbers; from_chars also takes "8." and "1.e5".
bool complete_decimal(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const auto digits = [&] {
    const std::size_t begin = i;
    while (i < text.size() && is_digit(text[i])) ++i;
    return i > begin;
  };
  const bool integer = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    if (!digits()) return false;
  } else if (!integer) {
    return false;
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == text.size();
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (is_control(c) || c == '\\') {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

CsvReader::CsvReader(std::string name, std::string text, bool skip_comments)
    : name_(std::move(name)), text_(std::move(text)), skip_comments_(skip_comments) {
  skip_byte_order_mark();
}

void CsvReader::skip_byte_order_mark() {
  // Spreadsheet programs write UTF-8 files with a BOM: it is not part of the first field.
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  if (std::string_view(text_).starts_with(kUtf8Bom)) pos_ = kUtf8Bom.size();
}

CsvReader CsvReader::from_text(std::string name, std::string text, bool skip_comments) {
  return CsvReader(std::move(name), std::move(text), skip_comments);
}

CsvReader::CsvReader(const std::filesystem::path& path, bool skip_comments)
    : name_(path.string()), skip_comments_(skip_comments) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) {
    throw CliError(
        fmt::format("{}: cannot open: {}", name_,
                    std::filesystem::exists(path) ? "not a readable file" : "no such file"));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw CliError(fmt::format("{}: read error", name_));
  text_ = std::move(buffer).str();
  skip_byte_order_mark();
}

bool CsvReader::next_row(std::vector<std::string_view>& fields) {
  fields.clear();
  while (pos_ < text_.size()) {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view line = trim(std::string_view(text_).substr(pos_, end - pos_));
    pos_ = end + 1;
    ++line_;
    if (line.empty() || (skip_comments_ && line.front() == '#')) continue;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(trim(line.substr(start, comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return true;
  }
  return false;
}

std::vector<std::string> CsvReader::read_header(std::span<const std::string_view> required,
                                                bool allow_extra) {
  std::string expected;
  for (const std::string_view name : required) {
    expected += expected.empty() ? "" : ",";
    expected += name;
  }
  std::vector<std::string_view> fields;
  if (!next_row(fields)) {
    throw CliError(fmt::format("{}: empty file (expected the header '{}')", name_, expected));
  }
  for (std::size_t i = 0; i < required.size(); ++i) {
    if (i >= fields.size()) {
      fail(fmt::format("header: field '{}' missing (expected the header '{}')", required[i],
                       expected));
    }
    if (fields[i] != required[i]) {
      fail(
          fmt::format("header: field '{}' expected in column {}, got '{}' (the header must be "
                      "'{}')",
                      required[i], i + 1, printable(fields[i]), expected));
    }
  }
  if (!allow_extra && fields.size() > required.size()) {
    fail(fmt::format("header: unexpected extra field '{}' (the header must be '{}')",
                     printable(fields[required.size()]), expected));
  }
  return {fields.begin(), fields.end()};
}

void CsvReader::check_field_count(std::span<const std::string_view> fields,
                                  std::span<const std::string_view> names) const {
  if (fields.size() < names.size()) {
    fail_field(names[fields.size()],
               fmt::format("missing (short row: {} of {} fields)", fields.size(), names.size()));
  }
  if (fields.size() > names.size()) {
    fail(fmt::format("too many fields: {} (expected {})", fields.size(), names.size()));
  }
}

double CsvReader::number(std::string_view text, std::string_view field) const {
  // Python's repr never writes '+', but accept it as people do type it.
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || end != digits.data() + digits.size() ||
      (error != std::errc() && error != std::errc::result_out_of_range)) {
    fail_field(field, fmt::format("not a number: '{}'", printable(text)));
  }
  const std::string_view unsigned_part = digits.substr(digits.front() == '-' ? 1 : 0);
  const bool decimal = is_digit(unsigned_part.front()) || unsigned_part.front() == '.';
  if (decimal && !complete_decimal(digits)) {
    fail_field(field, fmt::format("incomplete number: '{}' (a '.' needs digits after it; is the "
                                  "file cut off?)",
                                  printable(text)));
  }
  if (error == std::errc::result_out_of_range) {
    // Overflow or underflow: take strtod's value (+-inf, or a denormal/zero), so that
    // "1e999" is reported like "inf" (a problem-level error) rather than as a bad file.
    const std::string copy(digits);
    value = std::strtod(copy.c_str(), nullptr);
  }
  return value;
}

std::size_t CsvReader::index(std::string_view text, std::string_view field) const {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    fail_field(field, fmt::format("not a non-negative integer: '{}'", printable(text)));
  }
  return value;
}

void CsvReader::check_printable(std::string_view text, std::string_view field) const {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!is_control(text[i])) continue;
    fail_field(field, fmt::format("control character \\x{:02x} at byte {} of '{}'",
                                  static_cast<unsigned char>(text[i]), i + 1, printable(text)));
  }
}

void CsvReader::fail(std::string_view message) const {
  throw CliError(fmt::format("{}:{}: {}", name_, line_, message));
}

void CsvReader::fail_field(std::string_view field, std::string_view message) const {
  fail(fmt::format("field '{}': {}", field, message));
}

}  // namespace otgen::cli
