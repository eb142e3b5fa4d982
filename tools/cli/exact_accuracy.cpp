#include "exact_accuracy.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli_error.hpp"
#include "problem_solver.hpp"

namespace otgen::cli {

double ulp(double x) {
  const double m = std::fabs(x);
  return std::nextafter(m, std::numeric_limits<double>::infinity()) - m;
}

MotionMagnitudes motion_magnitudes(const AxisProblem& problem, const Profile& profile) {
  MotionMagnitudes m;
  const auto add = [&m](double p, double v, double a) {
    m.p = std::max(m.p, std::fabs(p));
    m.v = std::max(m.v, std::fabs(v));
    m.a = std::max(m.a, std::fabs(a));
  };
  for (const State& s : {problem.start, problem.target}) add(s.p, s.v, s.a);
  for (const State& s : profile.boundary) add(s.p, s.v, s.a);
  for (std::size_t k = 0; k < kPhases; ++k) {
    const State& s = profile.boundary[k];
    const double h = profile.t[k], j = profile.j[k];
    // Where the velocity crosses zero (a position extremum), and where the acceleration does
    // (a velocity extremum).
    double roots[2];
    int n = 0;
    if (j == 0.0) {
      if (s.a != 0.0) roots[n++] = -s.v / s.a;
    } else {
      const double disc = s.a * s.a - 2 * j * s.v;
      if (disc >= 0.0) {
        roots[n++] = (-s.a + std::sqrt(disc)) / j;
        roots[n++] = (-s.a - std::sqrt(disc)) / j;
      }
      const double t = -s.a / j;
      if (t > 0.0 && t < h) add(0.0, s.v + t * s.a / 2, 0.0);
    }
    for (int i = 0; i < n; ++i) {
      const double t = roots[i];
      if (t > 0.0 && t < h) add(s.p + t * (s.v + t * (s.a / 2 + t * j / 6)), 0.0, 0.0);
    }
  }
  return m;
}

namespace {

constexpr std::size_t kListedIds = 10;

// |error| / ulp(magnitude); 0 for no error, infinite for an error where nothing moves.
double in_ulps(long double error, double magnitude) {
  if (error == 0) return 0.0;
  return static_cast<double>(std::fabs(error) / ulp(magnitude));
}

struct LongState {
  long double p, v, a;
};

LongState advance(const LongState& s, long double t, long double j) {
  return {s.p + t * (s.v + t * (s.a / 2 + t * j / 6)), s.v + t * (s.a + t * j / 2), s.a + t * j};
}

LongState widen(const State& s) { return {s.p, s.v, s.a}; }

struct StateUlps {
  double p = 0, v = 0, a = 0;
  void keep_worst(const LongState& x, const State& y, const MotionMagnitudes& m, bool position) {
    if (position) p = std::max(p, in_ulps(x.p - y.p, m.p));
    v = std::max(v, in_ulps(x.v - y.v, m.v));
    a = std::max(a, in_ulps(x.a - y.a, m.a));
  }
};

// The profile as it is sampled (Profile::at_time advances each phase from its boundary
// state): boundary[7] against the target, and each phase, integrated in long double from
// its boundary state (the brake from the start), against the next boundary state.
StateUlps profile_ulps(const AxisProblem& problem, const Profile& profile) {
  const MotionMagnitudes m = motion_magnitudes(problem, profile);
  StateUlps out;
  LongState s = widen(problem.start);
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    s = advance(s, profile.brake_t[k], profile.brake_j[k]);
  }
  out.keep_worst(s, profile.boundary[0], m, true);
  for (std::size_t k = 0; k < kPhases; ++k) {
    out.keep_worst(advance(widen(profile.boundary[k]), profile.t[k], profile.j[k]),
                   profile.boundary[k + 1], m, true);
  }
  out.keep_worst(widen(problem.target), profile.final_state(), m,
                 problem.interface == Interface::Position);
  return out;
}

double percentile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  return x[static_cast<std::size_t>(q * static_cast<double>(x.size() - 1))];
}

std::string sci(double x) { return fmt::format("{:.3g}", x); }

}  // namespace

