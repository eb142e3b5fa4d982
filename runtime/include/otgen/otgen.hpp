// The public multi-axis API, in the shape users of online trajectory generators know:
// input parameters, a trajectory that can be sampled at any time, output parameters for
// the control loop, and result codes (no exceptions). Nothing here allocates.
//
// Independent axes (Synchronization::None, or one active axis) with the position or the
// velocity interface chosen per axis; time synchronization through the fixed-duration
// (Step 2) cases of both interfaces; phase
// synchronization (homothetic, Kröger 2011: a straight line, time-optimal, or time
// synchronization as fallback) and the straight line at limits every axis keeps (Kröger's
// Sec. VI), see phase_synchronization.hpp. Trajectory::synchronization_applied() says which
// synchronization the trajectory got, phase_fallback() which condition made a requested
// phase synchronization fall back to time synchronization.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "otgen/axis.hpp"
#include "otgen/phase_synchronization.hpp"
#include "otgen/synchronization.hpp"
#include "otgen/types.hpp"

namespace otgen {

// Time: all axes end together (Step 1-2). Phase: homothetic (a straight line in the space of
// the axes) when Kröger's Conditions 1-3 hold, else time synchronization. StraightLine: the
// straight line whenever the states are collinear (Condition 1), at the limits every axis
// keeps, possibly slower than time synchronization; else time synchronization. None: each
// axis on its own.
enum class Synchronization { Time, Phase, StraightLine, None };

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
  std::array<Limits, kCapacity> limits{};
  std::array<bool, kCapacity> enabled = filled(true);  // Kröger's selection vector
  Synchronization synchronization = Synchronization::Time;
  std::array<Interface, kCapacity> interface = filled_with(Interface::Position);  // per axis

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
  // The synchronization applied: None (Synchronization::None), Time, Phase or StraightLine;
  // Time also when a requested phase synchronization fell back (see phase_fallback()).
  // With at most one enabled axis the requested synchronization holds trivially.
  SyncApplied synchronization_applied() const noexcept { return sync_applied_; }
  // With Synchronization::Phase or StraightLine: None when applied, otherwise the condition
  // that failed (Collinearity, ScaledLimits, Duration) or Unsupported (position and
  // velocity axes together, or a start outside the limits); the trajectory is then
  // time-synchronized.
  PhaseFallback phase_fallback() const noexcept { return phase_fallback_; }
  // States of all axes at `time` (an axis that has arrived holds its final motion).
  void at_time(double time, std::array<State, kCapacity>& states) const noexcept {
    for (std::size_t k = 0; k < size_; ++k) states[k] = profiles_[k].at_time(time);
  }

 private:
  template <std::size_t>
  friend class Generator;
  std::array<Profile, kCapacity> profiles_{};
  std::array<double, kCapacity> min_durations_{};
  std::size_t size_ = AxisCount<DOFs>::capacity == DOFs ? DOFs : 0;
  double duration_ = 0.0;
  SyncApplied sync_applied_ = SyncApplied::None;
  PhaseFallback phase_fallback_ = PhaseFallback::None;
};

template <std::size_t DOFs>
struct OutputParameter {
  std::array<State, AxisCount<DOFs>::capacity> new_state{};  // one cycle ahead: the command
  Trajectory<DOFs> trajectory;
  double time = 0.0;             // of new_state along the trajectory, from its calculation
  bool new_calculation = false;  // this update planned anew (its input had changed)
  // Feeds the commanded state back as the next cycle's current state: then the next update
  // follows the trajectory instead of planning again.
  void pass_to_input(InputParameter<DOFs>& input) const noexcept {
    for (std::size_t k = 0; k < trajectory.size(); ++k) input.current[k] = new_state[k];
  }
};

// Two inputs that plan the same trajectory: every field of every axis, bit for bit.
template <std::size_t DOFs>
bool same_input(const InputParameter<DOFs>& a, const InputParameter<DOFs>& b) noexcept {
  if (a.size() != b.size() || a.synchronization != b.synchronization) return false;
  const auto same_state = [](const State& x, const State& y) {
    return x.p == y.p && x.v == y.v && x.a == y.a;
  };
  for (std::size_t k = 0; k < a.size() && k < InputParameter<DOFs>::kCapacity; ++k) {
    const Limits& x = a.limits[k];
    const Limits& y = b.limits[k];
    if (!same_state(a.current[k], b.current[k]) || !same_state(a.target[k], b.target[k]) ||
        a.enabled[k] != b.enabled[k] || a.interface[k] != b.interface[k] || x.vmax != y.vmax ||
        x.vmin != y.vmin || x.amax != y.amax || x.amin != y.amin || x.jmax != y.jmax) {
      return false;
    }
  }
  return true;
}

template <std::size_t DOFs>
class Generator {
 public:
  explicit Generator(double cycle_time) noexcept : cycle_time_(cycle_time) {}

