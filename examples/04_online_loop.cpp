// The control loop: one update per cycle, its commanded state fed back with pass_to_input.
// While the input stays as it was, update follows the trajectory it planned (nothing is
// calculated); a new target plans anew from the current state. Exits non-zero when wrong.
#include <cmath>
#include <cstdio>

#include "otgen/otgen.hpp"

int main() {
  constexpr double kCycle = 0.001;
  otgen::Generator<2> generator(kCycle);
  otgen::InputParameter<2> input;
  input.current = {otgen::State{0.0, 0.0, 0.0}, otgen::State{0.0, 0.0, 0.0}};
  input.target = {otgen::State{1.0, 0.0, 0.0}, otgen::State{-0.5, 0.0, 0.0}};
  input.limits.fill(otgen::Limits{1.0, -1.0, 2.0, -2.0, 10.0});
  // Durations in whole cycles: the loop ends exactly on a cycle.
  input.duration_discretization = otgen::DurationDiscretization::Discrete;

  otgen::OutputParameter<2> output;
  otgen::Result result = otgen::Result::Working;
  int cycles = 0, calculations = 0;
  double longest_calculation = 0.0;
  while (result == otgen::Result::Working && cycles < 100000) {
    if (cycles == 500) input.target[0] = {2.0, 0.0, 0.0};  // the goal moves on
    result = generator.update(input, output);
    if (otgen::is_error(result)) {
      std::fprintf(stderr, "cycle %d: %s\n", cycles, otgen::result_name(result));
      return 1;
    }
    if (output.new_calculation) {
      ++calculations;
      longest_calculation = std::max(longest_calculation, output.calculation_duration);
      std::printf("cycle %d: planned %.3f s\n", cycles, output.trajectory.duration());
    }
    output.pass_to_input(input);  // the command becomes the next cycle's current state
    ++cycles;
  }
  std::printf("%s after %d cycles, %d calculations (longest %.1f us)\n", otgen::result_name(result),
              cycles, calculations, longest_calculation);
  bool ok = result == otgen::Result::Finished && calculations == 2;
  for (std::size_t k = 0; k < 2; ++k) {
    ok = ok && std::abs(input.current[k].p - input.target[k].p) < 1e-9 &&
         std::abs(input.current[k].v) < 1e-9;
  }
  // The second plan took a whole number of cycles, and the loop ended on its last one.
  const double planned_cycles = output.trajectory.duration() / kCycle;
  ok = ok && std::abs(planned_cycles - std::round(planned_cycles)) < 1e-6 &&
       std::abs(output.time - output.trajectory.duration()) < 1e-9;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
