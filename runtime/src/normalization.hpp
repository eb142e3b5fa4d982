// Nondimensional form of one axis: time and length are scaled so that jMax = 1 and the
// problem's own magnitudes are O(1) (see scale_of), position is measured from p0, and direction
// DOWN is the mirror image (negated states, swapped limits). The generated solvers only
// ever see this form, which keeps their coefficients O(1) for limits over many decades.
#pragma once

#include <algorithm>
#include <cmath>

#include "generated/case_types.hpp"
#include "otgen/axis.hpp"

namespace otgen::detail {

struct Scale {
  double time;    // seconds per normalized time unit
  double length;  // length units per normalized length unit
  double velocity() const noexcept { return length / time; }
  double acceleration() const noexcept { return length / (time * time); }
};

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
  const double state_time =
      std::max({std::cbrt(std::abs(p.target.p - p.start.p) / l.jmax),
                std::sqrt(std::max(std::abs(p.start.v), std::abs(p.target.v)) / l.jmax),
                std::max(std::abs(p.start.a), std::abs(p.target.a)) / l.jmax});
  const double time = state_time > 0.0 ? std::min(limit_time, state_time) : limit_time;
  return {time, l.jmax * time * time * time};
}

inline generated::CaseInput normalized_input(const AxisProblem& p, const Scale& s,
                                             Direction d) noexcept {
  const double pv = 1.0 / s.velocity(), pa = 1.0 / s.acceleration();
  generated::CaseInput in{displacement(p) / s.length,
                          p.start.v * pv,
                          p.start.a * pa,
                          p.target.v * pv,
                          p.target.a * pa,
                          p.limits.vmax * pv,
                          p.limits.vmin * pv,
                          p.limits.amax * pa,
                          p.limits.amin * pa};
  if (d == Direction::Down) {
    in = {-in.dp, -in.v0, -in.a0, -in.vf, -in.af, -in.vMin, -in.vMax, -in.aMin, -in.aMax};
  }
  return in;
}

}  // namespace otgen::detail
