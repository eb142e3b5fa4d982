#include "runtime_profile_check.hpp"

#include <algorithm>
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

ExactState exact_state(const State& s) { return {exact(s.p), exact(s.v), exact(s.a)}; }

struct Magnitudes {
  double p = 0, v = 0, a = 0;
  void add(const State& s) {
    p = std::max(p, std::fabs(s.p));
    v = std::max(v, std::fabs(s.v));
    a = std::max(a, std::fabs(s.a));
  }
  // The extrema inside a phase of duration h and jerk j from s: the position where the
  // velocity crosses zero (a long hold that reverses goes far from both its ends) and the
  // velocity where the acceleration does.
  void add_interior(const State& s, double h, double j) {
    const auto position_at = [&](double t) { return s.p + t * (s.v + t * (s.a / 2 + t * j / 6)); };
    double roots[2];
    int n = 0;
    if (j == 0.0) {
      if (s.a != 0.0) roots[n++] = -s.v / s.a;
    } else {
      const double disc = s.a * s.a - 2 * j * s.v;
      if (disc >= 0.0) {
        roots[n++] = (-s.a + std::sqrt(disc)) / j;
        roots[n++] = (-s.a - std::sqrt(disc)) / j;
      }
      const double t = -s.a / j;
      if (t > 0.0 && t < h) v = std::max(v, std::fabs(s.v + t * s.a / 2));
    }
    for (int i = 0; i < n; ++i) {
      if (roots[i] > 0.0 && roots[i] < h) p = std::max(p, std::fabs(position_at(roots[i])));
    }
  }
};

double in_ulps(const cln::cl_R& error, double magnitude) {
  if (cln::zerop(error)) return 0.0;
  return std::fabs(cln::double_approx(error)) / ulp(magnitude);
}

StateUlps difference(const ExactState& x, const State& y, const Magnitudes& m, bool position) {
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
  Magnitudes m;
  m.add(problem.start);
  m.add(problem.target);
  for (const State& s : profile.boundary) m.add(s);
  for (std::size_t k = 0; k < kPhases; ++k)
    m.add_interior(profile.boundary[k], profile.t[k], profile.j[k]);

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
