// Step 2 of one axis: a profile of a given duration from the fixed-duration cases.
#include "fixed_duration.hpp"

#include <algorithm>
#include <cmath>

#include "brake.hpp"
#include "candidate.hpp"
#include "generated/position_step1.hpp"
#include "generated/position_step2.hpp"
#include "generated/velocity_step2.hpp"
#include "input_check.hpp"
#include "normalization.hpp"
#include "otgen/axis.hpp"
#include "profile_builder.hpp"
#include "root_finding.hpp"
#include "shape_refinement.hpp"
#include "step2_order.hpp"
#include "tolerances.hpp"

namespace otgen {

namespace {

// The fixed-duration cases of one interface: their table and solvers.
struct Family {
  int count;
  const generated::CaseInfo* cases;
  int (*polynomial)(int, const generated::CaseInput&, generated::CasePolynomial&) noexcept;
  bool (*durations)(int, const generated::CaseInput&, double, generated::Durations&) noexcept;
  Interface interface;
};

constexpr Family kPositionFamily{generated::kPositionStep2CaseCount,
                                 generated::kPositionStep2Cases.data(),
                                 &generated::position_step2_polynomial,
                                 &generated::position_step2_durations, Interface::Position};
constexpr Family kVelocityFamily{generated::kVelocityStep2CaseCount,
                                 generated::kVelocityStep2Cases.data(),
                                 &generated::velocity_step2_polynomial,
                                 &generated::velocity_step2_durations, Interface::Velocity};

static_assert(generated::kVelocityStep2CaseCount <= generated::kPositionStep2CaseCount);

// Slots of Step 1's final pieces in a fixed-duration profile (final_piece): after the Step-2
// cases in both directions, each Step-1 case index up, then down.
constexpr int kFinalPieceSlots = generated::kPositionStep1CaseCount;
static_assert(2 * generated::kPositionStep2CaseCount + 2 * kFinalPieceSlots <= 256);

// The limits a fixed-duration case reports (a free plateau or cruise reaches none). Both
// acceleration limits without the velocity limit (T123567_ACC0_ACC1) report ACC0, as they
// always have: kept so that the typed table changes no result.
ReachedLimits reported_limits(const generated::LimitFlags& f) noexcept {
  if (f.acc0 && f.acc1 && !f.vel) return ReachedLimits::ACC0;
  return detail::reached_limits(f);
}

// A valid candidate (into `c`) that lasts the duration in.tf. Validation clamps
// rounding-negative phases to zero, which costs the total that much: near an axis' own minimum
// duration (the Step-1 optimum with a phase of zero duration) this is 1e-11 of it. The longest
// hold takes it back.
bool lasts_duration(const generated::CaseInput& in, const detail::JerkSigns& jerk,
                    const generated::Durations& t, detail::Candidate& c, Interface interface,
                    double position_resolution = 0.0) noexcept {
  const double tf = in.tf;
  if (!detail::validate_candidate(in, jerk, t, c, interface, position_resolution)) return false;
  const double missing = tf - c.duration;
  if (std::abs(missing) <= tolerance::kFixedDuration * tf) return true;
  if (!(std::abs(missing) <= tolerance::kAbsorbableDuration * tf)) return false;
  int hold = -1;
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (jerk[k] == 0 && c.t[k] > 0.0 && (hold < 0 || c.t[k] > c.t[hold])) {
      hold = static_cast<int>(k);
    }
  }
  if (hold < 0) return false;
  generated::Durations repaired = c.t;
  repaired[hold] += missing;
  return detail::validate_candidate(in, jerk, repaired, c, interface, position_resolution) &&
         std::abs(c.duration - tf) <= tolerance::kFixedDuration * tf;
}

// How hard a pass of the search tries: the candidates as they come; refined on the shape's
// equations; the polynomials' touching points (refined too).
enum class Pass { Plain, Refined, Touching };

// One fixed-duration case in one direction: its first candidate that is valid and lasts tf.
// `refinable` is set where a candidate of a plausible shape did not validate: only such a
// case can succeed in the refined pass (a candidate that validates as it is would have
// succeeded in the plain pass already, the same computation).
bool try_case(const Family& family, const AxisProblem& problem, const detail::Scale& scale,
              const generated::CaseInput& in, Direction direction, int index, Pass pass,
              Profile& out, bool& refinable) noexcept {
  const bool touching = pass == Pass::Touching;
  const double tf = in.tf;
  const auto& info = family.cases[index];
  generated::CasePolynomial poly;
  const int degree = family.polynomial(index, in, poly);
  if (touching && degree == 0) return false;  // (explicit cases were tried in the first pass)
  double roots[detail::kMaxRoots];
  roots[0] = 0.0;  // explicit durations: one candidate (u unused)
  int n = 1;
  if (degree > 0) {
    n = detail::roots_in_interval(
        poly.c.data(), degree, poly.lo, poly.hi,
        touching ? detail::RootKind::Touching : detail::RootKind::Crossing,
        detail::IntervalEnds::Exact, roots);
  }
  for (int r = 0; r < n; ++r) {
    generated::Durations t;
    detail::Candidate c;
    if (!family.durations(index, in, roots[r], t)) continue;
    const auto lasts = [&] { return lasts_duration(in, info.jerk_signs, t, c, family.interface); };
    const auto refine = [&] { return detail::refine_on_shape(in, info, t, family.interface); };
    if (lasts()) {
      // Valid, but with a final position short of rounding level (a long hold multiplies
      // the digits the back-substitution lost): polished on the shape's own equations,
      // kept where that validates with a smaller error.
      if (std::abs(c.position_error) >
          tolerance::kPolishPosition * std::max(1.0, std::abs(in.dp))) {
        const generated::Durations kept_t = t;
        const detail::Candidate kept = c;
        if (!(refine() && lasts() && std::abs(c.position_error) < std::abs(kept.position_error))) {
          t = kept_t;
          c = kept;
        }
      }
    } else {
      // A candidate of the right shape that misses the final state by the digits a long
      // hold multiplies is refined on the shape's own equations (second pass).
      if (!detail::plausible_shape(t, tf)) continue;
      refinable = true;
      if (!(pass != Pass::Plain && refine() && lasts())) continue;
    }
    detail::fill_profile(c, info, direction, problem, scale, out);
    out.limits = reported_limits(info.limits);
    out.slot = static_cast<std::uint8_t>(index + (direction == Direction::Down ? family.count : 0));
    return true;
  }
  return false;
}

// The first fixed-duration case that gives a valid profile of the duration: the previous
// cycle's (slot) first, then every case toward `first` in `order` (the likely shapes first),
// then the other direction; where none does, again with refinement (only the cases that had
// a plausible candidate), then with the polynomials' touching points. Counts every case
// tried in `tried`: at most 6 * cases (2 * cases per pass; the preferred case replaces its
// plain try). `first_plain_only`: the preferred case and the plain pass toward `first` only
// (Step2Resorts::FirstPlainPass), at most cases + 1.
bool search(const AxisProblem& problem, double duration, Profile& out, Direction first,
            int preferred_slot, const detail::PositionShapeOrder& order, std::size_t& tried,
            bool first_plain_only = false) noexcept {
  const detail::Scale scale = detail::scale_of(problem, duration);
  const Family& family =
      problem.interface == Interface::Velocity ? kVelocityFamily : kPositionFamily;
  const int cases = family.count;
  // The normalized problem in each direction, with the duration (once, not per case).
  generated::CaseInput inputs[2];
  inputs[0] = detail::normalized_input(problem, scale, Direction::Up);
  inputs[1] = detail::mirrored(inputs[0]);
  for (generated::CaseInput& in : inputs) in.tf = duration / scale.time;
  const auto side = [](Direction d) { return d == Direction::Up ? 0 : 1; };
  // Per direction and case: a plausible candidate missed in the plain pass (try_case).
  bool refinable[2][generated::kPositionStep2CaseCount] = {};
  int preferred = -1;  // the preferred case, by direction: 0 .. 2 * cases - 1
  if (preferred_slot >= 0 && preferred_slot < 2 * cases) {
    preferred = preferred_slot;
    const Direction d = preferred_slot < cases ? Direction::Up : Direction::Down;
    const int i = preferred_slot % cases;
    ++tried;
    if (try_case(family, problem, scale, inputs[side(d)], d, i, Pass::Plain, out,
                 refinable[side(d)][i])) {
      out.duration = duration;
      return true;
    }
  }
  const Direction second = first == Direction::Up ? Direction::Down : Direction::Up;
  // A refined candidate is second choice: its long holds keep less of the final state's
  // accuracy than a candidate that validates as it is, so every case is tried plain first.
  for (const Pass pass : {Pass::Plain, Pass::Refined, Pass::Touching}) {
    if (first_plain_only && pass != Pass::Plain) break;
    for (const Direction direction : {first, second}) {
      if (first_plain_only && direction == second) break;
      for (int n = 0; n < cases; ++n) {
        const int i = order[static_cast<std::size_t>(n)];
        bool& may_refine = refinable[side(direction)][i];
        // Tried plain already (the same computation), or nothing to refine: skipped.
        const int slot = i + (direction == Direction::Down ? cases : 0);
        if (pass == Pass::Plain && slot == preferred) continue;
        if (pass == Pass::Refined && !may_refine) continue;
        ++tried;
        if (try_case(family, problem, scale, inputs[side(direction)], direction, i, pass, out,
                     may_refine)) {
          out.duration = duration;
          return true;
        }
      }
    }
  }
  return false;
}

// A profile that ends at its target at rest, with its last phase unused: that phase holds the
// target until `duration` (its end state, anchored on the target, stays exact).
void hold_at_rest(double duration, Profile& p) noexcept {
  p.t[kPhases - 1] = duration - p.duration;
  p.j[kPhases - 1] = 0.0;
  p.boundary[kPhases - 1] = p.boundary[kPhases];
  p.duration = duration;
}

// Step 1's final pieces (a lone ramp, hold or cruise, a hold then a ramp, a ramp onto the
// acceleration limit, a hold there and a ramp, the ramp pair from the position, and the ramp
// pair of the pinned UDUD NONE template), whose durations follow from the state alone: the
// remainder of a synchronized profile replanned inside its last phases (a hold at a free level,
// then the last ramp). Their position is checked to the positions' own resolution, as in Step 1: a
// sub-cycle remainder far from the origin is resolved by its positions only to their ulps,
// which the shapes, solving the position exactly, cannot meet in the given duration (the
// exact minimum of the rounded state can lie beyond it: 8.12e-6 s for a remainder of 7.97e-6 s
// at p = -38 whose displacement is six ulps of it). Their duration follows from the rounded
// state too (a velocity sampled from a long profile carries the rounding of that profile's
// velocities), so a piece within the synchronization's rounding of the duration is taken with
// its own duration, as a Step-1 profile is (synchronization.cpp, profile_of_duration). Only
// after the search failed, so no profile it finds changes. Bounded: six explicit cases and the
// ramp pair's cubic in each direction. A target at rest is also met by a shorter piece, which then
// holds it (hold_at_rest): the remainder of a synchronized profile that waits at its target,
// replanned from a state the positions resolve only to their rounding (the shapes, which solve for
// the position exactly, lose that remainder to cancellation).
bool final_piece(const AxisProblem& problem, double duration, Profile& out,
                 std::size_t& tried) noexcept {
  if (problem.interface != Interface::Position) return false;
  const detail::Scale scale = detail::scale_of(problem, duration);
  const double resolution = detail::position_resolution(problem, scale);
  const double rounding = tolerance::kSynchronizationRounding * std::max(1.0, duration);
  const bool at_rest = problem.target.v == 0.0 && problem.target.a == 0.0 && !problem.free.any();
  constexpr int kPinnedPair = static_cast<int>(generated::PositionStep1Case::UdudNone);
  for (const Direction d : {Direction::Up, Direction::Down}) {
    const generated::CaseInput in = detail::normalized_input(problem, scale, d);
    for (int index = 0; index < generated::kPositionStep1CaseCount; ++index) {
      const generated::CaseInfo& info = generated::kPositionStep1Cases[index];
      const bool piece = info.final_piece != generated::FinalPiece::None || index == kPinnedPair;
      if (!piece) continue;
      ++tried;
      // The ramp pair from the position solves a cubic for it, so its position gets no
      // resolution (as in Step 1); the others' durations are explicit.
      double roots[detail::kMaxRoots];
      roots[0] = 0.0;
      int n = 1;
      if (info.degree > 0) {
        generated::CasePolynomial poly;
        const int degree = generated::position_step1_polynomial(index, in, poly);
        n = degree > 0 ? detail::roots_in_interval(poly.c.data(), degree, poly.lo, poly.hi,
                                                   detail::RootKind::Crossing,
                                                   detail::IntervalEnds::Exact, roots)
                       : 0;
      }
      const double own_resolution = info.degree > 0 ? 0.0 : resolution;
      for (int r = 0; r < n; ++r) {
        generated::Durations t;
        detail::Candidate c;
        if (!generated::position_step1_durations(index, in, roots[r], t) ||
            (index != kPinnedPair && !detail::final_piece_durations(t)) ||
            !detail::validate_candidate(in, info.jerk_signs, t, c, Interface::Position,
                                        own_resolution)) {
          continue;
        }
        const double own = c.duration * scale.time;
        const bool waits = at_rest && own < duration - rounding && c.t[kPhases - 1] == 0.0;
        if (!waits && !(std::abs(own - duration) <= rounding)) continue;
        detail::fill_profile(c, info, d, problem, scale, out);
        if (waits) hold_at_rest(duration, out);
        out.limits = detail::reached_limits(info.limits);  // (none)
        // Past the Step-2 slots, so never a preferred shape (solve_fixed_duration).
        out.slot = static_cast<std::uint8_t>(2 * generated::kPositionStep2CaseCount + index +
                                             (d == Direction::Down ? kFinalPieceSlots : 0));
        return true;
      }
    }
  }
  return false;
}

// Where no shape has a profile of the duration from a moving start, the acceleration is first
// ramped to zero at maximum jerk (in the pre-trajectory, Profile::brake_t), and the rest is
// searched from there. A duration thousands of times the axis' own minimum (a tiny motion
// whose first ramp already meets the target) leaves the shapes a creep at a velocity of
// 1e-13 of the start's, which their polynomials, written in the start's magnitudes, do not
// resolve; from the settled state the creep is in its own units. Only after the plain search
// failed, so no profile it finds changes.
bool settle_then_search(const AxisProblem& problem, double duration, Profile& out, Direction first,
                        int preferred_slot, const detail::PositionShapeOrder& order,
                        std::size_t& tried) noexcept {
  const double a0 = problem.start.a;
  const double ramp = std::abs(a0) / problem.limits.jmax;
  if (a0 == 0.0 || !(ramp < duration)) return false;
  const double jerk = a0 > 0.0 ? -problem.limits.jmax : problem.limits.jmax;
  const State& s = problem.start;
  AxisProblem rest = problem;
  rest.start = {s.p + ramp * (s.v + ramp * (s.a / 2 + ramp * jerk / 6)),
                s.v + ramp * (s.a + ramp * jerk / 2), 0.0};
  if (!search(rest, duration - ramp, out, first, preferred_slot, order, tried)) return false;
  out.brake_t = {ramp, 0.0};
  out.brake_j = {jerk, 0.0};
  out.start = problem.start;
  out.duration = duration;
  return true;
}

// A braked start whose search failed was settled after the brake (settle_then_search on the
// brake's end state, whose `out` has the settling ramp as its pre-trajectory): the brake's
// pieces come first, then the ramp, in the brake's unused second piece or, after a ramp and a
// hold at an acceleration limit, as the first phase's beginning where that phase is empty or
// ramps with the same jerk (the ramp's end state is that of the phase's first part, so the
// boundaries after it stay exact). False where neither fits (a first phase of opposite jerk).
bool append_settle_to_brake(const detail::Brake& brake, Profile& out) noexcept {
  const double ramp = out.brake_t[0], jerk = out.brake_j[0];
  if (brake.t[1] == 0.0) {
    out.brake_t = {brake.t[0], ramp};
    out.brake_j = {brake.j[0], jerk};
    return true;
  }
  if (out.t[0] > 0.0 && out.j[0] != jerk) return false;
  out.t[0] += ramp;
  out.j[0] = jerk;
  out.boundary[0] = brake.end;
  out.brake_t = brake.t;
  out.brake_j = brake.j;
  return true;
}

// A start beyond the limits: braked back inside, then searched from the brake's end, and where
// no shape meets the rest of the duration from there, settled first (append_settle_to_brake).
bool braked_search(const AxisProblem& problem, double duration, Profile& out, Direction first,
                   int preferred_slot, const detail::PositionShapeOrder& order,
                   std::size_t& tried) noexcept {
  detail::Brake brake;
  detail::compute_brake(problem, brake);
  AxisProblem rest = problem;
  rest.start = brake.end;
  const double remaining = duration - (brake.t[0] + brake.t[1]);
  if (!(remaining > 0.0)) return false;
  if (search(rest, remaining, out, first, preferred_slot, order, tried)) {
    out.brake_t = brake.t;
    out.brake_j = brake.j;
  } else if (!settle_then_search(rest, remaining, out, first, preferred_slot, order, tried) ||
             !append_settle_to_brake(brake, out)) {
    return false;
  }
  out.start = problem.start;
  out.duration = duration;
  return true;
}

// Makes the last phase free (zero duration) by dropping a phase of zero duration before it,
// whose start and end states are one: the later phases move up by one. False where all seven
// last.
bool free_last_phase(Profile& p) noexcept {
  if (p.t[kPhases - 1] == 0.0) return true;
  std::size_t empty = 0;
  while (empty < kPhases && p.t[empty] != 0.0) ++empty;
  if (empty == kPhases) return false;
  for (std::size_t k = empty; k + 1 < kPhases; ++k) {
    p.t[k] = p.t[k + 1];
    p.j[k] = p.j[k + 1];
    p.boundary[k] = p.boundary[k + 1];  // the start of the phase that moved up
  }
  p.t[kPhases - 1] = 0.0;
  p.j[kPhases - 1] = 0.0;
  p.boundary[kPhases - 1] = p.boundary[kPhases];
  return true;
}

// The last resort for a target at rest: the axis arrives on its own optimum and holds the
// target until `duration` (in its last phase, freed where the optimum uses it). Its motion can
// lie below the positions' resolution (a stop of 1e-8 m at p = 2e8, whose ulp is 3e-8): the
// optimum then ends within that resolution, as Step 1 allows, while the shapes solve for the
// position exactly and meet it only from a duration a hundred times longer (Ruckig 0.17.3's
// minimum). Only after every search failed, so no profile they find changes.
bool arrive_and_wait(const AxisProblem& problem, double duration, const Profile* own_optimum,
                     Profile& out) noexcept {
  const bool at_rest = problem.target.v == 0.0 && problem.target.a == 0.0 && !problem.free.any();
  if (!at_rest || own_optimum == nullptr || !(own_optimum->duration <= duration)) return false;
  Profile arrival = *own_optimum;
  if (!free_last_phase(arrival)) return false;
  out = arrival;
  hold_at_rest(duration, out);
  // Past the Step-2 slots, where final_piece puts the same Step-1 case: never a preferred shape.
  out.slot = static_cast<std::uint8_t>(2 * generated::kPositionStep2CaseCount + own_optimum->slot);
  return true;
}

// Makes the first phase free by dropping a phase of zero duration after it: the earlier phases
// move down by one. False where all seven last.
bool free_first_phase(Profile& p) noexcept {
  if (p.t[0] == 0.0) return true;
  std::size_t empty = kPhases;
  while (empty > 0 && p.t[empty - 1] != 0.0) --empty;
  if (empty == 0) return false;
  for (std::size_t k = empty - 1; k > 0; --k) {
    p.t[k] = p.t[k - 1];
    p.j[k] = p.j[k - 1];
    p.boundary[k] = p.boundary[k - 1];  // the start of the phase that moved down
  }
  p.t[0] = 0.0;
  p.j[0] = 0.0;
  p.boundary[1] = p.boundary[0];
  return true;
}

// The last resort for a start at rest: the axis holds its start until its own optimum, moved to
// the end of `duration`, departs (in its first phase, freed where the optimum uses it). Beside
// velocity limits 10^6 apart the shapes can miss a duration just past the axis' own minimum (a
// creep at vmax = 2.6e-5 for 2.6e5 s behind a target moving at -43 m/s, asked to last 8% longer).
// Only after every search failed, so no profile they find changes.
bool wait_then_depart(const AxisProblem& problem, double duration, const Profile* own_optimum,
                      Profile& out) noexcept {
  const bool at_rest = problem.start.v == 0.0 && problem.start.a == 0.0;
  if (!at_rest || own_optimum == nullptr || !(own_optimum->duration <= duration) ||
      own_optimum->brake_duration() != 0.0) {
    return false;
  }
  Profile departure = *own_optimum;
  if (!free_first_phase(departure)) return false;
  out = departure;
  out.t[0] = duration - own_optimum->duration;
  out.duration = duration;
  out.slot = static_cast<std::uint8_t>(2 * generated::kPositionStep2CaseCount + own_optimum->slot);
  return true;
}

// Every search of the shapes for `duration` (the first profile found): from a start inside the
// limits the shapes, Step 1's final pieces and the shapes after settling the acceleration; from
// one outside, the shapes directly (outside by the envelope only: met before the velocity
// crosses its limit) and braked.
bool search_shapes(const AxisProblem& problem, double duration, Profile& out, Direction first,
                   int preferred_slot, const detail::PositionShapeOrder& order, std::size_t& tried,
                   detail::Step2Resorts resorts = detail::Step2Resorts::All) noexcept {
  const bool settle = resorts == detail::Step2Resorts::All;
  const bool first_plain_only = resorts == detail::Step2Resorts::FirstPlainPass;
  if (!detail::start_outside_limits(problem)) {
    return search(problem, duration, out, first, preferred_slot, order, tried, first_plain_only) ||
           final_piece(problem, duration, out, tried) ||
           (settle &&
            settle_then_search(problem, duration, out, first, preferred_slot, order, tried));
  }
  return (!detail::start_beyond_limits(problem) &&
          search(problem, duration, out, first, preferred_slot, order, tried, first_plain_only)) ||
         braked_search(problem, duration, out, first, preferred_slot, order, tried);
}

// The slot of a profile that ends with the target's last ramp split off: past the final pieces'.
constexpr int kSplitFinalRampSlot = 2 * generated::kPositionStep2CaseCount + 2 * kFinalPieceSlots;
static_assert(kSplitFinalRampSlot < 256);

// The last resort for a target that accelerates: its last ramp (from zero acceleration at the
// target's jerk) is split off, the shapes are searched to that ramp's start in the rest of the
// duration, and the ramp is appended, continuing the profile's last ramp where that has the same
// jerk, else in an unused last phase. A target whose ramp starts on a velocity limit (on the
// edge of its envelope: vf + af |af| / (2 jmax) = vmax) is reached only through a cruise on that
// limit; beside a limit 10^3 to 10^5 times smaller than the other the shapes lose that cruise's
// start, asked to last 5 to 435 times the axis' minimum, while the ramp's start at zero
// acceleration is their best-conditioned target. The ramp keeps the velocity between the two
// ends' and the acceleration between zero and af, so the profile keeps the limits.
bool split_final_ramp(const AxisProblem& problem, double duration, Profile& out, Direction first,
                      std::size_t& tried) noexcept {
  const State& f = problem.target;
  if (problem.interface != Interface::Position || problem.free.any() || f.a == 0.0) return false;
  const double jerk = f.a > 0.0 ? problem.limits.jmax : -problem.limits.jmax;
  const double ramp = f.a / jerk;
  AxisProblem rest = problem;
  rest.target = {f.p - ramp * (f.v - ramp * (f.a / 2 - ramp * jerk / 6)),
                 f.v - ramp * (f.a - ramp * jerk / 2), 0.0};
  // A start on the envelope's edge is on the limit to the rounding of the ramp's velocity change.
  double& apex = rest.target.v;
  const double rounding = tolerance::kSnapVelocity * std::max(std::abs(f.v), std::abs(f.a * ramp));
  if (apex > problem.limits.vmax && apex - problem.limits.vmax <= rounding) {
    apex = problem.limits.vmax;
  }
  if (apex < problem.limits.vmin && problem.limits.vmin - apex <= rounding) {
    apex = problem.limits.vmin;
  }
  const double remaining = duration - ramp;
  if (!(remaining > 0.0) || !(apex <= problem.limits.vmax) || !(apex >= problem.limits.vmin) ||
      !std::isfinite(rest.target.p)) {
    return false;
  }
  Profile before;
  if (!search_shapes(rest, remaining, before, first, -1, detail::kPositionIndexOrder, tried)) {
    return false;
  }
  std::size_t last = kPhases;  // the last phase of a positive duration
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (before.t[k] > 0.0) last = k;
  }
  std::size_t slot = last == kPhases ? 0 : last;
  if (last != kPhases && before.j[last] != jerk) {
    if (last + 1 == kPhases) return false;
    slot = last + 1;
  }
  out = before;
  if (slot != last) {
    out.t[slot] = 0.0;
    out.j[slot] = jerk;
    out.boundary[slot] = before.boundary[kPhases];  // the ramp's start
  }
  out.t[slot] += ramp;
  for (std::size_t k = slot + 1; k <= kPhases; ++k) out.boundary[k] = f;
  for (std::size_t k = slot + 1; k < kPhases; ++k) out.j[k] = 0.0;
  out.duration = duration;
  out.slot = static_cast<std::uint8_t>(kSplitFinalRampSlot);
  return true;
}

}  // namespace

