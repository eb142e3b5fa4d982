#include "verifier/verifier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace otgen::verify {

namespace {

using Real = long double;

struct Kinematics {
  Real p;
  Real v;
  Real a;
};

// Exact state after time h of constant jerk j.
Kinematics advance(const Kinematics& s, Real j, Real h) {
  return {s.p + h * (s.v + h * (s.a / 2 + h * j / 6)), s.v + h * (s.a + h * j / 2), s.a + h * j};
}

enum class Side { Inside, Above, Below };

// Relative amount by which `value` lies outside [lo, hi] (0 inside), and on which side. A limit
// of zero or of the wrong sign cannot be made relative: any excess beyond it counts as infinite.
double relative_excess(Real value, Real lo, Real hi, Side* side) {
  Real excess = 0.0L;
  Real limit = 1.0L;
  if (value > hi) {
    excess = value - hi;
    limit = std::fabs(hi);
    *side = Side::Above;
  } else if (value < lo) {
    excess = lo - value;
    limit = std::fabs(lo);
    *side = Side::Below;
  } else {
    *side = Side::Inside;
    return 0.0;
  }
  if (limit == 0.0L) return std::numeric_limits<double>::infinity();
  return static_cast<double>(excess / limit);
}

// Integral of |a| over a segment with linear acceleration from a0 to a1 (jerk j, duration h).
Real abs_integral_linear(Real a0, Real a1, Real j, Real h) {
  if ((a0 >= 0 && a1 >= 0) || (a0 <= 0 && a1 <= 0)) return std::fabs(h * (a0 + a1) / 2);
  // Strict sign change: j != 0 and the zero lies inside.
  return (a0 * a0 + a1 * a1) / (2 * std::fabs(j));
}

// Integral of |v| over a segment: split at the zeros of v inside (0, h), where on each piece
// v keeps its sign, so the integral of |v| is the absolute position change.
Real abs_integral_velocity(const Kinematics& s, Real j, Real h) {
  std::array<Real, 4> cuts{};
  std::size_t n = 0;
  cuts[n++] = 0.0L;
  // Zeros of (j/2) tau^2 + a tau + v.
  std::array<Real, 2> roots{};
  std::size_t nr = 0;
  const Real qa = j / 2;
  const Real qb = s.a;
  const Real qc = s.v;
  if (qa == 0.0L) {
    if (qb != 0.0L) roots[nr++] = -qc / qb;
  } else {
    const Real disc = qb * qb - 4 * qa * qc;
    if (disc > 0.0L) {
      // Cancellation-free form; q != 0 because disc > 0.
      const Real q = -(qb + std::copysign(std::sqrt(disc), qb)) / 2;
      roots[nr++] = q / qa;
      roots[nr++] = qc / q;
    }
  }
  if (nr == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
  for (std::size_t i = 0; i < nr; ++i) {
    if (roots[i] > 0.0L && roots[i] < h) cuts[n++] = roots[i];
  }
  cuts[n++] = h;
  Real total = 0.0L;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Real p0 = advance(s, j, cuts[i]).p;
    const Real p1 = advance(s, j, cuts[i + 1]).p;
    total += std::fabs(p1 - p0);
  }
  return total;
}

bool finite(double x) { return std::isfinite(x); }

// A plateau acceleration given by segments is a sum of double products j * t, known only to
// a few ulps of the largest |a|: over a duration T it moves v by up to this times |a| T and p
// by |a| T^2 / 2, whoever computed the segments.
constexpr Real kSegmentRounding = 4 * std::numeric_limits<double>::epsilon();

class Checker {
 public:
  Checker(const Limits& limits, VerifyReport& report) : limits_(limits), report_(report) {}

  // Velocity drift that the segment representation itself allows up to now (see header).
  void set_velocity_rounding(Real drift) { velocity_rounding_ = drift; }
  // Likewise the acceleration: a sum of double products j * t, each rounded, so known to a few
  // ulps of the accelerations ramped through so far (a ramp from -12.7 onto amax = 6e-5 ends
  // on amax only to the rounding of its duration, 1e-15, which is 2e-11 of that limit).
  void set_acceleration_rounding(Real drift) { acceleration_rounding_ = drift; }

