// Step 1 of one axis: evaluate the generated cases in both directions, validate every
// candidate, keep all valid profiles and pick the fastest.
#include "otgen/axis.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

#include "brake.hpp"
#include "candidate.hpp"
#include "generated/position_free_a.hpp"
#include "generated/position_free_v.hpp"
#include "generated/position_free_va.hpp"
#include "generated/position_step1.hpp"
#include "generated/velocity_free_a.hpp"
#include "generated/velocity_step1.hpp"
#include "input_check.hpp"
#include "near_piece_rescue.hpp"
#include "normalization.hpp"
#include "profile_builder.hpp"
#include "root_finding.hpp"
#include "tolerances.hpp"

namespace otgen {

namespace {

// Slots of the velocity interface: its cases in both directions (all evaluated but the negative
// peak where it cannot be valid: evaluate_velocity).
constexpr std::size_t kVelocityCases = generated::kVelocityStep1CaseCount;
constexpr int kNegativePeakCase =
    static_cast<int>(generated::VelocityStep1Case::UdNoneNegativePeak);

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

// A generated family, for the searches with free target components (typed tables; the
// runtime never reads a case's name).
struct Family {
  const generated::CaseInfo* cases;
  int count;
  int (*polynomial)(int, const generated::CaseInput&, generated::CasePolynomial&) noexcept;
  bool (*durations)(int, const generated::CaseInput&, double, generated::Durations&) noexcept;
};

template <std::size_t N>
constexpr Family family_of(const std::array<generated::CaseInfo, N>& cases,
                           int (*polynomial)(int, const generated::CaseInput&,
                                             generated::CasePolynomial&) noexcept,
                           bool (*durations)(int, const generated::CaseInput&, double,
                                             generated::Durations&) noexcept) {
  return {cases.data(), static_cast<int>(N), polynomial, durations};
}

constexpr Family kPositionStep1Family =
    family_of(generated::kPositionStep1Cases, &generated::position_step1_polynomial,
              &generated::position_step1_durations);
constexpr Family kPositionFreeAFamily =
    family_of(generated::kPositionFreeACases, &generated::position_free_a_polynomial,
              &generated::position_free_a_durations);
constexpr Family kPositionFreeVFamily =
    family_of(generated::kPositionFreeVCases, &generated::position_free_v_polynomial,
              &generated::position_free_v_durations);
constexpr Family kPositionFreeVAFamily =
    family_of(generated::kPositionFreeVaCases, &generated::position_free_va_polynomial,
              &generated::position_free_va_durations);
constexpr Family kVelocityFreeAFamily =
    family_of(generated::kVelocityFreeACases, &generated::velocity_free_a_polynomial,
              &generated::velocity_free_a_durations);

// Slots of a free-component search (for the tie of equal durations only: the lower wins):
// 2 * case + direction in the free family, then the fixed-target cases with the final
// velocity on its limit, then the lone final pieces.
constexpr std::uint8_t kFreeOnLimitSlot = 64;
constexpr std::uint8_t kFreeFinalSlot = 128;
static_assert(2 * generated::kPositionFreeACaseCount <= kFreeOnLimitSlot);
static_assert(kFreeOnLimitSlot + 2 * generated::kPositionStep1CaseCount <= kFreeFinalSlot);

// Necessary conditions of a valid profile of a Step-1 case, from the case's typed properties
// (generated::CaseInfo: control signs, reached limits, final piece, jerk signs; derive/) and
// `in` (its direction's input, jerk 1), each in a few operations (docs/performance.md). False
// only where the validation rejects every candidate the case could give: each condition holds
// for any durations of the case's template that the validation accepts (after its clamping,
// within its tolerances; kNecessaryConditionMargin is far beyond those), whatever root, polish
// or refinement produced them.
//  - Peak (UDDU ACC0, ACC1, ACC0_ACC1; UDUD ACC0; no cruise): where the acceleration crosses
//    zero on its way down the velocity peaks, and the validation keeps that peak at or below the
//    limit (or the start velocity, after a brake). With ACC0 the first ramp reaches aMax, so the
//    peak is at least v0 + aMax^2 - a0^2 / 2 (the ramps up to aMax and down to zero; the holds,
//    and a UDUD rise before a later crossing, add), unless the acceleration never comes down to
//    zero (ACC0 alone): then it ends at af >= 0 and the final velocity vf is at least that bound
//    less af^2 / 2. With UDDU ACC1 the hold at aMin and the ramp to af follow the peak, which is
//    then at least vf + aMin^2 - af^2 / 2, unless the acceleration never was above zero (ACC1
//    alone: a0 <= 0), when the velocity only fell from v0 + a0^2 / 2 to that bound.
//  - UdduCruise (UDDU with VEL): the cruise at vMax is reached through the hold at aMax (ACC0)
//    exactly where the ramps up to aMax and down to zero do not overshoot it, the bound of Peak
//    at most vMax (the hold's duration is that difference over aMax), and without it where they
//    would (the first ramp's peak at most aMax); it is left through the hold at aMin (ACC1)
//    exactly where vf + aMin^2 - af^2 / 2 is at most vMax, and without it where that is at least
//    vMax. So of the four cruise cases of a direction one passes (both, on a boundary).
//  - UdudCruise (UDUD with VEL): after the cruise at vMax the acceleration rises to a5 >=
//    max(0, af) and falls to af, so vf >= vMax + af |af| / 2.
//  - RampPair (the final ramp pair: phases 1 and 3, jerk +1 then -1; derive/src/position_step1.cpp,
//    ramp_pair_case): its peak acceleration am lies between max(a0, af) and aMax, and its end
//    velocity v0 + am^2 - (a0^2 + af^2) / 2 must be vf: so vf - v0 + (a0^2 + af^2) / 2 lies
//    within the squares of that interval.
//  - LoneRamp (the final ramp, phase 7, from the acceleration): its end velocity
//    v0 + (af^2 - a0^2) / (2 j) must be vf.
//  - LoneHold (the final hold and cruise: one phase of zero jerk): the acceleration stays a0,
//    which must be af.
//  - VelocityPair (the pinned UDUD NONE template: the ramp pair from the velocity, its peak the
//    square root of vf - v0 + (a0^2 + af^2) / 2, clamped at zero): the same phases as RampPair,
//    so the same velocity condition. With a0 = af = 0 and vf <= v0 its durations are all zero,
//    and so are the lone ramp's with af = a0 (LoneRamp): a profile of no duration has no
//    position tolerance (validate_candidate), so it is not on a target elsewhere.
enum class Condition : std::uint8_t {
  None,
  Peak,
  UdduCruise,
  UdudCruise,
  RampPair,
  LoneRamp,
  LoneHold,
  VelocityPair
};

constexpr Condition condition_of(const generated::CaseInfo& info) noexcept {
  using generated::CaseSigns;
  using generated::FinalPiece;
  switch (info.final_piece) {
    case FinalPiece::None:
      break;
    case FinalPiece::RampPairFromPosition:
      return Condition::RampPair;
    case FinalPiece::Ramp:
      return Condition::LoneRamp;
    case FinalPiece::Hold:
    case FinalPiece::Cruise:
      return Condition::LoneHold;
    default:
      return Condition::None;
  }
  if (info.signs == CaseSigns::UDUD && !info.limits.acc0 && !info.limits.acc1 && !info.limits.vel) {
    return Condition::VelocityPair;
  }
  if (info.signs == CaseSigns::UDUD && info.limits.vel) return Condition::UdudCruise;
  if (info.limits.vel)
    return info.signs == CaseSigns::UDDU ? Condition::UdduCruise : Condition::None;
  if (info.signs == CaseSigns::UDDU && (info.limits.acc0 || info.limits.acc1)) {
    return Condition::Peak;
  }
  if (info.signs == CaseSigns::UDUD && info.limits.acc0 && !info.limits.acc1) {
    return Condition::Peak;
  }
  return Condition::None;
}

template <std::size_t N>
constexpr std::array<Condition, N> conditions_of(const std::array<generated::CaseInfo, N>& cases) {
  std::array<Condition, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = condition_of(cases[i]);
  return out;
}

constexpr auto kStep1Conditions = conditions_of(generated::kPositionStep1Cases);
// (The derivation behind each condition: the templates' jerk signs, as the comment says.)
static_assert(generated::kPositionStep1Cases[kFinalRampCase].jerk_signs[6] == 1);
static_assert(kStep1Conditions[static_cast<int>(generated::PositionStep1Case::UdduNone)] ==
              Condition::None);
static_assert(kStep1Conditions[kRampPairFromVelocityCase] == Condition::VelocityPair);

// The margins of the conditions, which depend on the direction's input alone: computed once per
// direction, not per case.
struct ConditionMargins {
  double a_abs;         // the accelerations' magnitudes
  double margin;        // of the velocity conditions
  double peak_margin;   // of the peak and cruise conditions (see below)
  double input_margin;  // of the generated input conditions (see below)
};

ConditionMargins condition_margins(const generated::CaseInput& in) noexcept {
  const double a_abs = in.aMax - in.aMin + std::abs(in.a0) + std::abs(in.af);
  const double v_abs = std::abs(in.vMax) + std::abs(in.v0) + std::abs(in.vf);
  const double margin = tolerance::kNecessaryConditionMargin * (v_abs + a_abs * a_abs);
  // (The validation's velocity rounding grows with the velocity gained in a hold at aMax, up
  // to the velocities over aMax times the accelerations: allowed for.)
  const double edge_ramp = detail::envelope_edge_ramp(in);
  const double peak_margin = margin +
                             tolerance::kNecessaryConditionMargin * v_abs * a_abs / in.aMax +
                             4.0 * edge_ramp * a_abs;
  // The input conditions (generated::position_step1_impossible_cases, derive/:
  // add_input_conditions) are the largest values of a duration or a level's margin times c u
  // (|c| <= 4, u within the accelerations' span): what the validation forgives of those (a
  // duration clamped by 1e-10 of the profile's magnitudes, or by the envelope ramp) times up to
  // 4 a_abs, and their rounding, lie far inside this.
  const double input_margin = margin * (1.0 + a_abs) + 16.0 * edge_ramp * a_abs;
  return {a_abs, margin, peak_margin, input_margin};
}

// The final ramp pair's position (Condition::RampPair, after its velocity): a valid pair's peak
// am has its square within the margin of `square` (a peak below zero lies above a0, so |am| is at
// most |a0|), so the pair (t1 = am - a0, t3 = am - af) lasts at most 2 |am| + |a0| + |af| and
// moves at most that times its speed, at most |v0| + |vf| + that times |am|. Beyond 4 times that
// the end position is far outside the validation's tolerance (a start and a target at rest: the
// velocity leaves the pair empty, whatever the position's cubic gives).
bool ramp_pair_reaches(const generated::CaseInput& in, double square, double margin) noexcept {
  const double peak =
      std::max({std::abs(in.a0), std::abs(in.af), std::sqrt(std::max(square + margin, 0.0))});
  const double duration = 2 * peak + std::abs(in.a0) + std::abs(in.af);
  const double speed = std::abs(in.v0) + std::abs(in.vf) + duration * peak;
  return !(std::abs(in.dp) > 4 * duration * speed);
}

[[gnu::always_inline]] inline bool may_be_valid(Condition condition,
                                                const generated::CaseInfo& info,
                                                const generated::CaseInput& in,
                                                const ConditionMargins& margins) noexcept {
  const double a_abs = margins.a_abs, margin = margins.margin;
  switch (condition) {
    case Condition::None:
      return true;
    case Condition::RampPair:
    case Condition::VelocityPair: {
      if (condition == Condition::VelocityPair && in.a0 == 0.0 && in.af == 0.0 && in.vf <= in.v0 &&
          in.dp != 0.0) {
        return false;
      }
      const double lo = std::max(in.a0, in.af), hi = in.aMax;
      const double square = in.vf - in.v0 + (in.a0 * in.a0 + in.af * in.af) / 2;
      const double least = lo > 0.0 ? lo * lo : hi < 0.0 ? hi * hi : 0.0;
      const double most = std::max(lo * lo, hi * hi);
      if (lo > hi + margin || square < least - margin || square > most + margin) return false;
      // (The pinned template's position has the positions' resolution, which the bound leaves
      // out: its velocity only.)
      return condition == Condition::VelocityPair || ramp_pair_reaches(in, square, margin);
    }
    case Condition::LoneRamp: {
      if (in.af == in.a0 && in.dp != 0.0) return false;  // (empty)
      const double j = info.jerk_signs[6];
      return !(std::abs(in.vf - in.v0 - (in.af * in.af - in.a0 * in.a0) / (2 * j)) > margin);
    }
    case Condition::LoneHold:
      return !(std::abs(in.af - in.a0) >
               tolerance::kNecessaryConditionMargin * a_abs + std::numeric_limits<double>::min());
    case Condition::UdudCruise:
      return !(in.vf - in.af * std::abs(in.af) / 2 < in.vMax - margin);
    case Condition::Peak:
    case Condition::UdduCruise:
      break;
  }
  const double peak_margin = margins.peak_margin;
  if (condition == Condition::UdduCruise) {
    const double up = in.v0 + in.aMax * in.aMax - in.a0 * in.a0 / 2;
    const double down = in.vf + in.aMin * in.aMin - in.af * in.af / 2;
    const bool up_ok =
        info.limits.acc0 ? !(up > in.vMax + peak_margin) : !(up < in.vMax - peak_margin);
    const bool down_ok =
        info.limits.acc1 ? !(down > in.vMax + peak_margin) : !(down < in.vMax - peak_margin);
    return up_ok && down_ok;
  }
  const double cap = std::max(in.vMax, in.v0) + peak_margin;
  if (info.limits.acc0) {
    const double least = in.v0 + in.aMax * in.aMax - in.a0 * in.a0 / 2;
    const bool no_crossing = !info.limits.acc1 && in.af >= -peak_margin &&
                             in.vf + in.af * in.af / 2 >= least - peak_margin;
    if (least > cap && !no_crossing) return false;
  }
  if (info.limits.acc1) {  // (UDDU only)
    const double least = in.vf + in.aMin * in.aMin - in.af * in.af / 2;
    const bool no_crossing = !info.limits.acc0 && in.a0 <= peak_margin &&
                             least <= in.v0 + in.a0 * in.a0 / 2 + peak_margin;
    if (least > cap && !no_crossing) return false;
  }
  return true;
}

// Bit i: case i may be valid (may_be_valid; always for a case without a condition), for every
// case of a direction at once. The cases and their conditions are constants, so each check folds
// to its own condition, and the terms the conditions share (the peaks, the cruise bounds) are
// computed once: the same decisions, in fewer operations than case by case.
template <std::size_t... I>
std::uint32_t admissible_cases(const generated::CaseInput& in, const ConditionMargins& margins,
                               std::index_sequence<I...>) noexcept {
  return ((may_be_valid(kStep1Conditions[I], generated::kPositionStep1Cases[I], in, margins)
               ? std::uint32_t{1} << I
               : std::uint32_t{0}) |
          ...);
}
static_assert(generated::kPositionStep1CaseCount <= 32);

// Masks of generated case indices: the UDDU templates (the first kStep1Cases), and the UDUD ones
// with explicit durations (the next kStep1Cases, degree 0).
constexpr std::uint32_t kUdduTemplateCases = (std::uint32_t{1} << kStep1Cases) - 1;
// The lone final pieces (kFinalRampCase .. kFinalRampCase + kFinalCases - 1).
constexpr std::uint32_t kFinalPieceCases = ((std::uint32_t{1} << kFinalCases) - 1)
                                           << kFinalRampCase;
constexpr std::uint32_t kUdudExplicitCases = [] {
  std::uint32_t mask = 0;
  for (std::size_t c = kStep1Cases; c < 2 * kStep1Cases; ++c) {
    if (generated::kPositionStep1Cases[c].degree == 0) mask |= std::uint32_t{1} << c;
  }
  return mask;
}();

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
  bool touching = false;        // roots are the polynomials' touching points (second pass)
  bool last_resort = false;     // nothing valid otherwise (the last pass, see solve_inside)
  bool skip_impossible = true;  // Step1Cases::SkipImpossible (may_be_valid)
  // With skip_impossible, for a search that evaluates every case (a moving target; set_inputs):
  // the skips that cost operations of their own (the generated input conditions, the quick look
  // at a position the validation checks), worth them there.
  bool every_case = false;
  // The fixed-target search's normalized inputs (Up, Down) and their conditions' margins.
  const generated::CaseInput* inputs = nullptr;
  std::uint32_t admissible[2] = {~std::uint32_t{0}, ~std::uint32_t{0}};  // admissible_cases
  // The candidate under validation, one per search: its boundary states are zeroed on
  // construction (State's initializers), which is not worth doing for every slot. Nothing
  // reads it before a validation that integrated it (position_error finite) writes it whole.
  detail::Candidate candidate{};