  // Plans from input.current to input.target. Every profile of an ok trajectory is finite.
  Result calculate(const InputParameter<DOFs>& input, Trajectory<DOFs>& trajectory) noexcept {
    const Result r = plan(input, trajectory);
    if (is_error(r)) return r;
    for (std::size_t k = 0; k < trajectory.size(); ++k) {
      if (!trajectory.profiles_[k].finite()) return Result::ErrorNoProfile;
    }
    return r;
  }

  // One control cycle: the state one cycle ahead, in output.new_state. When the input is the
  // one of the last update with its current state replaced by the state that update commanded
  // (output.pass_to_input, or new_state copied into input.current), the trajectory in `output`
  // is followed: time advances by a cycle, nothing is planned. Any other input (a measured
  // state, a new target, other limits) is planned anew from input.current. Pass the same
  // `output` every cycle. Finished once the trajectory ends within this cycle.
  Result update(const InputParameter<DOFs>& input, OutputParameter<DOFs>& output) noexcept {
    output.new_calculation = !following_ || &output != last_output_ || !same_input(input, last_);
    if (output.new_calculation) {
      following_ = false;
      const Result r = calculate(input, output.trajectory);
      if (is_error(r)) return r;
      output.time = 0.0;
      last_ = input;
      last_output_ = &output;
      following_ = true;
    }
    const double start = output.time;
    output.time = start + cycle_time_;
    output.trajectory.at_time(output.time, output.new_state);
    for (std::size_t k = 0; k < output.trajectory.size(); ++k)
      last_.current[k] = output.new_state[k];
    return output.trajectory.duration() - start <= cycle_time_ ? Result::Finished : Result::Working;
  }

 private:
  Result plan(const InputParameter<DOFs>& input, Trajectory<DOFs>& trajectory) noexcept {
    static_assert(kCapacity <= kMaxSynchronizedAxes);
    const std::size_t n = input.size();
    if (n > kCapacity) return Result::ErrorInvalidInput;
    trajectory.size_ = n;
    std::size_t active = 0;
    for (std::size_t k = 0; k < n; ++k) active += input.enabled[k] ? 1 : 0;
    const Synchronization sync = input.synchronization;
    trajectory.phase_fallback_ = PhaseFallback::None;
    trajectory.sync_applied_ =
        sync == Synchronization::None ? SyncApplied::None : SyncApplied::Time;
    if (sync == Synchronization::Phase || sync == Synchronization::StraightLine ||
        (active > 1 && sync == Synchronization::Time)) {
      std::array<AxisProblem, kCapacity> problems;
      for (std::size_t k = 0; k < n; ++k) {
        problems[k] = {input.current[k], input.target[k], input.limits[k], input.interface[k]};
      }
      if (sync == Synchronization::Time) {
        return synchronize_time(problems.data(), input.enabled.data(), n, solutions_.data(),
                                orders_.data(), trajectory.profiles_.data(),
                                trajectory.min_durations_.data(), trajectory.duration_);
      }
      PhaseOutcome outcome;
      const Result r = synchronize_phase(
          problems.data(), input.enabled.data(), n,
          sync == Synchronization::Phase ? PhaseMode::Homothetic : PhaseMode::StraightLine,
          solutions_.data(), orders_.data(), trajectory.profiles_.data(),
          trajectory.min_durations_.data(), trajectory.duration_, outcome);
      trajectory.sync_applied_ = outcome.applied;
      trajectory.phase_fallback_ = outcome.fallback;
      return r;
    }
    trajectory.duration_ = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      Profile& p = trajectory.profiles_[k];
      if (!input.enabled[k]) {
        p = hold(input.current[k]);
        trajectory.min_durations_[k] = 0.0;
        continue;
      }
      const AxisProblem problem{input.current[k], input.target[k], input.limits[k],
                                input.interface[k]};
      const Result r = solve_axis(problem, solutions_[k], &orders_[k]);
      if (is_error(r)) return r;
      p = solutions_[k].optimal;
      trajectory.min_durations_[k] = p.duration;
      trajectory.duration_ = std::max(trajectory.duration_, p.duration);
    }
    return Result::Working;
  }

  static Profile hold(const State& s) noexcept {
    Profile p;
    p.start = s;
    p.boundary.fill(s);
    return p;
  }

  static constexpr std::size_t kCapacity = AxisCount<DOFs>::capacity;
  double cycle_time_;
  // What the trajectory being followed was planned for, its current state advanced to the
  // last commanded one; and the output that holds the trajectory.
  InputParameter<DOFs> last_{};
  const OutputParameter<DOFs>* last_output_ = nullptr;
  bool following_ = false;
  std::array<CaseOrder, kCapacity> orders_{};
  std::array<AxisSolution, kCapacity> solutions_{};
};

}  // namespace otgen
