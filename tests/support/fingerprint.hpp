// A fingerprint of the runtime's results on seeded random problems with nothing free: every
// bit of every result code, duration, segment and valid profile of solve_axis, and of the
// profiles of Generator (time and phase synchronization, a minimum duration), hashed with
// FNV-1a. Header only and self-contained (std::mt19937_64 and portable conversions, the API
// of otgen/otgen.hpp as of commit a04f74c), so that the same code built against an older
// runtime gives that runtime's fingerprint: tests/data/free_none_fingerprint.txt holds the
// one of commit a04f74c (before free target components), and the test checks that nothing
// free still gives exactly those results (tests/test_free_components.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "otgen/otgen.hpp"

namespace otgen::testing {

class Fingerprint {
 public:
  void add(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) {
      hash_ ^= (x >> (8 * i)) & 0xff;
      hash_ *= 0x100000001b3ull;
    }
  }
  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    add(bits);
  }
  void add(const Profile& p) {
    for (double x : p.brake_t) add(x);
    for (double x : p.brake_j) add(x);
    for (double x : p.t) add(x);
    for (double x : p.j) add(x);
    for (const State& s : p.boundary) {
      add(s.p);
      add(s.v);
      add(s.a);
    }
    add(p.duration);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

class FingerprintRng {
 public:
  explicit FingerprintRng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo, double hi) {
    return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uniform());
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

inline void random_axis(FingerprintRng& rng, State& start, State& target, Limits& l,
                        Interface& interface) {
  l.vmax = rng.log_uniform(0.01, 100);
  l.vmin = rng.chance(0.5) ? -l.vmax : -rng.log_uniform(0.01, 100);
  l.amax = rng.log_uniform(0.01, 100);
  l.amin = rng.chance(0.5) ? -l.amax : -rng.log_uniform(0.01, 100);
  l.jmax = rng.log_uniform(0.01, 100);
  interface = rng.chance(0.2) ? Interface::Velocity : Interface::Position;
  // Starts inside and (one in ten) outside the limits; targets at rest and moving.
  const double out = rng.chance(0.1) ? 1.5 : 0.9;
  start = {rng.uniform(-10, 10), rng.chance(0.3) ? 0.0 : out * rng.uniform(l.vmin, l.vmax),
           rng.chance(0.3) ? 0.0 : out * rng.uniform(l.amin, l.amax)};
  target = {rng.uniform(-10, 10), rng.chance(0.5) ? 0.0 : 0.5 * rng.uniform(l.vmin, l.vmax),
            rng.chance(0.5) ? 0.0 : 0.5 * rng.uniform(l.amin, l.amax)};
}

// A Generator problem of 1 to 4 such axes: time, phase or time-if-necessary synchronization, a
// fifth with a minimum duration.
inline InputParameter<kDynamicDOFs> random_generator_input(FingerprintRng& rng) {
  const std::size_t n = 1 + static_cast<std::size_t>(rng.uniform() * 4);
  InputParameter<kDynamicDOFs> input(n);
  for (std::size_t k = 0; k < n; ++k) {
    random_axis(rng, input.current[k], input.target[k], input.limits[k], input.interface[k]);
  }
  const double mode = rng.uniform();
  input.synchronization = mode < 0.5    ? Synchronization::Time
                          : mode < 0.75 ? Synchronization::Phase
                                        : Synchronization::TimeIfNecessary;
  input.minimum_duration = rng.chance(0.2) ? rng.uniform(0, 10) : 0.0;
  return input;
}

// `problems` single-axis solves and problems / 10 Generator calculations of 1 to 4 axes.
inline std::uint64_t results_fingerprint(std::size_t problems) {
  Fingerprint f;
  FingerprintRng rng(0x5eed2026);
  for (std::size_t i = 0; i < problems; ++i) {
    AxisProblem p;
    random_axis(rng, p.start, p.target, p.limits, p.interface);
    AxisSolution s;
    const Result r = solve_axis(p, s);
    f.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(r)));
    if (is_error(r)) continue;
    f.add(static_cast<std::uint64_t>(s.valid_count));
    f.add(s.optimal);
    for (std::size_t k = 0; k < s.valid_count; ++k) f.add(s.valid[k].duration);
  }
  for (std::size_t i = 0; i < problems / 10; ++i) {
    const InputParameter<kDynamicDOFs> input = random_generator_input(rng);
    const std::size_t n = input.size();
    Generator<kDynamicDOFs> generator(0.001);
    Trajectory<kDynamicDOFs> trajectory;
    const Result r = generator.calculate(input, trajectory);
    f.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(r)));
    if (is_error(r)) continue;
    f.add(trajectory.duration());
    for (std::size_t k = 0; k < n; ++k) f.add(trajectory.profile(k));
  }
  return f.value();
}

}  // namespace otgen::testing
