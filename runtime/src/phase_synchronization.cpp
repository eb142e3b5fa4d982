#include "otgen/phase_synchronization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "input_check.hpp"
#include "tolerances.hpp"

namespace otgen {

const char* phase_fallback_name(PhaseFallback f) noexcept {
  switch (f) {
    case PhaseFallback::None:
      return "none";
    case PhaseFallback::Collinearity:
      return "condition 1: collinearity";
    case PhaseFallback::ScaledLimits:
      return "condition 2: scaled limits";
    case PhaseFallback::Duration:
      return "condition 3: duration";
    case PhaseFallback::Unsupported:
      return "unsupported: mixed interfaces or a start outside the limits";
  }
  return "unknown";
}

namespace {

// The five vectors of Condition 1, component `axis`: 0 pf - p0, 1 v0, 2 vf, 3 a0, 4 af.
constexpr int kVectors = 5;

double component(const AxisProblem& p, int vector) noexcept {
  switch (vector) {
    case 0:
      return p.target.p - p.start.p;
    case 1:
      return p.start.v;
    case 2:
      return p.target.v;
    case 3:
      return p.start.a;
    default:
      return p.target.a;
  }
}

bool above(double x, double limit) noexcept { return x > limit * (1 + tolerance::kLimit); }

}  // namespace

Collinearity test_collinearity(const AxisProblem* problems, const bool* enabled, std::size_t count,
                               std::size_t reference, double time_scale, double* ratios) noexcept {
  // Velocity interface (every enabled axis): the positions are free, so only v0, vf, a0 and
  // af count, each weighed by what it contributes to the velocity over the duration T: |v|,
  // |a| T (velocity units). That is the position case's weighing divided by T (up to the
  // factor 1/2 of a T^2 / 2, which only scales the acceleration's share by two), so the
  // decision is again invariant under scaling of length and time.
  bool velocity = false;
  for (std::size_t k = 0; k < count; ++k) {
    if (!enabled[k]) continue;
    velocity = problems[k].interface == Interface::Velocity;
    if (!velocity) break;
  }
  // Each vector's largest component, weighed by what it contributes to the path over the
  // duration T: |pf - p0|, |v| T, |a| T^2 / 2 (length units, whatever the units of the axes).
  const double t = time_scale > 0.0 ? time_scale : 1.0;
  const int first = velocity ? 1 : 0;  // the velocity interface has no displacement vector
  const std::array<double, kVectors> weight =
      velocity ? std::array<double, kVectors>{0.0, 1.0, 1.0, t, t}
               : std::array<double, kVectors>{1.0, t, t, t * t / 2, t * t / 2};
  std::array<double, kVectors> path{};
  const auto position = [&](std::size_t k) {
    return std::max(std::abs(problems[k].start.p), std::abs(problems[k].target.p));
  };
  double largest_position = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    if (!enabled[k]) continue;
    for (int q = first; q < kVectors; ++q) {
      path[q] = std::max(path[q], weight[q] * std::abs(component(problems[k], q)));
    }
    if (!velocity) largest_position = std::max(largest_position, position(k));
  }
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double ulps = tolerance::kCollinearPositionUlps * eps;

  // The direction: the vector that contributes most to the path. A displacement that is
  // mostly rounding (near the end of an online motion, pf - p0 is the difference of two close
  // positions) is not used when another vector is there.
  const bool rough_displacement =
      velocity || tolerance::kRoughDisplacementMargin * ulps * largest_position >
                      tolerance::kCollinear * path[0];
  int direction = -1;
  double best = 0.0;
  for (int q = first; q < kVectors; ++q) {
    if (q == 0 && rough_displacement) continue;
    if (path[q] > best) {
      best = path[q];
      direction = q;
    }
  }
  if (direction < 0 && path[0] > 0.0) direction = 0;  // only the displacement moves
  // Nothing moves, or the whole motion is below the resolution of the positions (an online
  // loop's last cycle: at the target, velocities of 1e-23 in no particular direction). For
  // the velocity interface (path[0] = 0, no positions): only when every vector is zero.
  if (direction < 0 || (!velocity && std::max(best, path[0]) <= ulps * largest_position)) {
    return Collinearity::AtRest;
  }

