// Phase synchronization: axes whose start and target lie on one line move along that straight
// line (Kröger's homothetic motion); otherwise the trajectory falls back to time
// synchronization and says why. Exits non-zero when the result is wrong.
#include <cmath>
#include <cstdio>

#include "otgen/otgen.hpp"

int main() {
  otgen::Generator<3> generator(0.001);
  otgen::InputParameter<3> input;
  input.synchronization = otgen::Synchronization::Phase;
  input.current = {otgen::State{0.0, 0.0, 0.0}, otgen::State{1.0, 0.0, 0.0},
                   otgen::State{-1.0, 0.0, 0.0}};
  input.target = {otgen::State{2.0, 0.0, 0.0}, otgen::State{0.0, 0.0, 0.0},
                  otgen::State{0.0, 0.0, 0.0}};  // displacements 2, -1, 1: one line
  input.limits.fill(otgen::Limits{1.0, -1.0, 1.0, -1.0, 2.0});

  otgen::Trajectory<3> trajectory;
  otgen::Result result = generator.calculate(input, trajectory);
  if (result != otgen::Result::Working) {
    std::fprintf(stderr, "calculate: %s\n", otgen::result_name(result));
    return 1;
  }
  std::printf("duration %.6f s, synchronization: %s\n", trajectory.duration(),
              otgen::synchronization_name(trajectory.synchronization_applied()));
  bool ok = trajectory.synchronization_applied() == otgen::Synchronization::Phase;
  // On the line: every axis has covered the same share of its displacement at every time.
  std::array<otgen::State, 3> states;
  double largest_deviation = 0.0;
  for (int i = 0; i <= 100; ++i) {
    trajectory.at_time(trajectory.duration() * i / 100, states);
    const double share = (states[0].p - input.current[0].p) / 2.0;
    for (std::size_t k = 1; k < 3; ++k) {
      const double displacement = input.target[k].p - input.current[k].p;
      const double deviation = (states[k].p - input.current[k].p) / displacement - share;
      largest_deviation = std::max(largest_deviation, std::abs(deviation));
    }
  }
  std::printf("largest deviation from the line: %.3g\n", largest_deviation);
  ok = ok && largest_deviation < 1e-12;

  // A start velocity across the line: no straight line exists, time synchronization it is.
  input.current[2].v = 0.5;
  result = generator.calculate(input, trajectory);
  std::printf("with a start velocity off the line: %s, synchronization: %s (%s)\n",
              otgen::result_name(result),
              otgen::synchronization_name(trajectory.synchronization_applied()),
              otgen::phase_fallback_name(trajectory.phase_fallback()));
  ok = ok && result == otgen::Result::Working &&
       trajectory.synchronization_applied() == otgen::Synchronization::Time &&
       trajectory.phase_fallback() == otgen::PhaseFallback::Collinearity;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
