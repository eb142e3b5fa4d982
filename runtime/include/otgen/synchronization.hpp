// Time synchronization (docs/method.md section 2): from each axis' valid Step-1 profiles, the
// durations in which it can reach its target, the synchronization time of several axes, and
// (Step 2) each axis' profile of exactly that duration from the fixed-duration
// cases: an axis for which none of the derived ones fits gets ErrorSynchronization.)
#pragma once

#include <array>
#include <cstddef>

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

// The reachable durations of a solved axis (its valid profiles are sorted by duration).
AxisDurations reachable_durations(const AxisSolution& solution) noexcept;

// The smallest duration, at least every axis' minimum, in no axis' inoperative interval.
double synchronization_time(const AxisDurations* axes, std::size_t count) noexcept;

constexpr std::size_t kMaxSynchronizedAxes = 32;

// Time synchronization of `count` axes (<= kMaxSynchronizedAxes; disabled ones hold still):
// Step 1 per axis, the synchronization time, then per axis a valid Step-1 profile of that
// duration or a Step-2 one. Writes profiles[k] and each axis' own minimum.
Result synchronize_time(const AxisProblem* problems, const bool* enabled, std::size_t count,
                        AxisSolution* solutions, CaseOrder* orders, Profile* profiles,
                        double* min_durations, double& duration) noexcept;

// The same after Step 1: solutions[k] of every enabled axis is solve_axis' answer for
// problems[k]. (Phase synchronization falls back to this without solving Step 1 again.)
// orders (may be null) keep each axis' last Step-2 case.
Result synchronize_time_solved(const AxisProblem* problems, const bool* enabled, std::size_t count,
                               const AxisSolution* solutions, CaseOrder* orders, Profile* profiles,
                               double& duration) noexcept;

}  // namespace otgen