  // Where a valid normalized profile of `duration` goes: a new entry, or the one of equal
  // duration it replaces, or nowhere (null). Of two profiles of equal duration to a fixed target
  // the one of fewer phases wins, then the lower slot, so the kept profile does not depend on the
  // order of the search. (Fewer phases: a case with a ramp pair more ties with its neighbour where
  // the pair is spurious, a dip of one amin^2 / jmax = 4.3e-12 m/s from a cruise on vmax = 1.08e-5
  // m/s, beside a start at -0.05 m/s, that the final velocity's tolerance of 1e-10 of that swing
  // accepts; the states integrated back from the target then cruise above vmax.)
  Profile* entry_for(const detail::Candidate& c, std::uint8_t slot, double duration) noexcept {
    const auto phases = [](const auto& t) {
      return std::count_if(t.begin(), t.end(), [](double h) { return h > 0.0; });
    };
    for (std::size_t i = 0; i < solution.valid_count; ++i) {
      Profile& q = solution.valid[i];
      if (!(std::abs(q.duration - duration) <= tolerance::kSameDuration * duration)) continue;
      // (With free components profiles of equal duration can end in other states: by slot.)
      const auto mine = problem.free.any() ? 0 : phases(c.t);
      const auto theirs = problem.free.any() ? 0 : phases(q.t);
      return mine < theirs || (mine == theirs && slot < q.slot) ? &q : nullptr;
    }
    if (solution.valid_count == kMaxValidProfiles) return nullptr;
    return &solution.valid[solution.valid_count++];
  }

