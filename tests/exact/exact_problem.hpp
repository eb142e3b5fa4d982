// The exact reference's view of a runtime problem (otgen::AxisProblem) and back: the same
// doubles, so both solve the very same rational inputs.
#pragma once

#include "exact_solver.hpp"
#include "otgen/axis.hpp"

namespace otgen::exact {

inline ExactProblem exact_problem(const AxisProblem& p) {
  ExactProblem e;
  e.p0 = p.start.p;
  e.v0 = p.start.v;
  e.a0 = p.start.a;
  e.pf = p.interface == Interface::Velocity ? p.start.p : p.target.p;
  e.vf = p.target.v;
  e.af = p.target.a;
  e.vmax = p.limits.vmax;
  e.vmin = p.limits.vmin;
  e.amax = p.limits.amax;
  e.amin = p.limits.amin;
  e.jmax = p.limits.jmax;
  e.velocity_interface = p.interface == Interface::Velocity;
  return e;
}

}  // namespace otgen::exact
