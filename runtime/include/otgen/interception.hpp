// The earliest interception of accelerating targets where the target frame's relaxation does
// not keep the absolute velocity limits (target_motion.hpp): T is searched over the
// fixed-duration solutions in the absolute frame. At a candidate T every enabled axis plans
// to its target's state at T (Step 1); T is feasible when it is at least every axis' minimum
// and in none of its inoperative intervals. From the lower bound the search steps T up by a
// factor of 1 + 1 / kInterceptionScanSteps (more where the window is long, at most
// kInterceptionScanSteps steps over it), then bisects the first step that became feasible to
// the double resolution of T. A feasible stretch of T shorter than one step that lies
// before the answer is not seen: the answer is then a later feasible T, never an infeasible
// one (tests/test_interception.cpp measures this with a scan a hundred times as dense).
#pragma once

#include <span>

#include "otgen/synchronization.hpp"

namespace otgen {

inline constexpr int kInterceptionScanSteps = 256;

// Axes whose `moving[k]` meet their target's state at T (target_state_at), the others their
// target as given. The earliest T in [lower, upper] (and at least request.minimum, a multiple
// of request.step when that is positive) at which every enabled axis can, and each axis'
// profile of that duration (time synchronization, Step 2). ErrorTargetNotInterceptable when
// no T in the range is feasible.
Result intercept_by_search(const SynchronizationAxes& axes, std::span<const bool> moving,
                           double lower, double upper, const DurationRequest& request,
                           double& duration) noexcept;

}  // namespace otgen
