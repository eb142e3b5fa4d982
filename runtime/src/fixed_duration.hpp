// Step 2 inside the runtime: solve_fixed_duration (otgen/axis.hpp) with a choice of how far it
// goes where the shapes find nothing.
#pragma once

#include <cstddef>
#include <cstdint>

#include "otgen/axis.hpp"

namespace otgen::detail {

// All: every last resort (otgen/axis.hpp). WithoutSecondSearch: not those that search the shapes
// a second time (after settling the acceleration of a start inside the limits; to the start of
// the target's last ramp), for a duration tried on the chance that it works (the slowest axis'
// minimum that another axis' valid profiles put in an inoperative interval: a search there
// usually fails, and the synchronization has a later duration to go on to). FirstPlainPass: of
// the shapes' search only the previous cycle's shape and the plain pass toward the preferred
// direction, for such a duration deep inside a wide interval (where a search succeeds, in a
// control loop, it is by those: synchronization.cpp).
enum class Step2Resorts : std::uint8_t { All, WithoutSecondSearch, FirstPlainPass };

Result solve_fixed_duration(const AxisProblem& problem, double duration, Profile& out,
                            Direction first, int preferred_slot, std::size_t* shapes_tried,
                            const Profile* own_optimum, Step2Resorts resorts) noexcept;

}  // namespace otgen::detail