  // Adds a valid normalized profile (see entry_for), its cruise timed on the target position
  // first (detail::time_cruise_on_position).
  void add(detail::Candidate& c, std::uint8_t slot) noexcept {
    if (problem.interface == Interface::Position) detail::time_cruise_on_position(c);
    const double duration = c.duration * scale.time;
    Profile* target = entry_for(c, slot, duration);
    if (!target) return;
    const bool final_case = problem.interface == Interface::Position && slot >= kFinalRampSlot;
    const std::size_t base = slot % kCaseSlots;  // (UDUD slots follow the UDDU ones)
    const Direction direction =
        final_case ? (slot - kFinalRampSlot) % 2 == 0 ? Direction::Up : Direction::Down
        : base < cases_per_direction ? Direction::Up
                                     : Direction::Down;
    const auto& info = problem.interface == Interface::Position
                           ? generated::kPositionStep1Cases[generated_case(slot)]
                           : generated::kVelocityStep1Cases[base % cases_per_direction];
    store(c, info, direction, slot, duration, *target);
  }

  void store(const detail::Candidate& c, const generated::CaseInfo& info, Direction direction,
             std::uint8_t slot, double duration, Profile& p) const noexcept {
    detail::fill_profile(c, info, direction, problem, scale, p);
    p.duration = duration;
    p.limits = detail::reached_limits(info.limits);  // (the final pieces reach none)
    p.slot = slot;
  }

