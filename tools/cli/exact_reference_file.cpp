#include "exact_reference_file.hpp"

#include <cmath>

#include "csv_reader.hpp"

namespace otgen::cli {

std::vector<ExactReference> read_exact_reference_file(const std::filesystem::path& path) {
  CsvReader reader(path);
  reader.read_header(kExactReferenceColumns, /*allow_extra=*/false);
  std::vector<ExactReference> rows;
  std::vector<std::string_view> fields;
  while (reader.next_row(fields)) {
    reader.check_field_count(fields, kExactReferenceColumns);
    ExactReference r;
    r.id = std::string(fields[0]);
    r.status = std::string(fields[1]);
    r.duration_hi = reader.number(fields[3], "duration_hi");
    r.duration_lo = reader.number(fields[4], "duration_lo");
    r.case_name = std::string(fields[5]);
    r.direction = std::string(fields[6]);
    r.valid_profiles = reader.index(fields[7], "valid_profiles");
    for (std::size_t k = 0; k < 7; ++k) {
      r.t[k] = reader.number(fields[8 + k], kExactReferenceColumns[8 + k]);
    }
    r.line = reader.line();
    if (r.id.empty()) reader.fail_field("id", "empty");
    if (r.status.empty()) reader.fail_field("status", "empty");
    if (r.ok() && !(std::isfinite(r.duration_hi) && std::isfinite(r.duration_lo))) {
      reader.fail_field("duration_hi", "status ok needs a finite duration");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace otgen::cli
