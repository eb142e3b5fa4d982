// Evenly spaced samples of a profile, as CSV t,p,v,a,j (for `otgen plan --samples`).
#pragma once

#include <cstddef>
#include <ostream>

#include "otgen/types.hpp"

namespace otgen::cli {

inline constexpr std::size_t kDefaultSampleCount = 1000;

// Writes a header and `count` samples from t = 0 to t = duration inclusive.
void write_samples(std::ostream& os, const Profile& profile,
                   std::size_t count = kDefaultSampleCount);

}  // namespace otgen::cli
