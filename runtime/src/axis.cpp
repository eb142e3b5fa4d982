// Step 1 of one axis: evaluate the generated cases in both directions, validate every
// candidate, keep all valid profiles and pick the fastest.
#include "otgen/axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "brake.hpp"
#include "candidate.hpp"
#include "generated/position_step1.hpp"
#include "generated/velocity_step1.hpp"
#include "input_check.hpp"
#include "normalization.hpp"
#include "profile_builder.hpp"
#include "root_finding.hpp"
#include "tolerances.hpp"

namespace otgen {

namespace {

// Slots of the velocity interface: its two cases in both directions (all evaluated).
constexpr std::size_t kVelocityCases = generated::kVelocityStep1CaseCount;

// Position slots: the UDDU cases in both directions (0 .. kCaseSlots - 1), the UDUD ones
// (kCaseSlots .. 2 kCaseSlots - 1), then the lone final ramp, hold and cruise, the final
// ramp pair, the final hold and ramp and the ramp, hold and ramp onto a limit, each up and down
// (the remainders near an end, see derive/src/position_step1.cpp).
constexpr int kFinalRampCase = static_cast<int>(generated::PositionStep1Case::UdduRamp);
constexpr int kFinalCases = 6;
static_assert(kFinalRampCase == 2 * kStep1Cases);
static_assert(generated::kPositionStep1CaseCount == kFinalRampCase + kFinalCases);
static_assert(generated::kPositionStep1Cases[kFinalRampCase].final_piece ==
              generated::FinalPiece::Ramp);
static_assert(generated::kPositionStep1Cases[kFinalRampCase + 1].final_piece ==
              generated::FinalPiece::Hold);
static_assert(generated::kPositionStep1Cases[kFinalRampCase + 2].final_piece ==
              generated::FinalPiece::Cruise);
static_assert(generated::kPositionStep1Cases[kFinalRampCase + 3].final_piece ==
              generated::FinalPiece::RampPairFromPosition);
static_assert(generated::kPositionStep1Cases[kFinalRampCase + 4].final_piece ==
              generated::FinalPiece::HoldRamp);
static_assert(generated::kPositionStep1Cases[kFinalRampCase + 5].final_piece ==
              generated::FinalPiece::RampHoldRamp);
// The pinned UDUD NONE template: the final ramp pair from the velocity (its peak a0 + t1).
constexpr int kRampPairFromVelocityCase = static_cast<int>(generated::PositionStep1Case::UdudNone);
constexpr std::uint8_t kFinalRampSlot = 2 * kCaseSlots;

struct Search {
  const AxisProblem& problem;
  const detail::Scale& scale;
  AxisSolution& solution;
  std::size_t cases_per_direction = kStep1Cases;
  // The positions' own resolution (see validate_candidate), allowed to the final pieces whose
  // position is checked, not solved for (the lone ramp, hold and cruise, the hold and ramp, the
  // ramp, hold and ramp, and UDUD NONE, the ramp pair from the velocity): a remainder near its end
  // lies on their manifold to the rounding of its state. There a profile within it can be faster
  // than the exact minimum of the rounded inputs (the exact reference counts those). The other
  // pinned UDUD templates get none.
  double position_resolution = 0.0;
  bool touching = false;  // roots are the polynomials' touching points (second pass)
  // The candidate under validation, one per search: its boundary states are zeroed on
  // construction (State's initializers), which is not worth doing for every slot. Nothing
  // reads it before a validation that integrated it (position_error finite) writes it whole.
  detail::Candidate candidate{};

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
    const bool final_case = problem.interface == Interface::Position && slot >= kFinalRampSlot;
    const std::size_t base = slot % kCaseSlots;  // (UDUD slots follow the UDDU ones)
    const Direction direction =
        final_case ? (slot - kFinalRampSlot) % 2 == 0 ? Direction::Up : Direction::Down
        : base < cases_per_direction ? Direction::Up
                                     : Direction::Down;
    const auto& info = problem.interface == Interface::Position
                           ? generated::kPositionStep1Cases[generated_case(slot)]
                           : generated::kVelocityStep1Cases[base % cases_per_direction];
    detail::fill_profile(c, info, direction, problem, scale, p);
    p.duration = duration;
    p.limits = detail::reached_limits(info.limits);  // (the final pieces reach none)
    p.slot = slot;
  }

