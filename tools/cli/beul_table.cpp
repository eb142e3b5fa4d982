#include "beul_table.hpp"

#include <fmt/format.h>

#include <string_view>

#include "csv_reader.hpp"

namespace otgen::cli {

namespace {

constexpr std::array<std::string_view, 12> kColumns = {"row", "ours", "t1", "t2",  "t3",    "t4",
                                                       "t5",  "t6",   "t7", "neq", "total", "note"};

std::optional<std::int64_t> optional_count(const CsvReader& reader, std::string_view text,
                                           std::string_view field) {
  if (text.empty()) return std::nullopt;
  const std::size_t value = reader.index(text, field);
  return static_cast<std::int64_t>(value);
}

}  // namespace

std::vector<BeulRow> read_beul_table(const std::filesystem::path& path) {
  CsvReader reader(path, /*skip_comments=*/true);
  reader.read_header(kColumns, /*allow_extra=*/false);
  std::vector<BeulRow> rows;
  std::vector<std::string_view> fields;
  while (reader.next_row(fields)) {
    // The note is free text in the last column; a comma in it would split it.
    if (fields.size() > kColumns.size()) {
      reader.fail(fmt::format("too many fields: {} (expected {}; no commas in notes)",
                              fields.size(), kColumns.size()));
    }
    reader.check_field_count(fields, kColumns);
    BeulRow row;
    row.row = std::string(fields[0]);
    row.ours = std::string(fields[1]);
    if (row.row.empty()) reader.fail_field("row", "empty");
    for (std::size_t k = 0; k < 7; ++k)
      row.t[k] = optional_count(reader, fields[2 + k], kColumns[2 + k]);
    row.neq = optional_count(reader, fields[9], "neq");
    row.total = optional_count(reader, fields[10], "total");
    row.note = std::string(fields[11]);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace otgen::cli
