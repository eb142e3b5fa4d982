#include "checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace kroeger {

namespace {

// Relative tolerance of the checks: far above rounding over ~10^4 cycles, far below any
// real limit violation or bend of the path.
constexpr double kTolerance = 1e-9;

// Distance of point q from the line through p with direction u (over the axes in `axes`).
template <std::size_t M>
double distance_from_line(const Vector& q, const Vector& p, const Vector& u,
                          const std::array<std::size_t, M>& axes) {
  double uu = 0.0, du = 0.0;
  for (std::size_t k : axes) {
    uu += u[k] * u[k];
    du += (q[k] - p[k]) * u[k];
  }
  double d2 = 0.0;
  for (std::size_t k : axes) {
    const double e = q[k] - p[k] - (uu > 0.0 ? du / uu * u[k] : 0.0);
    d2 += e * e;
  }
  return std::sqrt(d2);
}

constexpr std::array<std::size_t, 2> kXY = {0, 1};
constexpr std::array<std::size_t, 5> kEnabled = {0, 1, 3, 4, 5};

Vector positions(const States& states) {
  Vector p{};
  for (std::size_t k = 0; k < kAxes; ++k) p[k] = states[k].p;
  return p;
}

double norm(const Vector& v) {
  double s = 0.0;
  for (std::size_t k : kEnabled) s += v[k] * v[k];
  return std::sqrt(s);
}

Vector difference(const Vector& a, const Vector& b) {
  Vector d{};
  for (std::size_t k = 0; k < kAxes; ++k) d[k] = a[k] - b[k];
  return d;
}

// The move's size over the enabled axes, the scale of the position tolerances.
double move_length() { return norm(difference(setup().target, setup().start)); }

Check check_cycles(const Run& run) {
  Check c{"every cycle succeeds", run.error.empty() && run.finished, ""};
  c.detail = run.error.empty() ? fmt::format("{} cycles, final target reached at t = {:.3f} s",
                                             run.rows.size() - 1, run.rows.back().t)
                               : run.error;
  return c;
}

Check check_limits(const Run& run) {
  double worst = 0.0;
  std::string where = "-";
  auto consider = [&](double ratio, double t, std::size_t k, std::string_view what) {
    if (ratio > worst) {
      worst = ratio;
      where = fmt::format("{} {} at t = {:.3f} s", kAxisNames[k], what, t);
    }
  };
  for (const Row& row : run.rows) {
    for (std::size_t k = 0; k < kAxes; ++k) {
      if (!setup().enabled[k]) continue;
      const otgen::Limits& l = setup().limits[k];
      const otgen::State& s = row.state[k];
      consider(s.v >= 0 ? s.v / l.vmax : s.v / l.vmin, row.t, k, "velocity");
      consider(s.a >= 0 ? s.a / l.amax : s.a / l.amin, row.t, k, "acceleration");
      consider(std::abs(row.jerk[k]) / l.jmax, row.t, k, "mean jerk of the cycle");
    }
    if (row.planned_max_jerk_ratio > worst) {
      worst = row.planned_max_jerk_ratio;
      where = fmt::format("planned jerk at t = {:.3f} s", row.t);
    }
  }
  return {"limits of the enabled axes kept", worst <= 1.0 + kTolerance,
          fmt::format("largest |value| / limit {:.12f} ({})", worst, where)};
}

Check check_masked_axis(const Run& run) {
  const double z0 = setup().start[kZ];
  std::size_t moved = 0;
  for (const Row& row : run.rows) {
    const otgen::State& z = row.state[kZ];
    if (z.p != z0 || z.v != 0.0 || z.a != 0.0 || row.jerk[kZ] != 0.0) ++moved;
  }
  return {"masked z never moves", moved == 0,
          moved == 0 ? fmt::format("z = {} mm, v = a = j = 0 in every cycle", z0)
                     : fmt::format("z moved in {} cycles", moved)};
}

Check check_final_state(const Run& run) {
  const Row& last = run.rows.back();
  double dp = 0.0, dv = 0.0, da = 0.0;
  for (std::size_t k = 0; k < kAxes; ++k) {
    if (!setup().enabled[k]) continue;
    const otgen::Limits& l = setup().limits[k];
    dp = std::max(dp, std::abs(last.state[k].p - setup().target[k]));
    dv = std::max(dv, std::abs(last.state[k].v) / l.vmax);
    da = std::max(da, std::abs(last.state[k].a) / l.amax);
  }
  const bool ok =
      run.finished && dp <= kTolerance * move_length() && dv <= kTolerance && da <= kTolerance;
  return {"final state equals the final target", ok,
          fmt::format("max |p - target| {:.3g}, max |v| / vmax {:.3g}, max |a| / amax {:.3g}", dp,
                      dv, da)};
}

// Phase synchronization: every cycle planned phase-synchronized moves along a straight line.
// A stretch of consecutive phase-synchronized cycles within a segment is one line: through the
// stretch's first state and the segment's target (along the velocity if the two coincide). A
// stretch begins at a switch or where phase synchronization is applied again after a
// fallback.
Check check_straight_line(const Run& run) {
  double xy = 0.0, all = 0.0;
  std::size_t cycles = 0, stretches = 0;
  Vector p0{}, direction{};
  bool in_stretch = false;
  for (std::size_t i = 0; i + 1 < run.rows.size(); ++i) {
    const Row& row = run.rows[i];
    const bool phase = row.planned && row.sync == otgen::Synchronization::Phase;
    if (!phase) {
      in_stretch = false;
      continue;
    }
    if (!in_stretch || row.segment != run.rows[i - 1].segment) {
      ++stretches;
      in_stretch = true;
      p0 = positions(row.state);
      direction = difference(positions(run.segments[row.segment].target), p0);
      if (norm(direction) <= kTolerance * move_length()) {
        for (std::size_t k = 0; k < kAxes; ++k) direction[k] = row.state[k].v;
      }
    }
    ++cycles;
    const Vector q = positions(run.rows[i + 1].state);  // where this cycle's command went
    xy = std::max(xy, distance_from_line(q, p0, direction, kXY));
    all = std::max(all, distance_from_line(q, p0, direction, kEnabled));
  }
  const bool ok = cycles > 0 && all <= kTolerance * move_length();
  return {"phase-synchronized cycles stay on a straight line", ok,
          fmt::format("{} cycles in {} stretches; largest distance from the stretch's line "
                      "{:.3g} mm (XY), {:.3g} (all enabled axes)",
                      cycles, stretches, xy, all)};
}

Check check_phase_at_switches(const Run& run) {
  std::string detail;
  bool ok = true;
  for (const Segment& segment : run.segments) {
    ok &= segment.sync == otgen::Synchronization::Phase;
    detail += fmt::format("{}{}: {}", detail.empty() ? "" : "; ", segment.trigger,
                          sync_description(segment.sync, segment.fallback));
  }
  return {"phase synchronization applied at the start and after each switch", ok, detail};
}

}  // namespace

