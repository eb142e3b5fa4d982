// Plain data types of the otgen runtime: states, limits, profiles and result codes.
// Everything here is fixed-size so the solve path never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace otgen {

// Result of a calculation. Values >= 0 are success, negative values are errors. Working and
// Finished mean what they mean in Ruckig; the errors are otgen's own, numbered from -201 so
// that no value means something else there (Ruckig's -101 is ErrorTrajectoryDuration, say).
// Compare by name (result_name gives it), not by number.
enum class Result : int {
  Working = 0,                         // trajectory calculated (online use: target not reached yet)
  Finished = 1,                        // online use: the target has been reached
  ErrorInvalidInput = -201,            // axis count, minimum_duration < 0, no cycle for Discrete
  ErrorNonFiniteInput = -202,          // NaN or infinite value
  ErrorMissingLimit = -203,            // an enabled axis' limit left unset (NaN, see Limits)
  ErrorVelocityLimit = -204,           // vmax <= 0 or vmin >= 0
  ErrorAccelerationLimit = -205,       // amax <= 0 or amin >= 0
  ErrorJerkLimit = -206,               // jmax <= 0
  ErrorUnreachableTarget = -207,       // target state needs a velocity-limit crossing
  ErrorOutOfRange = -208,              // a value beyond the supported magnitudes (kMaxMagnitude)
  ErrorNoProfile = -209,               // no valid profile found (internal failure)
  ErrorSynchronization = -210,         // no profile of the synchronization duration found
  ErrorUnsupported = -211,             // not returned any more (every synchronization exists)
  ErrorTargetBeyondLimits = -212,      // a moving target's own motion is beyond the limits
                                       // whenever it could be met (target_motion.hpp)
  ErrorTargetNotInterceptable = -213,  // a moving target leaves the velocity limits before
                                       // any time at which the axes could meet it
};

// The magnitudes the arithmetic supports: states up to kMaxMagnitude (denormal residuals
// included), limits from 1 / kMaxMagnitude to kMaxMagnitude. The documented and tested range
// is far inside (limits 1e-6..1e6, displacements 1e-9..1e9, durations up to 1e7 s); beyond
// these bounds powers of the normalized values would overflow, so the input is refused.
inline constexpr double kMaxMagnitude = 1e100;

constexpr bool is_error(Result r) noexcept { return static_cast<int>(r) < 0; }
const char* result_name(Result r) noexcept;

// Kinematic state of one axis.
struct State {
  double p = 0.0;
  double v = 0.0;
  double a = 0.0;
};

// Limits of one axis: vmin < 0 < vmax, amin < 0 < amax, |j| <= jmax. No silent defaults:
// a limit left unset is NaN, which Generator answers with ErrorMissingLimit (a position axis
// needs all five, a velocity axis only amax, amin and jmax) and validate_axis_problem with
// ErrorNonFiniteInput.
struct Limits {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double vmax = kUnset;
  double vmin = kUnset;
  double amax = kUnset;
  double amin = kUnset;
  double jmax = kUnset;
};

// Control-sign pattern of a 7-phase profile (jerk signs of phases 1, 3, 5, 7).
enum class ControlSigns : std::uint8_t { UDDU = 0, UDUD = 1 };

// Which limits a profile reaches (docs/method.md section 1).
enum class ReachedLimits : std::uint8_t {
  ACC0_ACC1_VEL = 0,
  ACC0_ACC1 = 1,
  ACC1_VEL = 2,
  ACC0_VEL = 3,
  VEL = 4,
  ACC1 = 5,
  ACC0 = 6,
  NONE = 7,
};

// UP uses (vmax, vmin, amax, amin, +jmax); DOWN is its mirror.
enum class Direction : std::uint8_t { Up = 0, Down = 1 };

const char* control_signs_name(ControlSigns s) noexcept;
const char* reached_limits_name(ReachedLimits l) noexcept;
const char* direction_name(Direction d) noexcept;

constexpr std::size_t kPhases = 7;

// What the target fixes: the full state (position interface) or only velocity and
// acceleration (velocity interface, position free).
enum class Interface : std::uint8_t { Position = 0, Velocity = 1 };

