#include "accuracy.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>

#include "cli_error.hpp"
#include "otgen/target_motion.hpp"
#include "problem_solver.hpp"
#include "verifier/verifier.hpp"

namespace otgen::cli {

namespace {

void compare_duration(SetAccuracy& set, const std::string& id, double duration, double reference) {
  ++set.compared;
  const double error = verify::duration_disagreement(duration, reference);
  if (!(error <= set.max_duration_error)) {  // also catches NaN
    set.max_duration_error = std::isnan(error) ? INFINITY : error;
    set.worst_duration_id = id;
  }
  if (verify::durations_agree(duration, reference)) {
    ++set.match;
  } else if (duration < reference) {
    ++set.shorter;
  } else {
    ++set.longer;
  }
}

void check_profiles(SetAccuracy& set, const Problem& problem, const ProblemResult& result) {
  for (std::size_t k = 0; k < problem.axes.size(); ++k) {
    // The tests' verifier (docs/method.md section 9), from the problem's own start.
    // A moving target is met in its state at the end of the axis' profile.
    AxisProblem axis = problem.axes[k];
    if (k < problem.motions.size() && problem.motions[k] == TargetMotion::Moving) {
      axis.target = target_state_at(axis.target, result.profiles[k].duration);
    }
    const verify::VerifyReport r = verify::verify_profile(axis, result.profiles[k]);
    const bool position_checked = axis.interface == Interface::Position;
    const long double p_error = position_checked ? r.error_p : 0.0;
    const long double worst_final = std::max({set.max_p_error, set.max_v_error, set.max_a_error});
    if (position_checked) {
      ++set.position_checked;
      set.max_p_error = std::max(set.max_p_error, p_error);
    }
    set.max_v_error = std::max<long double>(set.max_v_error, r.error_v);
    set.max_a_error = std::max<long double>(set.max_a_error, r.error_a);
    if (std::max<long double>({p_error, r.error_v, r.error_a}) > worst_final) {
      set.worst_final_id = problem.id;
    }
    const long double excess = verify::excess_beyond_start(r, position_checked);
    if (excess > set.max_limit_violation) {
      set.max_limit_violation = excess;
      set.worst_limit_id = problem.id;
    }
    if (r.negative_durations > 0 || r.non_finite > 0 || r.duration_mismatch) ++set.malformed;
  }
}

std::string count_list(const std::map<std::string, std::size_t>& counts) {
  std::vector<std::string> parts;
  for (const auto& [status, n] : counts) parts.push_back(fmt::format("{} {}", status, n));
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::string sci(long double x) { return fmt::format("{:.3g}", static_cast<double>(x)); }

}  // namespace

SetAccuracy evaluate_reference_set(const std::string& name, const std::vector<Problem>& problems,
                                   const std::vector<ReferenceResult>& reference,
                                   const std::string& reference_source) {
  if (reference.size() != problems.size()) {
    throw CliError(fmt::format("{}: {} results for {} problems", reference_source, reference.size(),
                               problems.size()));
  }
  const std::vector<ProblemResult> results = solve_all(problems);
  SetAccuracy set;
  set.name = name;
  set.problems = problems.size();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& problem = problems[i];
    const ReferenceResult& ref = reference[i];
    if (ref.id != problem.id) {
      throw CliError(fmt::format("{}:{}: field 'id': '{}' does not match problem '{}'",
                                 reference_source, ref.line, ref.id, problem.id));
    }
    const ProblemResult& result = results[i];
    const bool ok = !is_error(result.status);
    ++set.statuses[result_name(result.status)];
    ++set.reference_statuses[ref.status];
    set.reference_ok += ref.ok() ? 1 : 0;
    if (ok) {
      ++set.ok;
    } else if (result.status == Result::ErrorUnsupported) {
      ++set.unsupported;
    } else {
      ++set.errors;
    }
    if (ok && ref.ok()) compare_duration(set, problem.id, result.duration, ref.duration);
    if (ok && !ref.ok()) ++set.ok_reference_failed;
    // An unsupported problem is not a failure of the solver: it was never attempted.
    if (!ok && ref.ok() && result.status != Result::ErrorUnsupported) ++set.failed_reference_ok;
    if (ok) check_profiles(set, problem, result);
  }
  return set;
}

void write_accuracy_markdown(std::ostream& os, std::span<const SetAccuracy> sets,
                             const std::string& data_source) {
  fmt::print(os, "# Accuracy against the reference sets\n\n");
  fmt::print(os,
             "Reference sets from `{}`: Ruckig 0.17.3's durations for the same problems. "
             "*match*: |T − T_ref| ≤ {:g}·max(1, T_ref); *shorter*/*longer*: otgen's duration "
             "beyond that tolerance (over the problems both solved). *ok, ref. failed*: otgen "
             "solved a problem Ruckig did not; *failed, ref. ok*: otgen returned an error "
             "(other than unsupported) where Ruckig found a trajectory. Final-state errors "
             "are absolute, from integrating each otgen profile in long double from the "
             "problem's start state, the brake pre-trajectory's segments (degenerated "
             "starts) first, then the 7 phases. Velocity-interface problems fix only the "
             "target velocity and acceleration: their position is free, so they count for "
             "Δv and Δa only (Δp is over the position-interface axes; — when there are "
             "none), and their velocity limits are not checked. The limit excess is "
             "relative to the limit (0: all limits hold, checked at segment ends and at "
             "velocity extrema inside segments). A degenerated start (outside the limits, or "
             "inside but with an acceleration that carries the velocity over a limit) "
             "exceeds a limit whatever the profile does: the excess reported is only the "
             "part beyond what the start commits the motion to (the verifier's rule, "
             "docs/method.md section 9: while outside a limit, any growth of v + a|a|/(2 jmax) "
             "beyond the limit, or of a; once inside, the plain excess), so 0 "
             "means the profile never goes further out than its start forces. "
             "Integrating segments (t, j) carries each plateau acceleration to a few ulps "
             "only, so over a plateau of length T the velocity drifts by up to about "
             "4 eps |a|max T: that is what the edge sets' cruises of 1e4 to 1e6 s show here "
             "(the verifier judges excess beyond that drift). "
             "*malformed*: axis profiles with a negative or non-finite segment duration or "
             "durations (brake and phases) that do not sum to T.\n\n",
             data_source, verify::kDurationAgreement);
  if (sets.empty()) {
    fmt::print(os, "No reference sets (NAME.problems.csv with NAME.reference.csv) found.\n");
    return;
  }
  fmt::print(os,
             "| set | problems | unsupported | errors | ok | ref. ok | match | shorter | longer "
             "| ok, ref. failed | failed, ref. ok | max rel. ΔT | max Δp | max Δv | max Δa "
             "| max limit excess | malformed |\n");
  fmt::print(os,
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
             "---:|---:|\n");
  for (const SetAccuracy& s : sets) {
    if (s.all_unsupported()) {
      fmt::print(os, "| {} | {} | {} | — | — | {} | — | — | — | — | — | — | — | — | — | — | — |\n",
                 s.name, s.problems, s.unsupported, s.reference_ok);
      continue;
    }
    const bool compared = s.compared > 0;
    const bool checked = s.ok > 0;
    fmt::print(os,
               "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} "
               "| {} | {} |\n",
               s.name, s.problems, s.unsupported, s.errors, s.ok, s.reference_ok, s.match,
               s.shorter, s.longer, s.ok_reference_failed, s.failed_reference_ok,
               compared ? sci(s.max_duration_error) : "—",
               s.position_checked > 0 ? sci(s.max_p_error) : "—",
               checked ? sci(s.max_v_error) : "—", checked ? sci(s.max_a_error) : "—",
               checked ? sci(s.max_limit_violation) : "—", s.malformed);
  }

  fmt::print(os, "\n## Status counts\n\n| set | otgen | Ruckig |\n|---|---|---|\n");
  for (const SetAccuracy& s : sets) {
    fmt::print(os, "| {} | {} | {} |\n", s.name, count_list(s.statuses),
               count_list(s.reference_statuses));
  }

  fmt::print(os,
             "\n## Worst problems\n\n| set | largest ΔT | largest final-state error "
             "| largest limit excess |\n|---|---|---|---|\n");
  for (const SetAccuracy& s : sets) {
    if (s.all_unsupported()) continue;
    const auto id = [](const std::string& text) {
      return text.empty() ? std::string("—") : fmt::format("`{}`", text);
    };
    fmt::print(os, "| {} | {} | {} | {} |\n", s.name, id(s.worst_duration_id), id(s.worst_final_id),
               id(s.worst_limit_id));
  }
}

}  // namespace otgen::cli