LineDeviation deviation_from_line(const Run& run) {
  const Vector direction = difference(setup().target, setup().start);
  LineDeviation d;
  for (const Row& row : run.rows) {
    const Vector q = positions(row.state);
    d.xy = std::max(d.xy, distance_from_line(q, setup().start, direction, kXY));
    d.all = std::max(d.all, distance_from_line(q, setup().start, direction, kEnabled));
  }
  return d;
}

std::array<std::size_t, kAxes> jerk_reversals(const Run& run) {
  std::array<std::size_t, kAxes> count{};
  for (std::size_t i = 1; i < run.rows.size(); ++i) {
    for (std::size_t k = 0; k < kAxes; ++k) {
      const double threshold = 0.9 * setup().limits[k].jmax;
      const double before = run.rows[i - 1].jerk[k], after = run.rows[i].jerk[k];
      if ((before >= threshold && after <= -threshold) ||
          (before <= -threshold && after >= threshold)) {
        ++count[k];
      }
    }
  }
  return count;
}

std::vector<Check> check_run(const Run& run) {
  std::vector<Check> checks = {check_cycles(run)};
  if (run.rows.empty()) return checks;
  checks.push_back(check_limits(run));
  checks.push_back(check_masked_axis(run));
  checks.push_back(check_final_state(run));
  if (run.spec.synchronization == otgen::Synchronization::Phase) {
    checks.push_back(check_phase_at_switches(run));
    checks.push_back(check_straight_line(run));
  }
  return checks;
}

}  // namespace kroeger
