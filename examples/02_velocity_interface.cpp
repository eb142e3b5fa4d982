// The velocity interface: target velocities and accelerations, positions free. A velocity
// axis needs only its acceleration and jerk limits. Exits non-zero when the result is wrong.
#include <cmath>
#include <cstdio>

#include "otgen/otgen.hpp"

int main() {
  otgen::Generator<2> generator(0.001);
  otgen::InputParameter<2> input;
  input.interface.fill(otgen::Interface::Velocity);
  input.current = {otgen::State{0.0, 0.5, 0.0}, otgen::State{2.0, 0.0, 0.3}};
  input.target = {otgen::State{0.0, -1.0, 0.0}, otgen::State{0.0, 1.5, 0.0}};  // p ignored
  input.limits.fill(otgen::Limits{.amax = 2.0, .amin = -2.0, .jmax = 5.0});    // no vmax, vmin

  otgen::Trajectory<2> trajectory;
  const otgen::Result result = generator.calculate(input, trajectory);
  if (result != otgen::Result::Working) {
    std::fprintf(stderr, "calculate: %s\n", otgen::result_name(result));
    return 1;
  }
  std::printf("duration %.6f s; own minimum durations %.6f s, %.6f s\n", trajectory.duration(),
              trajectory.independent_min_durations()[0], trajectory.independent_min_durations()[1]);
  std::array<otgen::State, 2> states;
  trajectory.at_time(trajectory.duration(), states);
  bool ok = true;
  for (std::size_t k = 0; k < 2; ++k) {
    std::printf("axis %zu ends at p %.6f, v %.6f, a %.6f\n", k, states[k].p, states[k].v,
                states[k].a);
    ok = ok && std::abs(states[k].v - input.target[k].v) < 1e-9 &&
         std::abs(states[k].a - input.target[k].a) < 1e-9;
  }

  // A position axis does need its velocity limits: leaving them unset is an input error.
  input.interface[1] = otgen::Interface::Position;
  const otgen::Result missing = generator.calculate(input, trajectory);
  std::printf("axis 1 as a position axis without vmax, vmin: %s\n", otgen::result_name(missing));
  ok = ok && missing == otgen::Result::ErrorMissingLimit;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