  // Newton on the original equations: the polynomial's root is refined on the integrated
  // end position (the back-substitution meets the other conditions by construction), for
  // roots that lost accuracy to an ill-conditioned polynomial. Bounded: kPolishSteps.
  bool polish(int case_index, const generated::CaseInput& in, double u,
              detail::Candidate& candidate) const noexcept {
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

  // An explicit case with a cruise (phase 4 at zero acceleration) whose end position missed:
  // the position is linear in the cruise's duration, so one exact Newton step on it (its
  // formula cancels terms of the velocity squared, which a velocity far above the
  // acceleration's scale makes large). Bounded: one step, then the validation judges.
  bool refine_cruise(const generated::CaseInput& in, const detail::JerkSigns& jerk,
                     detail::Candidate& candidate) const noexcept {
    // (position_error first: the other fields are the candidate's only once it integrated.)
    if (!std::isfinite(candidate.position_error)) return false;
    const double v = candidate.boundary[3].v;
    if (!(candidate.t[3] > 0.0) || candidate.boundary[3].a != 0.0 || !(std::abs(v) > 0.0)) {
      return false;
    }
    generated::Durations t = candidate.t;
    t[3] -= candidate.position_error / v;
    return detail::validate_candidate(in, jerk, t, candidate);
  }

  // The velocity interface: explicit cases only.
  void evaluate_velocity(std::uint8_t slot, const generated::CaseInput& in) noexcept {
    const int case_index = static_cast<int>(slot % kVelocityCases);
    ++solution.cases_evaluated;
    generated::Durations t;
    if (generated::velocity_step1_durations(case_index, in, 0.0, t) &&
        detail::validate_candidate(in, generated::kVelocityStep1Cases[case_index].jerk_signs, t,
                                   candidate, Interface::Velocity)) {
      add(candidate, slot);
    }
  }

  // The generated position case of a slot: UDDU for slots below kCaseSlots, UDUD above, then
  // the lone final ramp, hold, cruise, ramp pair, hold-and-ramp and ramp-hold-ramp (each up, then
  // down).
  static int generated_case(std::uint8_t slot) noexcept {
    if (slot >= kFinalRampSlot) return kFinalRampCase + (slot - kFinalRampSlot) / 2;
    return static_cast<int>(slot % kStep1Cases + (slot >= kCaseSlots ? kStep1Cases : 0));
  }

  void evaluate(std::uint8_t slot, const generated::CaseInput& in) noexcept {
    const int case_index = generated_case(slot);
    const auto& info = generated::kPositionStep1Cases[case_index];
    ++solution.cases_evaluated;
    // The table's degree is the generated polynomial's (0: explicit durations), so an
    // explicit case builds no polynomial.
    if (info.degree == 0) {
      generated::Durations t;
      if (!generated::position_step1_durations(case_index, in, 0.0, t)) return;
      const bool final_piece = slot >= kFinalRampSlot || case_index == kRampPairFromVelocityCase;
      if (slot >= kFinalRampSlot && !detail::final_piece_durations(t)) return;
      const double resolution = final_piece ? position_resolution : 0.0;
      if (detail::validate_candidate(in, info.jerk_signs, t, candidate, Interface::Position,
                                     resolution) ||
          refine_cruise(in, info.jerk_signs, candidate)) {
        add(candidate, slot);
      }
      return;
    }
    evaluate_polynomial(case_index, in, slot);
  }

  // (Out of line: the explicit cases, most of the slots, then need no frame for the roots.)
  [[gnu::noinline]] void evaluate_polynomial(int case_index, const generated::CaseInput& in,
                                             std::uint8_t slot) noexcept {
    generated::CasePolynomial poly;
    const int degree = generated::position_step1_polynomial(case_index, in, poly);
    // A profile on a case boundary (one of its durations zero: every remainder of a profile
    // replanned from its own states is one) has its root at an end of the interval, where the
    // rounding of the bounds may exclude it: the interval is widened by that rounding (the
    // validation clamps the slightly negative duration it gives), and its ends are tried
    // themselves (a remainder with several durations zero at once has a multiple root there).
    double roots[detail::kMaxRoots];
    const int n = detail::roots_in_interval(
        poly.c.data(), degree, poly.lo, poly.hi,
        touching ? detail::RootKind::Touching : detail::RootKind::Crossing,
        detail::IntervalEnds::Widened, roots);
    for (int i = 0; i < n; ++i) try_root(case_index, in, roots[i], slot);
  }

  void try_root(int case_index, const generated::CaseInput& in, double root,
                std::uint8_t slot) noexcept {
    const auto& info = generated::kPositionStep1Cases[case_index];
    generated::Durations t;
    if (!generated::position_step1_durations(case_index, in, root, t)) return;
    if (detail::validate_candidate(in, info.jerk_signs, t, candidate)) {
      add(candidate, slot);
      return;
    }
    if (!std::isfinite(candidate.position_error)) return;  // not for the position alone
    const detail::Candidate missed = candidate;
    if (polish(case_index, in, root, candidate)) {
      add(candidate, slot);
    } else if (candidate = missed; refine_hold(in, info.jerk_signs, candidate)) {
      add(candidate, slot);
    }
  }

  // A candidate that missed only its end position, with a hold at a small acceleration (amax
  // = 3.6e-5 beside amin = -3e5): the hold's duration follows from a velocity over that
  // acceleration, so an ulp of the root moves the position by more than its tolerance, and
  // the polish cannot place it. The position is linear in the hold's duration, its velocity
  // barely: one exact Newton step on that hold (the one moving the position most per end
  // velocity), and the validation judges the velocity it moves. Bounded: one step.
  bool refine_hold(const generated::CaseInput& in, const detail::JerkSigns& jerk,
                   detail::Candidate& candidate) const noexcept {
    std::size_t hold = kPhases;
    double slope = 0.0, best = 0.0, rest = candidate.duration;
    for (std::size_t k = 0; k < kPhases; ++k) {
      rest -= candidate.t[k];
      const double a = candidate.boundary[k].a;
      if (jerk[k] != 0 || !(candidate.t[k] > 0.0) || a == 0.0) continue;
      // A longer hold moves every later phase too: d p / d t_k = v(end of k) + a_k * rest,
      // and the end velocity by a_k: the hold moving the position most per velocity.
      const double d = candidate.boundary[k + 1].v + a * rest;
      if (std::abs(d / a) > best) {
        best = std::abs(d / a);
        slope = d;
        hold = k;
      }
    }
    if (hold == kPhases || !std::isfinite(slope)) return false;
    generated::Durations t = candidate.t;
    t[hold] -= candidate.position_error / slope;
    return detail::validate_candidate(in, jerk, t, candidate);
  }
};

}  // namespace

namespace {

// Step 1 from a start inside the limits.
Result solve_inside(const AxisProblem& problem, AxisSolution& solution, CaseOrder* order) noexcept {
  const detail::Scale scale = detail::scale_of(problem);
  const generated::CaseInput inputs[2] = {
      detail::normalized_input(problem, scale, Direction::Up),
      detail::normalized_input(problem, scale, Direction::Down)};
  solution.valid_count = 0;
  solution.cases_evaluated = 0;
  Search search{problem, scale, solution};
  search.position_resolution = detail::position_resolution(problem, scale);
  static const CaseOrder kCold;

  if (problem.interface == Interface::Velocity) {
    search.cases_per_direction = kVelocityCases;
    for (std::uint8_t slot = 0; slot < 2 * kVelocityCases; ++slot) {
      search.evaluate_velocity(slot, inputs[slot < kVelocityCases ? 0 : 1]);
    }
  } else if (problem.target.v == 0.0 && problem.target.a == 0.0) {
    // With the target at rest the valid profile is unique: the first one ends the search,
    // tried in the previous cycle's order, the direction toward the target first.
    const CaseOrder& used = order ? *order : kCold;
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
  if (problem.interface == Interface::Position) {
    // The explicit UDUD templates: in Step 1 only degenerate profiles, but those include
    // remainders that the UDDU parametrizations reach only at a singular point (a lone ramp,
    // where the swing of UDDU NONE is zero). Also for a target at rest: its profile is unique,
    // but near such a point a UDDU candidate within the validation's tolerance can be slower
    // (memoryless replanning of one axis: 175 of 1000 census loops fail with them, 302
    // without them for targets at rest).
    for (std::uint8_t slot = kCaseSlots; slot < 2 * kCaseSlots; ++slot) {
      if (generated::kPositionStep1Cases[Search::generated_case(slot)].degree != 0) continue;
      search.evaluate(slot, inputs[(slot - kCaseSlots) < kStep1Cases ? 0 : 1]);
    }
    // The lone final ramp, hold and cruise, the ramp pair, the hold and ramp and the ramp, hold and
    // ramp: the remainders of profiles replanned inside their last phases, which the templates
    // reach only where they are ill-conditioned (see derive/).
    for (std::uint8_t k = 0; k < 2 * kFinalCases; ++k) {
      search.evaluate(kFinalRampSlot + k, inputs[k % 2]);
    }
  }
  if (solution.valid_count == 0 && problem.interface == Interface::Position) {
    // On a case boundary rounding may have lifted the root off the axis: try the
    // polynomials' touching points (a second pass only where the first found nothing).
    search.touching = true;
    for (std::uint8_t slot : kCold.order) search.evaluate(slot, inputs[slot < kStep1Cases ? 0 : 1]);
  }
  // A profile whose values overflowed is no answer (never an ok with a non-finite value).
  std::size_t finite = 0;
  for (std::size_t i = 0; i < solution.valid_count; ++i) {
    if (solution.valid[i].finite()) solution.valid[finite++] = solution.valid[i];
  }
  solution.valid_count = finite;
  if (solution.valid_count == 0) return Result::ErrorNoProfile;

  std::sort(solution.valid.begin(), solution.valid.begin() + solution.valid_count,
            [](const Profile& a, const Profile& b) { return a.duration < b.duration; });
  // A target at rest has one valid profile and no inoperative durations: a slower candidate
  // that passed the validation by its tolerance would block durations the axis can take.
  if (problem.interface == Interface::Position && problem.target.v == 0.0 &&
      problem.target.a == 0.0) {
    solution.valid_count = 1;
  }
  solution.optimal = solution.valid[0];
  if (order && problem.interface == Interface::Position)
    order->move_to_front(solution.optimal.slot);
  return Result::Working;
}

void prepend_brake(const detail::Brake& brake, const State& start, Profile& p) noexcept {
  p.brake_t = brake.t;
  p.brake_j = brake.j;
  p.start = start;
  p.duration += brake.t[0] + brake.t[1];
}

// A start beyond the velocity envelope only, with `direct` holding its valid profiles that meet
// the target before the velocity crosses its limit: their durations are bounded sets, [T1, T2]
// (an even count of bounds), which the braked ones follow ([T3, T4], ..., [Tn, inf): an odd
// count). Appended when they lie beyond the direct ones and fit, so that the combined count is
// odd again; otherwise (never seen) the direct profiles are left as they are. The direct
// optimum stays the optimum. Bounded: one more Step-1 search.
void append_braked(const AxisProblem& rest, const detail::Brake& brake, const State& start,
                   AxisSolution& direct) noexcept {
  const std::size_t n = direct.valid_count;
  if (n % 2 != 0 || (rest.target.v == 0.0 && rest.target.a == 0.0)) return;
  AxisSolution braked;
  if (is_error(solve_inside(rest, braked, nullptr))) return;
  direct.cases_evaluated += braked.cases_evaluated;
  const std::size_t m = braked.valid_count;
  if (m % 2 == 0 || n + m > kMaxValidProfiles) return;
  for (std::size_t i = 0; i < m; ++i) prepend_brake(brake, start, braked.valid[i]);
  if (!(braked.valid[0].duration > direct.valid[n - 1].duration)) return;
  for (std::size_t i = 0; i < m; ++i) direct.valid[n + i] = braked.valid[i];
  direct.valid_count = n + m;
}

// The start already is the target: exactly, or but for an acceleration residual that
// maximum jerk removes in less than the smallest normal time. The trajectory has zero
// duration. (A start a few ulps off its target is a motion: the exact reference needs it.)
bool at_target(const AxisProblem& p) noexcept {
  const bool position = p.interface == Interface::Velocity || p.start.p == p.target.p;
  const bool acceleration =
      p.start.a == p.target.a ||
      std::abs(p.start.a - p.target.a) < p.limits.jmax * std::numeric_limits<double>::min();
  return position && p.start.v == p.target.v && acceleration;
}

}  // namespace

Result solve_axis(const AxisProblem& problem, AxisSolution& solution, CaseOrder* order) noexcept {
  solution.shapes_evaluated = 0;  // (Step 2 counts its own, in synchronize_time_solved)
  const Result valid = validate_axis_problem(problem, nullptr);
  if (is_error(valid)) return valid;
  if (at_target(problem)) {
    // Zero duration. A moving start can also come back to itself by a loop (out and back
    // to the same position, velocity and acceleration): those profiles follow the zero one,
    // so the durations in between are inoperative for time synchronization.
    std::size_t loops = 0;
    solution.cases_evaluated = 0;  // (the loop search below counts its own)
    // (With the velocity interface only an acceleration moves the state.)
    const bool moving = problem.start.a != 0.0 ||
                        (problem.interface == Interface::Position && problem.start.v != 0.0);
    if (moving && !detail::start_outside_limits(problem) &&
        !is_error(solve_inside(problem, solution, nullptr))) {
      for (std::size_t i = 0; i < solution.valid_count; ++i) {
        if (solution.valid[i].duration > 0.0) solution.valid[loops++] = solution.valid[i];
      }
      loops = std::min(loops, kMaxValidProfiles - 2);  // (and at most as many intervals)
      for (std::size_t i = loops; i > 0; --i) solution.valid[i] = solution.valid[i - 1];
    }
    Profile& p = solution.valid[0];
    p = Profile{};
    p.start = problem.start;
    p.boundary.fill(problem.start);
    solution.valid_count = 1 + loops;
    solution.optimal = p;
    return Result::Working;
  }
  if (!detail::start_outside_limits(problem)) return solve_inside(problem, solution, order);
  detail::Brake brake;
  AxisProblem rest = problem;
  if (!detail::start_beyond_limits(problem) && !is_error(solve_inside(problem, solution, order))) {
    // The target is met before the velocity crosses its limit, but only within a bounded set
    // of durations: a later arrival crosses the limit, so it brakes first. The braked
    // profiles follow the direct ones, so that time synchronization sees the durations in
    // between as inoperative (without them a synchronization time past the direct ones had
    // no profile of the templates: ErrorSynchronization).
    detail::compute_brake(problem, brake);
    rest.start = brake.end;
    append_braked(rest, brake, problem.start, solution);
    return Result::Working;
  }

  // A start outside the limits: brake back inside, then the time-optimal profile.
  detail::compute_brake(problem, brake);
  rest.start = brake.end;
  const Result r = solve_inside(rest, solution, order);
  if (is_error(r)) return r;
  for (std::size_t i = 0; i < solution.valid_count; ++i) {
    prepend_brake(brake, problem.start, solution.valid[i]);
  }
  prepend_brake(brake, problem.start, solution.optimal);
  return r;
}

}  // namespace otgen