  // The same for a search with free components: the case's info and direction given.
  void add_free(const detail::Candidate& c, const generated::CaseInfo& info, Direction direction,
                std::uint8_t slot, const generated::CaseInput& in) noexcept {
    if (!excess_shrinks(in, info.jerk_signs, c)) return;
    const double duration = c.duration * scale.time;
    Profile* target = entry_for(c, slot, duration);
    if (!target) return;
    store(c, info, direction, slot, duration, *target);
  }

  // With a free velocity the end need not be inside the velocity limits: a start outside
  // them (after the brake) may meet its target before it is back. The validation lets the
  // excess shrink from phase end to phase end; here also within a phase, and once inside, the
  // velocity stays inside (the rule of the verifier for degenerated starts). A phase whose
  // velocity dips inside and comes back out (a ramp through zero acceleration, at the end of
  // a profile that needs no final velocity) is no valid profile.
  bool excess_shrinks(const generated::CaseInput& in, const detail::JerkSigns& jerk,
                      const detail::Candidate& c) const noexcept {
    if (problem.interface != Interface::Position || !problem.free.velocity) return true;
    const double hi = in.vMax * (1 + tolerance::kLimit), lo = in.vMin * (1 + tolerance::kLimit);
    const double rounding = tolerance::kSnapVelocity *
                            std::max({std::abs(in.v0), std::abs(in.vMax), std::abs(in.vMin)});
    double up = std::max(hi, in.v0), down = std::min(lo, in.v0);
    const auto visit = [&](double v) {
      if (v > up + rounding || v < down - rounding) return false;
      up = std::max(hi, std::min(up, v));
      down = std::min(lo, std::max(down, v));
      return true;
    };
    for (std::size_t k = 0; k < kPhases; ++k) {
      if (c.t[k] == 0.0) continue;
      const State& s = c.boundary[k];
      const double j = jerk[k], a_end = c.boundary[k + 1].a;
      if (j != 0.0 && s.a * a_end < 0.0 && !visit(s.v - s.a * s.a / (2 * j))) return false;
      if (!visit(c.boundary[k + 1].v)) return false;
    }
    return true;
  }

  // One case of a family with free components `free` (what the validation leaves out) from
  // the normalized input `in`: its roots (or its explicit durations), each validated, a
  // missed position polished (Newton on the integrated end position, kPolishSteps).
  void evaluate_free_case(const Family& family, int case_index, const generated::CaseInput& in,
                          Direction direction, std::uint8_t slot, FreeComponents free) noexcept {
    const generated::CaseInfo& info = family.cases[case_index];
    ++solution.cases_evaluated;
    const Interface interface = problem.interface;
    generated::Durations t;
    if (info.degree == 0) {
      if (family.durations(case_index, in, 0.0, t) &&
          detail::validate_candidate(in, info.jerk_signs, t, candidate, interface, 0.0, free)) {
        add_free(candidate, info, direction, slot, in);
      }
      return;
    }
    generated::CasePolynomial poly;
    const int degree = family.polynomial(case_index, in, poly);
    double roots[detail::kMaxRoots];
    const int n = detail::roots_in_interval(
        poly.c.data(), degree, poly.lo, poly.hi,
        touching ? detail::RootKind::Touching : detail::RootKind::Crossing,
        detail::IntervalEnds::Widened, roots);
    for (int i = 0; i < n; ++i) {
      double u = roots[i];
      if (!family.durations(case_index, in, u, t)) continue;
      if (detail::validate_candidate(in, info.jerk_signs, t, candidate, interface, 0.0, free) ||
          refine_free(in, info.jerk_signs, t, free)) {
        add_free(candidate, info, direction, slot, in);
        continue;
      }
      if (interface != Interface::Position) continue;
      for (int step = 0; step < tolerance::kPolishSteps; ++step) {
        if (!std::isfinite(candidate.position_error) || candidate.position_error == 0.0) break;
        const double h = tolerance::kPolishDifference * std::max(1.0, std::abs(u));
        detail::Candidate shifted;
        if (!family.durations(case_index, in, u + h, t)) break;
        detail::validate_candidate(in, info.jerk_signs, t, shifted, interface, 0.0, free);
        const double slope = (shifted.position_error - candidate.position_error) / h;
        if (!(std::abs(slope) > 0.0) || !std::isfinite(slope)) break;
        u -= candidate.position_error / slope;
        if (!family.durations(case_index, in, u, t)) break;
        if (detail::validate_candidate(in, info.jerk_signs, t, candidate, interface, 0.0, free)) {
          add_free(candidate, info, direction, slot, in);
          break;
        }
      }
    }
  }

