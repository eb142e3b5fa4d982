#include "bench_sets.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

namespace otgen::bench {

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(line.substr(begin, comma == std::string_view::npos ? comma : comma - begin));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "otgen bench: %s\n", message.c_str());
  std::exit(1);
}

double to_double(std::string_view text, const std::string& where) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    fail(where + ": not a number: '" + std::string(text) + "'");
  }
  return value;
}

SetSync sync_of(std::string_view text, const std::string& where) {
  if (text == "time") return SetSync::Time;
  if (text == "phase") return SetSync::Phase;
  if (text == "straight_line") return SetSync::StraightLine;
  if (text == "none") return SetSync::None;
  fail(where + ": unknown sync '" + std::string(text) + "'");
}

}  // namespace

std::vector<SetProblem> load_set_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  static constexpr const char* kColumns[] = {"id", "sync", "p0",   "v0",   "a0",   "pf",  "vf",
                                             "af", "vmax", "vmin", "amax", "amin", "jmax"};
  constexpr std::size_t kCount = std::size(kColumns);
  std::string line;
  if (!std::getline(in, line)) fail(path + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string_view> header = split(line);
  std::size_t column[kCount];
  for (std::size_t k = 0; k < kCount; ++k) {
    const auto it = std::find(header.begin(), header.end(), std::string_view(kColumns[k]));
    if (it == header.end()) fail(path + ": no column " + kColumns[k]);
    column[k] = static_cast<std::size_t>(it - header.begin());
  }
  const auto interface_column = std::find(header.begin(), header.end(), "interface");
  std::vector<SetProblem> problems;
  std::string previous_id;
  std::size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = split(line);
    const std::string where = path + ":" + std::to_string(row);
    if (fields.size() != header.size()) fail(where + ": field count");
    double x[kCount];
    for (std::size_t k = 2; k < kCount; ++k) x[k] = to_double(fields[column[k]], where);
    AxisProblem p;
    p.start = {x[2], x[3], x[4]};
    p.target = {x[5], x[6], x[7]};
    p.limits = {x[8], x[9], x[10], x[11], x[12]};
    if (interface_column != header.end() &&
        fields[static_cast<std::size_t>(interface_column - header.begin())] == "velocity") {
      p.interface = Interface::Velocity;
    }
    const std::string id(fields[column[0]]);
    if (problems.empty() || id != previous_id) {
      problems.emplace_back();
      problems.back().sync = sync_of(fields[column[1]], where);
    }
    problems.back().axes.push_back(p);
    previous_id = id;
  }
  return problems;
}

std::vector<SetProblem> load_set(const std::string& name) {
  return load_set_file(std::string(OTGEN_BENCH_DATA_DIR) + "/" + name + ".problems.csv");
}

SetSolver::SetSolver()
    : solutions_(kMaxSynchronizedAxes),
      orders_(kMaxSynchronizedAxes),
      profiles_(kMaxSynchronizedAxes),
      minima_(kMaxSynchronizedAxes) {}

void SetSolver::reset_orders() noexcept {
  for (CaseOrder& order : orders_) order.reset();
}

Result SetSolver::solve(const SetProblem& problem, bool persistent) noexcept {
  axes_ = std::min(problem.axes.size(), kMaxSynchronizedAxes);
  duration_ = 0.0;
  const bool phase = problem.sync == SetSync::Phase || problem.sync == SetSync::StraightLine;
  if ((axes_ > 1 && problem.sync == SetSync::Time) || phase) {
    bool enabled[kMaxSynchronizedAxes];
    std::fill(enabled, enabled + axes_, true);
    const SynchronizationAxes axes{
        {problem.axes.data(), axes_},
        {enabled, axes_},
        {solutions_.data(), axes_},
        persistent ? std::span<CaseOrder>(orders_.data(), axes_) : std::span<CaseOrder>(),
        {profiles_.data(), axes_},
        {minima_.data(), axes_}};
    if (!phase) return synchronize_time(axes, {}, duration_);
    PhaseOutcome outcome;
    return synchronize_phase(
        axes, problem.sync == SetSync::Phase ? PhaseMode::Homothetic : PhaseMode::StraightLine,
        duration_, outcome);
  }
  // Each axis on its own (one axis, or sync none), as the CLI does.
  for (std::size_t k = 0; k < axes_; ++k) {
    const Result r = solve_axis(problem.axes[k], solutions_[k], persistent ? &orders_[k] : nullptr);
    if (is_error(r)) return r;
    profiles_[k] = solutions_[k].optimal;
    duration_ = std::max(duration_, profiles_[k].duration);
  }
  return Result::Working;
}

std::size_t SetSolver::cases() const noexcept {
  std::size_t n = 0;
  for (std::size_t k = 0; k < axes_; ++k) n += solutions_[k].cases_evaluated;
  return n;
}

std::size_t SetSolver::shapes() const noexcept {
  std::size_t n = 0;
  for (std::size_t k = 0; k < axes_; ++k) n += solutions_[k].shapes_evaluated;
  return n;
}

std::size_t SetSolver::axis_cases_max() const noexcept {
  std::size_t n = 0;
  for (std::size_t k = 0; k < axes_; ++k) n = std::max(n, solutions_[k].cases_evaluated);
  return n;
}

std::size_t SetSolver::axis_shapes_max() const noexcept {
  std::size_t n = 0;
  for (std::size_t k = 0; k < axes_; ++k) n = std::max(n, solutions_[k].shapes_evaluated);
  return n;
}

SolvedSet solvable_problems(const std::vector<SetProblem>& problems) {
  SolvedSet out;
  SetSolver solver;
  for (const SetProblem& p : problems) {
    if (is_error(solver.solve(p, false))) {
      ++out.skipped;
    } else {
      out.problems.push_back(p);
    }
  }
  return out;
}

}  // namespace otgen::bench
