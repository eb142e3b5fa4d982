#include "profile_builder.hpp"

namespace otgen::detail {

namespace {

// The end on the target exactly, and the phases after the one holding the profile's middle
// integrated back from it, so that every state sampled there (Profile::at_time takes a
// phase from its nearer end) is consistent with the target to the rounding of its own
// magnitudes, not of the whole profile's: replanning from a state near the end then finds
// the remainder (Bellman), and an axis that has arrived holds its target without residual.
// The forward and the backward chain meet in that middle phase, where they differ by what
// the validation accepted of the end state. Accelerations keep their forward values: ramps
// end on their plateau levels exactly.
void anchor_end_on_target(const AxisProblem& problem, Profile& p) noexcept {
  State& end = p.boundary[kPhases];
  if (problem.interface == Interface::Position) end.p = problem.target.p;
  if (!problem.free.velocity) end.v = problem.target.v;  // (a free one ends as integrated)
  if (!problem.free.acceleration) end.a = problem.target.a;
  double half = 0.0;
  for (double h : p.t) half += h / 2;
  std::size_t middle = 0;
  for (double begin = 0.0; middle + 1 < kPhases && begin + p.t[middle] < half; ++middle) {
    begin += p.t[middle];
  }
  for (std::size_t k = kPhases - 1; k > middle; --k) {
    const double h = p.t[k];
    const State& next = p.boundary[k + 1];
    State& s = p.boundary[k];
    s.v = next.v - h * (s.a + h * p.j[k] / 2);
    s.p = next.p - h * (s.v + h * (s.a / 2 + h * p.j[k] / 6));
  }
}

}  // namespace

void fill_profile(const Candidate& c, const generated::CaseInfo& info, Direction direction,
                  const AxisProblem& problem, const Scale& scale, Profile& p) noexcept {
  const double sign = direction == Direction::Up ? 1.0 : -1.0;
  const double jerk = sign * problem.limits.jmax;
  for (std::size_t k = 0; k < kPhases; ++k) {
    p.t[k] = c.t[k] * scale.time;
    p.j[k] = info.jerk_signs[k] * jerk;
  }
  const double sp = sign * scale.length, sv = sign * scale.velocity();
  const double sa = sign * scale.acceleration();
  p.boundary[0] = problem.start;
  for (std::size_t k = 1; k <= kPhases; ++k) {
    const State& n = c.boundary[k];
    p.boundary[k] = {problem.start.p + sp * n.p, n.v * sv, n.a * sa};
  }
  p.brake_t = {};  // a brake, if any, is prepended by the caller
  p.brake_j = {};
  p.start = problem.start;
  p.duration = c.duration * scale.time;
  anchor_end_on_target(problem, p);
  // (The velocity interface's UD is its UDDU; a brake has no case of its own in a Profile.)
  p.signs = info.signs == generated::CaseSigns::UDUD ? ControlSigns::UDUD : ControlSigns::UDDU;
  p.direction = direction;
}

}  // namespace otgen::detail
