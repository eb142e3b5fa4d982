// Benchmarks of the single-axis solve (otgen::solve_axis) on the reference problem sets.
//
//   BM_Solve/<set>/<order>   every successful problem of a set solved back to back
//   BM_Replan/<set>/<order>  a 1 kHz replanning loop: plan, step 1 ms along the trajectory,
//                            replan to the same target, ... (first 200 problems of a set)
//   BM_SynchronizeTime/<set> time synchronization (Step 1 and 2) of the multi-axis sets
//   BM_SynchronizePhase/pos3_phase, BM_SynchronizeStraightLine/pos3_phase
//                            phase synchronization (homothetic, with its time-synchronized
//                            fallback) and the straight-line mode; counter `straight`: the
//                            problems that got a straight line
//
// <order> is `cold` (solve_axis(..., nullptr)) or `persistent` (one CaseOrder carried from
// solve to solve, the previous-cycle order). Counters:
//   us_per_problem / us_per_solve  mean wall time of one solve in microseconds
//   cases_per_solve                mean AxisSolution::cases_evaluated of one solve
//   problems, solves, skipped      set sizes (skipped: problems whose solve fails)
//   min_us, median_us, max_us      spread of the per-problem time over the set (BM_Solve:
//                                  each problem timed on its own, best of 5 runs)
//
// Run: otgen_bench [--benchmark_min_time=0.5] [--benchmark_filter=BM_Replan]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/phase_synchronization.hpp"
#include "otgen/synchronization.hpp"
#include "otgen/types.hpp"

namespace {

// ---- Tiny CSV loader (NAME.problems.csv, single-axis position sets) ------------------------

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
  std::fprintf(stderr, "otgen_bench: %s\n", message.c_str());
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

// Loads every row of tests/data/<set>.problems.csv as one axis problem.
std::vector<otgen::AxisProblem> load_problems(const std::string& set) {
  const std::string path = std::string(OTGEN_BENCH_DATA_DIR) + "/" + set + ".problems.csv";
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  static constexpr const char* kColumns[] = {"p0",   "v0",   "a0",   "pf",   "vf",  "af",
                                             "vmax", "vmin", "amax", "amin", "jmax"};
  constexpr std::size_t kCount = std::size(kColumns);
  std::string line;
  if (!std::getline(in, line)) fail(path + ": empty file");
  const std::vector<std::string_view> header = split(line);
  std::size_t column[kCount];
  for (std::size_t k = 0; k < kCount; ++k) {
    const auto it = std::find(header.begin(), header.end(), std::string_view(kColumns[k]));
    if (it == header.end()) fail(path + ": no column " + kColumns[k]);
    column[k] = static_cast<std::size_t>(it - header.begin());
  }
  const auto interface_column = std::find(header.begin(), header.end(), "interface");
  std::vector<otgen::AxisProblem> problems;
  std::size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() != header.size()) fail(path + ":" + std::to_string(row) + ": field count");
    double x[kCount];
    const std::string where = path + ":" + std::to_string(row);
    for (std::size_t k = 0; k < kCount; ++k) x[k] = to_double(fields[column[k]], where);
    otgen::AxisProblem p;
    p.start = {x[0], x[1], x[2]};
    p.target = {x[3], x[4], x[5]};
    p.limits = {x[6], x[7], x[8], x[9], x[10]};
    if (interface_column != header.end() &&
        fields[static_cast<std::size_t>(interface_column - header.begin())] == "velocity") {
      p.interface = otgen::Interface::Velocity;
    }
    problems.push_back(p);
  }
  return problems;
}

// The problems of a set whose (cold) solve succeeds; `skipped` counts the others.
struct SolvableSet {
  std::vector<otgen::AxisProblem> problems;
  std::size_t skipped = 0;
};

SolvableSet solvable(const std::string& set) {
  SolvableSet out;
  otgen::AxisSolution solution;
  for (const otgen::AxisProblem& p : load_problems(set)) {
    if (otgen::is_error(otgen::solve_axis(p, solution, nullptr))) {
      ++out.skipped;
    } else {
      out.problems.push_back(p);
    }
  }
  return out;
}

