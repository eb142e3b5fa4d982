#include "runtime_profile_check.hpp"

#include <cmath>
#include <limits>

#include "exact_profile.hpp"
#include "exact_solver.hpp"

namespace otgen::exact {

double ulp(double x) {
  const double m = std::fabs(x);
  return std::nextafter(m, std::numeric_limits<double>::infinity()) - m;
}

namespace {

double in_ulps(const cln::cl_R& error, const cln::cl_R& magnitude) {
  if (cln::zerop(error)) return 0.0;
  return std::fabs(cln::double_approx(error)) / ulp(cln::double_approx(magnitude));
}

}  // namespace

FinalStateUlps final_state_ulps(const AxisProblem& problem, const Profile& profile) {
  ExactState s{exact(problem.start.p), exact(problem.start.v), exact(problem.start.a)};
  const ExactState target{exact(problem.target.p), exact(problem.target.v),
                          exact(problem.target.a)};
  cln::cl_R mp = cln::max(cln::abs(s.p), cln::abs(target.p));
  cln::cl_R mv = cln::max(cln::abs(s.v), cln::abs(target.v));
  cln::cl_R ma = cln::max(cln::abs(s.a), cln::abs(target.a));
  const auto segment = [&](double t, double j) {
    s = integrate_phase(s, exact(t), exact(j));
    mp = cln::max(mp, cln::abs(s.p));
    mv = cln::max(mv, cln::abs(s.v));
    ma = cln::max(ma, cln::abs(s.a));
  };
  for (std::size_t k = 0; k < kBrakePhases; ++k) segment(profile.brake_t[k], profile.brake_j[k]);
  for (std::size_t k = 0; k < kPhases; ++k) segment(profile.t[k], profile.j[k]);
  FinalStateUlps out;
  if (problem.interface == Interface::Position) out.p = in_ulps(s.p - target.p, mp);
  out.v = in_ulps(s.v - target.v, mv);
  out.a = in_ulps(s.a - target.a, ma);
  return out;
}

}  // namespace otgen::exact