  void velocity(Real v, long segment, Real time) {
    report_.v_highest = std::max(report_.v_highest, static_cast<double>(v));
    report_.v_lowest = std::min(report_.v_lowest, static_cast<double>(v));
    Side side;
    double excess = relative_excess(v, limits_.vmin, limits_.vmax, &side);
    if (side != Side::Inside) {
      const Real limit = side == Side::Above ? Real{limits_.vmax} : -Real{limits_.vmin};
      excess = std::max(0.0, excess - static_cast<double>(velocity_rounding_ / limit));
    }
    if (side != Side::Inside && excess > 0.0) {
      record(excess, side == Side::Above ? LimitKind::VelocityMax : LimitKind::VelocityMin, segment,
             time, v);
    }
  }

  void acceleration(Real a, long segment, Real time) {
    report_.a_highest = std::max(report_.a_highest, static_cast<double>(a));
    report_.a_lowest = std::min(report_.a_lowest, static_cast<double>(a));
    Side side;
    const double excess = relative_excess(a, limits_.amin, limits_.amax, &side);
    if (side != Side::Inside && !within_acceleration_rounding(a)) {
      record(excess, side == Side::Above ? LimitKind::AccelerationMax : LimitKind::AccelerationMin,
             segment, time, a);
    }
  }

  void jerk(Real j, long segment, Real time) {
    report_.j_largest = std::max(report_.j_largest, static_cast<double>(std::fabs(j)));
    Side side;
    const Real jmax = limits_.jmax;
    const double excess = relative_excess(std::fabs(j), -jmax, jmax, &side);
    if (side != Side::Inside) {
      record(excess, LimitKind::Jerk, segment, time, j);
      if (excess > report_.jerk_violation) {
        report_.jerk_violation = excess;
        report_.jerk_violation_segment = segment;
      }
    }
  }

  // Records a check point: plain and committed excess over each limit (header comment).
  void checkpoint(const Kinematics& s, long segment, Real time) {
    CheckPoint cp;
    cp.segment = segment;
    cp.time = static_cast<double>(time);
    cp.v = static_cast<double>(s.v);
    cp.a = static_cast<double>(s.a);
    const Real vmax = limits_.vmax, vmin = limits_.vmin;
    const Real amax = limits_.amax, amin = limits_.amin;
    const Real jmax = limits_.jmax;
    // Velocity the state cannot avoid reaching: a ramped to zero at maximum jerk.
    Real swing_up = 0.0L, swing_down = 0.0L;
    if (s.a > 0.0L) {
      swing_up = jmax > 0.0L ? s.a * s.a / (2 * jmax) : std::numeric_limits<Real>::infinity();
    } else if (s.a < 0.0L) {
      swing_down = jmax > 0.0L ? s.a * s.a / (2 * jmax) : std::numeric_limits<Real>::infinity();
    }
    cp.excess[0] = above(s.v, vmax, velocity_rounding_);
    cp.excess[1] = below(s.v, vmin, velocity_rounding_);
    const bool a_rounding = within_acceleration_rounding(s.a);
    cp.excess[2] = a_rounding ? 0.0 : above(s.a, amax, 0.0L);
    cp.excess[3] = a_rounding ? 0.0 : below(s.a, amin, 0.0L);
    cp.committed[0] = above(s.v + swing_up, vmax, velocity_rounding_);
    cp.committed[1] = below(s.v - swing_down, vmin, velocity_rounding_);
    cp.committed[2] = cp.excess[2];
    cp.committed[3] = cp.excess[3];
    report_.checkpoints.push_back(cp);
  }

 private:
  // An acceleration beyond a limit by no more than its own rounding keeps the limit.
  bool within_acceleration_rounding(Real a) const {
    return a - Real{limits_.amax} <= acceleration_rounding_ &&
           Real{limits_.amin} - a <= acceleration_rounding_;
  }

  void record(double excess, LimitKind kind, long segment, Real time, Real value) {
    if (report_.violation_kind == LimitKind::None || excess > report_.limit_violation) {
      report_.limit_violation = excess;
      report_.violation_kind = kind;
      report_.violation_segment = segment;
      report_.violation_time = static_cast<double>(time);
      report_.violation_value = static_cast<double>(value);
    }
  }

  // Relative excess of x over the upper limit hi (below the lower limit lo), less an allowed
  // drift; a limit of the wrong sign makes any excess infinite.
  static double above(Real x, Real hi, Real drift) {
    if (!(x > hi)) return x == x ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    if (!(hi > 0.0L)) return std::numeric_limits<double>::infinity();
    return static_cast<double>(std::max(0.0L, (x - hi - drift) / hi));
  }
  static double below(Real x, Real lo, Real drift) {
    if (!(x < lo)) return x == x ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    if (!(lo < 0.0L)) return std::numeric_limits<double>::infinity();
    return static_cast<double>(std::max(0.0L, (lo - x - drift) / -lo));
  }

