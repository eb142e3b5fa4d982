#include "profile_builder.hpp"

#include <string_view>

namespace otgen::detail {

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
  p.signs = std::string_view(info.signs) == "UDUD" ? ControlSigns::UDUD : ControlSigns::UDDU;
  p.direction = direction;
}

}  // namespace otgen::detail
