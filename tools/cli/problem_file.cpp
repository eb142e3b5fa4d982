#include "problem_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <cmath>
#include <unordered_map>
#include <utility>

#include "csv_reader.hpp"

namespace otgen::cli {

namespace {

constexpr std::array<std::string_view, 15> kColumns = {"id",   "sync", "interface", "dof",  "p0",
                                                       "v0",   "a0",   "pf",        "vf",   "af",
                                                       "vmax", "vmin", "amax",      "amin", "jmax"};

Sync parse_sync(const CsvReader& reader, std::string_view word) {
  if (word == "time") return Sync::Time;
  if (word == "phase") return Sync::Phase;
  if (word == "straight_line") return Sync::StraightLine;
  if (word == "none") return Sync::None;
  reader.fail_field("sync",
                    fmt::format("unknown word '{}' (expected time, phase, straight_line or none)",
                                printable(word)));
}

Interface parse_interface(const CsvReader& reader, std::string_view word) {
  if (word == "position") return Interface::Position;
  if (word == "velocity") return Interface::Velocity;
  reader.fail_field("interface", fmt::format("unknown word '{}' (expected position or velocity)",
                                             printable(word)));
}

// The optional 16th column: how the target moves.
constexpr std::string_view kTargetColumn = "target";
constexpr std::array<std::string_view, 16> kColumnsWithTarget = {
    "id", "sync", "interface", "dof",  "p0",   "v0",   "a0",   "pf",
    "vf", "af",   "vmax",      "vmin", "amax", "amin", "jmax", kTargetColumn};

TargetMotion parse_target_motion(const CsvReader& reader, std::string_view word) {
  if (word == "fixed") return TargetMotion::Fixed;
  if (word == "moving") return TargetMotion::Moving;
  reader.fail_field(kTargetColumn,
                    fmt::format("unknown word '{}' (expected fixed or moving)", printable(word)));
}

AxisProblem parse_axis(const CsvReader& reader, const std::vector<std::string_view>& f,
                       Interface interface) {
  const auto num = [&](std::size_t column) { return reader.number(f[column], kColumns[column]); };
  AxisProblem axis;
  axis.interface = interface;
  axis.start = {num(4), num(5), num(6)};
  axis.target = {num(7), num(8), num(9)};
  // NaN in vf or af: that component is free (not constrained).
  axis.free = {std::isnan(axis.target.v), std::isnan(axis.target.a)};
  axis.limits = {num(10), num(11), num(12), num(13), num(14)};
  return axis;
}

std::vector<Problem> read_problems(CsvReader& reader) {
  const std::vector<std::string> header = reader.read_header(kColumns, /*allow_extra=*/true);
  // One optional column after the fifteen: the target's motion.
  if (header.size() > kColumns.size() &&
      (header[kColumns.size()] != kTargetColumn || header.size() > kColumnsWithTarget.size())) {
    const std::string_view extra =
        header.size() > kColumnsWithTarget.size() && header[kColumns.size()] == kTargetColumn
            ? header[kColumnsWithTarget.size()]
            : header[kColumns.size()];
    reader.fail(
        fmt::format("header: unexpected extra field '{}' (the header must be '{}', "
                    "optionally followed by ',{}')",
                    printable(extra), fmt::join(kColumns, ","), kTargetColumn));
  }
  const bool with_target = header.size() == kColumnsWithTarget.size();
  const std::span<const std::string_view> columns =
      with_target ? std::span<const std::string_view>(kColumnsWithTarget)
                  : std::span<const std::string_view>(kColumns);
  std::vector<Problem> problems;
  std::unordered_map<std::string, std::size_t> first_lines;  // id -> line of its first row
  std::vector<std::string_view> fields;
  while (reader.next_row(fields)) {
    reader.check_field_count(fields, columns);
    const std::string_view id = fields[0];
    if (id.empty()) reader.fail_field("id", "empty");
    reader.check_printable(id, "id");
    const Sync sync = parse_sync(reader, fields[1]);
    const Interface interface = parse_interface(reader, fields[2]);
    const std::size_t dof = reader.index(fields[3], "dof");
    const AxisProblem axis = parse_axis(reader, fields, interface);
    const TargetMotion motion =
        with_target ? parse_target_motion(reader, fields[kColumns.size()]) : TargetMotion::Fixed;

    const bool continues = !problems.empty() && problems.back().id == id;
    if (!continues) {
      // A repeated id would give two result rows of one name.
      const auto [first, fresh] = first_lines.try_emplace(std::string(id), reader.line());
      if (!fresh) {
        reader.fail_field("id", fmt::format("problem '{}' already appeared at line {} (rows that "
                                            "share an id must be consecutive)",
                                            id, first->second));
      }
      if (dof != 0) {
        reader.fail_field(
            "dof", fmt::format("the first row of problem '{}' must be axis 0, not {}", id, dof));
      }
      problems.push_back(Problem{std::string(id), sync, interface, {}, {}, reader.line()});
    }
    Problem& problem = problems.back();
    if (continues) {
      // Rows of one problem must agree on the problem-wide columns and list axes in order.
      if (dof != problem.axes.size()) {
        reader.fail_field("dof", fmt::format("expected axis {} of problem '{}', got {}",
                                             problem.axes.size(), id, dof));
      }
      if (sync != problem.sync) {
        reader.fail_field("sync", fmt::format("'{}' differs from '{}' of line {} (same problem)",
                                              fields[1], sync_name(problem.sync), problem.line));
      }
      if (interface != problem.interface) {
        reader.fail_field("interface",
                          fmt::format("'{}' differs from '{}' of line {} (same problem)", fields[2],
                                      interface_name(problem.interface), problem.line));
      }
    }
    problem.axes.push_back(axis);
    problem.motions.push_back(motion);
  }
  return problems;
}

}  // namespace

std::string_view sync_name(Sync sync) {
  switch (sync) {
    case Sync::Time:
      return "time";
    case Sync::Phase:
      return "phase";
    case Sync::StraightLine:
      return "straight_line";
    case Sync::None:
      return "none";
  }
  return "?";
}

std::string_view interface_name(Interface interface) {
  return interface == Interface::Position ? "position" : "velocity";
}

std::vector<Problem> read_problem_file(const std::filesystem::path& path) {
  CsvReader reader(path);
  return read_problems(reader);
}

std::vector<Problem> read_problem_text(std::string name, std::string text) {
  CsvReader reader = CsvReader::from_text(std::move(name), std::move(text));
  return read_problems(reader);
}

}  // namespace otgen::cli
