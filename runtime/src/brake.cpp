#include "brake.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "generated/position_brake.hpp"
#include "normalization.hpp"
#include "tolerances.hpp"

namespace otgen::detail {

namespace {

using generated::CaseInput;
using generated::Durations;

// A piece's durations (normalized); zero when its formula is singular.
template <bool (*Piece)(const CaseInput&, double, Durations&) noexcept>
Durations piece(const CaseInput& in) noexcept {
  Durations t{};
  if (!Piece(in, 0.0, t)) t.fill(0.0);
  return t;
}

// The velocity after a ramp of duration t with jerk -1 from (v0, a0).
double v_after(const CaseInput& in, double t) noexcept { return in.v0 + t * (in.a0 - t / 2); }

// Too fast (UP form): ramp down to aMin and hold, or stop ramping where the velocity is
// back at vMax or at the lower envelope, whichever comes first.
void velocity_brake(const CaseInput& in, double& ramp, double& hold) noexcept {
  const double to_a_min = in.a0 - in.aMin;
  const double to_v =
      std::min(piece<generated::position_brake_vel_to_vmax_durations>(in)[0],
               piece<generated::position_brake_vel_to_vmin_envelope_durations>(in)[0]);
  if (to_a_min < to_v) {
    ramp = std::max(to_a_min, 0.0);
    hold = std::max(
        std::min(
            piece<generated::position_brake_vel_to_amin_hold_to_vmax_durations>(in)[1],
            piece<generated::position_brake_vel_to_amin_hold_to_vmin_envelope_durations>(in)[1]),
        0.0);
  } else {
    ramp = std::max(to_v, 0.0);
    hold = 0.0;
  }
}

// Accelerating beyond aMax (UP form): ramp down to aMax; if that still overshoots vMax it
// is a velocity brake; if the velocity there is below vMin, hold aMax until it recovers.
void acceleration_brake(const CaseInput& in, Interface interface, double& ramp,
                        double& hold) noexcept {
  ramp = piece<generated::position_brake_acc_to_amax_durations>(in)[0];
  hold = 0.0;
  if (interface == Interface::Velocity) return;
  if (in.v0 + in.a0 * in.a0 / 2 > in.vMax) {
    velocity_brake(in, ramp, hold);
  } else if (v_after(in, ramp) < in.vMin) {
    hold = std::max(
        std::min(
            piece<generated::position_brake_acc_to_amax_hold_to_vmin_durations>(in)[1],
            piece<generated::position_brake_acc_to_amax_hold_to_vmax_envelope_durations>(in)[1]),
        0.0);
  }
}

// A ramp designed to end on an acceleration limit does so to the rounding of a0 + j t; made
// exact, the profile from there keeps that limit (amin = -7e-6 after a ramp from 0.6 missed it
// by 1.7e-11 of itself).
double snap_to_limit(double a, double swing, const Limits& limits) noexcept {
  const double rounding = tolerance::kBrakeEndUlps * std::numeric_limits<double>::epsilon() * swing;
  for (double limit : {limits.amax, limits.amin}) {
    if (std::abs(a - limit) <= rounding) return limit;
  }
  return a;
}

// The brake integrated in physical units: where the main profile starts.
State integrate(const AxisProblem& problem, const Brake& brake) noexcept {
  State s = problem.start;
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    const double h = brake.t[k], j = brake.j[k];
    const double a_start = s.a;
    s = {s.p + h * (s.v + h * (s.a / 2 + h * j / 6)), s.v + h * (s.a + h * j / 2), s.a + h * j};
    s.a = snap_to_limit(s.a, std::max(std::abs(a_start), std::abs(h * j)), problem.limits);
  }
  return s;
}

// Whether the end of a brake of the UP form (sign 1: jerk -jmax, decelerating) is beyond the
// lower envelope edge, where ramping its acceleration to zero at maximum jerk ends below vmin
// (the mirror for sign -1).
bool beyond_far_edge(const AxisProblem& problem, const State& end, double sign) noexcept {
  const double a = sign * end.a, v = sign * end.v;
  const double v_min = sign > 0.0 ? problem.limits.vmin : -problem.limits.vmax;
  return problem.interface == Interface::Position && a < 0.0 &&
         v - a * a / (2 * problem.limits.jmax) < v_min;
}

}  // namespace

void compute_brake(const AxisProblem& problem, Brake& brake) noexcept {
  const Scale scale = scale_of(problem);
  const CaseInput up = normalized_input(problem, scale, Direction::Up);
  const CaseInput down = normalized_input(problem, scale, Direction::Down);
  double ramp = 0.0, hold = 0.0;
  double sign = 1.0;  // +1: the UP form applies (brake jerk -jmax); -1: the mirror
  if (up.a0 > up.aMax) {
    acceleration_brake(up, problem.interface, ramp, hold);
  } else if (down.a0 > down.aMax) {
    acceleration_brake(down, problem.interface, ramp, hold);
    sign = -1.0;
  } else if (problem.interface == Interface::Position) {
    const bool too_fast = (up.v0 > up.vMax && up.v0 - up.a0 * up.a0 / 2 > up.vMin) ||
                          (up.a0 > 0 && up.v0 + up.a0 * up.a0 / 2 > up.vMax);
    if (too_fast) {
      velocity_brake(up, ramp, hold);
    } else {
      velocity_brake(down, ramp, hold);
      sign = -1.0;
    }
  }
  const double jerk = -sign * problem.limits.jmax;
  brake.t = {ramp * scale.time, hold * scale.time};
  brake.j = {jerk, 0.0};
  brake.end = integrate(problem, brake);
  // A brake that ends on the far envelope edge (a velocity brake that holds, or ramps, until
  // the ramp to zero acceleration lands on the other limit) ends there only to rounding: an
  // ulp beyond it, the main profile's ramp onto that limit is the square root of a negative
  // excess, and Step 1 has no profile (a brake of 191 s from 14.5 m/s^2 to a cruise at vmin =
  // -0.0526, 5e-16 beyond). Its last phase is shortened until the end is on the edge's inner
  // side: it ramps less far, or holds its deceleration for less. Bounded: kBrakeEdgeSteps.
  const std::size_t last = brake.t[1] > 0.0 ? 1 : 0;
  double shortening = 0.0;
  for (int step = 0; step < tolerance::kBrakeEdgeSteps && beyond_far_edge(problem, brake.end, sign);
       ++step) {
    const double h = brake.t[last];
    shortening = shortening == 0.0 ? h - std::nextafter(h, 0.0) : 2 * shortening;
    if (!(shortening < h)) break;
    brake.t[last] = h - shortening;
    brake.end = integrate(problem, brake);
  }
}

}  // namespace otgen::detail
