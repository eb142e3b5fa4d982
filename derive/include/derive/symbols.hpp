// The one symbol table of the derivation. GiNaC tells symbols apart by identity, not by
// name, so it is created once and passed around by reference.
//
// Normalization: the runtime scales time and length so that jMax = 1 and shifts position
// so that p0 = 0; direction DOWN is the mirrored problem. The derivation therefore only
// sees dp = pf - p0 and the UP limits.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace otgen::derive {

struct Symbols {
  // Inputs of a Step-1 position case (normalized).
  GiNaC::realsymbol dp{"dp"}, v0{"v0"}, a0{"a0"}, vf{"vf"}, af{"af"};
  GiNaC::realsymbol vMax{"vMax"}, vMin{"vMin"}, aMax{"aMax"}, aMin{"aMin"};
  // The total duration of a fixed-duration (Step 2) case.
  GiNaC::realsymbol tf{"tf"};
  // The unknown of a polynomial case (the runtime passes its root back in).
  GiNaC::realsymbol u{"u"};
  // Plateau levels: acceleration after phase 1 and after phase 5 (or 3), velocity after 3.
  GiNaC::realsymbol A1{"A1"}, A5{"A5"}, V3{"V3"};
  // Brake: time past the acceleration's zero crossing (ramps that end beyond the peak).
  GiNaC::realsymbol S{"S"};
  // Phase durations while they are still unknowns of the equations.
  GiNaC::realsymbol t1{"t1"}, t2{"t2"}, t3{"t3"}, t4{"t4"}, t5{"t5"}, t6{"t6"}, t7{"t7"};

  // Inputs in the fixed order used for Horner forms and for the generated input struct.
  std::vector<GiNaC::ex> inputs() const { return {dp, v0, a0, vf, af, vMax, vMin, aMax, aMin, tf}; }
  std::vector<GiNaC::ex> durations() const { return {t1, t2, t3, t4, t5, t6, t7}; }
};

}  // namespace otgen::derive
