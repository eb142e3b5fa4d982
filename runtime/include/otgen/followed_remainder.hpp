// What is left of a profile that a control loop follows, continued from the state read back
// instead of the one commanded (a few ulps off it). Near its end a remainder can lie on a
// manifold of states so thin that the rounding of a sampled state falls off it: from there the
// exact minimum is a long way round (0.53 s for a remainder of 0.026 s, at jmax = 0.0093, toward
// a target at -8e-4 m/s^2), though the remainder still ends on the target within the rounding
// the validation allows any profile. Generator::update keeps the remainder then.
#pragma once

#include "otgen/axis.hpp"

namespace otgen {

// The part of `followed` after `time` (past its brake) from problem.start, a state read back
// within kReadBackUlps of each component of `commanded`, the state commanded at `time`: the
// remaining phases with their jerks. From `commanded` they must end on problem.target as Step 1
// validates its candidates (the positions' own resolution allowed, and the commanded state's
// rounding: its position's, and what the profile's validation allowed its end over the part
// travelled), and from problem.start keep the limits; the profile is then built from there as
// Step 1 builds its profiles (profile_builder.cpp: its end anchored on the target, which takes
// up the reading's difference carried to it). False otherwise, where `time` lies inside the
// brake or at or past the end, or where the problem has free components.
bool followed_remainder(const AxisProblem& problem, const State& commanded, const Profile& followed,
                        double time, Profile& out) noexcept;

}  // namespace otgen
