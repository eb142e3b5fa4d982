// An otgen profile (otgen::Profile: brake segments, then 7 phases of (t, j) doubles)
// integrated exactly, in rationals, from its problem's start state: its true final state,
// and how far that is from the target in ulps of the quantity's magnitude.
#pragma once

#include "otgen/axis.hpp"

namespace otgen::exact {

struct FinalStateUlps {
  // |x(T) - x_target| / ulp(m_x), where m_x is the largest |x| at the start, the target
  // and every segment boundary of the exact integration: the spacing of the doubles the
  // motion passes through. Position not counted for the velocity interface (0).
  double p = 0, v = 0, a = 0;
  double worst() const { return p > v ? (p > a ? p : a) : (v > a ? v : a); }
};

FinalStateUlps final_state_ulps(const AxisProblem& problem, const Profile& profile);

// The spacing of the doubles at |x| (ulp(0) is the smallest subnormal).
double ulp(double x);

}  // namespace otgen::exact
