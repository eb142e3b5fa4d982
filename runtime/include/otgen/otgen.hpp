// The public multi-axis API, in the shape users of online trajectory generators (Ruckig) know:
// input parameters, a trajectory that can be sampled and queried at any time, output
// parameters for the control loop, and result codes (no exceptions). Nothing here allocates.
//
// Independent axes (Synchronization::None, or one active axis) with the position or the
// velocity interface chosen per axis; time synchronization through the fixed-duration
// (Step 2) cases of both interfaces, of all axes or only those that need it
// (TimeIfNecessary), with axes left out one by one (InputParameter::synchronized); phase
// synchronization (homothetic, Kröger 2011: a straight line, time-optimal, or time
// synchronization as fallback) and the straight line at limits every axis keeps (Kröger's
// Sec. VI), see phase_synchronization.hpp. A minimum duration and durations rounded up to a
// multiple of the control cycle (DurationDiscretization::Discrete, blocked intervals
// respected). Trajectory::synchronization_applied() says which synchronization the trajectory
// got, phase_fallback() which condition made a requested phase synchronization fall back to
// time synchronization; position_extrema() and first_time_at_position() answer where each
// axis goes, calculation_duration() how long the calculation took.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "otgen/axis.hpp"
#include "otgen/followed_remainder.hpp"
#include "otgen/interception.hpp"
#include "otgen/phase_synchronization.hpp"
#include "otgen/synchronization.hpp"
#include "otgen/target_motion.hpp"
#include "otgen/trajectory_queries.hpp"
#include "otgen/types.hpp"

namespace otgen {

// Continuous: the trajectory takes the time it needs. Discrete: the synchronized duration is
// rounded up to a multiple of the control cycle (Generator's cycle time), to the first
// multiple at which every synchronized axis can arrive (none in an axis' blocked interval).
enum class DurationDiscretization : std::uint8_t { Continuous, Discrete };

// The number of axes is a template argument (compile time), or kDynamicDOFs: then it is
// chosen at run time (InputParameter's constructor), up to kMaxSynchronizedAxes, with the
// storage of that many axes (still no heap).
inline constexpr std::size_t kDynamicDOFs = 0;

template <std::size_t DOFs>
struct AxisCount {
  static constexpr std::size_t capacity = DOFs;
  constexpr std::size_t size() const noexcept { return DOFs; }
};

template <>
struct AxisCount<kDynamicDOFs> {
  static constexpr std::size_t capacity = kMaxSynchronizedAxes;
  std::size_t count = 0;
  constexpr std::size_t size() const noexcept { return count; }
};

template <std::size_t DOFs>
struct InputParameter : AxisCount<DOFs> {
  static constexpr std::size_t kCapacity = AxisCount<DOFs>::capacity;
  InputParameter() = default;
  // Run-time axis count (DOFs == kDynamicDOFs); more than kMaxSynchronizedAxes makes
  // calculate() answer ErrorInvalidInput.
  explicit InputParameter(std::size_t dofs) noexcept {
    static_assert(DOFs == kDynamicDOFs, "the axis count is fixed at compile time");
    this->count = dofs;
  }

  std::array<State, kCapacity> current{};
  std::array<State, kCapacity> target{};
  // Unset (NaN) by default: every enabled axis must be given its limits (a velocity axis
  // needs no vmax and vmin), otherwise ErrorMissingLimit.
  std::array<Limits, kCapacity> limits{};
  std::array<bool, kCapacity> enabled = filled(true);  // Kröger's selection vector
  Synchronization synchronization = Synchronization::Time;
  // false: the axis is left out of the synchronization and takes its own time-optimal
  // profile (Ruckig's per-DoF Synchronization::None). The synchronized axes still end no
  // earlier than it.
  std::array<bool, kCapacity> synchronized = filled(true);
  std::array<Interface, kCapacity> interface = filled_with(Interface::Position);  // per axis
  // Per axis: Fixed, the target as given; or Moving, `target` is the state now of a target
  // that moves on with constant acceleration target.a, and the axes meet it at the earliest
  // time they can (target_motion.hpp). Re-predict it every cycle by giving its new state.
  std::array<TargetMotion, kCapacity> target_motion = filled_with(TargetMotion::Fixed);
  // Target components left open, per axis (default: none; see FreeComponents). Synchronized
  // axes fix them first (fix_free_components in synchronization.hpp).
  std::array<FreeComponents, kCapacity> free{};
  // The synchronized axes take at least this long (seconds; 0: no minimum). With
  // Synchronization::None, or no synchronized axis, each axis does on its own.
  double minimum_duration = 0.0;
  // Discrete: the duration a multiple of the cycle time (synchronized axes, or each axis on
  // its own as for minimum_duration).
  DurationDiscretization duration_discretization = DurationDiscretization::Continuous;

