// Checks shared by the regression tests of single problems: a profile through the independent
// verifier, and time synchronization through Generator::calculate with every axis verified.
#pragma once

#include <vector>

#include "otgen/otgen.hpp"

namespace otgen::testing {

// The verifier accepts the profile as a solution of the problem (a gtest failure otherwise).
void expect_verified(const AxisProblem& problem, const Profile& profile);

// Time synchronization of `axes`: ok, every axis verified and of the trajectory's duration.
// Returns that duration (-1 on an error); `minima`, when given, gets each axis' own minimum.
double synchronized(const std::vector<AxisProblem>& axes, std::vector<double>* minima = nullptr);

}  // namespace otgen::testing
