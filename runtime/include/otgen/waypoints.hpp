// Waypoint sequences (Beul & Behnke 2017, Fig. 7): the axes fly through waypoints one after
// another, each leg time-optimal (synchronized as the input asks) from the state in which the
// previous waypoint was met, and end at the input's target. A waypoint is a full state per
// axis, fixed (passed with its velocity and acceleration) or moving (TargetMotion::Moving: its
// state at the time of the calculation, moving on with constant acceleration; each leg meets
// it at the earliest time it can). The result is one trajectory, sampled across all legs.
// Any component of a waypoint may be free (Waypoint::free: passed at any velocity, say); a
// fixed waypoint's free components are fixed where the axis' own optimum ends, kept where the
// next leg can start inside the limits (detail::fix_waypoint_components); a moving waypoint
// (but the last target) with a free component is ErrorInvalidInput.
// Nothing here allocates; the number of legs is bounded by the template argument.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>

#include "otgen/otgen.hpp"

namespace otgen {

template <std::size_t DOFs>
struct Waypoint {
  static constexpr std::size_t kCapacity = AxisCount<DOFs>::capacity;
  std::array<State, kCapacity> state{};
  std::array<TargetMotion, kCapacity> motion = filled(TargetMotion::Fixed);
  std::array<FreeComponents, kCapacity> free{};  // e.g. passed at any velocity

 private:
  static constexpr std::array<TargetMotion, kCapacity> filled(TargetMotion m) {
    std::array<TargetMotion, kCapacity> a{};
    a.fill(m);
    return a;
  }
};

namespace detail {

// A fixed waypoint's free components fixed so that the next leg can start inside the limits
// (a free optimum may end beyond the velocity envelope, which the next leg could only brake
// from, over the limit). Left free where no attempt is accepted.
inline void fix_waypoint_components(const State& start, const Limits& limits, Interface interface,
                                    State& target, FreeComponents& free) noexcept {
  const AxisProblem problem{start, target, limits, interface, free};
  AxisSolution solution;
  if (is_error(solve_axis(problem, solution))) return;
  // fix_free_components' attempts in order (the optimum's end values, then zero), each moved
  // into the forward envelope, v + a |a| / (2 jmax) within the velocity limits, so that the
  // next leg need not overshoot; the first the input check accepts from the start.
  for (int attempt = 0; attempt < kFreeAttempts; ++attempt) {
    AxisProblem fixed;
    if (is_error(fix_free_components(problem, solution.optimal, attempt, fixed))) continue;
    State& t = fixed.target;
    if (interface == Interface::Position) {
      const double overshoot = t.a * std::fabs(t.a) / (2 * limits.jmax);
      if (free.velocity) {
        t.v = std::clamp(t.v, limits.vmin - std::min(overshoot, 0.0),
                         limits.vmax - std::max(overshoot, 0.0));
      }
      if (free.acceleration) {
        const double up = std::sqrt(2 * limits.jmax * std::max(limits.vmax - t.v, 0.0));
        const double down = std::sqrt(2 * limits.jmax * std::max(t.v - limits.vmin, 0.0));
        t.a = std::clamp(t.a, -down, up);
      }
    }
    const char* message = nullptr;
    if (is_error(validate_axis_problem(fixed, &message))) continue;
    target = t;
    free = {};
    return;
  }
}

}  // namespace detail

template <std::size_t DOFs, std::size_t MaxLegs = 8>
class WaypointTrajectory {
 public:
  static constexpr std::size_t kCapacity = AxisCount<DOFs>::capacity;
  static constexpr std::size_t kMaxLegs = MaxLegs;
  std::size_t leg_count() const noexcept { return legs_; }
  std::size_t size() const noexcept { return axes_; }
  // Axis k's profile of leg i: from waypoint i - 1 (the start for i = 0) to waypoint i (the
  // target for the last leg), and when it begins (from the calculation).
  const Profile& profile(std::size_t leg, std::size_t k) const noexcept { return profile_[leg][k]; }
  double leg_begin(std::size_t leg, std::size_t k) const noexcept { return begin_[leg][k]; }
  // When the last axis ends its last leg.
  double duration() const noexcept {
    double end = 0.0;
    for (std::size_t k = 0; k < axes_ && legs_ > 0; ++k) {
      end = std::max(end, begin_[legs_ - 1][k] + profile_[legs_ - 1][k].duration);
    }
    return end;
  }
  // States of all axes at `time`: each in the leg that time falls in for it (after its last
  // leg it continues with its final motion).
  void at_time(double time, std::array<State, kCapacity>& states) const noexcept {
    for (std::size_t k = 0; k < axes_; ++k) states[k] = at_time(k, time);
  }
  // Axis k's state (and jerk) at `time`.
  State at_time(std::size_t k, double time, double* jerk = nullptr) const noexcept {
    if (legs_ == 0) return {};
    std::size_t i = 0;
    while (i + 1 < legs_ && time >= begin_[i + 1][k]) ++i;
    return profile_[i][k].at_time(time - begin_[i][k], jerk);
  }