 private:
  static constexpr std::array<bool, kCapacity> filled(bool value) { return filled_with(value); }
  template <typename T>
  static constexpr std::array<T, kCapacity> filled_with(T value) {
    std::array<T, kCapacity> a{};
    a.fill(value);
    return a;
  }
};

template <std::size_t DOFs>
class Trajectory {
 public:
  static constexpr std::size_t kCapacity = AxisCount<DOFs>::capacity;
  std::size_t size() const noexcept { return size_; }  // the axes of the last calculation
  double duration() const noexcept { return duration_; }
  const Profile& profile(std::size_t dof) const noexcept { return profiles_[dof]; }
  // Each axis' own minimum duration (Step 1).
  const std::array<double, kCapacity>& independent_min_durations() const noexcept {
    return min_durations_;
  }
  // The synchronization applied: None, Time, Phase or StraightLine; Time also when a
  // requested phase synchronization fell back (see phase_fallback()), and for
  // TimeIfNecessary when some axis was synchronized (None when no axis needed it). With at
  // most one enabled axis the requested synchronization holds trivially.
  Synchronization synchronization_applied() const noexcept { return sync_applied_; }
  // With Synchronization::Phase or StraightLine: None when applied, otherwise the condition
  // that failed (Collinearity, ScaledLimits, Duration: also when the phase-synchronized
  // duration misses minimum_duration or the cycle multiple) or Unsupported (position and
  // velocity axes together, or a start outside the limits); the trajectory is then
  // time-synchronized.
  PhaseFallback phase_fallback() const noexcept { return phase_fallback_; }
  // States of all axes at `time` (an axis that has arrived holds its final motion).
  void at_time(double time, std::array<State, kCapacity>& states) const noexcept {
    for (std::size_t k = 0; k < size_; ++k) states[k] = profiles_[k].at_time(time);
  }
  // Axis `dof`'s smallest and largest position over [0, duration()] and when it first has them.
  PositionExtrema position_extrema(std::size_t dof) const noexcept {
    return otgen::position_extrema(profiles_[dof], duration_);
  }
  // The first time in [after, duration()] at which axis `dof` is at `position`, if it is.
  std::optional<double> first_time_at_position(std::size_t dof, double position,
                                               double after = 0.0) const noexcept {
    return otgen::first_time_at_position(profiles_[dof], position, after, duration_);
  }
  // How long the calculation of this trajectory took, in microseconds (steady_clock).
  double calculation_duration() const noexcept { return calculation_duration_; }