enum class Order { Cold, Persistent };
const char* order_name(Order o) { return o == Order::Cold ? "cold" : "persistent"; }

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Wall time of the timed loop, measured alongside Google Benchmark's own timer so that the
// mean per solve can be printed as a plain number of microseconds.
using Clock = std::chrono::steady_clock;
double micros(Clock::time_point t0, Clock::time_point t1) {
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

// ---- BM_Solve ------------------------------------------------------------------------------

void bm_solve(benchmark::State& state, const SolvableSet* set, Order order) {
  const std::vector<otgen::AxisProblem>& problems = set->problems;
  otgen::AxisSolution solution;
  otgen::CaseOrder case_order;
  otgen::CaseOrder* used = order == Order::Persistent ? &case_order : nullptr;
  std::size_t cases = 0;
  const Clock::time_point start = Clock::now();
  for (auto _ : state) {
    case_order.reset();  // every pass starts from the same order
    for (const otgen::AxisProblem& p : problems) {
      benchmark::DoNotOptimize(otgen::solve_axis(p, solution, used));
      benchmark::DoNotOptimize(solution.optimal.duration);
      cases += solution.cases_evaluated;
    }
    benchmark::ClobberMemory();
  }
  const double elapsed_us = micros(start, Clock::now());
  const double n = static_cast<double>(problems.size());
  const double solves = n * static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(solves));
  state.counters["us_per_problem"] = elapsed_us / solves;
  state.counters["cases_per_solve"] = static_cast<double>(cases) / solves;
  state.counters["problems"] = n;
  state.counters["skipped"] = static_cast<double>(set->skipped);

  // Spread over the set: each problem timed on its own (best of 5). The benchmark timer has
  // stopped with the loop, so this does not count in the reported times.
  std::vector<double> us(problems.size());
  case_order.reset();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    double best = 1e300;
    for (int rep = 0; rep < 5; ++rep) {
      otgen::CaseOrder saved = case_order;  // same order for every repetition
      const Clock::time_point t0 = Clock::now();
      benchmark::DoNotOptimize(otgen::solve_axis(problems[i], solution, used ? &saved : nullptr));
      best = std::min(best, micros(t0, Clock::now()));
      if (rep == 4 && used) case_order = saved;
    }
    us[i] = best;
  }
  if (!us.empty()) {
    state.counters["min_us"] = *std::min_element(us.begin(), us.end());
    state.counters["median_us"] = median_of(us);
    state.counters["max_us"] = *std::max_element(us.begin(), us.end());
  }
}

// ---- BM_Replan -----------------------------------------------------------------------------

constexpr std::size_t kReplanProblems = 200;
constexpr std::size_t kReplanCycles = 50;  // replans after the first plan, at most
constexpr double kCycle = 0.001;           // 1 kHz

// The replanning loop itself; calls `on_solve` after every solve. Stops a trajectory after
// kReplanCycles replans, when the remaining trajectory is at most one cycle long, or when a
// solve fails (counted in `failures`).
template <typename OnSolve>
void replan_loop(const std::vector<otgen::AxisProblem>& problems, otgen::CaseOrder* order,
                 otgen::AxisSolution& solution, std::size_t& failures, OnSolve&& on_solve) {
  for (const otgen::AxisProblem& initial : problems) {
    otgen::AxisProblem p = initial;
    for (std::size_t cycle = 0; cycle <= kReplanCycles; ++cycle) {
      if (otgen::is_error(otgen::solve_axis(p, solution, order))) {
        ++failures;
        break;
      }
      on_solve(p, solution);
      if (solution.optimal.duration <= kCycle) break;
      p.start = solution.optimal.at_time(kCycle);
    }
  }
}

struct ReplanSet {
  std::vector<otgen::AxisProblem> problems;  // the first kReplanProblems solvable problems
  std::size_t solves = 0;                    // solves of one pass of the loop
  std::size_t failures = 0;                  // failed replans of one pass
};

ReplanSet replan_set(const SolvableSet& set) {
  ReplanSet out;
  const std::size_t n = std::min(kReplanProblems, set.problems.size());
  out.problems.assign(set.problems.begin(), set.problems.begin() + static_cast<std::ptrdiff_t>(n));
  otgen::AxisSolution solution;
  replan_loop(out.problems, nullptr, solution, out.failures,
              [&](const otgen::AxisProblem&, const otgen::AxisSolution&) { ++out.solves; });
  return out;
}

