#include "support/reference_sets.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string_view>
#include <system_error>

#ifndef OTGEN_TEST_DATA_DIR
#error "OTGEN_TEST_DATA_DIR must be defined (tests/CMakeLists.txt sets it)"
#endif

namespace otgen::testing {

namespace {

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(sep, begin);
    if (end == std::string_view::npos) {
      out.push_back(text.substr(begin));
      return out;
    }
    out.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
}

// Parses a whole field as a double ("nan" and "inf" included). Returns false on any junk.
bool parse_double(std::string_view field, double* value) {
  const char* first = field.data();
  const char* last = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(first, last, *value);
  return ec == std::errc() && ptr == last && !field.empty();
}

bool parse_int(std::string_view field, int* value) {
  const char* first = field.data();
  const char* last = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(first, last, *value);
  return ec == std::errc() && ptr == last && !field.empty();
}

// Reads all lines of a file (without the trailing '\r' of CRLF files); the first line must be
// the expected header, or start with it when `header_prefix_only`.
std::vector<std::string> read_lines(const std::string& path, const std::string& header,
                                    bool header_prefix_only) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  if (lines.empty()) fail(path, 1, "empty file");
  const bool header_ok = header_prefix_only ? lines[0].rfind(header, 0) == 0 : lines[0] == header;
  if (!header_ok) fail(path, 1, "unexpected header '" + lines[0] + "', expected '" + header + "'");
  return lines;
}

constexpr const char* kProblemsHeader =
    "id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax";
constexpr const char* kReferenceHeader = "id,status,duration";

std::vector<ReferenceProblem> load_problems(const std::string& path) {
  const std::vector<std::string> lines = read_lines(path, kProblemsHeader, false);
  std::vector<ReferenceProblem> problems;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line_no = i + 1;
    if (lines[i].empty()) continue;
    const std::vector<std::string_view> f = split(lines[i], ',');
    if (f.size() != 15) fail(path, line_no, "expected 15 fields, got " + std::to_string(f.size()));
    ReferenceAxis axis;
    if (!parse_int(f[3], &axis.dof)) fail(path, line_no, "bad dof '" + std::string(f[3]) + "'");
    double v[11];
    for (std::size_t k = 0; k < 11; ++k) {
      if (!parse_double(f[4 + k], &v[k])) {
        fail(path, line_no,
             "bad number '" + std::string(f[4 + k]) + "' in column " + std::to_string(5 + k));
      }
    }
    axis.start = State{v[0], v[1], v[2]};
    axis.target = State{v[3], v[4], v[5]};
    axis.limits = Limits{v[6], v[7], v[8], v[9], v[10]};

    if (problems.empty() || problems.back().id != f[0]) {
      ReferenceProblem problem;
      problem.id = std::string(f[0]);
      problem.sync = std::string(f[1]);
      problem.interface = std::string(f[2]);
      problems.push_back(std::move(problem));
    } else if (problems.back().sync != f[1] || problems.back().interface != f[2]) {
      fail(path, line_no,
           "sync or interface differs between axes of problem " + problems.back().id);
    }
    ReferenceProblem& problem = problems.back();
    if (axis.dof != static_cast<int>(problem.axes.size())) {
      fail(path, line_no,
           "axes of problem " + problem.id + " not consecutive (dof " + std::to_string(axis.dof) +
               ", expected " + std::to_string(problem.axes.size()) + ")");
    }
    problem.axes.push_back(axis);
  }
  return problems;
}