  const double anchor = component(problems[reference], direction);
  if (anchor == 0.0) return Collinearity::NotCollinear;
  for (std::size_t k = 0; k < count; ++k) {
    ratios[k] = !enabled[k]      ? 0.0
                : k == reference ? 1.0
                                 : component(problems[k], direction) / anchor;
  }
  // Every component on the line, to kCollinear of the largest contribution to the path (in
  // the vector's own units: divided by its weight). A vector whose share of the path is
  // rounding, like an acceleration passing zero, cannot break the line; pf - p0 may also
  // differ by the rounding of the subtractions of both axes.
  const double allowed_path = tolerance::kCollinear * best;
  for (int q = first; q < kVectors; ++q) {
    const double x_ref = component(problems[reference], q);
    for (std::size_t k = 0; k < count; ++k) {
      if (!enabled[k] || k == reference) continue;
      double allowed = allowed_path / weight[q];
      if (q == 0) allowed += ulps * (position(k) + std::abs(ratios[k]) * position(reference));
      if (!(std::abs(component(problems[k], q) - ratios[k] * x_ref) <= allowed)) {
        return Collinearity::NotCollinear;
      }
    }
  }
  return Collinearity::Collinear;
}

void scale_profile(const Profile& reference, double reference_target_p, double ratio,
                   const State& start, double target_p, Profile& out) noexcept {
  out = reference;  // phase durations, duration, case, control signs, slot
  out.brake_t = {};
  out.brake_j = {};
  out.start = start;
  // (A phase of no duration carries no jerk: scaled, the reference's could exceed the axis'
  // jmax in a segment that the limits' check skips and a verifier does not.)
  for (std::size_t i = 0; i < kPhases; ++i) {
    out.j[i] = reference.t[i] > 0.0 ? ratio * reference.j[i] : 0.0;
  }
  for (std::size_t i = 0; i <= kPhases; ++i) {
    const State& r = reference.boundary[i];
    out.boundary[i] = {target_p + ratio * (r.p - reference_target_p), ratio * r.v, ratio * r.a};
  }
  if (ratio < 0.0) {
    out.direction = reference.direction == Direction::Up ? Direction::Down : Direction::Up;
  }
}

bool profile_within_limits(const Profile& profile, const Limits& limits) noexcept {
  const auto velocity_ok = [&](double v) {
    return !above(v, limits.vmax) && !above(-v, -limits.vmin);
  };
  const auto acceleration_ok = [&](double a) {
    return !above(a, limits.amax) && !above(-a, -limits.amin);
  };
  for (std::size_t i = 0; i < kPhases; ++i) {
    const double h = profile.t[i];
    if (!(h > 0.0)) continue;
    const State& s = profile.boundary[i];
    const State& e = profile.boundary[i + 1];
    const double j = profile.j[i];
    if (above(std::abs(j), limits.jmax)) return false;
    if (!velocity_ok(s.v) || !velocity_ok(e.v)) return false;
    if (!acceleration_ok(s.a) || !acceleration_ok(e.a)) return false;
    // The velocity's extremum where the acceleration crosses zero inside the phase.
    if (j != 0.0 && s.a * e.a < 0.0 && !velocity_ok(s.v - s.a * s.a / (2 * j))) return false;
  }
  return true;
}

