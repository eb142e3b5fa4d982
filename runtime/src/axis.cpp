// Step 1 of one axis: evaluate the generated cases in both directions, validate every
// candidate, keep all valid profiles and pick the fastest.
#include "otgen/axis.hpp"

#include <algorithm>
#include <cmath>

#include "candidate.hpp"
#include "generated/position_step1.hpp"
#include "normalization.hpp"
#include "otgen/roots.hpp"
#include "quartic.hpp"
#include "root_exclusion.hpp"
#include "tolerances.hpp"

namespace otgen {

namespace {

bool finite(double x) noexcept { return std::isfinite(x); }

// Lowest velocity the axis passes through while ramping its acceleration to `a` with
// maximum jerk, arriving at velocity `v` (and the highest, for a < 0).
bool arrival_crosses_velocity_limit(double v, double a, const Limits& l) noexcept {
  const double slack = tolerance::kInputOnLimit * std::max(l.vmax, -l.vmin);
  const double swing = a * a / (2 * l.jmax);
  if (a > 0.0) return v - swing < l.vmin - slack;
  if (a < 0.0) return v + swing > l.vmax + slack;
  return false;
}

// The start state must let maximum jerk keep the velocity inside (no degenerated start).
bool departure_crosses_velocity_limit(double v, double a, const Limits& l) noexcept {
  const double slack = tolerance::kInputOnLimit * std::max(l.vmax, -l.vmin);
  const double swing = a * a / (2 * l.jmax);
  if (a > 0.0) return v + swing > l.vmax + slack;
  if (a < 0.0) return v - swing < l.vmin - slack;
  return false;
}

bool outside(double x, double lo, double hi) noexcept {
  const double slack = tolerance::kInputOnLimit * std::max(hi, -lo);
  return x > hi + slack || x < lo - slack;
}

struct Search {
  const AxisProblem& problem;
  const detail::Scale& scale;
  AxisSolution& solution;

  // Adds a valid normalized profile, unless one of equal duration is there already: then
  // the lower slot wins, so the kept profile does not depend on the order of the search.
  void add(const detail::Candidate& c, std::uint8_t slot) noexcept {
    const double duration = c.duration * scale.time;
    Profile* target = nullptr;
    for (std::size_t i = 0; i < solution.valid_count && !target; ++i) {
      Profile& q = solution.valid[i];
      if (std::abs(q.duration - duration) <= tolerance::kSameDuration * duration) {
        if (slot > q.slot) return;
        target = &q;
      }
    }
    if (!target) {
      if (solution.valid_count == kMaxValidProfiles) return;
      target = &solution.valid[solution.valid_count++];
    }
    Profile& p = *target;
    const std::size_t case_index = slot % kStep1Cases;
    const Direction direction = slot < kStep1Cases ? Direction::Up : Direction::Down;
    const auto& info = generated::kPositionStep1Cases[case_index];
    const double sign = direction == Direction::Up ? 1.0 : -1.0;
    const double jerk = sign * problem.limits.jmax;
    for (std::size_t k = 0; k < kPhases; ++k) {
      p.t[k] = c.t[k] * scale.time;
      p.j[k] = info.jerk_signs[k] * jerk;
    }
    const double sp = sign * scale.length, sv = sign * scale.velocity();
    const double sa = sign * scale.acceleration();
    p.boundary[0] = problem.start;
    for (std::size_t k = 1; k <= kPhases; ++k) {
      const State& n = c.boundary[k];
      p.boundary[k] = {problem.start.p + sp * n.p, n.v * sv, n.a * sa};
    }
    p.start = problem.start;
    p.duration = duration;
    p.signs = ControlSigns::UDDU;
    p.limits = static_cast<ReachedLimits>(case_index);
    p.direction = direction;
    p.slot = slot;
  }

  // Newton on the original equations: the polynomial's root is refined on the integrated
  // end position (the back-substitution meets the other conditions by construction), for
  // roots that lost accuracy to an ill-conditioned polynomial. Bounded: kPolishSteps.
  static bool polish(int case_index, const generated::CaseInput& in, double u,
                     detail::Candidate& candidate) noexcept {
    const auto& jerk = generated::kPositionStep1Cases[case_index].jerk_signs;
    generated::Durations t;
    if (!std::isfinite(candidate.position_error) || candidate.position_error == 0.0) return false;
    for (int step = 0; step < tolerance::kPolishSteps; ++step) {
      const double h = tolerance::kPolishDifference * std::max(1.0, std::abs(u));
      detail::Candidate shifted;
      if (!generated::position_step1_durations(case_index, in, u + h, t)) return false;
      detail::validate_candidate(in, jerk, t, shifted);
      const double slope = (shifted.position_error - candidate.position_error) / h;
      if (!(std::abs(slope) > 0.0) || !std::isfinite(slope)) return false;
      u -= candidate.position_error / slope;
      if (!generated::position_step1_durations(case_index, in, u, t)) return false;
      if (detail::validate_candidate(in, jerk, t, candidate)) return true;
    }
    return false;
  }

