// Nondimensional form of one axis: time and length are scaled so that jMax = 1 and the
// problem's own magnitudes are O(1) (see scale_of), position is measured from p0, and direction
// DOWN is the mirror image (negated states, swapped limits). The generated solvers only
// ever see this form, which keeps their coefficients O(1) for limits over many decades.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "generated/case_types.hpp"
#include "otgen/axis.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

// The units jmax time^k underflow for the time unit of a residual state (v0 = 1e-216 gives
// time = 1e-108 and a length unit of 1e-324): values are normalized by dividing by time and
// jmax step by step, which never underflows, and only the way back multiplies by the units,
// where a unit that underflowed stands for values that do too.
struct Scale {
  double time;               // seconds per normalized time unit
  double jmax;               // the jerk unit
  double velocity_unit;      // jmax time^2 (may underflow)
  double acceleration_unit;  // jmax time
  double length;             // jmax time^3 (may underflow)
  double velocity() const noexcept { return velocity_unit; }
  double acceleration() const noexcept { return acceleration_unit; }
  // x / (jmax time^power), without forming the unit.
  double per_unit(double x, int power) const noexcept {
    if (x == 0.0) return 0.0;
    for (int i = 0; i < power; ++i) x /= time;
    return x / jmax;
  }
};

// Normalized limits are capped here. The time unit comes from the state when the state is
// smaller than the limits, so limits are >= 1 in normalized units; one 1e30 times the state's
// own magnitudes is never reached by a profile whose magnitudes are O(1), and the cap keeps
// the powers of the limits in the generated polynomials finite (a residual velocity of 1e-216
// would make them 1e215).
inline constexpr double kNormalizedLimitCap = 1e30;

inline Scale make_scale(double time, double jmax) noexcept {
  const double velocity = jmax * time * time;
  return {time, jmax, velocity, jmax * time, velocity * time};
}

// The position to cover; none with the velocity interface (position free).
inline double displacement(const AxisProblem& p) noexcept {
  return p.interface == Interface::Position ? p.target.p - p.start.p : 0.0;
}

// The time unit is the shortest of the limits' own times (ramping to the acceleration
// limit, reaching the velocity limit) and the problem's time (its displacement and start
// and target states): whatever the limits, the quantities that shape the profile are O(1).
inline Scale scale_of(const AxisProblem& p) noexcept {
  const Limits& l = p.limits;
  const double limit_time =
      std::min(std::max(l.amax, -l.amin) / l.jmax, std::sqrt(std::max(l.vmax, -l.vmin) / l.jmax));
  // (Roots taken before the division: a residual velocity of 1e-319 over a jerk of 1e5
  // underflows to zero, its square root over the jerk's does not.)
  double state_time =
      std::max(std::sqrt(std::max(std::abs(p.start.v), std::abs(p.target.v))) / std::sqrt(l.jmax),
               std::max(std::abs(p.start.a), std::abs(p.target.a)) / l.jmax);
  // The displacement's time cbrt(|dp|) / cbrt(jmax) only where it can decide the unit: two cbrt
  // calls cost more than the rest of the scale. Where |dp| / jmax exceeds the cube of the limits'
  // time by far more than the roundings of both sides (a normal cube, not one that underflowed
  // or overflowed), that time exceeds the limits' time, which is then the time unit (as min
  // gives it): the same scale.
  const double displacement = std::abs(p.target.p - p.start.p);
  const double cube = limit_time * limit_time * limit_time;
  const bool displacement_longer =
      cube >= std::numeric_limits<double>::min() &&
      displacement / l.jmax > cube * (1.0 + tolerance::kCubeRootSkipMargin);
  if (state_time < limit_time && !displacement_longer) {
    state_time = std::max(std::cbrt(displacement) / std::cbrt(l.jmax), state_time);
  }
  const double time =
      state_time > 0.0 && !displacement_longer ? std::min(limit_time, state_time) : limit_time;
  // (A residual acceleration of a few denormals gives a time below the smallest normal.)
  return make_scale(std::max(time, std::numeric_limits<double>::min()), l.jmax);
}

// For a profile of a given duration: the same, with a time unit no shorter than the duration
// over kMaxNormalizedDuration, so that the powers of the normalized duration stay finite (an
// axis whose residual state is 1e-216 asked to last a second). Its state is then far below
// O(1), which the fixed-duration shapes handle like the exact zeros they approximate.
inline constexpr double kMaxNormalizedDuration = 1e50;

inline Scale scale_of(const AxisProblem& p, double duration) noexcept {
  const Scale s = scale_of(p);
  const double floor = duration / kMaxNormalizedDuration;
  return s.time >= floor ? s : make_scale(floor, p.limits.jmax);
}

inline double capped(double limit) noexcept {
  return std::clamp(limit, -kNormalizedLimitCap, kNormalizedLimitCap);
}

// The mirror image of a normalized input (direction Down from Up): negated states, swapped
// limits. (From the Up input: the same values as normalizing again, without the divisions.)
inline generated::CaseInput mirrored(const generated::CaseInput& in) noexcept {
  return {-in.dp, -in.v0, -in.a0, -in.vf, -in.af, -in.vMin, -in.vMax, -in.aMin, -in.aMax};
}

inline generated::CaseInput normalized_input(const AxisProblem& p, const Scale& s,
                                             Direction d) noexcept {
  generated::CaseInput in{s.per_unit(displacement(p), 3),
                          s.per_unit(p.start.v, 2),
                          s.per_unit(p.start.a, 1),
                          s.per_unit(p.target.v, 2),
                          s.per_unit(p.target.a, 1),
                          capped(s.per_unit(p.limits.vmax, 2)),
                          capped(s.per_unit(p.limits.vmin, 2)),
                          capped(s.per_unit(p.limits.amax, 1)),
                          capped(s.per_unit(p.limits.amin, 1))};
  return d == Direction::Down ? mirrored(in) : in;
}

}  // namespace otgen::detail
