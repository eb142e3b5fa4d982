#include "support/bellman.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "support/sync_property.hpp"

namespace otgen::testing::bellman {

namespace {
// (At least the smallest denormals' spacing: a position sampled 1e-109 s into a motion at
// 1e-214 m/s underflows to zero, and the remainder's duration goes with what it lost.)
double resolution_ulp(const AxisProblem& p) {
  const double magnitude = std::max(std::abs(p.start.p), std::abs(p.target.p));
  return std::max(kResolutionUlps * std::numeric_limits<double>::epsilon() * magnitude,
                  kResolutionDenormals * std::numeric_limits<double>::denorm_min());
}
}  // namespace

double duration_spread(AxisProblem problem) {
  if (problem.interface != Interface::Position) return 0.0;
  const double step = resolution_ulp(problem);
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  AxisSolution s;
  // (A denormal velocity or acceleration is rounded to the smallest denormals' spacing: 1e-318
  // has five digits. Where those steps move nothing, nothing is solved.)
  const double denormals = kResolutionDenormals * std::numeric_limits<double>::denorm_min();
  const std::pair<double*, double> moves[] = {{&problem.target.p, step},
                                              {&problem.start.p, step},
                                              {&problem.start.v, denormals},
                                              {&problem.start.a, denormals}};
  for (const auto& [moved, by] : moves) {
    const double original = *moved;
    for (const double sign : {-1.0, 1.0}) {
      *moved = original + sign * by;
      if (*moved != original && !is_error(solve_axis(problem, s))) {
        lowest = std::min(lowest, s.optimal.duration);
        highest = std::max(highest, s.optimal.duration);
      }
    }
    *moved = original;
  }
  return highest >= lowest ? highest - lowest : 0.0;
}

double position_rounding_time(const AxisProblem& problem) {
  if (problem.interface != Interface::Position) return 0.0;
  const double residual = kResolutionDenormals * std::numeric_limits<double>::denorm_min();
  double speed = 0.0;  // the slower of start and target that moves
  for (const double v : {std::abs(problem.start.v), std::abs(problem.target.v)}) {
    if (v > residual) speed = speed > 0.0 ? std::min(speed, v) : v;
  }
  return speed > 0.0 ? resolution_ulp(problem) / speed : 0.0;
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

bool SynchronizedReplan::off_remainder() const {
  return !error() && std::abs(duration - (T - t)) > allowed;
}

std::size_t synchronized_axes(std::size_t index) {
  return 2 + index % (sync_property::kMaxAxes - 1);
}

void replan_synchronized_at(const Trajectory<kDynamicDOFs>& first, double t,
                            Generator<kDynamicDOFs>& generator, SynchronizedReplan& r) {
  r.t = t;
  r.T = first.duration();
  r.replan = r.input;
  first.at_time(t, r.replan.current);
  // An axis whose own profile ended before t arrived early (the synchronization lets it, at a
  // moving target: it moves on with the target's motion) and is past its target, or holds its
  // target at rest: it has no remainder to replan, and is left out (held). Planned anew from past
  // a moving target it would come back (44 s from 3.6e-159 m past a target at 0.23 m/s, 1e-164 s
  // before the end); a loop holds such an axis within its arrival slack (Generator::update,
  // passed_target).
  for (std::size_t k = 0; k < r.replan.size(); ++k) {
    if (first.profile(k).duration < t) r.replan.enabled[k] = false;
  }
  Trajectory<kDynamicDOFs> again;
  r.result = generator.calculate(r.replan, again);
  r.duration = 0.0;
  r.allowed = 0.0;
  if (r.error()) return;
  // The synchronization time is the largest of the axes' own minima (or a later one where
  // some axis cannot take it): each axis' spread bounds how far its minimum may move, and so
  // does the time its speed takes over its position's rounding (a remainder of a cruise
  // shorter than that is no resolved motion: the solver does not see it).
  double spread = 0.0;
  for (std::size_t k = 0; k < r.replan.size(); ++k) {
    if (!r.replan.enabled[k]) continue;
    const AxisProblem p{r.replan.current[k], r.replan.target[k], r.replan.limits[k],
                        r.replan.interface[k]};
    spread = std::max({spread, duration_spread(p), position_rounding_time(p)});
  }
  r.duration = again.duration();
  r.allowed = kBellman * r.T + spread;
}

bool replan_synchronized(std::size_t index, Generator<kDynamicDOFs>& generator,
                         void (*visit)(const SynchronizedReplan&, void*), void* context) {
  const std::size_t axes = synchronized_axes(index);
  const auto problem = sync_property::random_problem(kSeed, axes, index);
  SynchronizedReplan r;
  r.index = index;
  r.axes = axes;
  r.input = InputParameter<kDynamicDOFs>(axes);
  for (std::size_t k = 0; k < axes; ++k) {
    const AxisProblem& p = problem.axis[k].problem;
    r.input.current[k] = p.start;
    r.input.target[k] = p.target;
    r.input.limits[k] = p.limits;
    r.input.interface[k] = p.interface;
  }
  r.input.synchronization = Synchronization::Time;
  Trajectory<kDynamicDOFs> first;
  if (is_error(generator.calculate(r.input, first))) return false;
  if (!(first.duration() > 0.0)) return false;
  const auto times = replan_times(index, first.duration());
  for (std::size_t kind = 0; kind < kReplanKinds; ++kind) {
    r.kind = kind;
    replan_synchronized_at(first, times[kind], generator, r);
    visit(r, context);
  }
  return true;
}

std::string input_csv(const InputParameter<kDynamicDOFs>& input, const std::string& id) {
  std::string out = "id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax\n";
  char line[512];
  for (std::size_t k = 0; k < input.size(); ++k) {
    const State& s = input.current[k];
    const State& f = input.target[k];
    const Limits& l = input.limits[k];
    const bool velocity = input.interface[k] == Interface::Velocity;
    std::snprintf(line, sizeof line,
                  "%s,time,%s,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                  "%.17g\n",
                  id.c_str(), velocity ? "velocity" : "position", k, s.p, s.v, s.a,
                  velocity ? s.p : f.p, f.v, f.a, l.vmax, l.vmin, l.amax, l.amin, l.jmax);
    out += line;
  }
  return out;
}

}  // namespace otgen::testing::bellman
