#include "reference_file.hpp"

#include <array>
#include <cmath>
#include <string_view>

#include "csv_reader.hpp"

namespace otgen::cli {

std::vector<ReferenceResult> read_reference_file(const std::filesystem::path& path) {
  constexpr std::array<std::string_view, 3> kRequired = {"id", "status", "duration"};
  CsvReader reader(path);
  const std::vector<std::string> header = reader.read_header(kRequired, /*allow_extra=*/true);
  std::vector<std::string_view> names(header.begin(), header.end());
  std::vector<ReferenceResult> results;
  std::vector<std::string_view> fields;
  while (reader.next_row(fields)) {
    reader.check_field_count(fields, names);
    ReferenceResult r;
    r.id = std::string(fields[0]);
    r.status = std::string(fields[1]);
    r.duration = reader.number(fields[2], "duration");
    r.line = reader.line();
    if (r.id.empty()) reader.fail_field("id", "empty");
    if (r.status.empty()) reader.fail_field("status", "empty");
    if (r.ok() && !std::isfinite(r.duration)) {
      reader.fail_field("duration", "status ok needs a finite duration");
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace otgen::cli