  const Limits& limits_;
  VerifyReport& report_;
  Real velocity_rounding_ = 0.0L;
  Real acceleration_rounding_ = 0.0L;
};

}  // namespace

const char* limit_kind_name(LimitKind kind) noexcept {
  switch (kind) {
    case LimitKind::None:
      return "none";
    case LimitKind::VelocityMax:
      return "vmax";
    case LimitKind::VelocityMin:
      return "vmin";
    case LimitKind::AccelerationMax:
      return "amax";
    case LimitKind::AccelerationMin:
      return "amin";
    case LimitKind::Jerk:
      return "jmax";
  }
  return "unknown";
}

VerifyReport verify_segments(const State& start, const State& target, const Limits& limits,
                             const Segment* segs, std::size_t n) {
  VerifyReport report;
  report.segments = n;
  for (double x : {start.p, start.v, start.a, target.p, target.v, target.a, limits.vmax,
                   limits.vmin, limits.amax, limits.amin, limits.jmax}) {
    if (!finite(x)) ++report.non_finite;
  }

  Kinematics s{start.p, start.v, start.a};
  report.v_highest = report.v_lowest = start.v;
  report.a_highest = report.a_lowest = start.a;

  Checker check(limits, report);
  check.velocity(s.v, -1, 0.0L);
  check.acceleration(s.a, -1, 0.0L);
  check.checkpoint(s, -1, 0.0L);
  report.start_violation = report.limit_violation;

  Real time = 0.0L;
  Real travel_p = 0.0L;  // integral of |v|
  Real travel_v = 0.0L;  // integral of |a|
  Real travel_a = 0.0L;  // integral of |j|
  Real a_peak = std::fabs(Real{start.a});
  for (std::size_t k = 0; k < n; ++k) {
    const long index = static_cast<long>(k);
    const Real h = segs[k].t;
    const Real j = segs[k].j;
    if (!finite(segs[k].t) || !finite(segs[k].j)) ++report.non_finite;
    if (segs[k].t < 0.0) ++report.negative_durations;

    check.jerk(j, index, time);
    a_peak = std::max(a_peak, std::fabs(s.a));
    check.set_velocity_rounding(kSegmentRounding * a_peak * (time + h));
    // Interior velocity extremum where a crosses zero strictly inside the segment.
    if (j != 0.0L) {
      const Real tau = -s.a / j;
      if (tau > 0.0L && tau < h) {
        const Kinematics extremum = advance(s, j, tau);
        check.velocity(extremum.v, index, time + tau);
        check.checkpoint({extremum.p, extremum.v, 0.0L}, index, time + tau);
      }
    }
    const Kinematics e = advance(s, j, h);
    travel_p += abs_integral_velocity(s, j, h);
    travel_v += abs_integral_linear(s.a, e.a, j, h);
    travel_a += std::fabs(j * h);
    time += h;
    a_peak = std::max(a_peak, std::fabs(e.a));
    check.set_velocity_rounding(kSegmentRounding * a_peak * time);
    check.set_acceleration_rounding(kSegmentRounding * travel_a);
    check.velocity(e.v, index, time);
    check.acceleration(e.a, index, time);
    check.checkpoint(e, index, time);
    s = e;
  }

  report.duration = time;
  report.final_p = s.p;
  report.final_v = s.v;
  report.final_a = s.a;
  report.error_p = static_cast<double>(std::fabs(s.p - static_cast<Real>(target.p)));
  report.error_v = static_cast<double>(std::fabs(s.v - static_cast<Real>(target.v)));
  report.error_a = static_cast<double>(std::fabs(s.a - static_cast<Real>(target.a)));
  report.scale_p = static_cast<double>(
      std::max({1.0L, std::fabs(Real{start.p}), std::fabs(Real{target.p}), travel_p}));
  report.scale_v = static_cast<double>(
      std::max({1.0L, std::fabs(Real{start.v}), std::fabs(Real{target.v}), travel_v}));
  report.scale_a = static_cast<double>(
      std::max({1.0L, std::fabs(Real{start.a}), std::fabs(Real{target.a}), travel_a}));
  report.rounding_v = static_cast<double>(kSegmentRounding * a_peak * time);
  report.rounding_p = static_cast<double>(kSegmentRounding * a_peak * time * time / 2);
  report.scaled_error_p = std::max(0.0, report.error_p - report.rounding_p) / report.scale_p;
  report.scaled_error_v = std::max(0.0, report.error_v - report.rounding_v) / report.scale_v;
  report.scaled_error_a = report.error_a / report.scale_a;
  return report;
}

