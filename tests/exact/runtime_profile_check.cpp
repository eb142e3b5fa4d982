#include "runtime_profile_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "exact_accuracy.hpp"
#include "exact_profile.hpp"
#include "exact_solver.hpp"

namespace otgen::exact {

namespace {

ExactState exact_state(const State& s) { return {exact(s.p), exact(s.v), exact(s.a)}; }

double in_ulps(const cln::cl_R& error, double magnitude) {
  if (cln::zerop(error)) return 0.0;
  return std::fabs(cln::double_approx(error)) / ulp(magnitude);
}

StateUlps difference(const ExactState& x, const State& y, const cli::MotionMagnitudes& m,
                     bool position) {
  const ExactState e = exact_state(y);
  return {position ? in_ulps(x.p - e.p, m.p) : 0.0, in_ulps(x.v - e.v, m.v),
          in_ulps(x.a - e.a, m.a)};
}

void keep_worst(StateUlps& worst, const StateUlps& u) {
  worst.p = std::max(worst.p, u.p);
  worst.v = std::max(worst.v, u.v);
  worst.a = std::max(worst.a, u.a);
}

}  // namespace

ProfileUlps profile_ulps(const AxisProblem& problem, const Profile& profile) {
  const cli::MotionMagnitudes m = cli::motion_magnitudes(problem, profile);

  ProfileUlps out;
  ExactState s = exact_state(problem.start);
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    s = integrate_phase(s, exact(profile.brake_t[k]), exact(profile.brake_j[k]));
  }
  keep_worst(out.continuity, difference(s, profile.boundary[0], m, true));
  for (std::size_t k = 0; k < kPhases; ++k) {
    const ExactState end =
        integrate_phase(exact_state(profile.boundary[k]), exact(profile.t[k]), exact(profile.j[k]));
    keep_worst(out.continuity, difference(end, profile.boundary[k + 1], m, true));
  }
  const bool position = problem.interface == Interface::Position;
  out.target = difference(exact_state(problem.target), profile.final_state(), m, position);
  return out;
}

}  // namespace otgen::exact