 private:
  template <std::size_t>
  friend class Generator;
  std::array<Profile, kCapacity> profiles_{};
  std::array<double, kCapacity> min_durations_{};
  std::size_t size_ = AxisCount<DOFs>::capacity == DOFs ? DOFs : 0;
  double duration_ = 0.0;
  double calculation_duration_ = 0.0;
  Synchronization sync_applied_ = Synchronization::None;
  PhaseFallback phase_fallback_ = PhaseFallback::None;
};

template <std::size_t DOFs>
struct OutputParameter {
  std::array<State, AxisCount<DOFs>::capacity> new_state{};  // one cycle ahead: the command
  Trajectory<DOFs> trajectory;
  double time = 0.0;                  // of new_state along the trajectory, from its calculation
  bool new_calculation = false;       // this update planned anew (its input had changed)
  double calculation_duration = 0.0;  // microseconds this update spent planning (0: followed)
  // Feeds the commanded state back as the next cycle's current state (the trajectory is
  // followed, as it is when the input is left unchanged).
  void pass_to_input(InputParameter<DOFs>& input) const noexcept {
    for (std::size_t k = 0; k < trajectory.size(); ++k) input.current[k] = new_state[k];
  }
};

// Every field but the current states the same, bit for bit, in two inputs of as many axes.
template <std::size_t DOFs>
bool same_request(const InputParameter<DOFs>& a, const InputParameter<DOFs>& b) noexcept {
  if (a.size() != b.size() || a.synchronization != b.synchronization ||
      a.minimum_duration != b.minimum_duration ||
      a.duration_discretization != b.duration_discretization) {
    return false;
  }
  const auto same_state = [](const State& x, const State& y) {
    return x.p == y.p && x.v == y.v && x.a == y.a;
  };
  // Unset limits (NaN) compare as equal to themselves.
  const auto same_limit = [](double x, double y) {
    return x == y || (std::isnan(x) && std::isnan(y));
  };
  for (std::size_t k = 0; k < a.size() && k < InputParameter<DOFs>::kCapacity; ++k) {
    const Limits& x = a.limits[k];
    const Limits& y = b.limits[k];
    if (!same_state(a.target[k], b.target[k]) || a.enabled[k] != b.enabled[k] ||
        a.synchronized[k] != b.synchronized[k] || a.interface[k] != b.interface[k] ||
        a.target_motion[k] != b.target_motion[k] || a.free[k].velocity != b.free[k].velocity ||
        a.free[k].acceleration != b.free[k].acceleration || !same_limit(x.vmax, y.vmax) ||
        !same_limit(x.vmin, y.vmin) || !same_limit(x.amax, y.amax) || !same_limit(x.amin, y.amin) ||
        !same_limit(x.jmax, y.jmax)) {
      return false;
    }
  }
  return true;
}

// The current states of the first `count` axes the same, bit for bit.
template <std::size_t N>
bool same_states(const std::array<State, N>& a, const std::array<State, N>& b,
                 std::size_t count) noexcept {
  for (std::size_t k = 0; k < count && k < N; ++k) {
    if (a[k].p != b[k].p || a[k].v != b[k].v || a[k].a != b[k].a) return false;
  }
  return true;
}

// Two inputs that plan the same trajectory: every field of every axis, bit for bit.
template <std::size_t DOFs>
bool same_input(const InputParameter<DOFs>& a, const InputParameter<DOFs>& b) noexcept {
  return same_request(a, b) && same_states(a.current, b.current, a.size());
}

template <std::size_t DOFs>
class Generator {
  static constexpr std::size_t kCapacity = AxisCount<DOFs>::capacity;

 public:
  explicit Generator(double cycle_time) noexcept : cycle_time_(cycle_time) {}
  double cycle_time() const noexcept { return cycle_time_; }

  // Plans from input.current to input.target. Every profile of an ok trajectory is finite.
  // The trajectory records how long this took (calculation_duration, steady_clock).
  Result calculate(const InputParameter<DOFs>& input, Trajectory<DOFs>& trajectory) noexcept {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point begin = Clock::now();
    Result r = plan(input, trajectory);
    // Never a wrong ok: every profile finite and starting from its axis' current state (a
    // profile built in another frame that kept that frame's start would command a jump).
    for (std::size_t k = 0; !is_error(r) && k < trajectory.size(); ++k) {
      const Profile& p = trajectory.profiles_[k];
      const State& s = input.current[k];
      if (!p.finite() || p.start.p != s.p || p.start.v != s.v || p.start.a != s.a) {
        r = Result::ErrorNoProfile;
      }
    }
    trajectory.calculation_duration_ =
        std::chrono::duration<double, std::micro>(Clock::now() - begin).count();
    return r;
  }

  // One control cycle: the state one cycle ahead, in output.new_state. The trajectory in
  // `output` is followed (time advances by a cycle, nothing is planned) when the input has
  // not changed since the last update: either left as it was, or with its current state
  // replaced by the state that update commanded (output.pass_to_input, or new_state copied
  // into input.current). Any other input (a measured state, a new target, other limits or
  // options) is planned anew from input.current. Pass the same `output` every cycle.
  // Finished once the trajectory ends within this cycle.
  Result update(const InputParameter<DOFs>& input, OutputParameter<DOFs>& output) noexcept {
    const std::size_t n = std::min(input.size(), kCapacity);
    output.new_calculation =
        !following_ || &output != last_output_ || !same_request(input, last_) ||
        !(same_states(input.current, last_.current, n) || same_states(input.current, given_, n));
    output.calculation_duration = 0.0;
    if (output.new_calculation) {
      // A trajectory being followed, planned anew from another current state (a measured
      // one): its axes may arrive early by kReplanArrivalCycles of a cycle where they cannot
      // meet the slowest axis' remainder exactly (arrival_slack_).
      const bool replanned = following_ && &output == last_output_ && same_request(input, last_);
      arrival_slack_ = replanned ? kReplanArrivalCycles * cycle_time_ : 0.0;
      following_ = false;
      // (The followed trajectory, for keep_followed: where it stood and what it would take.)
      const double followed_time = output.time;
      const double followed_left = output.trajectory.duration() - followed_time;
      if (replanned) {
        for (std::size_t k = 0; k < output.trajectory.size(); ++k) {
          followed_[k] = output.trajectory.profiles_[k];
          commanded_[k] = last_.current[k];
        }
      }
      const Result r = calculate(input, output.trajectory);
      arrival_slack_ = 0.0;
      if (replanned && !is_error(r) && followed_left > 0.0 &&
          output.trajectory.duration() > followed_left + cycle_time_) {
        keep_followed(input, output.trajectory, followed_time);
      }
      output.calculation_duration = output.trajectory.calculation_duration();
      if (is_error(r)) return r;
      cycles_ = 0;
      last_ = input;
      last_output_ = &output;
      following_ = true;
    }
    // Time as a count of cycles, not a sum: a duration of whole cycles (Discrete) ends
    // exactly on its last cycle.
    ++cycles_;
    output.time = static_cast<double>(cycles_) * cycle_time_;
    output.trajectory.at_time(output.time, output.new_state);
    for (std::size_t k = 0; k < output.trajectory.size(); ++k) {
      given_[k] = input.current[k];
      last_.current[k] = output.new_state[k];
    }
    return output.time >= output.trajectory.duration() ? Result::Finished : Result::Working;
  }