// How an axis' target moves. Fixed: the target state is met as given (a point, passed with
// the given velocity and acceleration). Moving: the target state is that of a body moving
// with constant acceleration target.a, given at the time of the calculation; the trajectory
// meets it at the earliest time T it can, in its state at T (target_motion.hpp).
enum class TargetMotion : std::uint8_t { Fixed = 0, Moving = 1 };

// Target components left open (not constrained): a waypoint passed at any velocity, a final
// acceleration left open. A free component's target value is ignored (it may be NaN); the
// profile ends wherever the time-optimal motion does, within the limits. (A free position is
// the velocity interface.) With Interface::Velocity only the acceleration can be free (a free
// velocity there is ErrorInvalidInput).
struct FreeComponents {
  bool velocity = false;
  bool acceleration = false;
  constexpr bool any() const noexcept { return velocity || acceleration; }
};

constexpr std::size_t kBrakePhases = 2;

// One axis' constant-jerk profile from its start state. A start outside the limits is first
// brought back inside by the brake pre-trajectory (brake_t[i] with jerk brake_j[i], zero
// durations when not needed); a fixed-duration profile may use it to settle a moving start's
// acceleration to zero first (one ramp), and a synchronized one to wait at a start at rest in
// acceleration (one hold of zero jerk, shorter than its positions resolve); then phase k lasts
// t[k] with jerk j[k].
struct Profile {
  std::array<double, kBrakePhases> brake_t{};
  std::array<double, kBrakePhases> brake_j{};
  std::array<double, kPhases> t{};
  std::array<double, kPhases> j{};
  State start{};          // the axis' start state (before the brake)
  double duration = 0.0;  // brake and phases
  double brake_duration() const noexcept { return brake_t[0] + brake_t[1]; }
  ControlSigns signs = ControlSigns::UDDU;
  ReachedLimits limits = ReachedLimits::NONE;
  Direction direction = Direction::Up;
  // (case, direction) slot that produced it: of the Step-1 cases (see CaseOrder), or for a
  // fixed-duration profile of the Step-2 cases (see solve_fixed_duration).
  std::uint8_t slot = 0;
  // State at the start of each phase (boundary[0]: after the brake) and at the end
  // (boundary[7]). Ramps that end on a
  // plateau level (zero, a limit, the target acceleration) end on it exactly, so a long
  // plateau does not drift by rounding; sampling starts from these states.
  std::array<State, kPhases + 1> boundary{};

  // State at time `time`; before 0 the start state, after `duration` the final state
  // continued with constant acceleration. Past the middle of the phases the time is measured
  // back from `duration` (and the state taken back from the phase's end): what remains of a
  // profile is then known to the rounding of the remainder, not of the time elapsed.
  State at_time(double time, double* jerk = nullptr) const noexcept;
  State final_state() const noexcept { return boundary[kPhases]; }
  // The state where the brake's second piece begins. A hold (a brake that ramps onto an
  // acceleration limit and holds it) is integrated back from where the phases begin,
  // boundary[0], whose acceleration the brake ended on the limit exactly: a + j t after the ramp
  // is the limit only to its rounding (4.3e-13 m/s^2 off amin = -4.3e-6 after a ramp from 2231
  // m/s^2, which a hold of 7e5 s carried to 8e-8 m/s). Otherwise the first piece's end.
  State brake_second_start() const noexcept;
  // Every duration, jerk and boundary state finite (never true of a profile returned as ok
  // with a value that overflowed: the solve answers ErrorNoProfile instead).
  bool finite() const noexcept;
  // The profile of zero duration that stays at `s` (an axis held, or on its target).
  static Profile standing_at(const State& s) noexcept {
    Profile p;
    p.start = s;
    p.boundary.fill(s);
    return p;
  }
};

// Fixed bound on the number of valid profiles of one axis (cases x roots x directions,
// after deduplication); a stated bound instead of a heap vector.
constexpr std::size_t kMaxValidProfiles = 16;

}  // namespace otgen