// Times the whole loop (solves plus the cheap at_time sampling between them).
void bm_replan(benchmark::State& state, const ReplanSet* set, Order order) {
  otgen::AxisSolution solution;
  otgen::CaseOrder case_order;
  otgen::CaseOrder* used = order == Order::Persistent ? &case_order : nullptr;
  std::size_t solves = 0;
  std::size_t cases = 0;
  std::size_t failures = 0;
  const Clock::time_point start = Clock::now();
  for (auto _ : state) {
    case_order.reset();  // one controller axis per pass, starting from the cold order
    replan_loop(set->problems, used, solution, failures,
                [&](const otgen::AxisProblem&, const otgen::AxisSolution& s) {
                  benchmark::DoNotOptimize(s.optimal.duration);
                  ++solves;
                  cases += s.cases_evaluated;
                });
    benchmark::ClobberMemory();
  }
  const double elapsed_us = micros(start, Clock::now());
  const double total = static_cast<double>(solves);
  state.SetItemsProcessed(static_cast<std::int64_t>(solves));
  state.counters["us_per_solve"] = total > 0 ? elapsed_us / total : 0.0;
  state.counters["cases_per_solve"] = total > 0 ? static_cast<double>(cases) / total : 0.0;
  state.counters["problems"] = static_cast<double>(set->problems.size());
  state.counters["solves"] = total / static_cast<double>(state.iterations());
  state.counters["failures"] =
      static_cast<double>(failures) / static_cast<double>(state.iterations());
  if (total / static_cast<double>(state.iterations()) != static_cast<double>(set->solves)) {
    // The order must not change the result, so both orders must replay the same loop.
    state.SkipWithError("the replanning loop depends on the case order");
  }
}

// ---- Time synchronization ---------------------------------------------------------------

