// A consumer's first program: plans a two-axis move with otgen::Generator and checks it.
// Exit status 0 only if the trajectory is the known time-optimal one and ends on the target.
#include <cmath>
#include <cstdio>

#include "otgen/otgen.hpp"

int main() {
  otgen::InputParameter<2> input;
  // Axis 0: rest to rest over 10 with vmax = amax = jmax = 1 reaches every limit: 2 s
  // to full speed, 8 s at it, 2 s to stop, 12 s. Axis 1 is synchronized to it.
  input.current[0] = {0.0, 0.0, 0.0};
  input.target[0] = {10.0, 0.0, 0.0};
  input.current[1] = {1.0, 0.0, 0.0};
  input.target[1] = {-2.0, 0.0, 0.0};
  for (otgen::Limits& l : input.limits) l = {1.0, -1.0, 1.0, -1.0, 1.0};
  input.synchronization = otgen::Synchronization::Time;

  otgen::Generator<2> generator(0.001);
  otgen::Trajectory<2> trajectory;
  const otgen::Result result = generator.calculate(input, trajectory);
  if (otgen::is_error(result)) {
    std::fprintf(stderr, "calculate failed: %s\n", otgen::result_name(result));
    return 1;
  }
  const double duration = trajectory.duration();
  if (std::abs(duration - 12.0) > 1e-9) {
    std::fprintf(stderr, "duration %.17g, expected 12\n", duration);
    return 1;
  }
  for (std::size_t k = 0; k < 2; ++k) {
    const otgen::State end = trajectory.profile(k).at_time(duration);
    const otgen::State& goal = input.target[k];
    if (std::abs(end.p - goal.p) > 1e-9 || std::abs(end.v) > 1e-9 || std::abs(end.a) > 1e-9) {
      std::fprintf(stderr, "axis %zu ends at (%g, %g, %g)\n", k, end.p, end.v, end.a);
      return 1;
    }
  }
  std::printf("otgen consumer: 2 axes, %.6f s, on target\n", duration);
  return 0;
}
