// Every numerical tolerance of the runtime, in one place. Values are relative to the
// normalized problem (jMax = 1, largest |acceleration limit| = 1), see normalization.hpp.
#pragma once

namespace otgen::tolerance {

// A duration this far below zero (relative to the profile's duration) is rounding: clamp it.
inline constexpr double kNegativeDuration = 1e-10;
// Final state accepted by the solver's validation, relative to the state's scale.
inline constexpr double kFinalPosition = 1e-10;
inline constexpr double kFinalVelocity = 1e-10;
inline constexpr double kFinalAcceleration = 1e-11;
// A limit is kept when exceeded by at most this, relative to the limit.
inline constexpr double kLimit = 1e-13;
// Input checks: a start or target state on a limit stays valid up to this relative excess.
inline constexpr double kInputOnLimit = 1e-12;
// Two valid profiles whose durations agree to this are the same profile.
inline constexpr double kSameDuration = 1e-12;

}  // namespace otgen::tolerance