namespace {

// The scales of a profile's rounding, as the runtime's validation measures them: the
// distance travelled, the velocity and the acceleration swings.
struct Swings {
  double path = 0.0, velocity = 0.0, acceleration = 0.0;
};

Swings swings_of(const Profile& p) noexcept {
  Swings s{0.0, std::max(std::abs(p.boundary[0].v), std::abs(p.boundary[kPhases].v)),
           std::max(std::abs(p.boundary[0].a), std::abs(p.boundary[kPhases].a))};
  for (std::size_t i = 0; i < kPhases; ++i) {
    const State& b = p.boundary[i];
    const State& e = p.boundary[i + 1];
    s.path += p.t[i] * std::max(std::abs(b.v), std::abs(e.v));
    s.velocity += p.t[i] * std::max(std::abs(b.a), std::abs(e.a));
    s.acceleration += p.t[i] * std::abs(p.j[i]);
  }
  return s;
}

// The scaled profile leaves the axis' own start and ends on its own target: the axis' start
// velocity and acceleration, target velocity and acceleration and displacement are `ratio`
// times the reference's, to the final-state tolerances of the validation. Condition 1 weighs
// the vectors by the duration, which can hide an axis that has to move (its displacement
// small beside the reference's start acceleration times T^2); this check cannot be fooled.
bool scaled_ends_match(const AxisProblem& axis, const AxisProblem& ref, double ratio,
                       const Swings& ref_swings) noexcept {
  const double r = std::abs(ratio);
  const auto close = [](double x, double y, double tol, double scale) {
    return std::abs(x - y) <= tol * scale;
  };
  const double v_scale =
      r * ref_swings.velocity + std::max(std::abs(axis.start.v), std::abs(axis.target.v));
  const double a_scale =
      r * ref_swings.acceleration + std::max(std::abs(axis.start.a), std::abs(axis.target.a));
  bool match = close(axis.start.v, ratio * ref.start.v, tolerance::kFinalVelocity, v_scale) &&
               close(axis.target.v, ratio * ref.target.v, tolerance::kFinalVelocity, v_scale) &&
               close(axis.start.a, ratio * ref.start.a, tolerance::kFinalAcceleration, a_scale) &&
               close(axis.target.a, ratio * ref.target.a, tolerance::kFinalAcceleration, a_scale);
  if (axis.interface == Interface::Position) {
    const double dp = axis.target.p - axis.start.p;
    const double dp_ref = ref.target.p - ref.start.p;
    match = match && close(dp, ratio * dp_ref, tolerance::kFinalPosition,
                           r * ref_swings.path + std::abs(dp));
  }
  return match;
}

// Every enabled axis' profile as ratios[k] times `reference`; the reference axis gets it
// unchanged. False when an axis' scaled profile leaves its limits (Condition 2).
bool scale_all(const Profile& reference, std::size_t ref, const AxisProblem* problems,
               const bool* enabled, std::size_t count, const double* ratios,
               Profile* profiles) noexcept {
  bool fits = true;
  for (std::size_t k = 0; k < count; ++k) {
    if (!enabled[k]) {
      profiles[k] = Profile::standing_at(problems[k].start);
      continue;
    }
    // Velocity interface: no target position, so the positions follow from the starts
    // (p_k = p_k0 + lambda_k (p_ref - p_ref0)), and the velocity limits do not apply.
    const bool velocity = problems[k].interface == Interface::Velocity;
    Limits limits = problems[k].limits;
    if (velocity) {
      limits.vmax = std::numeric_limits<double>::infinity();
      limits.vmin = -limits.vmax;
    }
    if (k == ref) {
      profiles[k] = reference;
    } else {
      scale_profile(reference, velocity ? problems[ref].start.p : problems[ref].target.p, ratios[k],
                    problems[k].start, velocity ? problems[k].start.p : problems[k].target.p,
                    profiles[k]);
    }
    fits = fits && profile_within_limits(profiles[k], limits);
  }
  return fits;
}

// The limits along the line in the reference axis' coordinate: the tightest of every axis'
// limits divided by its ratio (the lower and upper limit swapped for a negative ratio), so
// that every axis keeps its own limits when the reference keeps these. With the velocity
// interface the velocity limits do not constrain the motion: the line keeps the reference
// axis' own (finite, valid, ignored by the solve).
Limits line_limits(const AxisProblem* problems, const bool* enabled, std::size_t count,
                   std::size_t ref, const double* ratios) noexcept {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Limits line{inf, -inf, inf, -inf, inf};
  for (std::size_t k = 0; k < count; ++k) {
    const double r = ratios[k];
    if (!enabled[k] || r == 0.0) continue;
    const Limits& l = problems[k].limits;
    const double v_hi = r > 0.0 ? l.vmax / r : l.vmin / r;
    const double v_lo = r > 0.0 ? l.vmin / r : l.vmax / r;
    const double a_hi = r > 0.0 ? l.amax / r : l.amin / r;
    const double a_lo = r > 0.0 ? l.amin / r : l.amax / r;
    line = {std::min(line.vmax, v_hi), std::max(line.vmin, v_lo), std::min(line.amax, a_hi),
            std::max(line.amin, a_lo), std::min(line.jmax, l.jmax / std::abs(r))};
  }
  if (problems[ref].interface == Interface::Velocity) {
    line.vmax = problems[ref].limits.vmax;
    line.vmin = problems[ref].limits.vmin;
  }
  return line;
}

}  // namespace