ExactAccuracy evaluate_exact_set(const std::string& name, const std::vector<Problem>& problems,
                                 const std::vector<ExactReference>& exact,
                                 const std::string& exact_source) {
  if (exact.size() != problems.size()) {
    throw CliError(
        fmt::format("{}: {} rows for {} problems", exact_source, exact.size(), problems.size()));
  }
  const std::vector<ProblemResult> results = solve_all(problems);
  ExactAccuracy set;
  set.name = name;
  set.problems = problems.size();
  std::vector<double> duration_ulps;
  double worst_final = -1;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& problem = problems[i];
    const ExactReference& ref = exact[i];
    if (ref.id != problem.id) {
      throw CliError(fmt::format("{}:{}: field 'id': '{}' does not match problem '{}'",
                                 exact_source, ref.line, ref.id, problem.id));
    }
    if (!ref.ok() || problem.axes.size() != 1) {
      ++set.exact_unsolved;
      continue;
    }
    const ProblemResult& result = results[i];
    if (is_error(result.status)) {
      ++set.otgen_errors;
      continue;
    }
    ++set.compared;
    // T - hi is exact (Sterbenz) whenever T is within a factor 2 of T*.
    const long double error = (static_cast<long double>(result.duration) - ref.duration_hi) -
                              static_cast<long double>(ref.duration_lo);
    const double ulps = in_ulps(error, ref.duration_hi);
    duration_ulps.push_back(ulps);
    if (ulps > set.worst_duration_ulps) {
      set.worst_duration_ulps = ulps;
      set.worst_duration_id = problem.id;
    }
    const long double tolerance = kExactDurationTolerance * ref.duration_hi;
    if (error > tolerance || error < -tolerance) {
      ++(error > 0 ? set.not_fastest : set.faster);
      if (set.not_fastest_ids.size() < kListedIds) {
        set.not_fastest_ids.push_back(
            fmt::format("{} ({:+.3g})", problem.id,
                        static_cast<double>(error / std::max(ref.duration_hi, 1e-300))));
      }
    }

    const StateUlps u = profile_ulps(problem.axes[0], result.profiles[0]);
    set.worst_p_ulps = std::max(set.worst_p_ulps, u.p);
    set.worst_v_ulps = std::max(set.worst_v_ulps, u.v);
    set.worst_a_ulps = std::max(set.worst_a_ulps, u.a);
    if (std::max({u.p, u.v, u.a}) > worst_final) {
      worst_final = std::max({u.p, u.v, u.a});
      set.worst_final_id = problem.id;
    }
  }
  set.p99_duration_ulps = percentile(duration_ulps, 0.99);
  return set;
}

void write_exact_accuracy_markdown(std::ostream& os, std::span<const ExactAccuracy> sets,
                                   const std::string& exact_source) {
  fmt::print(os, "\n## Against the exact reference\n\n");
  fmt::print(
      os,
      "Exact minimum durations T* from `{}` (tests/exact/otgen_exact: the derived case "
      "equations on the exact rational inputs at 60 digits, every valid profile "
      "validated; see its README). *ΔT ulps*: |T − T*| / ulp(T*). *Δp, Δv, Δa ulps*: "
      "the profile as it is sampled (each phase advanced from its boundary state): the "
      "larger of its final state's error against the target and its worst jump between "
      "phases (each phase integrated in long double from its boundary state against the "
      "next one), over ulp(m_x), m_x the largest |x| at the start, the target and "
      "otgen's phase boundaries and the extrema inside its phases (the spacing of the doubles the "
      "motion passes through); "
      "the target's position only for the position interface. *not fastest*: T > T*(1 + "
      "{:g}); *faster*: "
      "T < T*(1 − {:g}), a profile that is not exactly valid (it reaches the target or "
      "keeps the limits only within the runtime's tolerances). *compared*: problems "
      "both solved; *no exact*: rows the reference does not solve (e.g. a start outside "
      "the limits).\n\n",
      exact_source, kExactDurationTolerance, kExactDurationTolerance);
  if (sets.empty()) {
    fmt::print(os, "No exact reference files (exact/NAME.exact.csv) found.\n");
    return;
  }
  fmt::print(os,
             "| set | problems | compared | no exact | otgen errors | worst ΔT ulps | p99 ΔT "
             "ulps | worst Δp ulps | worst Δv ulps | worst Δa ulps | not fastest | faster "
             "| worst ΔT | worst final state |\n"
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
  for (const ExactAccuracy& s : sets) {
    const auto id = [](const std::string& text) {
      return text.empty() ? std::string("—") : fmt::format("`{}`", text);
    };
    fmt::print(os, "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
               s.name, s.problems, s.compared, s.exact_unsolved, s.otgen_errors,
               sci(s.worst_duration_ulps), sci(s.p99_duration_ulps), sci(s.worst_p_ulps),
               sci(s.worst_v_ulps), sci(s.worst_a_ulps), s.not_fastest, s.faster,
               id(s.worst_duration_id), id(s.worst_final_id));
  }
  for (const ExactAccuracy& s : sets) {
    if (s.not_fastest_ids.empty()) continue;
    fmt::print(os, "\n{}: duration not the exact minimum (relative error): {}\n", s.name,
               fmt::join(s.not_fastest_ids, ", "));
  }
}

}  // namespace otgen::cli