// Multi-axis problems: consecutive rows with the same id.
std::vector<std::vector<otgen::AxisProblem>> load_grouped(const std::string& set) {
  const std::vector<otgen::AxisProblem> rows = load_problems(set);
  std::ifstream in(std::string(OTGEN_BENCH_DATA_DIR) + "/" + set + ".problems.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<otgen::AxisProblem>> problems;
  std::string previous;
  for (const otgen::AxisProblem& row : rows) {
    std::getline(in, line);
    const std::string id = line.substr(0, line.find(','));
    if (problems.empty() || id != previous) problems.emplace_back();
    problems.back().push_back(row);
    previous = id;
  }
  return problems;
}

// Time synchronization, or phase synchronization in one of its modes (with its fallback to
// time synchronization where a condition fails).
enum class SyncMode { Time, Phase, StraightLine };

struct SyncSet {
  std::vector<std::vector<otgen::AxisProblem>> problems;  // those the synchronization solves
  std::size_t skipped = 0;
  std::size_t lines = 0;  // phase synchronization: the problems that got a straight line
  SyncMode mode = SyncMode::Time;
};

otgen::Result synchronize(const std::vector<otgen::AxisProblem>& axes,
                          std::vector<otgen::AxisSolution>& solutions,
                          std::vector<otgen::Profile>& profiles, std::vector<double>& minima,
                          SyncMode mode, otgen::Synchronization* applied = nullptr) {
  bool enabled[otgen::kMaxSynchronizedAxes];
  std::fill(enabled, enabled + axes.size(), true);
  double duration = 0.0;
  const otgen::SynchronizationAxes sync_axes{axes,  {enabled, axes.size()}, solutions, {}, profiles,
                                             minima};
  if (mode == SyncMode::Time) return otgen::synchronize_time(sync_axes, {}, duration);
  otgen::PhaseOutcome outcome;
  const otgen::Result r = otgen::synchronize_phase(
      sync_axes,
      mode == SyncMode::Phase ? otgen::PhaseMode::Homothetic : otgen::PhaseMode::StraightLine,
      duration, outcome);
  if (applied) *applied = outcome.applied;
  return r;
}

SyncSet synchronizable(const std::string& name, SyncMode mode = SyncMode::Time) {
  SyncSet set;
  std::vector<otgen::AxisSolution> solutions(otgen::kMaxSynchronizedAxes);
  std::vector<otgen::Profile> profiles(otgen::kMaxSynchronizedAxes);
  std::vector<double> minima(otgen::kMaxSynchronizedAxes);
  for (auto& axes : load_grouped(name)) {
    otgen::Synchronization applied = otgen::Synchronization::Time;
    if (otgen::is_error(synchronize(axes, solutions, profiles, minima, mode, &applied))) {
      ++set.skipped;
    } else {
      set.lines += applied == otgen::Synchronization::Phase ||
                           applied == otgen::Synchronization::StraightLine
                       ? 1
                       : 0;
      set.problems.push_back(std::move(axes));
    }
  }
  set.mode = mode;
  return set;
}

void bm_synchronize(benchmark::State& state, const SyncSet* set) {
  std::vector<otgen::AxisSolution> solutions(otgen::kMaxSynchronizedAxes);
  std::vector<otgen::Profile> profiles(otgen::kMaxSynchronizedAxes);
  std::vector<double> minima(otgen::kMaxSynchronizedAxes);
  using Clock = std::chrono::steady_clock;
  double seconds = 0.0;
  for (auto _ : state) {
    const Clock::time_point begin = Clock::now();
    for (const auto& axes : set->problems) {
      benchmark::DoNotOptimize(synchronize(axes, solutions, profiles, minima, set->mode));
    }
    seconds += std::chrono::duration<double>(Clock::now() - begin).count();
  }
  const double n = static_cast<double>(set->problems.size() * state.iterations());
  state.counters["us_per_problem"] = 1e6 * seconds / n;
  state.counters["problems"] = static_cast<double>(set->problems.size());
  state.counters["skipped"] = static_cast<double>(set->skipped);  // no Step-2 profile yet
  if (set->mode != SyncMode::Time) {
    state.counters["straight"] = static_cast<double>(set->lines);  // phase or straight line
  }
}

// ---- Registration --------------------------------------------------------------------------

void register_all() {
  static const char* const kSolveSets[] = {"pos1_inside", "pos1_zero", "edge1", "pos1_uniform",
                                           "vel1"};
  static const char* const kReplanSets[] = {"pos1_inside", "pos1_zero"};
  static std::vector<SolvableSet> sets;  // kept alive for the benchmarks' pointers
  sets.reserve(std::size(kSolveSets));
  for (const char* name : kSolveSets) sets.push_back(solvable(name));
  for (std::size_t i = 0; i < std::size(kSolveSets); ++i) {
    for (Order o : {Order::Cold, Order::Persistent}) {
      const std::string bm = std::string("BM_Solve/") + kSolveSets[i] + "/" + order_name(o);
      benchmark::RegisterBenchmark(bm.c_str(), bm_solve, &sets[i], o)
          ->Unit(benchmark::kMillisecond);
    }
  }
  static const char* const kSyncSets[] = {"pos3_time", "pos7_time"};
  static std::vector<SyncSet> syncs;
  syncs.reserve(std::size(kSyncSets) + 3);
  for (const char* name : kSyncSets) {
    syncs.push_back(synchronizable(name));
    const std::string bm = std::string("BM_SynchronizeTime/") + name;
    benchmark::RegisterBenchmark(bm.c_str(), bm_synchronize, &syncs.back())
        ->Unit(benchmark::kMillisecond);
  }
  // pos3_phase (Ruckig: 3.2 us per problem with phase synchronization): time
  // synchronization for comparison, phase synchronization (straight where Kröger's conditions
  // hold, time synchronization otherwise) and the straight-line mode.
  const std::pair<const char*, SyncMode> phase_benchmarks[] = {
      {"BM_SynchronizeTime/pos3_phase", SyncMode::Time},
      {"BM_SynchronizePhase/pos3_phase", SyncMode::Phase},
      {"BM_SynchronizeStraightLine/pos3_phase", SyncMode::StraightLine}};
  for (const auto& [bm, mode] : phase_benchmarks) {
    syncs.push_back(synchronizable("pos3_phase", mode));
    benchmark::RegisterBenchmark(bm, bm_synchronize, &syncs.back())->Unit(benchmark::kMillisecond);
  }
  static std::vector<ReplanSet> replans;
  replans.reserve(std::size(kReplanSets));
  for (std::size_t i = 0; i < std::size(kReplanSets); ++i) {
    replans.push_back(replan_set(sets[i]));  // kReplanSets are the first kSolveSets
    for (Order o : {Order::Cold, Order::Persistent}) {
      const std::string bm = std::string("BM_Replan/") + kReplanSets[i] + "/" + order_name(o);
      benchmark::RegisterBenchmark(bm.c_str(), bm_replan, &replans[i], o)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
