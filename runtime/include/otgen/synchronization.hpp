// Time synchronization (docs/method.md section 2): from each axis' valid Step-1 profiles, the
// durations in which it can reach its target, the synchronization time of several axes, and
// (Step 2) each axis' profile of exactly that duration from the fixed-duration
// cases: an axis for which none of the derived ones fits gets ErrorSynchronization.)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "otgen/axis.hpp"

namespace otgen {

// Valid Step-1 profiles come as t_min, then pairs bounding the inoperative intervals in
// which the axis cannot reach its target (only with a non-zero target velocity or
// acceleration): durations T1 < T2 < T3 block the open interval (T2, T3). An even count
// means the first reachable range is the point T1 (a moving start that is its own target:
// zero, then its loops; start and target cruising on a velocity limit): (T1, T2) is
// blocked, then (T3, T4) and so on.
constexpr std::size_t kMaxInoperativeIntervals = (kMaxValidProfiles - 1) / 2;

struct Interval {
  double begin = 0.0, end = 0.0;  // open: begin and end themselves are reachable
};

struct AxisDurations {
  double t_min = 0.0;
  std::size_t interval_count = 0;
  std::array<Interval, kMaxInoperativeIntervals> inoperative{};
};

// What is requested of a multi-axis trajectory (InputParameter::synchronization) and what it
// got (Trajectory::synchronization_applied): one enum for both. Time: all axes end together
// (Step 1-2). TimeIfNecessary: only the axes whose target velocity or acceleration is
// non-zero are time-synchronized (they must arrive together with the rest: they end with the
// slowest axis); axes whose target is at rest keep their own time-optimal profiles. Phase:
// homothetic (a straight line in the space of the axes) when Kröger's Conditions 1-3 hold,
// else time synchronization. StraightLine: the straight line whenever the states are
// collinear (Condition 1), at the limits every axis keeps, possibly slower than time
// synchronization; else time synchronization. None: each axis on its own.
// As applied: None, Time, Phase or StraightLine (never TimeIfNecessary).
enum class Synchronization : std::uint8_t { None, Time, TimeIfNecessary, Phase, StraightLine };

// "none", "time", "time_if_necessary", "phase", "straight_line".
const char* synchronization_name(Synchronization s) noexcept;

// The reachable durations of a solved axis (its valid profiles are sorted by duration).
AxisDurations reachable_durations(const AxisSolution& solution) noexcept;

// What the synchronized duration must meet besides every axis' reachable durations.
struct DurationRequest {
  double minimum = 0.0;  // the duration is at least this (InputParameter::minimum_duration)
  double step = 0.0;     // > 0: the duration is a multiple of it (the control cycle)
  // The synchronization time itself or an error: no lengthening where an axis' Step 2 finds
  // no profile of it (see synchronize_time_solved). Interception aims the targets at the
  // duration, so a longer one would miss them.
  bool exact = false;
  // Seconds by which an axis that has no profile of the slowest axis' minimum may arrive early
  // beyond what the durations resolve (Generator::update sets it when it plans a trajectory it
  // was following anew from a measured state: kReplanArrivalCycles of its cycle).
  double arrival_slack = 0.0;
};

// The smallest duration, at least every axis' minimum and request.minimum, a multiple of
// request.step when that is positive, in no axis' inoperative interval. A multiple that falls
// into an interval is replaced by the first multiple at or after the interval's end.
// Bounded: one pass over the intervals per interval passed.
double synchronization_time(std::span<const AxisDurations> axes,
                            const DurationRequest& request = {}) noexcept;

constexpr std::size_t kMaxSynchronizedAxes = 32;

// The axes of a synchronization, one entry per axis in every span (the axis count is
// problems.size(), at most kMaxSynchronizedAxes; spans of other sizes are ErrorInvalidInput).
struct SynchronizationAxes {
  std::span<const AxisProblem> problems;
  std::span<const bool> enabled;      // a disabled axis holds still
  std::span<AxisSolution> solutions;  // scratch: each enabled axis' Step 1 (solve_axis)
  std::span<CaseOrder> orders;        // empty: the cold case order; else kept per axis
  std::span<Profile> profiles;        // out: each axis' profile
  std::span<double> min_durations;    // out: each axis' own minimum (0 when disabled)
  bool consistent() const noexcept {
    const std::size_t n = problems.size();
    return n <= kMaxSynchronizedAxes && enabled.size() == n && solutions.size() == n &&
           (orders.empty() || orders.size() == n) && profiles.size() == n &&
           min_durations.size() == n;
  }
};

// Time synchronization (disabled axes hold still): Step 1 per axis, the synchronization time
// (with `request`), then per axis a valid Step-1 profile of that duration or a Step-2 one.
// Writes the profiles, each axis' own minimum and the common duration. Where an axis' Step 2
// finds no profile of the synchronization time although no inoperative interval holds it (the
// shapes' polynomials lose it to cancellation: a remainder whose minimum has phases of 1e-5 of
// its long ramp), the duration is lengthened by kSynchronizationRetryFirst relative, then four
// times as much, at most kSynchronizationRetries times (1e-9 to 4.1e-6 relative), each outside
// every axis' inoperative intervals; with request.step the next multiples are tried instead.
// Where the axis still has none, the synchronization moves on to its next valid Step-1 profile
// (and the first duration from there outside every inoperative interval), at most
// kSynchronizationJumps times. Unless request.exact. The duration written is the one every
// profile lasts, but where the slowest axis' minimum lies inside another axis' inoperative
// interval and that axis has no profile of it: a shorter valid profile of that axis whose end
// state, continued with its final acceleration until the minimum, is still on its (moving)
// target as the validation judges a final state, is taken as it is, and the axis arrives
// early (a remainder replanned near the end, whose minima are rounded apart).
Result synchronize_time(const SynchronizationAxes& axes, const DurationRequest& request,
                        double& duration) noexcept;

// The same after Step 1: solutions[k] of every enabled axis is solve_axis' answer for
// problems[k] (min_durations are not written). Phase synchronization falls back to this
// without solving Step 1 again. The orders keep each axis' last Step-2 case.
Result synchronize_time_solved(const SynchronizationAxes& axes, const DurationRequest& request,
                               double& duration) noexcept;

// Synchronization of an axis with free target components (AxisProblem::free): the
// fixed-duration cases need a full target, so the free components are fixed first and the
// axis is synchronized as a fixed-target axis (its profiles then end at the constrained
// components exactly, within the limits, as every synchronized profile does). Attempt 0 fixes
// them to the values the axis' own time-optimal profile `optimum` ends with (Step 1 of
// `problem`): its minimum is then the free optimum. Attempt 1 fixes them to zero. Either is
// projected onto the targets validate_axis_problem accepts (a free acceleration shrunk, or a
// free velocity moved, until the velocity can be kept inside its limits from there). A problem
// without free components is copied as it is. kFreeAttempts: what Generator tries, in order,
// until the synchronization succeeds.
inline constexpr int kFreeAttempts = 2;
Result fix_free_components(const AxisProblem& problem, const Profile& optimum, int attempt,
                           AxisProblem& fixed) noexcept;

}  // namespace otgen
