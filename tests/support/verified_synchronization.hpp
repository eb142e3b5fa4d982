// Checks shared by the regression tests of single problems: a profile through the independent
// verifier, and time synchronization through Generator::calculate with every axis verified.
#pragma once

#include <vector>

#include "otgen/otgen.hpp"

namespace otgen::testing {

// A position-interface axis from its start, target and limits.
AxisProblem position_axis(const State& start, const State& target, const Limits& limits);

// The verifier accepts the profile as a solution of the problem (a gtest failure otherwise).
void expect_verified(const AxisProblem& problem, const Profile& profile);

// The axis' Step-2 profile of `duration` as the synchronization asks for it (its own optimum
// given): Working, of that duration and verified (gtest failures otherwise). `own`, when given,
// gets the axis' own optimum.
Profile verified_fixed_duration(const AxisProblem& axis, double duration, Profile* own = nullptr);

// Time synchronization of `axes`: ok, every axis verified and of the trajectory's duration, and
// (Replans::Checked) replanned as expect_bellman checks. Returns that duration (-1 on an error);
// `minima`, when given, gets each axis' own minimum.
enum class Replans { Checked, Unchecked };
double synchronized(const std::vector<AxisProblem>& axes, std::vector<double>* minima = nullptr,
                    Replans replans = Replans::Checked);

// Replanned from the states of `trajectory` (of `input`) at 0.001, 0.1, 0.37, 0.5, 0.9, 0.999
// and 1 - 1e-6 of its duration T and a cycle before its end, as a control loop would: every
// replan ok and arriving at T to 1e-9 T plus what the rounding of the positions resolves
// (bellman.hpp).
void expect_bellman(const InputParameter<kDynamicDOFs>& input,
                    const Trajectory<kDynamicDOFs>& trajectory, Generator<kDynamicDOFs>& generator);

}  // namespace otgen::testing
