#include "profile_samples.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <array>

#include "number_format.hpp"

namespace otgen::cli {

void write_samples(std::ostream& os, const Profile& profile, std::size_t count) {
  os << "t,p,v,a,j\n";
  const std::size_t intervals = count > 1 ? count - 1 : 1;
  for (std::size_t i = 0; i < count; ++i) {
    // The last sample is exactly the duration (not a rounded i * dt).
    const double time =
        i == intervals ? profile.duration
                       : profile.duration * static_cast<double>(i) / static_cast<double>(intervals);
    double jerk = 0.0;
    const State s = profile.at_time(time, &jerk);
    const std::array<double, 5> row = {time, s.p, s.v, s.a, jerk};
    os << join_doubles(row, ",") << '\n';
  }
}

}  // namespace otgen::cli
