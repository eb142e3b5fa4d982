// Closed control loops, run the way users run otgen: every cycle Generator::update plans from
// the state it commanded the cycle before (output.new_state fed back into input.current), until
// Result::Finished, then the target is held for a number of cycles. Shared by the closed-loop
// tests (test_closed_loop.cpp) and the census program (tools/closed_loop_census.cpp); no
// Google Test here.
//
// Problems are those of sync_property::random_problem (1-7 axes, starts inside, on limits,
// degenerated; targets at rest and moving, position and velocity interfaces), with a cycle time
// drawn so that the first plan spans 5 to 400 cycles (not a multiple of the cycle: sub-cycle
// remainders are the rule).
//
// Checks, every cycle:
// - no error result;
// - every plan passes the independent verifier (tools/cli/verifier/verifier.hpp) on every axis,
// from the
//   state it starts at: it ends at its target and keeps the limits (a degenerated start's
//   shrinking excess allowed); with Feedback::Follow only the first cycle plans;
// - Bellman: the plan from a state of the previous plan ends when the previous plan did
//   (duration = previous duration - cycle, to kBellman relative to the first plan's duration);
//   checked with Synchronization::None and for single-axis loops, where the optimum is unique
//   in time, and reported (not failed) for the synchronized modes; with Feedback::Measured
//   reported only (a state read back a few ulps off is another problem);
// - the loop finishes in the cycle the first plan predicts (ceil(T / cycle); measured, within a
//   cycle of it, or of a later plan's where the reading moved it: a plan that moves the finish
//   by more than a cycle is the reading's doing only where the same cycle planned from the state
//   commanded, as it was, still finishes as predicted; otherwise that is a failure), and once
//   finished
//   stays finished for kHoldCycles while the target is held (an axis that met a moving target
//   moves on with the target's velocity and acceleration; with Feedback::Replan only targets
//   that stay where they are met are held, the others the axis has to come back to).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "support/sync_property.hpp"

namespace otgen::testing::closed_loop {

// Replanning from a state of an optimal trajectory arrives at the same time, to this relative
// to the trajectory's duration.
constexpr double kBellman = 1e-9;
constexpr std::size_t kHoldCycles = 200;

// How the commanded state comes back. Follow: Generator::update with new_state fed back (the
// trajectory is followed, planned once). Replan: Generator::calculate every cycle from the
// fed-back state (memoryless replanning: every cycle solves a problem at a state of the last
// plan, down to sub-cycle remainders and arrival residuals). Measured: Generator::update with
// the commanded state as a sensor would read it back, each position and velocity moved by up to
// kMeasuredUlps ulps either way (a state within the rounding of the one commanded, which the
// plan cannot tell from it): every cycle plans anew from a state next to the last plan's.
enum class Feedback { Follow, Replan, Measured };
constexpr int kMeasuredUlps = 2;

struct Loop {
  sync_property::SyncProblem problem;
  Synchronization sync = Synchronization::Time;
  double cycle = 0.001;
  Feedback feedback = Feedback::Follow;
  std::uint64_t noise_seed = 0;  // Feedback::Measured's readings
};

// The loop of `index`: a random problem, one of the four synchronizations, a cycle time.
Loop random_loop(std::uint64_t base_seed, std::size_t axes, std::size_t index,
                 double velocity_share, Feedback feedback = Feedback::Follow);

struct LoopOutcome {
  bool passed = true;
  std::size_t cycles = 0;           // cycles until Finished (or until the failure)
  std::size_t expected_cycles = 0;  // ceil(first duration / cycle)
  double first_duration = 0.0;
  double worst_bellman = 0.0;     // largest |duration - (previous - cycle)| / first duration
  bool bellman_checked = false;   // Bellman is a failure for this loop (see the header)
  std::size_t reading_jumps = 0;  // measured: plans whose finish the reading moved (header)
  std::string failure;            // the first failed check, with the cycle and the state
  std::string reproducer;         // the failing cycle's problem as problem-file lines
};

// With `trace`, prints every cycle's plan (a diagnostic).
LoopOutcome run_loop(const Loop& loop, bool trace = false);

}  // namespace otgen::testing::closed_loop
