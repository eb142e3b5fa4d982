// A valid profile of one duration made one of a duration close by: where Step 2 loses a
// profile to rounding at an extreme scale, the neighbouring Step-1 profile still describes it.
#pragma once

#include "otgen/axis.hpp"

namespace otgen::detail {

// Where revalidated() changes the profile: its zero-jerk phase `place` (below kPhases), a hold
// before its first phase (kBeforeFirst: of a profile without a brake), or nowhere (kNowhere).
inline constexpr std::size_t kBeforeFirst = kPhases;
inline constexpr std::size_t kNowhere = kPhases + 1;

// `near` (of any interface) with `by` added at `place`, validated as a profile of `problem`
// from its start, after the brake, as Step 1 validates its candidates (the end state with the
// positions' own resolution, the limits), and built into `out` as Step 1 builds its profiles
// (its start the problem's, its end anchored on the target). False where it does not validate.
bool revalidated(const AxisProblem& problem, const Profile& near, std::size_t place, double by,
                 Profile& out) noexcept;

// `near`, a valid profile of `problem` (fixed target), made one of `duration`: the difference
// added to one of its zero-jerk phases (a hold or a cruise; shortened where it is negative) or,
// where it has no brake and the difference is positive, as a hold before its first phase; the
// places that move the end state least first, each kept only where it revalidates. A hold at
// acceleration a lengthened by d moves the end velocity by a d: at a remainder of 0.001 s at
// 2e8 m, 5.8e-6 m/s and 1.2e-7 m/s^2, Step 2 found no profile 2.8e-10 s shorter, where
// shortening the hold misses the target velocity by 3e-17 m/s. False where no place takes the
// difference. Bounded: kPhases + 1 validations.
bool stretched_profile(const AxisProblem& problem, const Profile& near, double duration,
                       Profile& out) noexcept;

}  // namespace otgen::detail