Result synchronize_phase(const SynchronizationAxes& axes, PhaseMode mode, double& duration,
                         PhaseOutcome& outcome, double arrival_slack) noexcept {
  outcome = PhaseOutcome{};
  duration = 0.0;
  if (!axes.consistent()) return Result::ErrorInvalidInput;
  const std::size_t count = axes.problems.size();
  const AxisProblem* problems = axes.problems.data();
  const bool* enabled = axes.enabled.data();
  AxisSolution* solutions = axes.solutions.data();
  CaseOrder* orders = axes.orders.empty() ? nullptr : axes.orders.data();
  Profile* profiles = axes.profiles.data();
  double* min_durations = axes.min_durations.data();

  // Step 1 of every axis (also what the time-synchronized fallback starts from).
  std::size_t active = 0, ref = count;
  // Applicable: every enabled axis' start inside its limits, and all of them position axes
  // or all velocity axes (a mix has no common straight line: positions are free on some).
  bool applicable = true, any_position = false, any_velocity = false;
  for (std::size_t k = 0; k < count; ++k) {
    min_durations[k] = 0.0;
    if (!enabled[k]) continue;
    const Result r = solve_axis(problems[k], solutions[k], orders ? &orders[k] : nullptr);
    if (is_error(r)) return r;
    min_durations[k] = solutions[k].optimal.duration;
    ++active;
    if (ref == count || min_durations[k] > min_durations[ref]) ref = k;
    (problems[k].interface == Interface::Velocity ? any_velocity : any_position) = true;
    applicable = applicable && !detail::start_outside_limits(problems[k]);
  }
  applicable = applicable && !(any_position && any_velocity);
  const Synchronization kept =
      mode == PhaseMode::Homothetic ? Synchronization::Phase : Synchronization::StraightLine;
  outcome.reference = ref == count ? 0 : ref;

  // Nothing to synchronize: no axis, one axis (a line in one dimension), or none moves.
  const auto own_optima = [&]() {
    for (std::size_t k = 0; k < count; ++k) {
      profiles[k] = enabled[k] ? solutions[k].optimal : Profile::standing_at(problems[k].start);
      outcome.ratios[k] = enabled[k] && k == ref ? 1.0 : 0.0;
    }
    duration = ref == count ? 0.0 : min_durations[ref];
    outcome.applied = kept;
    return Result::Working;
  };
  if (active <= 1 || (applicable && min_durations[ref] == 0.0)) return own_optima();

  PhaseFallback reason = PhaseFallback::None;
  if (!applicable) {
    reason = PhaseFallback::Unsupported;
  } else {
    const Collinearity c =
        test_collinearity(problems, enabled, count, ref, min_durations[ref], outcome.ratios.data());
    if (c == Collinearity::AtRest) return own_optima();
    if (c == Collinearity::NotCollinear) reason = PhaseFallback::Collinearity;
  }
  if (reason == PhaseFallback::None) {
    const Swings ref_swings = swings_of(solutions[ref].optimal);
    for (std::size_t k = 0; k < count && reason == PhaseFallback::None; ++k) {
      if (enabled[k] && k != ref &&
          !scaled_ends_match(problems[k], problems[ref], outcome.ratios[k], ref_swings)) {
        reason = PhaseFallback::Collinearity;
      }
    }
  }

  if (reason == PhaseFallback::None) {
    const double* ratios = outcome.ratios.data();
    // Condition 2: the reference axis' optimum, scaled, within every axis' limits.
    const bool fits =
        scale_all(solutions[ref].optimal, ref, problems, enabled, count, ratios, profiles);
    if (mode == PhaseMode::Homothetic) {
      if (!fits) {
        reason = PhaseFallback::ScaledLimits;
      } else {
        // Condition 3: no axis' inoperative interval holds the reference's duration.
        std::array<AxisDurations, kMaxSynchronizedAxes> reachable{};
        std::size_t n = 0;
        for (std::size_t k = 0; k < count; ++k) {
          if (enabled[k]) reachable[n++] = reachable_durations(solutions[k]);
        }
        const double t_sync = synchronization_time({reachable.data(), n});
        const double t_ref = min_durations[ref];
        if (!(std::abs(t_sync - t_ref) <= tolerance::kSameDuration * t_ref)) {
          reason = PhaseFallback::Duration;
        }
      }
    } else if (!fits) {
      // The straight line at the limits every axis keeps (Kröger's B''): one 1-D problem,
      // solved into the reference axis' solution (no second AxisSolution on the stack).
      const AxisProblem line{problems[ref].start, problems[ref].target,
                             line_limits(problems, enabled, count, ref, ratios),
                             problems[ref].interface};
      if (is_error(validate_axis_problem(line, nullptr)) || detail::start_outside_limits(line)) {
        reason = PhaseFallback::ScaledLimits;  // no straight line keeps every axis' limits
      } else if (is_error(solve_axis(line, solutions[ref], nullptr)) ||
                 !scale_all(solutions[ref].optimal, ref, problems, enabled, count, ratios,
                            profiles)) {
        reason = PhaseFallback::ScaledLimits;
        // The fallback needs the reference axis' own Step 1 back (it succeeded before).
        const Result r = solve_axis(problems[ref], solutions[ref], orders ? &orders[ref] : nullptr);
        if (is_error(r)) return r;
      }
    }
    if (reason == PhaseFallback::None) {
      duration = profiles[ref].duration;
      outcome.applied = kept;
      return Result::Working;
    }
  }

  // Fallback: time synchronization from the same Step-1 solutions.
  outcome.applied = Synchronization::Time;
  outcome.fallback = reason;
  outcome.ratios.fill(0.0);
  DurationRequest request;
  request.arrival_slack = arrival_slack;
  return synchronize_time_solved(axes, request, duration);
}

}  // namespace otgen
