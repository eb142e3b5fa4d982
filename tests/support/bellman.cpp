#include "support/bellman.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/sync_property.hpp"

namespace otgen::testing::bellman {

namespace {
double resolution_ulp(const AxisProblem& p) {
  const double magnitude = std::max(std::abs(p.start.p), std::abs(p.target.p));
  return kResolutionUlps * std::numeric_limits<double>::epsilon() * magnitude;
}
}  // namespace

double duration_spread(AxisProblem problem) {
  if (problem.interface != Interface::Position) return 0.0;
  const double step = resolution_ulp(problem);
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  AxisSolution s;
  for (double* moved_p : {&problem.target.p, &problem.start.p}) {
    const double original = *moved_p;
    for (const double sign : {-1.0, 1.0}) {
      *moved_p = original + sign * step;
      if (!is_error(solve_axis(problem, s))) {
        lowest = std::min(lowest, s.optimal.duration);
        highest = std::max(highest, s.optimal.duration);
      }
    }
    *moved_p = original;
  }
  return highest >= lowest ? highest - lowest : 0.0;
}

bool OneAxisReplan::off_remainder() const {
  return !error() && std::abs(duration - (T - t)) > allowed;
}

bool first_solve(std::size_t index, AxisProblem& problem, AxisSolution& first) {
  problem = sync_property::random_problem(kSeed, 1, index).axis[0].problem;
  return !is_error(solve_axis(problem, first)) && first.optimal.duration > 0.0;
}

std::array<double, kReplanKinds> replan_times(std::size_t index, double T) {
  sync_property::Rng rng(kSeed + index);
  return {rng.uniform(0.0, T), T * (1.0 - 1e-4), T * (1.0 - 1e-7)};
}

void replan(const AxisProblem& problem, const AxisSolution& first, std::size_t kind, double t,
            OneAxisReplan& out) {
  out.kind = kind;
  out.t = t;
  out.T = first.optimal.duration;
  out.first = first.optimal;
  out.replan = problem;
  out.replan.start = first.optimal.at_time(t);
  AxisSolution again;
  out.result = solve_axis(out.replan, again);
  if (out.error()) return;
  out.duration = again.optimal.duration;
  out.allowed = kBellman * out.T + duration_spread(out.replan);
}

}  // namespace otgen::testing::bellman
