// A point-to-point move of three axes: plan once, sample the trajectory, ask where it goes.
// Exits non-zero when the trajectory does not do what it should (ctest runs it).
#include <cmath>
#include <cstdio>

#include "otgen/otgen.hpp"

int main() {
  otgen::Generator<3> generator(0.001);  // the control cycle: 1 ms
  otgen::InputParameter<3> input;
  input.current = {otgen::State{0.0, 0.0, 0.0}, otgen::State{0.0, 0.4, 0.0},
                   otgen::State{0.5, 0.0, 0.0}};
  input.target = {otgen::State{1.0, 0.0, 0.0}, otgen::State{-0.5, 0.0, 0.0},
                  otgen::State{0.7, 0.1, 0.0}};
  // vmax, vmin, amax, amin, jmax: every axis needs them (there are no defaults).
  input.limits.fill(otgen::Limits{1.0, -1.0, 2.0, -2.0, 10.0});

  otgen::Trajectory<3> trajectory;
  const otgen::Result result = generator.calculate(input, trajectory);
  if (result != otgen::Result::Working) {
    std::fprintf(stderr, "calculate: %s\n", otgen::result_name(result));
    return 1;
  }
  std::printf("duration %.6f s (calculated in %.1f us), synchronization: %s\n",
              trajectory.duration(), trajectory.calculation_duration(),
              otgen::synchronization_name(trajectory.synchronization_applied()));

  std::array<otgen::State, 3> states;
  for (int i = 0; i <= 10; ++i) {
    const double time = trajectory.duration() * i / 10;
    trajectory.at_time(time, states);
    std::printf("t %.4f  p %9.6f %9.6f %9.6f\n", time, states[0].p, states[1].p, states[2].p);
  }

  // Axis 1 starts moving away from its target: it turns around above its start.
  const otgen::PositionExtrema extrema = trajectory.position_extrema(1);
  std::printf("axis 1: min %.6f at %.4f s, max %.6f at %.4f s\n", extrema.min, extrema.time_min,
              extrema.max, extrema.time_max);
  const std::optional<double> halfway = trajectory.first_time_at_position(0, 0.5);
  if (halfway) std::printf("axis 0 passes 0.5 at %.6f s\n", *halfway);

  // Checks: every axis ends on its target together with the others, the extrema are where
  // the axis is, and axis 0 is at 0.5 when it first passes it.
  bool ok = trajectory.synchronization_applied() == otgen::Synchronization::Time;
  trajectory.at_time(trajectory.duration(), states);
  for (std::size_t k = 0; k < 3; ++k) {
    ok = ok && std::abs(states[k].p - input.target[k].p) < 1e-9 &&
         std::abs(states[k].v - input.target[k].v) < 1e-9 &&
         std::abs(trajectory.profile(k).duration - trajectory.duration()) < 1e-9;
  }
  trajectory.at_time(extrema.time_max, states);
  ok = ok && extrema.max > input.current[1].p &&
       std::abs(extrema.min - input.target[1].p) < 1e-12 &&
       std::abs(states[1].p - extrema.max) < 1e-12 && std::abs(states[1].v) < 1e-12;
  trajectory.at_time(halfway.value_or(-1.0), states);
  ok = ok && halfway && std::abs(states[0].p - 0.5) < 1e-12;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
