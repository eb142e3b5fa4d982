#include "otgen/followed_remainder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "candidate.hpp"
#include "generated/case_types.hpp"
#include "normalization.hpp"
#include "profile_builder.hpp"
#include "tolerances.hpp"

namespace otgen {

namespace {

// Whether `read` is within kReadBackUlps ulps of `commanded` (of the larger magnitude; a
// denormal's ulp is the least denormal).
bool within_read_back(double read, double commanded) noexcept {
  const double magnitude = std::max(std::abs(read), std::abs(commanded));
  const double ulp = std::nextafter(magnitude, std::numeric_limits<double>::infinity()) - magnitude;
  return std::abs(read - commanded) <= tolerance::kReadBackUlps * ulp;
}

}  // namespace

bool followed_remainder(const AxisProblem& problem, const State& commanded, const Profile& followed,
                        double time, Profile& out) noexcept {
  const State& read = problem.start;
  if (problem.free.any() || !within_read_back(read.p, commanded.p) ||
      !within_read_back(read.v, commanded.v) || !within_read_back(read.a, commanded.a)) {
    return false;
  }
  double begin = followed.brake_duration();
  if (!(time >= begin)) return false;
  // The phases after `time`: the one it lies in from there on, the later ones whole.
  generated::Durations t{};
  generated::CaseInfo info{};
  double remaining = 0.0;
  double travelled = 0.0;  // the path of the part before `time` (as validate_candidate sums it)
  for (std::size_t k = 0; k < kPhases; ++k) {
    const double end = begin + followed.t[k];
    t[k] = end <= time ? 0.0 : std::min(followed.t[k], end - time);
    const double speed =
        std::max(std::abs(followed.boundary[k].v), std::abs(followed.boundary[k + 1].v));
    travelled += std::max(0.0, std::min(end, time) - begin) * speed;
    info.jerk_signs[k] = followed.j[k] > 0.0 ? 1 : followed.j[k] < 0.0 ? -1 : 0;
    remaining += t[k];
    begin = end;
  }
  if (!(remaining > 0.0)) return false;
  // Normalized upward (the jerk signs are the profile's own), in one scale for both starts.
  const detail::Scale scale = detail::scale_of(problem, remaining);
  for (double& h : t) h /= scale.time;
  // From the state commanded, the remainder must end on the target as Step 1 judges its
  // candidates, with the positions' resolution and the commanded state's own rounding: the
  // profile sampled, its position rounded (kPositionUlps of its magnitude), and what the
  // profile's validation allowed its end over the part travelled (the remainder ends where the
  // profile did). (A synchronized remainder of 0.026 s, sampled from its own profile at
  // 0.45 m, missed by 2.5 times the positions' resolution, 1.05 times what the remainder's path
  // and that resolution allow.)
  AxisProblem from_commanded = problem;
  from_commanded.start = commanded;
  const double rounding =
      problem.interface == Interface::Position
          ? scale.per_unit(tolerance::kPositionUlps * tolerance::kEpsilon * std::abs(commanded.p) +
                               tolerance::kFinalPosition * travelled,
                           3)
          : 0.0;
  const double resolution = detail::position_resolution(problem, scale) + rounding;
  detail::Candidate candidate{};
  if (!detail::validate_candidate(detail::normalized_input(from_commanded, scale, Direction::Up),
                                  info.jerk_signs, t, candidate, problem.interface, resolution)) {
    return false;
  }
  // From the state read back it keeps the limits (integrated through: its end then differs by
  // the reading's difference carried there, which the anchored end takes up).
  detail::validate_candidate(detail::normalized_input(problem, scale, Direction::Up),
                             info.jerk_signs, t, candidate, problem.interface, resolution);
  if (!std::isfinite(candidate.position_error)) return false;
  info.signs = followed.signs == ControlSigns::UDUD ? generated::CaseSigns::UDUD
                                                    : generated::CaseSigns::UDDU;
  detail::fill_profile(candidate, info, Direction::Up, problem, scale, out);
  out.limits = followed.limits;
  out.direction = followed.direction;
  out.slot = followed.slot;
  return out.finite();
}

}  // namespace otgen
