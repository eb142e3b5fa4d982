// Bellman consistency of one axis, shared by the property test (test_bellman.cpp) and the
// census program (tools/bellman_census.cpp): the random problems of the property tests are
// solved, and replanned from the optimal trajectory's own state at a random t and just before
// its end; the replan must arrive when the trajectory does, T' = T - t, to kBellman T plus
// what the rounding of the positions resolves (duration_spread). No Google Test here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "otgen/otgen.hpp"

namespace otgen::testing::bellman {

constexpr std::uint64_t kSeed = 20261216;
constexpr double kBellman = 1e-9;
constexpr double kResolutionUlps = 2.0;
constexpr double kResolutionDenormals = 4.0;

// The replan times of a trajectory of duration T: a random one and two just before the end.
constexpr std::size_t kReplanKinds = 3;
constexpr const char* kReplanKindNames[kReplanKinds] = {"random t", "1e-4 T left", "1e-7 T left"};

// How far the minimum duration from `problem` moves when its start or its target moves by
// kResolutionUlps ulps of the positions (either way; at least kResolutionDenormals of the
// smallest denormals), or its start's velocity or acceleration by kResolutionDenormals of the
// smallest denormals: the sampled state is rounded there.
// The spread of those four solves among themselves, so that a miss of the solve under test
// does not widen its own allowance.
double duration_spread(AxisProblem problem);

// The time the slower of the start's and the target's velocities (denormal residuals aside)
// takes over kResolutionUlps ulps of the positions: how far the rounding of a sampled state
// leaves a cruise's remainder unresolved (0 where neither moves).
double position_rounding_time(const AxisProblem& problem);

// One replan of one axis.
struct OneAxisReplan {
  std::size_t kind = 0;  // index into kReplanKindNames
  double t = 0.0;        // the replan time on the first trajectory
  double T = 0.0;        // the first trajectory's duration
  AxisProblem replan;    // from the state at t
  Result result = Result::Working;
  double duration = 0.0;  // the replan's duration (when not an error)
  double allowed = 0.0;   // the deviation from T - t allowed
  Profile first;          // the first trajectory's profile
  bool error() const { return is_error(result); }
  bool off_remainder() const;
};

// Solves random problem `index` (one axis) and replans it at each kind of time; `visit` is
// called with every replan. Returns false where the first solve fails or has zero duration.
template <class Visit>
bool replan_one_axis(std::size_t index, Visit&& visit);

bool first_solve(std::size_t index, AxisProblem& problem, AxisSolution& first);
std::array<double, kReplanKinds> replan_times(std::size_t index, double T);
void replan(const AxisProblem& problem, const AxisSolution& first, std::size_t kind, double t,
            OneAxisReplan& out);

// One replan of time-synchronized axes (Generator::calculate) from the states at t of the
// first synchronized trajectory (the axes that arrived before t left out: held, as in a loop).
struct SynchronizedReplan {
  std::size_t index = 0;  // the problem
  std::size_t axes = 0;
  std::size_t kind = 0;                 // index into kReplanKindNames
  double t = 0.0;                       // the replan time on the first trajectory
  double T = 0.0;                       // the first trajectory's duration
  InputParameter<kDynamicDOFs> input;   // the first plan's input
  InputParameter<kDynamicDOFs> replan;  // from the states at t
  Result result = Result::Working;
  double duration = 0.0;  // the replan's duration (when not an error)
  double allowed = 0.0;   // the deviation from T - t allowed
  bool error() const { return is_error(result); }
  bool off_remainder() const;
};

// Replans r.input (time-synchronized; its first trajectory `first`) from the states of `first`
// at t: sets r.t, r.T, r.replan, r.result, r.duration and r.allowed.
void replan_synchronized_at(const Trajectory<kDynamicDOFs>& first, double t,
                            Generator<kDynamicDOFs>& generator, SynchronizedReplan& r);

// The axis count of synchronized problem `index`: 2 to kMaxAxes in turn.
std::size_t synchronized_axes(std::size_t index);

// Solves random synchronized problem `index` (time synchronization) and replans it at each
// kind of time; `visit` is called with every replan. Returns false where the first plan fails
// or has zero duration.
bool replan_synchronized(std::size_t index, Generator<kDynamicDOFs>& generator,
                         void (*visit)(const SynchronizedReplan&, void*), void* context);
template <class Visit>
bool replan_synchronized(std::size_t index, Generator<kDynamicDOFs>& generator, Visit&& visit) {
  return replan_synchronized(
      index, generator, [](const SynchronizedReplan& r, void* c) { (*static_cast<Visit*>(c))(r); },
      &visit);
}

// The replan's input as lines of the problem-file format (tests/data/README.md), with `id`.
std::string input_csv(const InputParameter<kDynamicDOFs>& input, const std::string& id);

template <class Visit>
bool replan_one_axis(std::size_t index, Visit&& visit) {
  AxisProblem problem;
  AxisSolution first;
  if (!first_solve(index, problem, first)) return false;
  const auto times = replan_times(index, first.optimal.duration);
  for (std::size_t kind = 0; kind < kReplanKinds; ++kind) {
    OneAxisReplan r;
    replan(problem, first, kind, times[kind], r);
    visit(r);
  }
  return true;
}

}  // namespace otgen::testing::bellman
