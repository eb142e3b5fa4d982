// Questions about one axis' motion along a profile that a control loop or a planner asks: where
// the position goes (its extrema and when), and when the axis first passes a position. The
// motion is piecewise cubic (constant jerk per phase, the brake's phases included), so both
// are answered exactly per phase: extrema at phase ends or where v = 0 inside a phase (a
// quadratic), positions as roots of a cubic. No allocation, no exceptions, bounded work.
#pragma once

#include <optional>

#include "otgen/types.hpp"

namespace otgen {

struct PositionExtrema {
  double min = 0.0;       // the smallest position
  double max = 0.0;       // the largest position
  double time_min = 0.0;  // the first time the position is min
  double time_max = 0.0;  // the first time the position is max
};

// The position's extrema over [0, horizon]; a negative horizon means the profile's duration.
// Beyond the duration the axis continues with its final velocity and acceleration (as
// Profile::at_time does), so an axis that arrives before the trajectory ends is followed on.
PositionExtrema position_extrema(const Profile& profile, double horizon = -1.0) noexcept;

// The first time in [after, horizon] (horizon as above) at which the axis is at `position`,
// or nothing when it never is there.
std::optional<double> first_time_at_position(const Profile& profile, double position,
                                             double after = 0.0, double horizon = -1.0) noexcept;

}  // namespace otgen
