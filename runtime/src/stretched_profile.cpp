#include "stretched_profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "candidate.hpp"
#include "generated/case_types.hpp"
#include "normalization.hpp"
#include "profile_builder.hpp"

namespace otgen::detail {

bool revalidated(const AxisProblem& problem, const Profile& near, std::size_t place, double by,
                 Profile& out) noexcept {
  generated::CaseInfo info{};
  for (std::size_t k = 0; k < kPhases; ++k) {
    info.jerk_signs[k] = near.j[k] > 0.0 ? 1 : near.j[k] < 0.0 ? -1 : 0;
  }
  info.signs =
      near.signs == ControlSigns::UDUD ? generated::CaseSigns::UDUD : generated::CaseSigns::UDDU;
  // Validated from the state after the brake (or the hold before the first phase), in the
  // direction the jerks are given in. (That state integrated here: a profile of the velocity
  // interface need not carry its positions.)
  const double brake = near.brake_duration();
  AxisProblem rest = problem;
  const auto integrate = [](State& s, double h, double j) {
    s = {s.p + h * (s.v + h * (s.a / 2 + h * j / 6)), s.v + h * (s.a + h * j / 2), s.a + h * j};
  };
  for (std::size_t k = 0; k < kBrakePhases; ++k)
    integrate(rest.start, near.brake_t[k], near.brake_j[k]);
  if (place == kBeforeFirst) integrate(rest.start, by, 0.0);
  const double phases = near.duration - brake + (place < kPhases ? by : 0.0);
  const Scale scale = scale_of(rest, phases);
  generated::Durations t{};
  for (std::size_t k = 0; k < kPhases; ++k) {
    t[k] = (near.t[k] + (k == place ? by : 0.0)) / scale.time;
  }
  Candidate candidate{};
  if (!validate_candidate(normalized_input(rest, scale, Direction::Up), info.jerk_signs, t,
                          candidate, problem.interface, position_resolution(rest, scale))) {
    return false;
  }
  fill_profile(candidate, info, Direction::Up, rest, scale, out);
  if (place == kBeforeFirst) {
    out.brake_t = {by, 0.0};
    out.brake_j = {0.0, 0.0};
  } else {
    out.brake_t = near.brake_t;
    out.brake_j = near.brake_j;
  }
  out.start = problem.start;
  out.duration += place == kBeforeFirst ? by : brake;
  out.limits = near.limits;
  out.direction = near.direction;
  out.slot = near.slot;
  return out.finite();
}

bool stretched_profile(const AxisProblem& problem, const Profile& near, double duration,
                       Profile& out) noexcept {
  const double by = duration - near.duration;
  if (problem.free.any() || !std::isfinite(by) || !(duration > 0.0)) return false;
  // The places that can take the difference: the zero-jerk phases, and before the first phase
  // where there is no brake; the least drift of the end state first (the acceleration's, then
  // the velocity's over the difference).
  std::array<std::size_t, kPhases + 1> order{};
  std::size_t count = 0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (near.j[k] == 0.0 && near.t[k] + by >= 0.0 && (near.t[k] > 0.0 || by > 0.0)) {
      order[count++] = k;
    }
  }
  if (near.brake_duration() == 0.0 && by > 0.0) order[count++] = kBeforeFirst;
  const auto state_at = [&](std::size_t k) -> const State& {
    return k == kBeforeFirst ? near.boundary[0] : near.boundary[k];
  };
  const auto before = [&](std::size_t x, std::size_t y) {
    const State& a = state_at(x);
    const State& b = state_at(y);
    if (std::abs(a.a) != std::abs(b.a)) return std::abs(a.a) < std::abs(b.a);
    return std::abs(a.v) < std::abs(b.v);
  };
  for (std::size_t i = 1; i < count; ++i) {  // (insertion: at most kPhases + 1 entries)
    for (std::size_t m = i; m > 0 && before(order[m], order[m - 1]); --m) {
      std::swap(order[m], order[m - 1]);
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (revalidated(problem, near, order[i], by, out)) return true;
  }
  return false;
}

}  // namespace otgen::detail
