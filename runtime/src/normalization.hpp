// Nondimensional form of one axis: time and length are scaled so that jMax = 1 and the
// largest acceleration limit magnitude is 1, position is measured from p0, and direction
// DOWN is the mirror image (negated states, swapped limits). The generated solvers only
// ever see this form, which keeps their coefficients O(1) for limits over many decades.
#pragma once

#include <algorithm>

#include "generated/case_types.hpp"
#include "otgen/axis.hpp"

namespace otgen::detail {

struct Scale {
  double time;    // seconds per normalized time unit
  double length;  // length units per normalized length unit
  double velocity() const noexcept { return length / time; }
  double acceleration() const noexcept { return length / (time * time); }
};

inline Scale scale_of(const Limits& l) noexcept {
  const double a = std::max(l.amax, -l.amin);
  const double time = a / l.jmax;
  return {time, l.jmax * time * time * time};
}

inline generated::CaseInput normalized_input(const AxisProblem& p, const Scale& s,
                                             Direction d) noexcept {
  const double pv = 1.0 / s.velocity(), pa = 1.0 / s.acceleration();
  generated::CaseInput in{(p.target.p - p.start.p) / s.length,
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