  void evaluate(std::uint8_t slot, const generated::CaseInput& in) noexcept {
    const int case_index = slot % kStep1Cases;
    const auto& info = generated::kPositionStep1Cases[case_index];
    ++solution.cases_evaluated;
    generated::Durations t;
    detail::Candidate candidate;
    generated::CasePolynomial poly;
    const int degree = generated::position_step1_polynomial(case_index, in, poly);
    if (degree == 0) {
      if (generated::position_step1_durations(case_index, in, 0.0, t) &&
          detail::validate_candidate(in, info.jerk_signs, t, candidate)) {
        add(candidate, slot);
      }
      return;
    }
    if (detail::certainly_no_root(poly.c.data(), degree, poly.lo, poly.hi)) return;
    double roots[kMaxPolynomialDegree];
    int n = 0;
    if (degree == 4) {
      n = detail::quartic_roots_in_interval(poly.c.data(), poly.lo, poly.hi, roots);
    } else if (degree == 2) {
      n = detail::quadratic_roots_in_interval(poly.c.data(), poly.lo, poly.hi, roots);
    } else {
      n = real_roots_in_interval(poly.c.data(), degree, poly.lo, poly.hi, roots);
    }
    for (int i = 0; i < n; ++i) {
      if (!generated::position_step1_durations(case_index, in, roots[i], t)) continue;
      if (detail::validate_candidate(in, info.jerk_signs, t, candidate) ||
          polish(case_index, in, roots[i], candidate)) {
        add(candidate, slot);
      }
    }
  }
};

}  // namespace

Result validate_axis_problem(const AxisProblem& p, const char** message) noexcept {
  const char* unused = nullptr;
  const char*& msg = message ? *message : unused;
  const Limits& l = p.limits;
  for (double x : {p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a, l.vmax,
                   l.vmin, l.amax, l.amin, l.jmax}) {
    if (!finite(x)) {
      msg = "a state or limit is NaN or infinite";
      return Result::ErrorNonFiniteInput;
    }
  }
  if (!(l.vmax > 0.0) || !(l.vmin < 0.0)) {
    msg = "velocity limits need vmin < 0 < vmax";
    return Result::ErrorVelocityLimit;
  }
  if (!(l.amax > 0.0) || !(l.amin < 0.0)) {
    msg = "acceleration limits need amin < 0 < amax";
    return Result::ErrorAccelerationLimit;
  }
  if (!(l.jmax > 0.0)) {
    msg = "the jerk limit needs jmax > 0";
    return Result::ErrorJerkLimit;
  }
  if (outside(p.target.v, l.vmin, l.vmax) || outside(p.target.a, l.amin, l.amax) ||
      arrival_crosses_velocity_limit(p.target.v, p.target.a, l)) {
    msg = "the target state cannot be reached without crossing a velocity limit";
    return Result::ErrorUnreachableTarget;
  }
  if (outside(p.start.v, l.vmin, l.vmax) || outside(p.start.a, l.amin, l.amax) ||
      departure_crosses_velocity_limit(p.start.v, p.start.a, l)) {
    msg = "the start state is outside the limits (degenerated start: not supported yet)";
    return Result::ErrorStartOutsideLimits;
  }
  msg = "ok";
  return Result::Working;
}

Result solve_axis(const AxisProblem& problem, AxisSolution& solution, CaseOrder* order) noexcept {
  const Result valid = validate_axis_problem(problem, nullptr);
  if (is_error(valid)) return valid;
  const detail::Scale scale = detail::scale_of(problem);
  const generated::CaseInput inputs[2] = {
      detail::normalized_input(problem, scale, Direction::Up),
      detail::normalized_input(problem, scale, Direction::Down)};
  // With the target at rest the valid profile is unique: the first one ends the search.
  const bool unique = problem.target.v == 0.0 && problem.target.a == 0.0;

  solution.valid_count = 0;
  solution.cases_evaluated = 0;
  Search search{problem, scale, solution};
  static const CaseOrder kCold;
  const CaseOrder& used = order ? *order : kCold;
  if (unique) {
    // The one valid profile most likely moves toward the target: that direction first.
    const bool up_first = problem.target.p >= problem.start.p;
    for (int pass = 0; pass < 2 && solution.valid_count == 0; ++pass) {
      for (std::uint8_t slot : used.order) {
        if ((slot < kStep1Cases) != (up_first == (pass == 0))) continue;
        search.evaluate(slot, inputs[slot < kStep1Cases ? 0 : 1]);
        if (solution.valid_count > 0) break;
      }
    }
  } else {
    // Every slot is evaluated: the fixed order is as good as any and predicts better.
    for (std::uint8_t slot : kCold.order) search.evaluate(slot, inputs[slot < kStep1Cases ? 0 : 1]);
  }
  if (solution.valid_count == 0) return Result::ErrorNoProfile;

  std::sort(solution.valid.begin(), solution.valid.begin() + solution.valid_count,
            [](const Profile& a, const Profile& b) { return a.duration < b.duration; });
  solution.optimal = solution.valid[0];
  if (order) order->move_to_front(solution.optimal.slot);
  return Result::Working;
}

}  // namespace otgen
