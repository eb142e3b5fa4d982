// Benchmarks of the solve on the reference problem sets (tests/data).
//
//   BM_Set/<set>             the per-set report: every problem of a set solved as `otgen batch`
//                            times it (one axis: solve_axis; several: synchronize_time, or
//                            synchronize_phase for the phase set; the case orders carried
//                            from problem to problem, reset at the start of each pass).
//                            Sets: pos1_inside, pos1_zero, vel1, pos3_time, pos3_phase,
//                            pos7_time.
//   BM_Solve/<set>/<order>   single-axis sets, cold and persistent order (below)
//   BM_Replan/<set>/<order>  a 1 kHz replanning loop: plan, step 1 ms along the trajectory,
//                            replan to the same target, ... (first 200 problems of a set)
//   BM_ReplanNoisy/<set>     the same loop with the state measured with noise (below)
//   BM_SynchronizeTime/<set> time synchronization (Step 1 and 2), cold order
//   BM_SynchronizePhase/pos3_phase, BM_SynchronizeStraightLine/pos3_phase
//                            phase synchronization (homothetic, with its time-synchronized
//                            fallback) and the straight-line mode, cold order; counter
//                            `straight`: the problems that got a straight line
//
// <order> is `cold` (solve_axis(..., nullptr)) or `persistent` (one CaseOrder carried from
// solve to solve, the previous-cycle order). Only the problems a cold solve solves are used
// (`skipped`: the others). Counters:
//   mean_us / us_per_problem / us_per_solve
//                    mean wall time of one solve in microseconds, the set solved back to back
//   mean_cpu_us (BM_Set)
//                    the same in process CPU time (std::clock): on a shared machine the
//                    wall time also counts the time the benchmark was descheduled
//   p50_us, p99_us, max_us (BM_Set)
//                    spread over the problems: each solve timed on its own (one steady_clock
//                    pair around it, as `otgen batch` times its calc_us), in kSpreadPasses
//                    passes over the set in order, the best of the passes per problem
//   min_us, median_us, max_us (BM_Solve)
//                    the same from 5 passes
//   cases, cases_max  Step-1 cases evaluated per solve (AxisSolution::cases_evaluated summed
//                    over the axes): mean and the most any one solve of the set evaluated
//   shapes, shapes_max
//                    Step-2 shapes tried per solve (AxisSolution::shapes_evaluated summed
//                    over the axes), mean and most
//   axis_cases_max, axis_shapes_max
//                    multi-axis sets: the most of one axis
//
// BM_ReplanNoisy/<set>: for the first problems of a set (10 of pos1_inside, 5 of pos3_time), a 1
// kHz loop: plan from the measured state, advance 1 ms along the planned trajectory, add zero-mean
// Gaussian noise to each axis' velocity (sigma = kNoiseSigma * that axis' vmax = 1e-3 vmax; the
// position and acceleration are taken as planned; std::mt19937 seeded with kNoiseSeed = 9,
// std::normal_distribution of libstdc++), replan with the persistent CaseOrder; until the
// remaining trajectory is at most one cycle long or as many cycles have passed as the first
// plan lasted (its nominal arrival: with noise the remainder never falls below a cycle).
// pos1_inside through solve_axis, pos3_time through synchronize_time with an order per axis.
// The loop runs once, untimed, and records the states planned from; the benchmark replays
// them, each of its 4 iterations once with the persistent order and once cold (alternating
// which first), so the two are timed in the same run. Counters: cycles (solves of one pass),
// cases_per_cycle and cases_max (persistent), cold_cases_per_cycle, shapes_per_cycle, us_per_cycle
// (persistent), cold_us_per_cycle, ratio (persistent / cold time), order_mismatch (cycles whose
// cold duration differs from the persistent one by more than 1e-9 relative; must be 0).
//
// Every benchmark prepares its data when it first runs (a filtered run reads only its sets).
// The whole program runs in about 40 s on a 2-core VM; docs/performance.md has the details.
//
// Run: otgen_bench [--benchmark_min_time=0.5] [--benchmark_filter=BM_Set]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <deque>
#include <functional>
#include <iterator>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bench_sets.hpp"
#include "otgen/axis.hpp"
#include "otgen/synchronization.hpp"
#include "otgen/types.hpp"