VerifyReport verify_segments(const Profile& profile, const State& target, const Limits& limits) {
  std::array<Segment, kBrakePhases + kPhases> segs{};
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    segs[k] = Segment{profile.brake_t[k], profile.brake_j[k]};
  }
  for (std::size_t k = 0; k < kPhases; ++k) {
    segs[kBrakePhases + k] = Segment{profile.t[k], profile.j[k]};
  }
  VerifyReport report = verify_segments(profile.start, target, limits, segs.data(), segs.size());
  // The profile's own duration must be what its segments add up to (a caller samples and
  // synchronizes with it).
  report.declared_duration = profile.duration;
  const long double declared = profile.duration;
  report.duration_mismatch =
      !finite(profile.duration) || !(std::fabs(report.duration - declared) <=
                                     kDurationSum * std::max(1.0L, std::fabs(declared)));
  return report;
}

VerifyReport verify_profile(const AxisProblem& problem, const Profile& profile) {
  Profile from_problem = profile;
  from_problem.start = problem.start;
  return verify_segments(from_problem, problem.target, problem.limits);
}

Tolerances tolerances_for(const AxisProblem& problem) {
  Tolerances tol;
  tol.allow_start_excess = true;
  const bool velocity = problem.interface == Interface::Velocity;
  tol.compare_position = !velocity;
  tol.check_velocity_limits = !velocity;
  return tol;
}

double excess_beyond_start(const VerifyReport& r, bool check_velocity_limits) {
  double worst = std::max(0.0, r.jerk_violation);
  if (r.checkpoints.empty()) return worst;
  const CheckPoint& start = r.checkpoints.front();
  // The walk of the degenerated-start rule, measuring instead of judging: while a limit's
  // committed excess is positive (only a start beyond it can be), any growth of it; from
  // the first check point inside on, the plain excess.
  for (std::size_t L = check_velocity_limits ? 0 : 2; L < 4; ++L) {
    bool outside = start.committed[L] > 0.0;
    double allowed = start.committed[L];
    for (std::size_t k = 0; k < r.checkpoints.size(); ++k) {
      const CheckPoint& cp = r.checkpoints[k];
      if (outside && k > 0) {
        worst = std::max(worst, cp.committed[L] - allowed);
        allowed = std::min(allowed, cp.committed[L]);
        outside = cp.committed[L] > 0.0;
      }
      if (!outside) worst = std::max(worst, cp.excess[L]);
    }
  }
  return worst;
}

bool ok(const VerifyReport& report, const Tolerances& tol) { return failures(report, tol).empty(); }

std::string describe(const VerifyReport& r) {
  double start_committed = 0.0;
  if (!r.checkpoints.empty()) {
    for (double e : r.checkpoints.front().committed) start_committed = std::max(start_committed, e);
  }
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "T=%.17Lg final=(%.17Lg, %.17Lg, %.17Lg) err_abs=(%.3g, %.3g, %.3g) "
                "err_scaled=(%.3g, %.3g, %.3g) scales=(%.3g, %.3g, %.3g) v=[%.17g, %.17g] "
                "a=[%.17g, %.17g] |j|<=%.17g violation=%.3g (%s, segment %ld, t=%.17g, "
                "value %.17g) start_violation=%.3g start_committed=%.3g negative=%zu "
                "non_finite=%zu",
                r.duration, r.final_p, r.final_v, r.final_a, r.error_p, r.error_v, r.error_a,
                r.scaled_error_p, r.scaled_error_v, r.scaled_error_a, r.scale_p, r.scale_v,
                r.scale_a, r.v_lowest, r.v_highest, r.a_lowest, r.a_highest, r.j_largest,
                r.limit_violation, limit_kind_name(r.violation_kind), r.violation_segment,
                r.violation_time, r.violation_value, r.start_violation, start_committed,
                r.negative_durations, r.non_finite);
  return buf;
}

