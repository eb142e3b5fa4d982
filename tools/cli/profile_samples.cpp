#include "profile_samples.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <array>
#include <string>
#include <vector>

#include "number_format.hpp"

namespace otgen::cli {

namespace {

// Sample i of `count` from 0 to duration inclusive; the last one is exactly the duration
// (not a rounded i * dt).
double sample_time(std::size_t i, std::size_t count, double duration) {
  const std::size_t intervals = count > 1 ? count - 1 : 1;
  return i == intervals ? duration
                        : duration * static_cast<double>(i) / static_cast<double>(intervals);
}

}  // namespace

void write_samples(std::ostream& os, const Profile& profile, std::size_t count) {
  os << "t,p,v,a,j\n";
  for (std::size_t i = 0; i < count; ++i) {
    const double time = sample_time(i, count, profile.duration);
    double jerk = 0.0;
    const State s = profile.at_time(time, &jerk);
    const std::array<double, 5> row = {time, s.p, s.v, s.a, jerk};
    os << join_doubles(row, ",") << '\n';
  }
}

void write_samples(std::ostream& os, std::size_t axes, double duration, const AxisSampler& state_at,
                   std::size_t count) {
  os << 't';
  for (std::size_t k = 0; k < axes; ++k) fmt::print(os, ",p_{0},v_{0},a_{0},j_{0}", k);
  os << '\n';
  std::vector<double> row;
  for (std::size_t i = 0; i < count; ++i) {
    const double time = sample_time(i, count, duration);
    row.assign(1, time);
    for (std::size_t k = 0; k < axes; ++k) {
      double jerk = 0.0;
      const State s = state_at(k, time, &jerk);
      row.insert(row.end(), {s.p, s.v, s.a, jerk});
    }
    os << join_doubles(row, ",") << '\n';
  }
}

void write_samples(std::ostream& os, std::span<const Profile> profiles, double duration,
                   std::size_t count) {
  write_samples(
      os, profiles.size(), duration,
      [&](std::size_t k, double time, double* jerk) { return profiles[k].at_time(time, jerk); },
      count);
}

}  // namespace otgen::cli