namespace {

using otgen::bench::SetProblem;
using otgen::bench::SetSolver;
using otgen::bench::SetSync;
using otgen::bench::SolvedSet;

enum class Order { Cold, Persistent };
const char* order_name(Order o) { return o == Order::Cold ? "cold" : "persistent"; }

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The nearest-rank percentile q (0 < q <= 1) of sorted values.
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const std::size_t rank =
      static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

// Wall time of the timed loop, measured alongside Google Benchmark's own timer so that the
// mean per solve can be printed as a plain number of microseconds.
using Clock = std::chrono::steady_clock;
double micros(Clock::time_point t0, Clock::time_point t1) {
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

// The first axis of every problem of a single-axis set.
struct SolvableSet {
  std::vector<otgen::AxisProblem> problems;
  std::size_t skipped = 0;
};

SolvableSet single_axis(const SolvedSet& set) {
  SolvableSet out;
  for (const SetProblem& p : set.problems) out.problems.push_back(p.axes.front());
  out.skipped = set.skipped;
  return out;
}

// Benchmark data made when a benchmark first runs, so that a filtered run prepares only
// what it runs.
template <typename T>
struct Lazy {
  std::function<T()> make;
  std::optional<T> value;
  const T& get() {
    if (!value) value = make();
    return *value;
  }
};

// ---- BM_Set --------------------------------------------------------------------------------

constexpr int kSpreadPasses = 3;

struct SetReport {
  SolvedSet set;
  bool multi_axis = false;
  // Work per solve, persistent order (one pass, untimed).
  double cases = 0.0, shapes = 0.0;
  std::size_t cases_max = 0, shapes_max = 0, axis_cases_max = 0, axis_shapes_max = 0;
};

SetReport set_report(const std::string& name) {
  SetReport r;
  r.set = otgen::bench::solvable_problems(otgen::bench::load_set(name));
  SetSolver solver;
  std::size_t cases = 0, shapes = 0;
  for (const SetProblem& p : r.set.problems) {
    solver.solve(p, true);
    cases += solver.cases();
    shapes += solver.shapes();
    r.cases_max = std::max(r.cases_max, solver.cases());
    r.shapes_max = std::max(r.shapes_max, solver.shapes());
    r.axis_cases_max = std::max(r.axis_cases_max, solver.axis_cases_max());
    r.axis_shapes_max = std::max(r.axis_shapes_max, solver.axis_shapes_max());
    r.multi_axis = r.multi_axis || p.axes.size() > 1;
  }
  const double n = static_cast<double>(std::max<std::size_t>(r.set.problems.size(), 1));
  r.cases = static_cast<double>(cases) / n;
  r.shapes = static_cast<double>(shapes) / n;
  return r;
}

void bm_set(benchmark::State& state, Lazy<SetReport>* lazy) {
  const SetReport* report = &lazy->get();
  const std::vector<SetProblem>& problems = report->set.problems;
  SetSolver solver;
  const Clock::time_point start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  for (auto _ : state) {
    solver.reset_orders();  // every pass starts from the same orders
    for (const SetProblem& p : problems) {
      benchmark::DoNotOptimize(solver.solve(p, true));
      benchmark::DoNotOptimize(solver.duration());
    }
    benchmark::ClobberMemory();
  }
  const double elapsed_us = micros(start, Clock::now());
  const double cpu_us = 1e6 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double n = static_cast<double>(problems.size());
  const double solves = n * static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(solves));

  // Spread: each solve timed on its own, passes over the set in order (the benchmark timer
  // has stopped with the loop).
  std::vector<double> us(problems.size(), 1e300);
  for (int pass = 0; pass < kSpreadPasses; ++pass) {
    solver.reset_orders();
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const Clock::time_point t0 = Clock::now();
      benchmark::DoNotOptimize(solver.solve(problems[i], true));
      const Clock::time_point t1 = Clock::now();
      us[i] = std::min(us[i], micros(t0, t1));
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["mean_us"] = elapsed_us / solves;
  state.counters["mean_cpu_us"] = cpu_us / solves;
  state.counters["p50_us"] = percentile(us, 0.5);
  state.counters["p99_us"] = percentile(us, 0.99);
  state.counters["max_us"] = us.empty() ? 0.0 : us.back();
  state.counters["cases"] = report->cases;
  state.counters["cases_max"] = static_cast<double>(report->cases_max);
  state.counters["shapes"] = report->shapes;
  state.counters["shapes_max"] = static_cast<double>(report->shapes_max);
  if (report->multi_axis) {
    state.counters["axis_cases_max"] = static_cast<double>(report->axis_cases_max);
    state.counters["axis_shapes_max"] = static_cast<double>(report->axis_shapes_max);
  }
  state.counters["problems"] = n;
  state.counters["skipped"] = static_cast<double>(report->set.skipped);
}

// ---- BM_Solve ------------------------------------------------------------------------------

void bm_solve(benchmark::State& state, Lazy<SolvableSet>* lazy, Order order) {
  const SolvableSet* set = &lazy->get();
  const std::vector<otgen::AxisProblem>& problems = set->problems;
  otgen::AxisSolution solution;
  otgen::CaseOrder case_order;
  otgen::CaseOrder* used = order == Order::Persistent ? &case_order : nullptr;
  std::size_t cases = 0;
  std::size_t cases_max = 0;
  const Clock::time_point start = Clock::now();
  for (auto _ : state) {
    case_order.reset();  // every pass starts from the same order
    for (const otgen::AxisProblem& p : problems) {
      benchmark::DoNotOptimize(otgen::solve_axis(p, solution, used));
      benchmark::DoNotOptimize(solution.optimal.duration);
      cases += solution.cases_evaluated;
      cases_max = std::max(cases_max, solution.cases_evaluated);
    }
    benchmark::ClobberMemory();
  }
  const double elapsed_us = micros(start, Clock::now());
  const double n = static_cast<double>(problems.size());
  const double solves = n * static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(solves));
  state.counters["us_per_problem"] = elapsed_us / solves;
  state.counters["cases_per_solve"] = static_cast<double>(cases) / solves;
  state.counters["cases_max"] = static_cast<double>(cases_max);
  state.counters["problems"] = n;
  state.counters["skipped"] = static_cast<double>(set->skipped);

  // Spread over the set: each problem timed on its own, best of 5 passes over the set in
  // order. The benchmark timer has stopped with the loop, so this does not count in the
  // reported times.
  std::vector<double> us(problems.size(), 1e300);
  for (int pass = 0; pass < 5; ++pass) {
    case_order.reset();
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const Clock::time_point t0 = Clock::now();
      benchmark::DoNotOptimize(otgen::solve_axis(problems[i], solution, used));
      us[i] = std::min(us[i], micros(t0, Clock::now()));
    }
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
void bm_replan(benchmark::State& state, Lazy<ReplanSet>* lazy, Order order) {
  const ReplanSet* set = &lazy->get();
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

// ---- BM_ReplanNoisy ------------------------------------------------------------------------

constexpr double kNoiseSigma = 1e-3;     // times each axis' vmax
constexpr std::uint32_t kNoiseSeed = 9;  // std::mt19937
constexpr std::size_t kNoisyCyclesMax = 20000;

struct NoisyLoop {
  std::vector<SetProblem> cycles;  // every state planned from, in loop order
  std::size_t problems = 0, failures = 0, order_mismatches = 0;
  double cases = 0.0, cold_cases = 0.0, shapes = 0.0;  // per cycle
  std::size_t cases_max = 0;
};

// Runs the noisy loop once (persistent orders) and records its states, then replays them
// cold to check that the order changes no duration.
NoisyLoop noisy_loop(const SolvedSet& set, std::size_t count) {
  NoisyLoop out;
  std::mt19937 rng(kNoiseSeed);
  std::normal_distribution<double> noise(0.0, 1.0);
  SetSolver solver;
  std::vector<double> durations;
  std::size_t cases = 0, shapes = 0;
  out.problems = std::min(count, set.problems.size());
  for (std::size_t i = 0; i < out.problems; ++i) {
    SetProblem p = set.problems[i];
    std::size_t cycles = kNoisyCyclesMax;
    for (std::size_t cycle = 0; cycle < cycles; ++cycle) {
      if (otgen::is_error(solver.solve(p, true))) {
        ++out.failures;
        break;
      }
      out.cycles.push_back(p);
      durations.push_back(solver.duration());
      cases += solver.cases();
      shapes += solver.shapes();
      out.cases_max = std::max(out.cases_max, solver.cases());
      if (cycle == 0) {
        cycles = std::min(cycles, static_cast<std::size_t>(std::ceil(solver.duration() / kCycle)));
      }
      if (solver.duration() <= kCycle) break;
      for (std::size_t k = 0; k < p.axes.size(); ++k) {
        otgen::AxisProblem& axis = p.axes[k];
        axis.start = solver.profile(k).at_time(kCycle);
        axis.start.v += kNoiseSigma * axis.limits.vmax * noise(rng);
      }
    }
  }
  std::size_t cold_cases = 0;
  for (std::size_t i = 0; i < out.cycles.size(); ++i) {
    const bool failed = otgen::is_error(solver.solve(out.cycles[i], false));
    cold_cases += solver.cases();
    if (failed ||
        std::abs(solver.duration() - durations[i]) > 1e-9 * std::max(1.0, std::abs(durations[i]))) {
      ++out.order_mismatches;
    }
  }
  const double n = static_cast<double>(std::max<std::size_t>(out.cycles.size(), 1));
  out.cases = static_cast<double>(cases) / n;
  out.cold_cases = static_cast<double>(cold_cases) / n;
  out.shapes = static_cast<double>(shapes) / n;
  return out;
}

void bm_replan_noisy(benchmark::State& state, Lazy<NoisyLoop>* lazy) {
  const NoisyLoop* loop = &lazy->get();
  SetSolver solver;
  double persistent_us = 0.0, cold_us = 0.0;
  const auto pass = [&](bool persistent) {
    solver.reset_orders();  // one controller per pass, starting from the cold order
    const Clock::time_point t0 = Clock::now();
    for (const SetProblem& p : loop->cycles) {
      benchmark::DoNotOptimize(solver.solve(p, persistent));
      benchmark::DoNotOptimize(solver.duration());
    }
    benchmark::ClobberMemory();
    (persistent ? persistent_us : cold_us) += micros(t0, Clock::now());
  };
  bool persistent_first = true;
  for (auto _ : state) {
    // Both orders in every iteration, which one first alternating: a drift of the machine's
    // speed falls on both alike.
    pass(persistent_first);
    pass(!persistent_first);
    persistent_first = !persistent_first;
  }
  const double n =
      static_cast<double>(loop->cycles.size()) * static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["problems"] = static_cast<double>(loop->problems);
  state.counters["cycles"] = static_cast<double>(loop->cycles.size());
  state.counters["failures"] = static_cast<double>(loop->failures);
  state.counters["cases_per_cycle"] = loop->cases;
  state.counters["cases_max"] = static_cast<double>(loop->cases_max);
  state.counters["cold_cases_per_cycle"] = loop->cold_cases;
  state.counters["shapes_per_cycle"] = loop->shapes;
  state.counters["us_per_cycle"] = n > 0 ? persistent_us / n : 0.0;
  state.counters["cold_us_per_cycle"] = n > 0 ? cold_us / n : 0.0;
  state.counters["ratio"] = cold_us > 0.0 ? persistent_us / cold_us : 0.0;
  state.counters["order_mismatch"] = static_cast<double>(loop->order_mismatches);
}

// ---- Synchronization, cold order -----------------------------------------------------------

struct SyncSet {
  SolvedSet set;          // with the sync mode of the benchmark
  std::size_t lines = 0;  // phase synchronization: the problems that got a straight line
  double shapes = 0.0;    // Step-2 shapes per problem
  std::size_t shapes_max = 0;
};

SyncSet synchronizable(const std::string& name, SetSync mode) {
  std::vector<SetProblem> problems = otgen::bench::load_set(name);
  for (SetProblem& p : problems) p.sync = mode;
  SyncSet out;
  out.set = otgen::bench::solvable_problems(problems);
  SetSolver solver;
  std::size_t shapes = 0;
  for (const SetProblem& p : out.set.problems) {
    solver.solve(p, false);
    shapes += solver.shapes();
    out.shapes_max = std::max(out.shapes_max, solver.shapes());
    if (mode == SetSync::Phase || mode == SetSync::StraightLine) {
      // A straight line needs no Step 2: every axis' profile is the reference's scaled.
      std::vector<otgen::AxisProblem> axes = p.axes;
      bool enabled[otgen::kMaxSynchronizedAxes];
      std::fill(enabled, enabled + axes.size(), true);
      std::vector<otgen::AxisSolution> solutions(axes.size());
      std::vector<otgen::Profile> profiles(axes.size());
      std::vector<double> minima(axes.size());
      double duration = 0.0;
      otgen::PhaseOutcome outcome;
      otgen::synchronize_phase(
          {axes, {enabled, axes.size()}, solutions, {}, profiles, minima},
          mode == SetSync::Phase ? otgen::PhaseMode::Homothetic : otgen::PhaseMode::StraightLine,
          duration, outcome);
      out.lines += outcome.applied == otgen::Synchronization::Phase ||
                           outcome.applied == otgen::Synchronization::StraightLine
                       ? 1
                       : 0;
    }
  }
  out.shapes = static_cast<double>(shapes) /
               static_cast<double>(std::max<std::size_t>(out.set.problems.size(), 1));
  return out;
}

void bm_synchronize(benchmark::State& state, Lazy<SyncSet>* lazy) {
  const SyncSet* sync = &lazy->get();
  SetSolver solver;
  double seconds = 0.0;
  for (auto _ : state) {
    const Clock::time_point begin = Clock::now();
    for (const SetProblem& p : sync->set.problems) {
      benchmark::DoNotOptimize(solver.solve(p, false));
    }
    seconds += std::chrono::duration<double>(Clock::now() - begin).count();
  }
  const double n = static_cast<double>(sync->set.problems.size() * state.iterations());
  state.counters["us_per_problem"] = 1e6 * seconds / n;
  state.counters["problems"] = static_cast<double>(sync->set.problems.size());
  state.counters["skipped"] = static_cast<double>(sync->set.skipped);  // no Step-2 profile yet
  state.counters["shapes"] = sync->shapes;
  state.counters["shapes_max"] = static_cast<double>(sync->shapes_max);
  if (!sync->set.problems.empty() && sync->set.problems.front().sync != SetSync::Time) {
    state.counters["straight"] = static_cast<double>(sync->lines);  // phase or straight line
  }
}

// ---- Registration --------------------------------------------------------------------------

void register_all() {
  // Deques: the benchmarks keep pointers to their data.
  static std::deque<Lazy<SetReport>> reports;
  for (const char* name :
       {"pos1_inside", "pos1_zero", "vel1", "pos3_time", "pos3_phase", "pos7_time"}) {
    reports.push_back({[name] { return set_report(name); }, {}});
    const std::string bm = std::string("BM_Set/") + name;
    benchmark::RegisterBenchmark(bm.c_str(), bm_set, &reports.back())
        ->Unit(benchmark::kMillisecond);
  }

  const auto solvable_set = [](const char* name) {
    return otgen::bench::solvable_problems(otgen::bench::load_set(name));
  };
  static std::deque<Lazy<SolvableSet>> sets;
  for (const char* name : {"pos1_inside", "pos1_zero", "edge1", "pos1_uniform", "vel1"}) {
    sets.push_back({[=] { return single_axis(solvable_set(name)); }, {}});
    for (Order o : {Order::Cold, Order::Persistent}) {
      const std::string bm = std::string("BM_Solve/") + name + "/" + order_name(o);
      benchmark::RegisterBenchmark(bm.c_str(), bm_solve, &sets.back(), o)
          ->Unit(benchmark::kMillisecond);
    }
  }

  static std::deque<Lazy<ReplanSet>> replans;
  for (const char* name : {"pos1_inside", "pos1_zero"}) {
    replans.push_back({[=] { return replan_set(single_axis(solvable_set(name))); }, {}});
    for (Order o : {Order::Cold, Order::Persistent}) {
      const std::string bm = std::string("BM_Replan/") + name + "/" + order_name(o);
      benchmark::RegisterBenchmark(bm.c_str(), bm_replan, &replans.back(), o)
          ->Unit(benchmark::kMillisecond);
    }
  }

  // The noisy loop over the first problems of a set, each until its arrival (10 of
  // pos1_inside: 53,149 cycles; 5 of pos3_time: 57,236).
  static std::deque<Lazy<NoisyLoop>> noisy;
  for (const auto& [name, count] : {std::pair<const char*, std::size_t>{"pos1_inside", 10},
                                    std::pair<const char*, std::size_t>{"pos3_time", 5}}) {
    noisy.push_back({[=] { return noisy_loop(solvable_set(name), count); }, {}});
    const std::string bm = std::string("BM_ReplanNoisy/") + name;
    benchmark::RegisterBenchmark(bm.c_str(), bm_replan_noisy, &noisy.back())
        ->Unit(benchmark::kMillisecond)
        ->Iterations(4);
  }

  const std::pair<const char*, std::pair<const char*, SetSync>> kSync[] = {
      {"BM_SynchronizeTime/pos3_time", {"pos3_time", SetSync::Time}},
      {"BM_SynchronizeTime/pos7_time", {"pos7_time", SetSync::Time}},
      {"BM_SynchronizeTime/pos3_phase", {"pos3_phase", SetSync::Time}},
      {"BM_SynchronizePhase/pos3_phase", {"pos3_phase", SetSync::Phase}},
      {"BM_SynchronizeStraightLine/pos3_phase", {"pos3_phase", SetSync::StraightLine}}};
  static std::deque<Lazy<SyncSet>> syncs;
  for (const auto& [bm, set] : kSync) {
    const auto [name, mode] = set;
    syncs.push_back({[=] { return synchronizable(name, mode); }, {}});
    benchmark::RegisterBenchmark(bm, bm_synchronize, &syncs.back())->Unit(benchmark::kMillisecond);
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