namespace detail {

Result solve_fixed_duration(const AxisProblem& problem, double duration, Profile& out,
                            Direction first, int preferred_slot, std::size_t* shapes_tried,
                            const Profile* own_optimum, Step2Resorts resorts) noexcept {
  const Result valid = validate_axis_problem(problem, nullptr);
  if (is_error(valid)) return valid;
  // The velocity interface's cases are the first indices of the index order.
  const auto limits = own_optimum ? static_cast<std::size_t>(own_optimum->limits) : 0;
  const PositionShapeOrder& order =
      own_optimum && problem.interface == Interface::Position && limits < kReachedLimitCases
          ? kPositionShapeOrders[limits]
          : kPositionIndexOrder;
  std::size_t unused = 0;
  std::size_t& tried = shapes_tried ? *shapes_tried : unused;
  return search_shapes(problem, duration, out, first, preferred_slot, order, tried, resorts) ||
                 arrive_and_wait(problem, duration, own_optimum, out) ||
                 wait_then_depart(problem, duration, own_optimum, out) ||
                 (resorts == Step2Resorts::All &&
                  split_final_ramp(problem, duration, out, first, tried))
             ? Result::Working
             : Result::ErrorSynchronization;
}

}  // namespace detail

Result solve_fixed_duration(const AxisProblem& problem, double duration, Profile& out,
                            Direction first, int preferred_slot, std::size_t* shapes_tried,
                            const Profile* own_optimum) noexcept {
  return detail::solve_fixed_duration(problem, duration, out, first, preferred_slot, shapes_tried,
                                      own_optimum, detail::Step2Resorts::All);
}

}  // namespace otgen