std::vector<ReferenceResult> load_results(const std::string& path) {
  const std::vector<std::string> lines = read_lines(path, kReferenceHeader, true);
  const std::vector<std::string_view> header = split(lines[0], ',');
  int per_dof_column = -1;
  int line_dev_column = -1;
  for (std::size_t k = 3; k < header.size(); ++k) {
    if (header[k] == "per_dof_min_durations") {
      per_dof_column = static_cast<int>(k);
    } else if (header[k] == "line_dev") {
      line_dev_column = static_cast<int>(k);
    } else {
      fail(path, 1, "unknown column '" + std::string(header[k]) + "'");
    }
  }

  std::vector<ReferenceResult> results;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line_no = i + 1;
    if (lines[i].empty()) continue;
    const std::vector<std::string_view> f = split(lines[i], ',');
    if (f.size() != header.size()) {
      fail(
          path, line_no,
          "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(f.size()));
    }
    ReferenceResult r;
    r.id = std::string(f[0]);
    r.status = std::string(f[1]);
    if (r.status.empty()) fail(path, line_no, "empty status");
    if (!parse_double(f[2], &r.duration)) {
      fail(path, line_no, "bad duration '" + std::string(f[2]) + "'");
    }
    if (per_dof_column >= 0 && !f[per_dof_column].empty()) {
      for (std::string_view item : split(f[per_dof_column], ';')) {
        double d;
        if (!parse_double(item, &d)) {
          fail(path, line_no, "bad per-dof duration '" + std::string(item) + "'");
        }
        r.per_dof_min_durations.push_back(d);
      }
    }
    if (line_dev_column >= 0 && !f[line_dev_column].empty()) {
      if (!parse_double(f[line_dev_column], &r.line_dev)) {
        fail(path, line_no, "bad line_dev '" + std::string(f[line_dev_column]) + "'");
      }
      r.has_line_dev = true;
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace

std::string test_data_dir() { return OTGEN_TEST_DATA_DIR; }

std::string test_data_path(const std::string& file_name) {
  return test_data_dir() + "/" + file_name;
}

std::vector<ReferenceProblem> load_problem_set(const std::string& name) {
  return load_problems(test_data_path(name + ".problems.csv"));
}

ReferenceSet load_reference_set(const std::string& name) {
  ReferenceSet set;
  set.name = name;
  const std::string problems_path = test_data_path(name + ".problems.csv");
  const std::string results_path = test_data_path(name + ".reference.csv");
  set.problems = load_problems(problems_path);
  set.results = load_results(results_path);
  if (set.problems.size() != set.results.size()) {
    throw std::runtime_error(name + ": " + std::to_string(set.problems.size()) + " problems but " +
                             std::to_string(set.results.size()) + " results");
  }
  for (std::size_t i = 0; i < set.problems.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& result = set.results[i];
    if (problem.id != result.id) {
      fail(results_path, i + 2, "id " + result.id + " where " + problem.id + " was expected");
    }
    if (!result.per_dof_min_durations.empty() &&
        result.per_dof_min_durations.size() != problem.axes.size()) {
      fail(results_path, i + 2,
           std::to_string(result.per_dof_min_durations.size()) + " per-dof durations for " +
               std::to_string(problem.axes.size()) + " axes");
    }
  }
  return set;
}

std::string describe_axis(const State& start, const State& target, const Limits& limits) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "p0=%.17g v0=%.17g a0=%.17g pf=%.17g vf=%.17g af=%.17g vmax=%.17g vmin=%.17g "
                "amax=%.17g amin=%.17g jmax=%.17g",
                start.p, start.v, start.a, target.p, target.v, target.a, limits.vmax, limits.vmin,
                limits.amax, limits.amin, limits.jmax);
  return buf;
}

std::string describe_axis(const ReferenceAxis& axis) {
  return describe_axis(axis.start, axis.target, axis.limits);
}

const ReferenceSet& reference_set(const std::string& name) {
  static std::map<std::string, ReferenceSet> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, load_reference_set(name)).first;
  return it->second;
}

bool is_ruckig_failure(const std::string& status) {
  return status == "ErrorExecutionTimeCalculation" || status == "ErrorSynchronizationCalculation" ||
         status == "ErrorTrajectoryDuration";
}

}  // namespace otgen::testing
