// Line-by-line reader for the simple CSV files of otgen (no quoting: fields never contain
// commas). Keeps the line number so that every error names "file:line: field 'x'".
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace otgen::cli {

class CsvReader {
 public:
  // Reads the whole file. Throws CliError if it cannot be opened or read. A UTF-8 byte
  // order mark at its start is skipped.
  // With `skip_comments`, lines starting with '#' are ignored. Blank lines are ignored.
  explicit CsvReader(const std::filesystem::path& path, bool skip_comments = false);
  // Reads `text` as if it were the file `name` (for the fuzz target and unit tests).
  static CsvReader from_text(std::string name, std::string text, bool skip_comments = false);

  // The next non-blank row split at commas (views into the reader's buffer, valid until
  // the next call). Returns false at the end of the file.
  bool next_row(std::vector<std::string_view>& fields);

  // Reads the header row and checks that its first columns are exactly `required`
  // (further columns are allowed only if `allow_extra`). Throws on an empty file or a
  // mismatch, naming the first wrong field. Returns the header fields.
  std::vector<std::string> read_header(std::span<const std::string_view> required,
                                       bool allow_extra);

  // Throws if `fields` has a different number of fields than `names`, naming the first
  // missing or the first extra field.
  void check_field_count(std::span<const std::string_view> fields,
                         std::span<const std::string_view> names) const;

  // Parses a floating-point field. "nan" and "inf" are numbers (they become problem-level
  // errors later); anything else that is not a complete number throws. Complete means
  // [+|-](DIGITS[.DIGITS] | .DIGITS)[(e|E)[+|-]DIGITS]: strtod's "8." is rejected, as that is
  // how a file cut off inside its last number ends.
  double number(std::string_view text, std::string_view field) const;
  // Throws if `text` has a control character (a byte below 0x20, or 0x7f): text fields are
  // copied into the outputs, where such bytes would break lines or terminals.
  void check_printable(std::string_view text, std::string_view field) const;
  // Parses a non-negative integer field.
  std::size_t index(std::string_view text, std::string_view field) const;

  // Throws CliError "NAME:LINE: message" for the current line.
  [[noreturn]] void fail(std::string_view message) const;
  [[noreturn]] void fail_field(std::string_view field, std::string_view message) const;

  const std::string& name() const { return name_; }
  std::size_t line() const { return line_; }

 private:
  CsvReader(std::string name, std::string text, bool skip_comments);
  // Starts reading after a UTF-8 byte order mark, if the text begins with one.
  void skip_byte_order_mark();

  std::string name_;  // the path as the user gave it
  std::string text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;  // 1-based number of the line last returned
  bool skip_comments_;
};

// Removes ASCII blanks and a trailing '\r' (CRLF files) from both ends.
std::string_view trim(std::string_view text);

// `text` for an error message: control characters and '\\' written as \xNN.
std::string printable(std::string_view text);

}  // namespace otgen::cli