 private:
  // A plan from a measured state that finishes more than a cycle after the trajectory it
  // replans would have: where every axis' remainder of that trajectory, continued from the
  // measured state, still ends on its target as the validation judges (followed_remainder.hpp),
  // those remainders take its place. (Fixed targets without free components, every axis
  // enabled; the plan's own minima are kept, capped at the remainders'.) Bounded: a validation
  // per axis.
  void keep_followed(const InputParameter<DOFs>& input, Trajectory<DOFs>& trajectory,
                     double time) noexcept {
    const std::size_t n = trajectory.size();
    double duration = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!input.enabled[k] || input.target_motion[k] == TargetMotion::Moving ||
          input.free[k].any()) {
        return;
      }
      AxisProblem problem{input.current[k], input.target[k], input.limits[k], input.interface[k],
                          input.free[k]};
      Profile remainder;
      if (is_error(complete_limits(problem)) ||
          !followed_remainder(problem, commanded_[k], followed_[k], time, remainder)) {
        return;
      }
      followed_[k] = remainder;
      duration = std::max(duration, remainder.duration);
    }
    for (std::size_t k = 0; k < n; ++k) {
      trajectory.profiles_[k] = followed_[k];
      trajectory.min_durations_[k] = std::min(trajectory.min_durations_[k], followed_[k].duration);
    }
    trajectory.duration_ = duration;
  }

  // The limits each interface needs: all five for a position axis; a velocity axis is not
  // constrained by vmax and vmin, so unset ones get the widest values the arithmetic takes.
  static Result complete_limits(AxisProblem& problem) noexcept {
    Limits& l = problem.limits;
    if (std::isnan(l.amax) || std::isnan(l.amin) || std::isnan(l.jmax)) {
      return Result::ErrorMissingLimit;
    }
    if (problem.interface == Interface::Velocity) {
      if (std::isnan(l.vmax)) l.vmax = kMaxMagnitude;
      if (std::isnan(l.vmin)) l.vmin = -kMaxMagnitude;
    } else if (std::isnan(l.vmax) || std::isnan(l.vmin)) {
      return Result::ErrorMissingLimit;
    }
    return Result::Working;
  }

  // Whether a duration meets the request (phase synchronization does not take one): at
  // least the minimum, and k * step as synchronization_time computes its multiples.
  static bool meets(double duration, const DurationRequest& request) noexcept {
    return duration >= request.minimum &&
           (request.step <= 0.0 || duration == std::round(duration / request.step) * request.step);
  }

  // Whether axis k is time- or phase-synchronized with the others (a moving target is never
  // at rest: TimeIfNecessary synchronizes it).
  static bool is_synchronized(const InputParameter<DOFs>& input, std::size_t k,
                              const bool* moving) noexcept {
    const Synchronization sync = input.synchronization;
    const bool target_at_rest = !(moving && moving[k]) && input.target[k].v == 0.0 &&
                                input.target[k].a == 0.0 && !input.free[k].any();
    return sync != Synchronization::None && input.synchronized[k] &&
           !(sync == Synchronization::TimeIfNecessary && target_at_rest);
  }

  Result plan(const InputParameter<DOFs>& input, Trajectory<DOFs>& trajectory) noexcept {
    for (std::size_t k = 0; k < input.size() && k < kCapacity; ++k) {
      if (input.enabled[k] && input.target_motion[k] == TargetMotion::Moving) {
        return plan_interception(input, trajectory);
      }
    }
    return plan_fixed(input, trajectory);
  }

  // Moving targets: planned in each one's frame (target_motion.hpp), the motion added back;
  // where an accelerating target's relaxed frame breaks the absolute velocity limits, the
  // earliest T is searched (interception.hpp).
  Result plan_interception(const InputParameter<DOFs>& input,
                           Trajectory<DOFs>& trajectory) noexcept {
    const std::size_t n = input.size();
    if (n > kCapacity) return Result::ErrorInvalidInput;
    relative_ = input;
    std::array<bool, kCapacity> moving{};
    std::array<bool, kCapacity> relaxed{};
    std::array<TimeWindow, kCapacity> windows{};
    std::array<AxisProblem, kCapacity> absolute{};
    bool any_relaxed = false;
    for (std::size_t k = 0; k < n; ++k) {
      absolute[k] = {input.current[k], input.target[k], input.limits[k], input.interface[k],
                     input.free[k]};
      if (!input.enabled[k]) continue;
      Result r = complete_limits(absolute[k]);
      if (is_error(r)) return r;
      if (input.target_motion[k] != TargetMotion::Moving) continue;
      r = check_target_motion(absolute[k], windows[k]);
      if (is_error(r)) return r;
      const RelativeProblem rel = relative_problem(absolute[k], windows[k]);
      relative_.current[k] = rel.problem.start;
      relative_.target[k] = rel.problem.target;
      relative_.limits[k] = rel.problem.limits;
      relative_.target_motion[k] = TargetMotion::Fixed;
      moving[k] = true;
      relaxed[k] = !rel.exact;
      any_relaxed = any_relaxed || relaxed[k];
    }
    const Result r = plan_fixed(relative_, trajectory, moving.data());
    if (!is_error(r)) {
      for (std::size_t k = 0; k < n; ++k) {
        if (moving[k])
          add_target_motion(trajectory.profiles_[k], input.current[k], input.target[k]);
      }
    }
    // An error is returned as it is: the other axes' profiles may not be planned, so no
    // search may pass them on as ok.
    if (!any_relaxed || is_error(r)) return r;
    // A relaxed axis whose trajectory keeps the absolute velocity limits met its target at
    // the earliest time (a lower bound that is feasible); otherwise search from that bound.
    std::array<bool, kCapacity> search{};
    bool search_synchronized = false;
    for (std::size_t k = 0; k < n; ++k) {
      search[k] = relaxed[k] && !keeps_velocity_limits(trajectory.profiles_[k], absolute[k].limits);
      search_synchronized =
          search_synchronized || (search[k] && is_synchronized(input, k, moving.data()));
    }
    return search_interception(input, absolute, moving, windows, search, search_synchronized,
                               trajectory.duration_, trajectory);
  }

  // The axes `search` marks found no interception in the relaxed frame: each free one is
  // searched alone, then the synchronized ones together (all of them when one of them is
  // marked), from the relaxed plan's durations as lower bounds.
  Result search_interception(const InputParameter<DOFs>& input,
                             const std::array<AxisProblem, kCapacity>& absolute,
                             const std::array<bool, kCapacity>& moving,
                             const std::array<TimeWindow, kCapacity>& windows,
                             const std::array<bool, kCapacity>& search, bool search_synchronized,
                             double relaxed_duration, Trajectory<DOFs>& trajectory) noexcept {
    const std::size_t n = input.size();
    const bool discrete = input.duration_discretization == DurationDiscretization::Discrete;
    const double step = discrete ? cycle_time_ : 0.0;
    double free_longest = 0.0;
    std::array<bool, kCapacity> group{};
    double group_end = std::numeric_limits<double>::infinity();
    std::size_t group_count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!input.enabled[k]) continue;
      Profile& p = trajectory.profiles_[k];
      if (is_synchronized(input, k, moving.data())) {
        group[k] = true;
        ++group_count;
        if (moving[k]) group_end = std::min(group_end, windows[k].end);
        continue;
      }
      if (search[k]) {
        const DurationRequest own{input.minimum_duration, step};
        double duration = 0.0;
        const Result r = intercept_by_search(axes_of(absolute, kAxisEnabled, k, 1, trajectory),
                                             std::span<const bool>(moving.data() + k, 1),
                                             p.duration, windows[k].end, own, duration);
        if (is_error(r)) return r;
      }
      free_longest = std::max(free_longest, p.duration);
    }
    trajectory.duration_ = free_longest;
    if (group_count == 0) return Result::Working;
    if (!search_synchronized) {
      for (std::size_t k = 0; k < n; ++k) {
        if (group[k])
          trajectory.duration_ = std::max(trajectory.duration_, trajectory.profiles_[k].duration);
      }
      return Result::Working;
    }
    // The synchronized axes in the absolute frame (phase synchronization is not searched:
    // time synchronization instead).
    const bool phase = input.synchronization == Synchronization::Phase ||
                       input.synchronization == Synchronization::StraightLine;
    trajectory.sync_applied_ = Synchronization::Time;
    trajectory.phase_fallback_ = phase ? PhaseFallback::Unsupported : PhaseFallback::None;
    const DurationRequest request{std::max(input.minimum_duration, free_longest), step};
    double duration = 0.0;
    const Result r = intercept_by_search(axes_of(absolute, group.data(), 0, n, trajectory),
                                         std::span<const bool>(moving.data(), n), relaxed_duration,
                                         group_end, request, duration);
    if (is_error(r)) return r;
    for (std::size_t k = 0; k < n; ++k) {
      if (!group[k]) continue;
      trajectory.duration_ = std::max(trajectory.duration_, trajectory.profiles_[k].duration);
    }
    return r;
  }

  Result plan_fixed(const InputParameter<DOFs>& input, Trajectory<DOFs>& trajectory,
                    const bool* moving = nullptr) noexcept {
    static_assert(kCapacity <= kMaxSynchronizedAxes);
    const std::size_t n = input.size();
    if (n > kCapacity) return Result::ErrorInvalidInput;
    trajectory.size_ = n;
    trajectory.duration_ = 0.0;
    trajectory.phase_fallback_ = PhaseFallback::None;
    trajectory.sync_applied_ = Synchronization::None;
    if (!std::isfinite(input.minimum_duration)) return Result::ErrorNonFiniteInput;
    if (input.minimum_duration < 0.0) return Result::ErrorInvalidInput;
    const bool discrete = input.duration_discretization == DurationDiscretization::Discrete;
    if (discrete && !(std::isfinite(cycle_time_) && cycle_time_ > 0.0)) {
      return Result::ErrorInvalidInput;
    }
    const Synchronization sync = input.synchronization;
    const bool phase = sync == Synchronization::Phase || sync == Synchronization::StraightLine;

    // Which axes are synchronized; the others (free) take their own optimum; disabled ones and,
    // in a replan of a loop, those that have passed their target (passed_target) hold their
    // motion.
    std::array<AxisProblem, kCapacity> problems;
    std::array<bool, kCapacity> synchronized{};
    std::array<bool, kCapacity> held{};
    std::size_t synchronized_count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      problems[k] = {input.current[k], input.target[k], input.limits[k], input.interface[k],
                     input.free[k]};
      held[k] = !input.enabled[k];
      if (held[k]) continue;
      const Result r = complete_limits(problems[k]);
      if (is_error(r)) return r;
      // (Not in an interception's frame, `moving`, where a met target is at rest.)
      held[k] = arrival_slack_ > 0.0 && !moving && passed_target(problems[k], arrival_slack_);
      if (held[k]) continue;
      synchronized[k] = is_synchronized(input, k, moving);
      synchronized_count += synchronized[k] ? 1 : 0;
    }
    double free_longest = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      Profile& p = trajectory.profiles_[k];
      trajectory.min_durations_[k] = 0.0;
      if (held[k]) {
        p = Profile::standing_at(input.current[k]);
      } else if (!synchronized[k]) {
        const Result r = solve_axis(problems[k], solutions_[k], &orders_[k]);
        if (is_error(r)) return r;
        p = solutions_[k].optimal;
        trajectory.min_durations_[k] = p.duration;
        free_longest = std::max(free_longest, p.duration);
      }
    }
    const double step = discrete ? cycle_time_ : 0.0;
    // The synchronized axes end no earlier than the free ones.
    DurationRequest request{std::max(input.minimum_duration, free_longest), step};
    request.arrival_slack = arrival_slack_;
    const bool trivial_request = request.minimum == 0.0 && step == 0.0;
    Result r = Result::Working;
    // The own minima of axes whose free components are fixed for Step 2: their free optima.
    std::array<double, kCapacity> free_minimum;
    free_minimum.fill(-1.0);  // (none)
    if (synchronized_count == 1 && !phase && trivial_request) {
      // One axis to time-synchronize with nothing: its own optimum.
      trajectory.sync_applied_ = Synchronization::Time;
      for (std::size_t k = 0; k < n; ++k) {
        if (!synchronized[k]) continue;
        r = solve_axis(problems[k], solutions_[k], &orders_[k]);
        if (is_error(r)) return r;
        trajectory.profiles_[k] = solutions_[k].optimal;
        trajectory.min_durations_[k] = solutions_[k].optimal.duration;
        trajectory.duration_ = solutions_[k].optimal.duration;
      }
    } else if (synchronized_count > 0) {
      // Free target components fixed first (attempt 0: where the axis' own optimum ends).
      const std::array<AxisProblem, kCapacity> given = problems;
      for (int attempt = 0; attempt < kFreeAttempts; ++attempt) {
        bool any_free = false;
        for (std::size_t k = 0; k < n && !is_error(r); ++k) {
          if (!synchronized[k] || !given[k].free.any()) continue;
          any_free = true;
          r = solve_axis(given[k], solutions_[k], nullptr);
          if (!is_error(r)) {
            free_minimum[k] = solutions_[k].optimal.duration;
            r = fix_free_components(given[k], solutions_[k].optimal, attempt, problems[k]);
          }
        }
        if (!is_error(r))
          r = synchronize(problems, synchronized, n, phase, sync, request, trajectory);
        if (!is_error(r) || !any_free) break;
        if (attempt + 1 < kFreeAttempts) r = Result::Working;
      }
      if (is_error(r)) return r;
    } else if (input.minimum_duration > 0.0 || discrete) {
      // Nothing synchronized: each axis takes the minimum duration and the cycle on its own
      // (free components fixed first, as above).
      const DurationRequest own{input.minimum_duration, step};
      for (std::size_t k = 0; k < n; ++k) {
        if (held[k] || meets(trajectory.profiles_[k].duration, own)) continue;
        double unused = 0.0;
        if (!problems[k].free.any()) {
          r = synchronize_time_solved(axes_of(problems, kAxisEnabled, k, 1, trajectory), own,
                                      unused);
        } else {
          const AxisProblem given = problems[k];
          for (int attempt = 0; attempt < kFreeAttempts; ++attempt) {
            r = solve_axis(given, solutions_[k], nullptr);
            if (!is_error(r)) {
              free_minimum[k] = solutions_[k].optimal.duration;
              r = fix_free_components(given, solutions_[k].optimal, attempt, problems[k]);
            }
            if (!is_error(r))
              r = synchronize_time(axes_of(problems, kAxisEnabled, k, 1, trajectory), own, unused);
            if (!is_error(r)) break;
          }
        }
        if (is_error(r)) return r;
      }
    }
    // Free axes: their own optima (the synchronization held them still).
    for (std::size_t k = 0; k < n; ++k) {
      if (!held[k] && !synchronized[k]) {
        if (synchronized_count > 0) trajectory.profiles_[k] = solutions_[k].optimal;
        trajectory.min_durations_[k] = solutions_[k].optimal.duration;
      }
      if (free_minimum[k] >= 0.0) trajectory.min_durations_[k] = free_minimum[k];
      trajectory.duration_ = std::max(trajectory.duration_, trajectory.profiles_[k].duration);
    }
    return r;
  }

  // Time or phase synchronization of the axes marked in `synchronized`, with the request.
  Result synchronize(const std::array<AxisProblem, AxisCount<DOFs>::capacity>& problems,
                     const std::array<bool, AxisCount<DOFs>::capacity>& synchronized, std::size_t n,
                     bool phase, Synchronization sync, const DurationRequest& request,
                     Trajectory<DOFs>& trajectory) noexcept {
    const SynchronizationAxes axes = axes_of(problems, synchronized.data(), 0, n, trajectory);
    trajectory.sync_applied_ = Synchronization::Time;
    if (!phase) return synchronize_time(axes, request, trajectory.duration_);
    PhaseOutcome outcome;
    const Result r = synchronize_phase(
        axes, sync == Synchronization::Phase ? PhaseMode::Homothetic : PhaseMode::StraightLine,
        trajectory.duration_, outcome, request.arrival_slack);
    if (is_error(r)) return r;
    trajectory.sync_applied_ = outcome.applied;
    trajectory.phase_fallback_ = outcome.fallback;
    const bool phase_kept = outcome.applied != Synchronization::Time;
    if (phase_kept ? meets(trajectory.duration_, request)
                   : request.minimum == 0.0 && request.step == 0.0) {
      return r;
    }
    // The phase-synchronized duration (or the fallback's) misses the request: time
    // synchronization with it (Step 1 again: a straight line overwrote the reference's).
    trajectory.sync_applied_ = Synchronization::Time;
    if (phase_kept) trajectory.phase_fallback_ = PhaseFallback::Duration;
    return synchronize_time(axes, request, trajectory.duration_);
  }

  // Axes [first, first + count) of the input, with `enabled` for the first of them.
  SynchronizationAxes axes_of(const std::array<AxisProblem, AxisCount<DOFs>::capacity>& problems,
                              const bool* enabled, std::size_t first, std::size_t count,
                              Trajectory<DOFs>& trajectory) noexcept {
    return {std::span<const AxisProblem>(problems.data() + first, count),
            std::span<const bool>(enabled, count),
            std::span<AxisSolution>(solutions_.data() + first, count),
            std::span<CaseOrder>(orders_.data() + first, count),
            std::span<Profile>(trajectory.profiles_.data() + first, count),
            std::span<double>(trajectory.min_durations_.data() + first, count)};
  }

  // Whether the start is the target continued with its acceleration for at most `slack`
  // seconds, to kPassedTargetUlps of each component's magnitude: an axis that arrived early in
  // the plan being followed (the synchronization lets it), read back past its target. Planned
  // anew it would have to come back (105 s for 3.2e-11 s left); it holds its motion instead.
  static bool passed_target(const AxisProblem& p, double slack) noexcept {
    const State& s = p.start;
    const State& f = p.target;
    if (p.free.any() || (f.v == 0.0 && f.a == 0.0)) return false;
    const double ulps = kPassedTargetUlps * std::numeric_limits<double>::epsilon();
    const bool position = p.interface == Interface::Position;
    // The time past the target: from the velocity where the target accelerates, else from the
    // position.
    const double tau = f.a != 0.0 ? (s.v - f.v) / f.a : position ? (s.p - f.p) / f.v : 0.0;
    if (!(tau >= 0.0 && tau <= slack)) return false;
    const auto near = [ulps](double x, double y, double scale) {
      return std::abs(x - y) <= ulps * std::max({std::abs(x), std::abs(y), scale});
    };
    const double v = f.v + f.a * tau;
    const double p_past = f.p + tau * (f.v + f.a * tau / 2);
    // (A time taken from the velocity is known to its ulps over the acceleration, and the
    // position moves at the velocity meanwhile: 4e-16 m at 193 m/s, 3.2e-12 s past.)
    const double timing =
        f.a != 0.0 ? ulps * std::max(std::abs(s.v), std::abs(f.v)) / std::abs(f.a) : 0.0;
    return near(s.a, f.a, 0.0) && near(s.v, v, std::abs(f.v)) &&
           (!position || std::abs(s.p - p_past) <=
                             ulps * std::max(std::abs(s.p), std::abs(f.p)) + std::abs(v) * timing);
  }

  static constexpr bool kAxisEnabled[1] = {true};
  // Near its end a remainder is rigid: an axis that cannot stretch it by what the slowest
  // axis' measured state leaves unresolved would otherwise take a long way round. In a loop
  // that plans every cycle from states read back a few ulps off, the arrivals of seven axes
  // drifted 5.7e-6 s apart (4.5e-4 of a cycle) by the end. No controller sees a thousandth of
  // its cycle.
  static constexpr double kReplanArrivalCycles = 1e-3;
  // A state read back this many ulps off its target continued has passed the target.
  static constexpr double kPassedTargetUlps = 4.0;
  double cycle_time_;
  double arrival_slack_ = 0.0;  // DurationRequest::arrival_slack of the plan being made
  // What the trajectory being followed was planned for, its current state advanced to the
  // last commanded one; the current states the last update was given; and the output that
  // holds the trajectory.
  InputParameter<DOFs> last_{};
  std::array<State, kCapacity> given_{};
  const OutputParameter<DOFs>* last_output_ = nullptr;
  bool following_ = false;
  std::uint64_t cycles_ = 0;  // along the trajectory being followed
  std::array<CaseOrder, kCapacity> orders_{};
  // update: the trajectory being replanned and the states it commanded (keep_followed)
  std::array<Profile, kCapacity> followed_{};
  std::array<State, kCapacity> commanded_{};
  std::array<AxisSolution, kCapacity> solutions_{};
  InputParameter<DOFs> relative_{};  // scratch: the input seen from moving targets
};

}  // namespace otgen