  // A candidate of a free case whose active phases are as many as its end conditions (the
  // two ramps of free a NONE: position and velocity; free v NONE: position and acceleration;
  // the one ramp of free v, a NONE: position) that missed them: its root comes from a
  // resultant of degree 6 whose back-substitution is ill-conditioned near a double root (a
  // velocity 3e-9 off, or 1e-9 beyond vmax where it should end on it). Newton on those
  // durations over the integrated end conditions (forward differences, at most
  // kPolishSteps + 1 steps), then the validation judges. Bounded; writes `candidate`.
  bool refine_free(const generated::CaseInput& in, const detail::JerkSigns& jerk,
                   generated::Durations t, FreeComponents free) noexcept {
    std::size_t active[3];
    std::size_t n = 0;
    double magnitude = 1.0;
    for (double tk : t) magnitude = std::max(magnitude, std::abs(tk));
    for (std::size_t k = 0; k < kPhases; ++k) {
      if (!std::isfinite(t[k])) return false;
      if (t[k] == 0.0) continue;
      if (t[k] < -tolerance::kNegativeDuration * magnitude || n == 3) return false;
      active[n++] = k;
    }
    const bool position = problem.interface == Interface::Position;
    const std::size_t equations =
        (position ? 1 : 0) + (free.velocity ? 0 : 1) + (free.acceleration ? 0 : 1);
    if (n == 0 || n != equations) return false;
    const auto residual = [&](const generated::Durations& d, double(&r)[3]) {
      double p = 0.0, v = in.v0, a = in.a0;
      for (std::size_t k = 0; k < kPhases; ++k) {
        const double h = d[k], j = jerk[k];
        p += h * (v + h * (a / 2 + h * j / 6));
        v += h * (a + h * j / 2);
        a += j * h;
      }
      std::size_t e = 0;
      if (position) r[e++] = p - in.dp;
      if (!free.velocity) r[e++] = v - in.vf;
      if (!free.acceleration) r[e++] = a - in.af;
    };
    const auto det = [](const double(&a)[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
             a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    for (int step = 0; step <= tolerance::kPolishSteps; ++step) {
      double r[3] = {}, m[3][3] = {};
      residual(t, r);
      for (std::size_t c = 0; c < n; ++c) {
        generated::Durations shifted = t;
        const double h = tolerance::kPolishDifference * std::max(1.0, std::abs(t[active[c]]));
        shifted[active[c]] += h;
        double rs[3] = {};
        residual(shifted, rs);
        for (std::size_t e = 0; e < n; ++e) m[e][c] = (rs[e] - r[e]) / h;
      }
      for (std::size_t e = n; e < 3; ++e) m[e][e] = 1.0;  // (padded to 3 x 3)
      const double d = det(m);
      if (!(std::abs(d) > 0.0) || !std::isfinite(d)) return false;
      double next[3];
      for (std::size_t c = 0; c < n; ++c) {  // Cramer's rule
        double mc[3][3];
        for (std::size_t e = 0; e < 3; ++e) {
          for (std::size_t f = 0; f < 3; ++f) mc[e][f] = f == c ? r[e] : m[e][f];
        }
        next[c] = std::max(0.0, t[active[c]] - det(mc) / d);
      }
      for (std::size_t c = 0; c < n; ++c) t[active[c]] = next[c];
      if (detail::validate_candidate(in, jerk, t, candidate, problem.interface, 0.0, free)) {
        return true;
      }
    }
    return false;
  }

  // Step 1 with free components (derive/src/free_step1.cpp): the family of the free set in
  // both directions; a free velocity also ends on a velocity limit (the fixed-target cases,
  // or those of a free acceleration, with vf on the limit: the direction's vMax); the lone
  // final ramp, hold and cruise (remainders replanned near the end), validated like the rest
  // (without the positions' resolution of the fixed search: with a free component their
  // other end condition is not checked, so the position must be met as by any case).
  void evaluate_free(const generated::CaseInput (&inputs)[2]) noexcept {
    const FreeComponents free = problem.free;
    const bool position = problem.interface == Interface::Position;
    const Family& family = !position           ? kVelocityFreeAFamily
                           : !free.velocity    ? kPositionFreeAFamily
                           : free.acceleration ? kPositionFreeVAFamily
                                               : kPositionFreeVFamily;
    for (int d = 0; d < 2; ++d) {
      const Direction direction = d == 0 ? Direction::Up : Direction::Down;
      for (int k = 0; k < family.count; ++k) {
        evaluate_free_case(family, k, inputs[d], direction, static_cast<std::uint8_t>(2 * k + d),
                           free);
      }
      if (!position) continue;
      if (free.velocity) {
        // On the limit exactly, and where that has no profile just inside it: a profile
        // that ends on vmax after a velocity swing far larger (vmax = 2e-3 beside vmin =
        // -215, a dip to -23 and back) misses it by the swing's rounding, which the
        // validation allows inside a phase but not at its end.
        generated::CaseInput on_limit = inputs[d];
        const FreeComponents rest{false, free.acceleration};
        const Family& fixed = free.acceleration ? kPositionFreeAFamily : kPositionStep1Family;
        const int count = free.acceleration ? fixed.count : static_cast<int>(kStep1Cases);
        const double inside = tolerance::kOnLimitInside * std::numeric_limits<double>::epsilon() *
                              std::max({std::abs(on_limit.vMax), std::abs(on_limit.vMin),
                                        std::abs(on_limit.v0), on_limit.af * on_limit.af / 2});
        for (int pass = 0; pass < 2; ++pass) {
          const std::size_t before = solution.valid_count;
          on_limit.vf = on_limit.vMax - (pass == 0 ? 0.0 : inside);
          for (int k = 0; k < count; ++k) {
            evaluate_free_case(fixed, k, on_limit, direction,
                               static_cast<std::uint8_t>(kFreeOnLimitSlot + 2 * k + d), rest);
          }
          if (solution.valid_count > before) break;
        }
      }
      for (int k = 0; k < kFinalCases - 1; ++k) {  // (ramp, hold, cruise: explicit)
        evaluate_free_case(kPositionStep1Family, kFinalRampCase + k, inputs[d], direction,
                           static_cast<std::uint8_t>(kFreeFinalSlot + 2 * k + d), free);
      }
    }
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
    // The ramp up to a negative peak -s and down (t1 = -s - a0, t3 = -s - af) needs a0 and af
    // below zero; elsewhere its durations are negative, or, with a0 or af at zero, both roots are
    // zero and UD NONE has the same profile.
    if (case_index == kNegativePeakCase && !(in.a0 < 0.0 && in.af < 0.0)) return;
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

  // `evaluates_every_case`: a moving target (every_case); a target at rest ends the search at its
  // first valid profile.
  void set_inputs(const generated::CaseInput (&both)[2], bool evaluates_every_case) noexcept {
    inputs = both;
    if (!skip_impossible) return;
    every_case = evaluates_every_case;
    for (int d = 0; d < 2; ++d) {
      const ConditionMargins margins = condition_margins(both[d]);
      admissible[d] = admissible_cases(
          both[d], margins, std::make_index_sequence<generated::kPositionStep1CaseCount>{});
      if (every_case) {
        admissible[d] &= ~generated::position_step1_impossible_cases(both[d], margins.input_margin);
      }
      if (at_rest_to_rest(both[d])) admissible[d] &= ~kFinalPieceCases;
    }
  }

  // From rest to rest elsewhere (v0 = a0 = vf = af = 0 exactly, dp != 0) no final piece is valid:
  // each keeps its acceleration of one sign (the lone ramp, empty here; the ramp pair; the ramp,
  // hold and ramp onto a limit), so its velocity does not come back to zero, or at zero (the lone
  // hold and cruise, the hold and ramp, whose ramp is empty here), so at v0 = 0 it does not move.
  static bool at_rest_to_rest(const generated::CaseInput& in) noexcept {
    return in.v0 == 0.0 && in.a0 == 0.0 && in.vf == 0.0 && in.af == 0.0 && in.dp != 0.0;
  }

  // A slot of the fixed-target search, in the direction `side` (0: Up, 1: Down; set_inputs).
  // (Inline: most slots end at their bit, without a call.)
  [[gnu::always_inline]] void evaluate(std::uint8_t slot, int side) noexcept {
    const int case_index = generated_case(slot);
    if (admissible[side] >> case_index & 1) evaluate_admitted(slot, side, case_index);
  }

  // The admitted ones of `cases` (a mask of generated case indices) in the direction `side`, in
  // ascending order, case c in slot first_slot + c - first_case: the same as evaluating their
  // slots in ascending order, without a test for each slot that is not admitted.
  void evaluate_each(std::uint32_t cases, int side, std::size_t first_case,
                     std::size_t first_slot) noexcept {
    for (std::uint32_t m = cases & admissible[side]; m != 0; m &= m - 1) {
      const int c = std::countr_zero(m);
      evaluate_admitted(static_cast<std::uint8_t>(first_slot + c - first_case), side, c);
    }
  }

  [[gnu::noinline]] void evaluate_admitted(std::uint8_t slot, int side, int case_index) noexcept {
    const generated::CaseInput& in = inputs[side];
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
      // (A cruise of phase 4 would get a Newton step on the position: refine_cruise.)
      if (every_case && info.position_checked && !(t[3] > 0.0) &&
          !detail::may_meet_position(in, info.jerk_signs, t, resolution)) {
        return;
      }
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
    if (!std::isfinite(candidate.position_error)) {
      // A hold at a small acceleration can come out negative (-0.016 for +0.013, normalized: a
      // hold at amax = 3.9e-6 beside amin = -978 before a drop to vmin, which the root puts to
      // a velocity over that acceleration): from zero, refine_hold places it. (Only in the last
      // resort: elsewhere it adds near copies of valid profiles, 3e-10 apart, and the first one
      // found for a target at rest then depends on the order of the search.)
      if (!last_resort) return;
      std::size_t negative_hold = kPhases;
      for (std::size_t k = 0; k < kPhases; ++k) {
        if (info.jerk_signs[k] != 0 || !(t[k] < 0.0)) continue;
        t[k] = 0.0;
        negative_hold = k;
      }
      if (negative_hold == kPhases) return;
      if (detail::validate_candidate(in, info.jerk_signs, t, candidate)) {
        add(candidate, slot);
      } else if (std::isfinite(candidate.position_error) &&
                 refine_hold(in, info.jerk_signs, candidate, negative_hold)) {
        add(candidate, slot);
      }
      return;
    }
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
  // the polish cannot place it. The position is linear in the hold's duration: one exact
  // Newton step on that hold (the one moving the position most per end velocity). The hold
  // moves the end velocity too, by its acceleration times the step; where that is more than
  // the validation accepts (a step of 1.5e-3 at amax = 3.1e-8 beside a target on vmin, all
  // normalized: 4.7e-11 beyond it), the last ramp and the ramp of opposite jerk before it,
  // with no hold between them, are lengthened alike, which leaves the end acceleration and
  // takes the velocity back: Newton on both, two steps at most (a sampled state 0.022 s before
  // a drop to vmin = -57 m/s, amax = 1.9e-4 beside amin = -42071, had no profile; one 0.18 s
  // before the end of a 184,416 s trajectory, with a hold at amin = -2.8e-6 beside amax =
  // 10,283, was still 1.2 times its position tolerance off after one step). Bounded: three
  // validations.
  bool refine_hold(const generated::CaseInput& in, const detail::JerkSigns& jerk,
                   detail::Candidate& candidate, std::size_t given_hold = kPhases) const noexcept {
    // The end position's and velocity's derivatives by phase k's duration: a moment more of
    // it adds its end state's velocity, acceleration and jerk, carried over the rest.
    std::array<double, kPhases> rest{};
    double after = 0.0;
    for (std::size_t k = kPhases; k-- > 0;) {
      rest[k] = after;
      after += candidate.t[k];
    }
    const auto dp = [&](std::size_t k) {
      const State& e = candidate.boundary[k + 1];
      return e.v + rest[k] * (e.a + rest[k] * jerk[k] / 2);
    };
    const auto dv = [&](std::size_t k) { return candidate.boundary[k + 1].a + rest[k] * jerk[k]; };
    // (The hold: the one moving the position most per end velocity, or `given_hold`, one of
    // zero duration so far.)
    std::size_t hold = kPhases;
    double best = 0.0;
    for (std::size_t k = 0; k < kPhases; ++k) {
      const double a = candidate.boundary[k].a;
      const bool held = candidate.t[k] > 0.0 || k == given_hold;
      if (jerk[k] != 0 || !held || a == 0.0) continue;
      if (std::abs(dp(k) / a) > best) {
        best = std::abs(dp(k) / a);
        hold = k;
      }
    }
    if (hold == kPhases || !std::isfinite(dp(hold))) return false;
    const double position_error = candidate.position_error;
    const double velocity_error = candidate.boundary[kPhases].v - in.vf;
    generated::Durations t = candidate.t;
    t[hold] -= position_error / dp(hold);
    const detail::Candidate missed = candidate;
    if (detail::validate_candidate(in, jerk, t, candidate)) return true;
    // The pair: the last ramp, and before it the nearest ramp of opposite jerk.
    std::size_t last = kPhases, first = kPhases;
    for (std::size_t k = kPhases; k-- > 0 && first == kPhases;) {
      if (!(missed.t[k] > 0.0)) continue;
      if (jerk[k] == 0) {
        if (last != kPhases) return false;  // a hold between them would change its level
      } else if (last == kPhases) {
        last = k;
      } else if (jerk[k] == -jerk[last]) {
        first = k;
      }
    }
    // (A hold given at zero duration is not among them yet: one between them would move too.)
    if (first == kPhases || (hold > first && hold < last)) return false;
    candidate = missed;
    t = missed.t;
    double p_error = position_error, v_error = velocity_error;
    for (int step = 0; step < 2; ++step) {  // (a second step where the first one's slopes moved)
      const double p_pair = dp(first) + dp(last), v_pair = dv(first) + dv(last);
      const double p_hold = dp(hold), v_hold = dv(hold);
      const double det = p_hold * v_pair - p_pair * v_hold;
      if (!std::isfinite(det) || det == 0.0) return false;
      const double step_hold = -(p_error * v_pair - p_pair * v_error) / det;
      const double step_pair = -(p_hold * v_error - p_error * v_hold) / det;
      t[hold] += step_hold;
      t[first] += step_pair;
      t[last] += step_pair;
      if (detail::validate_candidate(in, jerk, t, candidate)) return true;
      if (!std::isfinite(candidate.position_error)) return false;
      p_error = candidate.position_error;
      v_error = candidate.boundary[kPhases].v - in.vf;
    }
    return false;
  }
};

}  // namespace

namespace {

// Step 1 from a start inside the limits.
Result solve_inside(const AxisProblem& problem, AxisSolution& solution, CaseOrder* order,
                    Step1Cases cases) noexcept {
  const detail::Scale scale = detail::scale_of(problem);
  const generated::CaseInput up = detail::normalized_input(problem, scale, Direction::Up);
  const generated::CaseInput inputs[2] = {up, detail::mirrored(up)};
  solution.valid_count = 0;
  solution.cases_evaluated = 0;
  Search search{problem, scale, solution};
  search.skip_impossible = cases == Step1Cases::SkipImpossible;
  search.position_resolution = detail::position_resolution(problem, scale);
  const bool fixed_position = problem.interface == Interface::Position && !problem.free.any();
  const bool at_rest = problem.target.v == 0.0 && problem.target.a == 0.0;
  if (fixed_position) search.set_inputs(inputs, !at_rest);  // (the searches that call evaluate)
  static const CaseOrder kCold;

  if (problem.free.any()) {
    search.evaluate_free(inputs);
    if (solution.valid_count == 0) {
      search.touching = true;  // (as below: a root rounding lifted off the axis)
      search.evaluate_free(inputs);
    }
  } else if (problem.interface == Interface::Velocity) {
    search.cases_per_direction = kVelocityCases;
    for (std::uint8_t slot = 0; slot < 2 * kVelocityCases; ++slot) {
      search.evaluate_velocity(slot, inputs[slot < kVelocityCases ? 0 : 1]);
    }
  } else if (at_rest) {
    // With the target at rest the valid profile is unique: the first one ends the search,
    // tried in the previous cycle's order, the direction toward the target first.
    const CaseOrder& used = order ? *order : kCold;
    const bool up_first = problem.target.p >= problem.start.p;
    for (int pass = 0; pass < 2 && solution.valid_count == 0; ++pass) {
      for (std::uint8_t slot : used.order) {
        if ((slot < kStep1Cases) != (up_first == (pass == 0))) continue;
        search.evaluate(slot, slot < kStep1Cases ? 0 : 1);
        if (solution.valid_count > 0) break;
      }
    }
  } else {
    // Every slot is evaluated: the fixed order (the cold one, ascending) is as good as any and
    // predicts better.
    search.evaluate_each(kUdduTemplateCases, 0, 0, 0);
    search.evaluate_each(kUdduTemplateCases, 1, 0, kStep1Cases);
  }
  if (problem.interface == Interface::Position && !problem.free.any()) {
    // The explicit UDUD templates: in Step 1 only degenerate profiles, but those include
    // remainders that the UDDU parametrizations reach only at a singular point (a lone ramp,
    // where the swing of UDDU NONE is zero). Also for a target at rest: its profile is unique,
    // but near such a point a UDDU candidate within the validation's tolerance can be slower
    // (memoryless replanning of one axis: 175 of 1000 census loops fail with them, 302
    // without them for targets at rest).
    search.evaluate_each(kUdudExplicitCases, 0, kStep1Cases, kCaseSlots);
    search.evaluate_each(kUdudExplicitCases, 1, kStep1Cases, kCaseSlots + kStep1Cases);
    // The lone final ramp, hold and cruise, the ramp pair, the hold and ramp and the ramp, hold and
    // ramp: the remainders of profiles replanned inside their last phases, which the templates
    // reach only where they are ill-conditioned (see derive/).
    for (std::uint8_t k = 0; k < 2 * kFinalCases; ++k) {
      search.evaluate(kFinalRampSlot + k, k % 2);
    }
  }
  if (solution.valid_count == 0 && problem.interface == Interface::Position &&
      !problem.free.any()) {
    // On a case boundary rounding may have lifted the root off the axis: try the
    // polynomials' touching points (a second pass only where the first found nothing).
    search.touching = true;
    for (std::uint8_t slot : kCold.order) search.evaluate(slot, slot < kStep1Cases ? 0 : 1);
  }
  if (solution.valid_count == 0 && problem.interface == Interface::Position &&
      !problem.free.any()) {
    // An optimum that touches a velocity limit inside a ramp, beside a limit 10^5 times larger
    // (vmin = -2.3e-6 beside vmax = 0.27, a state sampled 1e-6 T before a synchronized
    // trajectory's end, the exact optimum 1.6e-13 of vmin beyond it): its durations are known
    // to the rounding of the whole velocity swing, and the dip they give passes the limit by
    // more than the segments reached so far round to (1.2e-12 of it). No neighbour shape ends
    // on the limit there, so that one is valid where nothing else is (a pass only where the
    // others found nothing; it also refines holds that came out negative, see try_root).
    search.touching = false;
    search.last_resort = true;
    search.candidate.beyond_by_swing = true;
    for (std::uint8_t slot : kCold.order) search.evaluate(slot, slot < kStep1Cases ? 0 : 1);
    search.candidate.beyond_by_swing = false;
  }
  // A profile whose values overflowed is no answer (never an ok with a non-finite value).
  std::size_t finite = 0;
  for (std::size_t i = 0; i < solution.valid_count; ++i) {
    if (!solution.valid[i].finite()) continue;
    if (finite != i) solution.valid[finite] = solution.valid[i];  // (no copy onto itself)
    ++finite;
  }
  solution.valid_count = finite;
  // Just off a final piece the cases may all lose the profile to cancellation: Step 2 near the
  // piece's duration (near_piece_rescue.hpp). Its profile numbers a Step-2 slot, so the case
  // order stays as it was.
  const bool rescued =
      solution.valid_count == 0 && problem.interface == Interface::Position &&
      !problem.free.any() &&
      detail::rescue_near_final_piece(problem, solution.valid[0], solution.cases_evaluated);
  if (rescued) solution.valid_count = 1;
  if (solution.valid_count == 0) return Result::ErrorNoProfile;

  std::sort(solution.valid.begin(), solution.valid.begin() + solution.valid_count,
            [](const Profile& a, const Profile& b) { return a.duration < b.duration; });
  // A target at rest has one valid profile and no inoperative durations: a slower candidate
  // that passed the validation by its tolerance would block durations the axis can take.
  if (problem.interface == Interface::Position && problem.target.v == 0.0 &&
      problem.target.a == 0.0 && !problem.free.any()) {
    solution.valid_count = 1;
  }
  solution.optimal = solution.valid[0];
  if (order && problem.interface == Interface::Position && !problem.free.any() && !rescued)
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
                   AxisSolution& direct, Step1Cases cases) noexcept {
  if (rest.target.v == 0.0 && rest.target.a == 0.0) return;
  std::size_t n = direct.valid_count;
  // An odd count: the last direct profile is a point of its own, a rigid piece (a lone final ramp
  // onto a target that accelerates, from a start that then passes vmax: no other direct profile
  // meets it), [Tn, Tn]; counted twice, so that the braked profiles follow as above (without them
  // every later duration looked reachable, and none of 0.2 to 1 s had a profile).
  if (n % 2 != 0) {
    if (n == kMaxValidProfiles) return;
    direct.valid[n] = direct.valid[n - 1];
    ++n;
  }
  AxisSolution braked;
  if (is_error(solve_inside(rest, braked, nullptr, cases))) return;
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
  const bool velocity = p.free.velocity || p.start.v == p.target.v;
  const bool acceleration =
      p.free.acceleration || p.start.a == p.target.a ||
      std::abs(p.start.a - p.target.a) < p.limits.jmax * std::numeric_limits<double>::min();
  return position && velocity && acceleration;
}

}  // namespace

Result solve_axis(const AxisProblem& given, AxisSolution& solution, CaseOrder* order,
                  Step1Cases cases) noexcept {
  solution.shapes_evaluated = 0;  // (Step 2 counts its own, in synchronize_time_solved)
  const Result valid = validate_axis_problem(given, nullptr);
  if (is_error(valid)) return valid;
  // Free components' target values are ignored: zero from here on (the scale, the inputs).
  const AxisProblem problem = detail::without_free_values(given);
  if (at_target(problem)) {
    // Zero duration. A moving start can also come back to itself by a loop (out and back
    // to the same position, velocity and acceleration): those profiles follow the zero one,
    // so the durations in between are inoperative for time synchronization.
    std::size_t loops = 0;
    solution.cases_evaluated = 0;  // (the loop search below counts its own)
    // (With the velocity interface only an acceleration moves the state.)
    // (With free components the loops are of no use: synchronization fixes them first.)
    const bool moving = !problem.free.any() &&
                        (problem.start.a != 0.0 ||
                         (problem.interface == Interface::Position && problem.start.v != 0.0));
    if (moving && !detail::start_outside_limits(problem) &&
        !is_error(solve_inside(problem, solution, nullptr, cases))) {
      for (std::size_t i = 0; i < solution.valid_count; ++i) {
        if (solution.valid[i].duration > 0.0) solution.valid[loops++] = solution.valid[i];
      }
      loops = std::min(loops, kMaxValidProfiles - 2);  // (and at most as many intervals)
      for (std::size_t i = loops; i > 0; --i) solution.valid[i] = solution.valid[i - 1];
    }
    solution.valid[0] = Profile::standing_at(problem.start);
    solution.valid_count = 1 + loops;
    solution.optimal = solution.valid[0];
    return Result::Working;
  }
  if (!detail::start_outside_limits(problem)) return solve_inside(problem, solution, order, cases);
  detail::Brake brake;
  AxisProblem rest = problem;
  if (!detail::start_beyond_limits(problem) &&
      !is_error(solve_inside(problem, solution, order, cases))) {
    // The target is met before the velocity crosses its limit, but only within a bounded set
    // of durations: a later arrival crosses the limit, so it brakes first. The braked
    // profiles follow the direct ones, so that time synchronization sees the durations in
    // between as inoperative (without them a synchronization time past the direct ones had
    // no profile of the templates: ErrorSynchronization).
    detail::compute_brake(problem, brake);
    rest.start = brake.end;
    append_braked(rest, brake, problem.start, solution, cases);
    return Result::Working;
  }

  // A start outside the limits: brake back inside, then the time-optimal profile.
  detail::compute_brake(problem, brake);
  rest.start = brake.end;
  const Result r = solve_inside(rest, solution, order, cases);
  if (is_error(r)) return r;
  for (std::size_t i = 0; i < solution.valid_count; ++i) {
    prepend_brake(brake, problem.start, solution.valid[i]);
  }
  prepend_brake(brake, problem.start, solution.optimal);
  return r;
}

}  // namespace otgen
