// Evenly spaced samples of a profile, as CSV t,p,v,a,j, or of several axes' profiles, as
// t,p_0,v_0,a_0,j_0,p_1,... (for `otgen plan --samples`).
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <span>

#include "otgen/types.hpp"

namespace otgen::cli {

inline constexpr std::size_t kDefaultSampleCount = 1000;

// Writes a header and `count` samples from t = 0 to t = duration inclusive.
void write_samples(std::ostream& os, const Profile& profile,
                   std::size_t count = kDefaultSampleCount);

// Several axes: a header t,p_0,v_0,a_0,j_0,p_1,... (axis k's columns 2 + 4k .. 5 + 4k) and
// `count` samples from t = 0 to t = duration inclusive (an axis that has arrived holds its
// final motion).
void write_samples(std::ostream& os, std::span<const Profile> profiles, double duration,
                   std::size_t count = kDefaultSampleCount);

// The same for any trajectory of `axes` axes: state_at(k, t, &jerk) is axis k's state at t.
using AxisSampler = std::function<State(std::size_t, double, double*)>;
void write_samples(std::ostream& os, std::size_t axes, double duration, const AxisSampler& state_at,
                   std::size_t count = kDefaultSampleCount);

}  // namespace otgen::cli