namespace {

constexpr std::array<LimitKind, 4> kCheckPointKinds{LimitKind::VelocityMax, LimitKind::VelocityMin,
                                                    LimitKind::AccelerationMax,
                                                    LimitKind::AccelerationMin};

// The limit checks of failures() when the velocity limits are ignored or a degenerated start
// is allowed: the rule of the header comment, on the report's check points. Only the first
// failure of each kind is reported.
template <typename Add>
void limit_failures(const VerifyReport& r, const Tolerances& tol, Add add) {
  char buf[256];
  if (!(r.jerk_violation <= tol.limits)) {
    std::snprintf(buf, sizeof buf, "jmax exceeded by %.3g relative (segment %ld)", r.jerk_violation,
                  r.jerk_violation_segment);
    add(buf);
  }
  const std::size_t first_kind = tol.check_velocity_limits ? 0 : 2;
  if (r.checkpoints.empty()) return;
  const CheckPoint& start = r.checkpoints.front();
  // Each limit on its own: outside it while its committed excess exceeds tol (only a start
  // beyond it can be); then that excess only shrinks; from inside on, the plain rule.
  for (std::size_t L = first_kind; L < 4; ++L) {
    const char* name = limit_kind_name(kCheckPointKinds[L]);
    // Kept at every check point: the limit holds, whatever the start committed to (a target
    // met before the velocity crosses the limit that maximum jerk could not have avoided).
    bool kept = true;
    for (const CheckPoint& cp : r.checkpoints) kept = kept && cp.excess[L] <= tol.limits;
    if (kept) continue;
    bool outside = tol.allow_start_excess && !(start.committed[L] <= tol.limits);
    const bool started_outside = outside;
    for (std::size_t k = 0; k < r.checkpoints.size(); ++k) {
      const CheckPoint& cp = r.checkpoints[k];
      if (outside && k > 0) {
        const CheckPoint& prev = r.checkpoints[k - 1];
        if (!(cp.committed[L] <= prev.committed[L] + tol.excess_increase)) {
          std::snprintf(buf, sizeof buf,
                        "degenerated start: committed %s excess grows from %.3g to %.3g "
                        "(segment %ld, t=%.17g, v=%.17g, a=%.17g)",
                        name, prev.committed[L], cp.committed[L], cp.segment, cp.time, cp.v, cp.a);
          add(buf);
          break;
        }
        if (!(cp.committed[L] <= start.committed[L] + tol.excess_increase)) {
          std::snprintf(buf, sizeof buf,
                        "degenerated start: committed %s excess %.3g beyond the start's %.3g "
                        "(segment %ld, t=%.17g)",
                        name, cp.committed[L], start.committed[L], cp.segment, cp.time);
          add(buf);
          break;
        }
        outside = !(cp.committed[L] <= tol.limits);
      }
      if (outside) continue;
      if (!(cp.excess[L] <= tol.limits)) {
        std::snprintf(buf, sizeof buf, "%s exceeded by %.3g relative (segment %ld, t=%.17g%s)",
                      name, cp.excess[L], cp.segment, cp.time,
                      started_outside ? ", after the state was inside" : "");
        add(buf);
        break;
      }
    }
  }
}

}  // namespace

std::string failures(const VerifyReport& r, const Tolerances& tol) {
  std::string out;
  char buf[160];
  auto add = [&out](const char* text) {
    if (!out.empty()) out += "; ";
    out += text;
  };
  if (r.non_finite > 0) {
    std::snprintf(buf, sizeof buf, "%zu non-finite values", r.non_finite);
    add(buf);
  }
  if (r.negative_durations > 0) {
    std::snprintf(buf, sizeof buf, "%zu negative durations", r.negative_durations);
    add(buf);
  }
  if (r.duration_mismatch) {
    std::snprintf(buf, sizeof buf, "the segments last %.17Lg, the profile says %.17g", r.duration,
                  r.declared_duration);
    add(buf);
  }
  // Written as !(x <= tol) so that NaN errors fail.
  if (tol.compare_position && !(r.scaled_error_p <= tol.p)) {
    std::snprintf(buf, sizeof buf, "position error %.3g (scaled %.3g > %.3g)", r.error_p,
                  r.scaled_error_p, tol.p);
    add(buf);
  }
  if (!(r.scaled_error_v <= tol.v)) {
    std::snprintf(buf, sizeof buf, "velocity error %.3g (scaled %.3g > %.3g)", r.error_v,
                  r.scaled_error_v, tol.v);
    add(buf);
  }
  if (!(r.scaled_error_a <= tol.a)) {
    std::snprintf(buf, sizeof buf, "acceleration error %.3g (scaled %.3g > %.3g)", r.error_a,
                  r.scaled_error_a, tol.a);
    add(buf);
  }
  if (!tol.allow_start_excess && tol.check_velocity_limits) {
    if (!(r.limit_violation <= tol.limits)) {
      std::snprintf(buf, sizeof buf, "%s exceeded by %.3g relative (segment %ld, t=%.17g)",
                    limit_kind_name(r.violation_kind), r.limit_violation, r.violation_segment,
                    r.violation_time);
      add(buf);
    }
    return out;
  }
  limit_failures(r, tol, add);
  return out;
}

}  // namespace otgen::verify