 private:
  template <std::size_t D, std::size_t M>
  friend Result calculate_waypoints(Generator<D>&, const InputParameter<D>&,
                                    std::type_identity_t<std::span<const Waypoint<D>>>,
                                    WaypointTrajectory<D, M>&, InputParameter<D>&,
                                    Trajectory<D>&) noexcept;
  std::array<std::array<Profile, kCapacity>, MaxLegs> profile_{};
  std::array<std::array<double, kCapacity>, MaxLegs> begin_{};
  std::size_t legs_ = 0;
  std::size_t axes_ = 0;
};

// Plans from input.current through `waypoints` to input.target (with input.target_motion),
// every leg with the input's limits, interfaces and synchronization. Synchronized legs begin
// together, when the previous leg ends (an axis that the synchronization left out and that
// arrived earlier moves on with its final motion until then); with Synchronization::None each
// axis flies its own chain, every leg beginning when it met its previous waypoint. Moving
// waypoints and a moving target are predicted to the leg's begin. `scratch` and `leg` are
// caller-provided (large for kDynamicDOFs). A leg's error is returned as it is;
// ErrorInvalidInput when the waypoints need more than MaxLegs legs.
template <std::size_t DOFs, std::size_t MaxLegs>
Result calculate_waypoints(Generator<DOFs>& generator, const InputParameter<DOFs>& input,
                           std::type_identity_t<std::span<const Waypoint<DOFs>>> waypoints,
                           WaypointTrajectory<DOFs, MaxLegs>& out, InputParameter<DOFs>& scratch,
                           Trajectory<DOFs>& leg) noexcept {
  out.legs_ = 0;
  out.axes_ = 0;
  const std::size_t n = input.size();
  if (waypoints.size() + 1 > MaxLegs || n > InputParameter<DOFs>::kCapacity) {
    return Result::ErrorInvalidInput;
  }
  const bool independent = input.synchronization == Synchronization::None;
  // Independent axes: one chain per enabled axis (the others held); else one for all.
  const std::size_t chains = independent ? n : 1;
  Result r = Result::Working;
  for (std::size_t chain = 0; chain < chains; ++chain) {
    scratch = input;
    if (independent) {
      for (std::size_t k = 0; k < n; ++k) scratch.enabled[k] = input.enabled[k] && k == chain;
    }
    double begin = 0.0;
    for (std::size_t i = 0; i <= waypoints.size(); ++i) {
      const bool last = i == waypoints.size();
      for (std::size_t k = 0; k < n; ++k) {
        const State& goal = last ? input.target[k] : waypoints[i].state[k];
        scratch.target_motion[k] = last ? input.target_motion[k] : waypoints[i].motion[k];
        scratch.free[k] = last ? input.free[k] : waypoints[i].free[k];
        // A moving waypoint is given at the calculation: where it is when this leg begins.
        scratch.target[k] =
            scratch.target_motion[k] == TargetMotion::Moving ? target_state_at(goal, begin) : goal;
        const bool planned = scratch.enabled[k] && (!independent || k == chain);
        // A moving waypoint's free components could end beyond the envelope the next leg
        // starts in, and cannot be fixed in its frame: refused.
        if (!last && planned && scratch.free[k].any() &&
            scratch.target_motion[k] == TargetMotion::Moving) {
          return Result::ErrorInvalidInput;
        }
        if (!last && planned && scratch.free[k].any() &&
            scratch.target_motion[k] == TargetMotion::Fixed) {
          detail::fix_waypoint_components(scratch.current[k], scratch.limits[k],
                                          scratch.interface[k], scratch.target[k], scratch.free[k]);
        }
      }
      r = generator.calculate(scratch, leg);
      if (is_error(r)) return r;
      for (std::size_t k = 0; k < n; ++k) {
        if (independent && k != chain) continue;
        out.profile_[i][k] = leg.profile(k);
        out.begin_[i][k] = begin;
      }
      const double end = independent ? leg.profile(chain).duration : leg.duration();
      leg.at_time(end, scratch.current);
      begin += end;
    }
  }
  out.legs_ = waypoints.size() + 1;
  out.axes_ = n;
  return r;
}

}  // namespace otgen
