#include "otgen/synchronization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fixed_duration.hpp"
#include "profile_middle.hpp"
#include "stretched_profile.hpp"
#include "tolerances.hpp"

namespace otgen {

AxisDurations reachable_durations(const AxisSolution& solution) noexcept {
  AxisDurations d;
  if (solution.valid_count == 0) return d;
  d.t_min = solution.valid[0].duration;
  // The reachable durations are [T1, T2], [T3, T4], ..., [Tn, inf): an odd count. An even
  // count means one of these shrank to a point, the first one: a start that is its own
  // target (zero duration, then only loops), or start and target on a velocity limit
  // (only the cruise itself, then the long way round). Then (T1, T2) is blocked.
  const std::size_t first = solution.valid_count % 2 == 0 ? 0 : 1;
  for (std::size_t i = first; i + 1 < solution.valid_count; i += 2) {
    d.inoperative[d.interval_count++] = {solution.valid[i].duration,
                                         solution.valid[i + 1].duration};
  }
  return d;
}

const char* synchronization_name(Synchronization s) noexcept {
  switch (s) {
    case Synchronization::None:
      return "none";
    case Synchronization::Time:
      return "time";
    case Synchronization::TimeIfNecessary:
      return "time_if_necessary";
    case Synchronization::Phase:
      return "phase";
    case Synchronization::StraightLine:
      return "straight_line";
  }
  return "unknown";
}

namespace {

// How far the minimum duration of an axis moves when its start or target state moves by its
// rounding:
// - a position by what the validation accepts of a final one (kPositionUlps of the positions'
//   magnitude), over the axis' speed: that of the slowest cruise of its optimum, else the
//   slower of its start's and its target's or, at rest at both, its average one (a cruise of
//   1 ms at 0.004 m/s at 41,914 m: 3.7e-9 s; one at 1e-6 m/s at 2e8 m: 0.09 s; not the target's
//   8.1e-11 m/s after a cruise at 1.6e-5 m/s at 8.5e6 m, which counted 46 s, and an axis
//   arrived 0.0173 s early and went on past its target by its whole displacement);
// - a velocity by what the validation allows a hold's timing (kVelocityUlpsInPosition of the
//   velocities' magnitude), over the acceleration of each hold of its optimum `optimal` (a hold
//   at -0.068 m/s^2 at -33,421 m/s: 4.4e-10 s; one at -2.07 m/s^2 at -540,700 m/s, sampled a
//   cycle before its end, came out 2.3 ulps of its velocity, 1.3e-10 s, longer than the other
//   axes' remainders). Not the start's acceleration where no hold is at it: a residual of
//   -2.8e-15 m/s^2 before a ramp, at 88 m/s, would have counted 28 s unresolved, and an axis
//   arrived 1.46 s early and left its target velocity by 375 m/s.
// The velocity interface: only the second.
double minimum_resolution(const AxisProblem& problem, const Profile& optimal) noexcept {
  const double minimum = optimal.duration;
  if (!(minimum > 0.0)) return 0.0;
  const double ulps = tolerance::kPositionUlps * tolerance::kEpsilon;
  const State& s = problem.start;
  const State& f = problem.target;
  // The smaller of two magnitudes that are more than a denormal residual, or the one that is
  // (a hold or a cruise at the smaller takes up a moved velocity or position), or 0.
  const auto smaller = [](double x, double y) noexcept {
    const double residual =
        tolerance::kResidualDenormals * std::numeric_limits<double>::denorm_min();
    x = std::abs(x) > residual ? std::abs(x) : 0.0;
    y = std::abs(y) > residual ? std::abs(y) : 0.0;
    return x > 0.0 && y > 0.0 ? std::min(x, y) : x + y;
  };
  double resolution = 0.0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    const double a = std::abs(optimal.boundary[k].a);
    if (optimal.j[k] != 0.0 || !(optimal.t[k] > 0.0) || !(a > 0.0)) continue;
    const double v = std::max(std::abs(optimal.boundary[k].v), std::abs(optimal.boundary[k + 1].v));
    resolution =
        std::max(resolution, tolerance::kVelocityUlpsInPosition * tolerance::kEpsilon * v / a);
  }
  if (problem.interface == Interface::Position) {
    double cruise = -1.0;  // the slowest cruise of the optimum (a phase at zero acceleration)
    for (std::size_t k = 0; k < kPhases; ++k) {
      if (optimal.j[k] != 0.0 || !(optimal.t[k] > 0.0) || optimal.boundary[k].a != 0.0) continue;
      const double v = std::abs(optimal.boundary[k].v);
      if (cruise < 0.0 || v < cruise) cruise = v;
    }
    double speed = cruise > 0.0 ? cruise : smaller(s.v, f.v);
    if (!(speed > 0.0)) speed = std::abs(f.p - s.p) / minimum;
    if (speed > 0.0) {
      resolution = std::max(resolution, ulps * std::max(std::abs(s.p), std::abs(f.p)) / speed);
    }
  }
  return resolution;
}

// The inoperative interval of any axis that holds t beyond the rounding of its ends, or null:
// a duration that agrees with an end to that rounding is the end's own profile (two axes
// whose minima agree but for their last bits, the slower one's minimum a few ulps past the
// faster one's, whose loops begin there).
const Interval* blocking(double t, std::span<const AxisDurations> axes) noexcept {
  const double rounding = tolerance::kSynchronizationRounding * std::max(1.0, t);
  for (const AxisDurations& a : axes) {
    for (std::size_t i = 0; i < a.interval_count; ++i) {
      const Interval& z = a.inoperative[i];
      if (t > z.begin + rounding && t < z.end - rounding) return &z;
    }
  }
  return nullptr;
}

// The smallest multiple k * step (as computed in double) that is at least t.
double multiple_at_or_after(double t, double step) noexcept {
  double k = std::ceil(t / step);
  if (k > 0.0 && (k - 1.0) * step >= t) k -= 1.0;
  if (k * step < t) k += 1.0;
  return k * step;
}

}  // namespace

double synchronization_time(std::span<const AxisDurations> axes,
                            const DurationRequest& request) noexcept {
  double t_min = request.minimum > 0.0 ? request.minimum : 0.0;
  for (const AxisDurations& a : axes) t_min = std::max(t_min, a.t_min);
  if (request.step > 0.0) {
    // Each multiple in an interval moves on to the first multiple at or after its end (the
    // end itself is reachable): every step passes an interval, so at most all of them.
    double t = multiple_at_or_after(t_min, request.step);
    for (std::size_t k = 0; k <= axes.size() * kMaxInoperativeIntervals; ++k) {
      const Interval* z = blocking(t, axes);
      if (!z) return t;
      t = multiple_at_or_after(z->end, request.step);
    }
    return -1.0;
  }
  if (!blocking(t_min, axes)) return t_min;
  // Otherwise the answer is the end of an interval: the smallest end above t_min that no
  // other interval covers. Bounded: at most count * kMaxInoperativeIntervals candidates.
  double best = -1.0;
  for (const AxisDurations& a : axes) {
    for (std::size_t i = 0; i < a.interval_count; ++i) {
      const double t = a.inoperative[i].end;
      if (t >= t_min && (best < 0.0 || t < best) && !blocking(t, axes)) best = t;
    }
  }
  return best;
}

Result synchronize_time(const SynchronizationAxes& axes, const DurationRequest& request,
                        double& duration) noexcept {
  if (!axes.consistent()) return Result::ErrorInvalidInput;
  for (std::size_t k = 0; k < axes.problems.size(); ++k) {
    axes.min_durations[k] = 0.0;
    if (!axes.enabled[k]) continue;
    const Result r = solve_axis(axes.problems[k], axes.solutions[k],
                                axes.orders.empty() ? nullptr : &axes.orders[k]);
    if (is_error(r)) return r;
    axes.min_durations[k] = axes.solutions[k].optimal.duration;
  }
  return synchronize_time_solved(axes, request, duration);
}

namespace {

// What the validation judges a final state by (validate_candidate's scales): the distance
// travelled and the velocity swing, both from the start, over the brake and the phases.
struct FinalStateScales {
  double path, swing;
};

FinalStateScales final_state_scales(const AxisProblem& problem, const Profile& p) noexcept {
  FinalStateScales out{std::abs(problem.target.p - problem.start.p),
                       std::max(std::abs(problem.start.v), std::abs(problem.target.v))};
  State before = p.start;
  double h = p.brake_duration();
  for (std::size_t k = 0; k <= kPhases; ++k) {
    const State& after = p.boundary[k];
    out.path += h * std::max(std::abs(before.v), std::abs(after.v));
    out.swing += h * std::max(std::abs(before.a), std::abs(after.a));
    before = after;
    h = k < kPhases ? p.t[k] : 0.0;
  }
  return out;
}

// Whether a final position `drift` off the target is on it as the validation judges: within
// kFinalPosition of the distance travelled plus the rounding of the positions (kPositionUlps of
// their magnitude).
bool position_within(const AxisProblem& problem, const FinalStateScales& scales,
                     double drift) noexcept {
  const double rounding = tolerance::kPositionUlps * tolerance::kEpsilon *
                          std::max(std::abs(problem.start.p), std::abs(problem.target.p));
  return problem.interface != Interface::Position ||
         drift <= tolerance::kFinalPosition * scales.path + rounding;
}

// Whether the axis is at its target but for a position within the positions' rounding (the
// validation's kPositionUlps of their magnitude), its velocity and acceleration exactly the
// target's: what is left of a plan after its last ulps.
bool on_target_to_rounding(const AxisProblem& p) noexcept {
  if (p.interface != Interface::Position || p.free.any()) return false;
  if (p.start.v != p.target.v || p.start.a != p.target.a) return false;
  // (No path: the positions' rounding alone.)
  return position_within(p, FinalStateScales{0.0, 0.0}, std::abs(p.target.p - p.start.p));
}

// Whether `p`, ended `early` before the synchronization time and continued with its final
// acceleration until then, is still on the target as the validation judges a final state: the
// position as position_within says, the velocity within kFinalVelocity of its swing. At a target
// at rest, always.
bool stays_on_target(const AxisProblem& problem, const Profile& p, double early) noexcept {
  const State& f = p.final_state();
  const FinalStateScales scales = final_state_scales(problem, p);
  const double drift_v = std::abs(f.a) * early;
  const double drift_p = early * (std::abs(f.v) + drift_v / 2);
  return position_within(problem, scales, drift_p) &&
         (problem.free.velocity || drift_v <= tolerance::kFinalVelocity * scales.swing);
}

// The boundaries of `out` after its phase `at` (or, `before_first`, a hold in the brake's place)
// was lengthened by a time in which the axis moves `moved` (negative: shortened), as the
// profile's chains move (profile_middle.hpp): those integrated forward from the start by that
// distance after the change, those integrated back from the target by it before.
void shift_boundaries(Profile& out, bool before_first, std::size_t at, double moved) noexcept {
  const std::size_t middle = detail::phase_middle(out.t).phase;
  for (std::size_t m = 0; m <= kPhases; ++m) {
    const bool after = before_first || m > at;  // boundary m follows the change
    if (m < middle && after) out.boundary[m].p += moved;
    if (m >= middle && !after) out.boundary[m].p -= moved;
  }
}

// `shorter`, `by` shorter than `duration`, lengthened to it at zero acceleration: in a phase of
// zero jerk that starts there (the cruise between the pulses), or before its first phase where
// it starts at rest in acceleration without a brake (a hold in the brake's place). Of those, the
// one of the least speed, where the distance covered meanwhile, that speed times `by`, is within
// what the positions resolve (position_within). Its end state is then the target's in velocity
// and acceleration, which a profile continued with its final acceleration (stays_on_target) is
// not: an axis at 9.5e7 m, whose minimum is 0.0156 s shorter than the others', an interval its
// position does not resolve at 1.9e-6 m/s, toward a target accelerating at -8e-6 m/s^2, arrived
// so 8% of its target's velocity off. False where no such place is.
bool lengthen_at_rest(const AxisProblem& problem, const Profile& shorter, double duration,
                      double by, Profile& out) noexcept {
  constexpr std::size_t kBeforeFirst = kPhases + 1;  // (the brake's place)
  std::size_t at = kPhases;
  double speed = std::numeric_limits<double>::infinity();
  if (shorter.brake_duration() == 0.0 && shorter.start.a == 0.0) {
    at = kBeforeFirst;
    speed = std::abs(shorter.start.v);
  }
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (shorter.j[k] != 0.0 || shorter.boundary[k].a != 0.0) continue;
    if (std::abs(shorter.boundary[k].v) < speed) {
      at = k;
      speed = std::abs(shorter.boundary[k].v);
    }
  }
  if (at == kPhases) return false;
  const double distance = speed * by;
  if (!position_within(problem, final_state_scales(problem, shorter), distance)) return false;
  out = shorter;
  if (at == kBeforeFirst) {
    out.brake_t = {by, 0.0};
    out.brake_j = {0.0, 0.0};
  } else {
    out.t[at] += by;
  }
  out.duration = duration;
  const double moved = (at == kBeforeFirst ? shorter.start.v : shorter.boundary[at].v) * by;
  shift_boundaries(out, at == kBeforeFirst, at, moved);
  return true;
}

// `optimum`, the axis' own, shortened by `by` to `duration` at zero acceleration: its cruise of
// the least speed lasts `by` less, where the distance it then misses by, that speed times `by`,
// is within what the validation accepts of a final position (position_within). For a minimum
// that the rounding of the sampled positions leaves that uncertain (see synchronize_time_solved).
// False where no cruise is longer than `by`.
bool shorten_at_rest(const AxisProblem& problem, const Profile& optimum, double duration, double by,
                     Profile& out) noexcept {
  std::size_t at = kPhases;
  double speed = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < kPhases; ++k) {
    if (optimum.j[k] != 0.0 || optimum.boundary[k].a != 0.0 || !(optimum.t[k] > by)) continue;
    if (std::abs(optimum.boundary[k].v) < speed) {
      at = k;
      speed = std::abs(optimum.boundary[k].v);
    }
  }
  if (at == kPhases) return false;
  if (!position_within(problem, final_state_scales(problem, optimum), speed * by)) return false;
  out = optimum;
  out.t[at] -= by;
  out.duration = duration;
  shift_boundaries(out, false, at, -optimum.boundary[at].v * by);
  return true;
}

// How much shorter the minimum duration of an axis can be, measured: solved again from its
// start moved by its rounding (the position by kPositionUlps of the positions' magnitude, the
// velocity by kVelocityUlpsInPosition of the velocities'), each way. Near the end of a motion the
// minimum is no linear function of the state (minimum_resolution's estimate): a position 6.1e-8 m
// before a target at rest, reached by a final ramp pair at jmax = 84, moved by two ulps of its
// 8.3 m, moves the minimum by 4.8e-7 s, not by the 3.3e-11 s of that distance at its speed.
// Bounded: four solves.
double measured_resolution(const AxisProblem& problem, double minimum) noexcept {
  const State& s = problem.start;
  const State& f = problem.target;
  const double dp =
      tolerance::kPositionUlps * tolerance::kEpsilon * std::max(std::abs(s.p), std::abs(f.p));
  const double dv = tolerance::kVelocityUlpsInPosition * tolerance::kEpsilon *
                    std::max(std::abs(s.v), std::abs(f.v));
  const bool position = problem.interface == Interface::Position;
  double resolution = 0.0;
  AxisSolution moved;
  for (const State& step :
       {State{dp, 0.0, 0.0}, State{-dp, 0.0, 0.0}, State{0.0, dv, 0.0}, State{0.0, -dv, 0.0}}) {
    if ((step.p != 0.0 && !position) || (step.p == 0.0 && step.v == 0.0)) continue;
    AxisProblem q = problem;
    q.start.p += step.p;
    q.start.v += step.v;
    if (is_error(solve_axis(q, moved))) continue;
    resolution = std::max(resolution, minimum - moved.optimal.duration);
  }
  return resolution;
}

// Where an axis may arrive early, having no profile of the synchronization time: by up to what
// the slowest axis' minimum resolves, anyway (minimum_resolution, or, in a replan of a loop,
// measured where that is not enough; computed once, when first asked).
class EarlyArrival {
 public:
  EarlyArrival() = default;
  EarlyArrival(bool allowed, const AxisProblem* slowest, const Profile* optimum, double minimum,
               double slack) noexcept
      : allowed_(allowed), slowest_(slowest), optimum_(optimum), minimum_(minimum), slack_(slack) {}
  bool allowed() const noexcept { return allowed_; }
  double slack() const noexcept { return slack_; }
  // Whether arriving `by` early is within what the slowest axis' minimum resolves (it could be
  // that much shorter).
  bool unresolved(double by) const noexcept {
    if (!slowest_) return false;
    if (estimated_ < 0.0) estimated_ = minimum_resolution(*slowest_, *optimum_);
    if (by <= estimated_ + rounding()) return true;
    // (Measured only in a replan of a loop, where a state read back off the plan is the rule:
    // elsewhere four solves for every blocked minimum cost 1.8% of pos3_time's instructions.)
    if (!(slack_ > 0.0)) return false;
    return by <= measured() + rounding();
  }
  // The same for an arrival that would leave a moving target: by what the slowest axis' minimum
  // measurably leaves unresolved (measured_resolution, in every plan). The estimate can be far
  // above it: an optimum at 1.2e8 m without a cruise, ending at 1.4e-9 m/s, counted 21 s from
  // that speed, and an axis cruising onto vmin toward its target arrived 4.95 s early, 0.19 m
  // past it.
  bool unresolved_leaving(double by) const noexcept {
    return slowest_ && by <= measured() + rounding();
  }

 private:
  // (Each bound to the synchronization's rounding, to which profiles are of a duration, or
  // kSynchronizationArrival: the moved minimum that meets the other axes' remainders meets
  // them to that, as they met the slowest one's in the plans before, 3.3e-14 s apart after
  // 183 cycles.)
  double rounding() const noexcept {
    return std::max({tolerance::kSynchronizationRounding * minimum_,
                     tolerance::kSynchronizationArrival, slack_});
  }
  double measured() const noexcept {
    if (measured_ < 0.0) measured_ = measured_resolution(*slowest_, minimum_);
    return measured_;
  }

  bool allowed_ = false;
  const AxisProblem* slowest_ = nullptr;
  const Profile* optimum_ = nullptr;  // the slowest axis' own optimum
  double minimum_ = 0.0;
  double slack_ = 0.0;                                 // DurationRequest::arrival_slack
  mutable double estimated_ = -1.0, measured_ = -1.0;  // (-1: not computed yet)
};

// The valid Step-1 profile nearest `duration` whose hold or cruise takes the difference and
// still validates (stretched_profile.hpp), the nearest first: where Step 2 loses the profile to
// rounding at an extreme scale. Bounded: kMaxValidProfiles stretches.
bool stretched_nearest(const AxisProblem& problem, const AxisSolution& s, double duration,
                       Profile& out) noexcept {
  std::array<bool, kMaxValidProfiles> tried{};
  for (std::size_t n = 0; n < s.valid_count; ++n) {
    std::size_t nearest = s.valid_count;
    for (std::size_t i = 0; i < s.valid_count; ++i) {
      if (tried[i]) continue;
      if (nearest == s.valid_count || std::abs(duration - s.valid[i].duration) <
                                          std::abs(duration - s.valid[nearest].duration)) {
        nearest = i;
      }
    }
    tried[nearest] = true;
    if (detail::stretched_profile(problem, s.valid[nearest], duration, out)) return true;
  }
  return false;
}

// The positions' own resolution (kPositionUlps of their magnitude) where it is at least
// kUnresolvedMotion of the motion (the larger of the displacement and the distance the start
// and target velocities cover over `duration`), else 0: the positions resolve the motion.
double unresolved_resolution(const AxisProblem& problem, double duration) noexcept {
  if (problem.interface != Interface::Position || problem.free.any()) return 0.0;
  const double resolution = tolerance::kPositionUlps * tolerance::kEpsilon *
                            std::max(std::abs(problem.start.p), std::abs(problem.target.p));
  const double dp = problem.target.p - problem.start.p;
  const double covered = (std::abs(problem.start.v) + std::abs(problem.target.v)) / 2 * duration;
  return resolution >= tolerance::kUnresolvedMotion * std::max(std::abs(dp), covered) ? resolution
                                                                                      : 0.0;
}

// Where the positions do not resolve the motion (kUnresolvedMotion: a remainder of 0.001 s at
// 3e-6 m/s, 1e7 m from the origin, moves 1.5 ulps), the position equation Step 2 solves with the
// others is rounding: the problem's Step 2 with the velocity interface (the same limits, the end
// velocity and acceleration of exactly `duration`; all its resorts: a hold of 0.944 ms at the
// start's acceleration, 49 ulps of 2.6e6 m from the target, needed them), kept where its profile
// validates as one of the position problem (revalidated). A hold at 1.7e-9 m/s^2 before the final
// ramp of such a remainder had no position profile of its duration.
bool unresolved_position_profile(const AxisProblem& problem, double duration, Direction first,
                                 std::size_t& shapes_evaluated, Profile& out) noexcept {
  if (!(unresolved_resolution(problem, duration) > 0.0)) return false;
  AxisProblem velocity = problem;
  velocity.interface = Interface::Velocity;
  Profile profile;
  return !is_error(detail::solve_fixed_duration(velocity, duration, profile, first, -1,
                                                &shapes_evaluated, nullptr,
                                                detail::Step2Resorts::All)) &&
         detail::revalidated(problem, profile, detail::kNowhere, 0.0, out);
}

// Where the positions resolve the motion only to a share of it (kUnresolvedMotion), the
// duration can lie in an inoperative interval of the rounded state alone: a state sampled a
// cycle before the end of a synchronized profile, 3.5e6 m from the origin, is 318 ulps behind
// its target, and the interval of its Step-1 profiles that held the remainder of 0.001 s ended
// 4.9e-7 s before it; moved 0.2 ulps further back, Step 2 has the remainder. So Step 2 of the
// displacement moved by half the positions' resolution, either way (computed relative to the
// start, where that is resolved), is kept where its profile validates as one of the problem
// itself (revalidated: it ends within the resolution). Bounded: two searches.
bool shifted_target_profile(const AxisProblem& problem, double duration, Direction first,
                            detail::Step2Resorts resorts, std::size_t& shapes_evaluated,
                            Profile& out) noexcept {
  const double resolution = unresolved_resolution(problem, duration);
  if (!(resolution > 0.0)) return false;
  const double dp = problem.target.p - problem.start.p;
  AxisProblem relative = problem;
  relative.start.p = 0.0;
  Profile profile;
  for (const double shift : {resolution / 2, -resolution / 2}) {
    relative.target.p = dp + shift;
    if (!is_error(detail::solve_fixed_duration(relative, duration, profile, first, -1,
                                               &shapes_evaluated, nullptr, resorts)) &&
        detail::revalidated(problem, profile, detail::kNowhere, 0.0, out)) {
      return true;
    }
  }
  return false;
}

// One enabled axis' profile of exactly `duration`.
// - A valid Step-1 profile of it (the slowest axis' optimum, or the end of an inoperative
//   interval) is taken as it is, and so is one that ends before it within the
//   synchronization's rounding and is still on its target then (stays_on_target).
// - Otherwise Step 2. A profile within that rounding that would arrive off the target is
//   not taken first: 9e-4 s short of 9e6 s, on a target at 5.8e-6 m/s and 1.2e-7 m/s^2, it
//   is 1.2e-10 m/s off it, and from its state a cycle before the end that axis has no profile
//   of what remains.
// - Where Step 2 has none, the nearest valid profile stretched to it (stretched_nearest), or
//   where the positions do not resolve the motion the velocity interface's profile
//   (unresolved_position_profile), each revalidated; then that profile after all; and where
//   `early` allows, the nearest shorter valid profile that is at most early.unresolved shorter,
//   or the axis' own minimum_resolution shorter and still on its target (always, at a target at
//   rest), or at a moving target still on it: the axis arrives early and moves on with its
//   target's motion.
Result profile_of_duration(const SynchronizationAxes& axes, std::size_t k, double duration,
                           detail::Step2Resorts resorts,
                           const EarlyArrival& early = EarlyArrival{}) noexcept {
  Profile& p = axes.profiles[k];
  const AxisSolution& s = axes.solutions[k];
  const AxisProblem& problem = axes.problems[k];
  const double rounding = tolerance::kSynchronizationRounding * std::max(1.0, duration);
  // (Shorter than the axis' own minimum by more than the rounding only where the minimum is
  // unresolved by as much: synchronize_time_solved.)
  if (duration < s.optimal.duration - rounding) {
    return shorten_at_rest(problem, s.optimal, duration, s.optimal.duration - duration, p)
               ? Result::Working
               : Result::ErrorSynchronization;
  }
  const double same = tolerance::kSameDurationUlps * tolerance::kEpsilon * duration;
  const Profile* within = nullptr;  // the nearest valid profile within the rounding
  for (std::size_t i = 0; i < s.valid_count; ++i) {
    const double by = duration - s.valid[i].duration;
    if (std::abs(by) <= rounding &&
        (!within || std::abs(by) < std::abs(duration - within->duration))) {
      within = &s.valid[i];
    }
  }
  if (within) {
    const double by = duration - within->duration;
    if (std::abs(by) <= same) {
      // Of that duration, to its last ulps: so it says (its states sampled near the end, which
      // Profile::at_time measures back from the duration, then agree with the other axes').
      p = *within;
      p.duration = duration;
      return Result::Working;
    }
    if (by > 0.0 && stays_on_target(problem, *within, by)) {
      p = *within;
      return Result::Working;
    }
  }
  // The axis' own optimum usually moves the way its slower profile has to, and its reached
  // limits say which shapes are likely (step2_order.hpp); the case that gave it its profile
  // in the last cycle goes first (in a control loop the continuation of that profile is
  // found again: no switching between shapes of the same duration).
  int unused_slot = -1;
  int& last = axes.orders.empty() ? unused_slot : axes.orders[k].fixed_duration_slot;
  const Result r =
      detail::solve_fixed_duration(problem, duration, p, s.optimal.direction, last,
                                   &axes.solutions[k].shapes_evaluated, &s.optimal, resorts);
  if (!is_error(r)) {
    last = p.slot;
    return Result::Working;
  }
  if (stretched_nearest(problem, s, duration, p) ||
      shifted_target_profile(problem, duration, s.optimal.direction, resorts,
                             axes.solutions[k].shapes_evaluated, p) ||
      unresolved_position_profile(problem, duration, s.optimal.direction,
                                  axes.solutions[k].shapes_evaluated, p)) {
    return Result::Working;
  }
  if (within) {
    p = *within;
    return Result::Working;
  }
  if (!early.allowed()) return r;
  const bool moving = problem.target.v != 0.0 || problem.target.a != 0.0;
  const double own = minimum_resolution(problem, s.optimal);
  for (std::size_t i = s.valid_count; i-- > 0;) {
    const double by = duration - s.valid[i].duration;
    if (!(by > 0.0)) continue;
    const bool stays = !moving || stays_on_target(problem, s.valid[i], by);
    if (!stays && (by <= own || early.unresolved(by))) {
      // (Continued, it would leave the target: lengthened at zero acceleration, where that
      // is unresolved, as it was before.)
      if (lengthen_at_rest(problem, s.valid[i], duration, by, p)) return Result::Working;
      // (Not by its own resolution, then: 9.6e-5 s early at 9.96e6 m, toward a target at
      // -0.0163 m/s^2, it arrived 50% of its velocity's swing off the target.)
      if (!early.unresolved_leaving(by)) continue;
    }
    if (by <= own || (moving && stays) || early.unresolved(by)) {
      p = s.valid[i];
      return Result::Working;
    }
  }
  // A replan in a loop (DurationRequest::arrival_slack): the remainder the axis followed can
  // be the longest it can stretch to, which the measured state puts just short of the slowest
  // axis' (a velocity axis whose Step 2 had profiles up to 0.13540 s, not of 0.13547 s): a
  // profile shorter by 1/64, 1/8 or all of the slack (the least that works: what is left of
  // the slack serves the next cycles).
  const double slack = early.slack();
  if (!(slack > 0.0 && duration > slack)) return r;
  for (const double share : {1.0 / 64, 1.0 / 8, 1.0}) {
    if (!is_error(detail::solve_fixed_duration(
            problem, duration - share * slack, p, s.optimal.direction, last,
            &axes.solutions[k].shapes_evaluated, &s.optimal, resorts))) {
      last = p.slot;
      return Result::Working;
    }
  }
  return r;
}

// Every enabled axis' profile of exactly `duration`. The axes marked in `first` are solved
// before the others: where one of them has no profile, the others' work is saved. `failed`,
// when given, is set to the axis that had none. `resorts`: how far Step 2 goes
// (fixed_duration.hpp).
Result profiles_of_duration(const SynchronizationAxes& axes, double duration,
                            const std::array<bool, kMaxSynchronizedAxes>& first = {},
                            std::size_t* failed = nullptr,
                            detail::Step2Resorts resorts = detail::Step2Resorts::All,
                            const EarlyArrival& early = EarlyArrival{}) noexcept {
  const std::span<const AxisProblem> problems = axes.problems;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (!axes.enabled[k]) axes.profiles[k] = Profile::standing_at(problems[k].start);
  }
  for (const bool marked : {true, false}) {
    for (std::size_t k = 0; k < problems.size(); ++k) {
      if (!axes.enabled[k] || first[k] != marked) continue;
      const Result r = profile_of_duration(axes, k, duration, resorts, early);
      if (is_error(r)) {
        if (failed) *failed = k;
        return r;
      }
    }
  }
  return Result::Working;
}

}  // namespace

Result synchronize_time_solved(const SynchronizationAxes& axes, const DurationRequest& request,
                               double& duration) noexcept {
  if (!axes.consistent()) return Result::ErrorInvalidInput;
  const std::size_t count = axes.problems.size();
  const std::span<const AxisSolution> solutions = axes.solutions;
  std::array<AxisDurations, kMaxSynchronizedAxes> reachable{};
  std::array<std::size_t, kMaxSynchronizedAxes> axis_of{};  // reachable[i] is of axis_of[i]
  std::size_t active = 0;
  double slowest = request.minimum > 0.0 ? request.minimum : 0.0;
  std::size_t slowest_axis = count;  // (count: the requested minimum)
  for (std::size_t k = 0; k < count; ++k) {
    if (!axes.enabled[k]) continue;
    axes.solutions[k].shapes_evaluated = 0;  // profiles_of_duration counts this call's
    axis_of[active] = k;
    reachable[active++] = reachable_durations(solutions[k]);
    if (solutions[k].optimal.duration > slowest) {
      slowest = solutions[k].optimal.duration;
      slowest_axis = k;
    }
  }
  // Every axis on its target, exactly or to the rounding of its position: none moves. (Else an
  // axis 2 ulps from its target at rest took 1.2e-7 s, and another, on its target at 0.022 m/s,
  // left it by 2.7e-9 m meanwhile: an axis on a moving target has no profile of that duration.)
  if (slowest > 0.0 && !request.exact && !(request.minimum > 0.0)) {
    bool none_moves = true;
    for (std::size_t k = 0; k < count && none_moves; ++k) {
      none_moves = !axes.enabled[k] || solutions[k].optimal.duration == 0.0 ||
                   on_target_to_rounding(axes.problems[k]);
    }
    if (none_moves) {
      for (std::size_t k = 0; k < count; ++k) {
        axes.profiles[k] = Profile::standing_at(axes.problems[k].start);
      }
      duration = 0.0;
      return Result::Working;
    }
  }
  duration = synchronization_time({reachable.data(), active}, request);
  // An axis that has no profile of the slowest axis' minimum may arrive early by what the
  // rounding of the slowest axis' positions leaves unresolved of it (minimum_resolution), or of
  // its own, or where it stays on its moving target (stays_on_target): replanned a cycle before
  // the end, a cruise's minimum came out 4.9e-10 s past another axis' own, whose interval
  // begins there, and the next duration outside it was 106 s.
  const EarlyArrival early(!request.exact && !(request.step > 0.0),
                           slowest_axis < count ? &axes.problems[slowest_axis] : nullptr,
                           slowest_axis < count ? &axes.solutions[slowest_axis].optimal : nullptr,
                           slowest, request.arrival_slack);
  if (!(request.step > 0.0) && (duration < 0.0 || duration > slowest)) {
    // The slowest axis' minimum lies in another axis' inoperative interval, or so its valid
    // profiles say: a tangent root (the remainder of a synchronized profile replanned near
    // its end is one) splits by rounding into two valid profiles around the true duration,
    // and the sliver between them is no real interval. Where every axis has a validated
    // profile of that minimum, it is the synchronization time.
    // The axes whose valid profiles block that minimum go first: they are the ones that
    // usually have no profile of it.
    std::array<bool, kMaxSynchronizedAxes> blocked{};
    bool sliver = false;  // (tolerance::kSliverInterval)
    for (std::size_t i = 0; i < active; ++i) {
      const Interval* z = blocking(slowest, {&reachable[i], 1});
      blocked[axis_of[i]] = z != nullptr;
      if (z &&
          std::min(slowest - z->begin, z->end - slowest) <= tolerance::kSliverInterval * slowest) {
        sliver = true;
      }
    }
    // (On the chance that it works: without Step 2's second searches, fixed_duration.hpp; deep
    // inside wide intervals with its first plain pass only.)
    const detail::Step2Resorts resorts =
        sliver ? detail::Step2Resorts::WithoutSecondSearch : detail::Step2Resorts::FirstPlainPass;
    if (!is_error(profiles_of_duration(axes, slowest, blocked, nullptr, resorts, early))) {
      duration = slowest;
      return Result::Working;
    }
    // Where the slowest minimum lies just past the last duration another axis reaches before
    // its interval (a sliver), that duration, with the slowest axis' cruise shortened to it
    // where the distance that misses is within what the validation accepts of a final position
    // (shorten_at_rest). Replanned 1e-6 T before the end, a cruise at vmax = 3.9e-5 m/s at 238 m
    // came out 4.6e-9 s (six ulps of the position) longer than what remained, past another
    // axis' only duration before 95 s, and the axes arrived 6.9e5 s later.
    if (sliver && !request.exact && slowest_axis < count) {
      double end = -1.0;
      for (std::size_t i = 0; i < active; ++i) {
        const Interval* z = blocking(slowest, {&reachable[i], 1});
        if (z) end = std::max(end, z->begin);
      }
      bool reached = end > 0.0 && !blocking(end, {reachable.data(), active});
      for (std::size_t i = 0; i < active && reached; ++i) {
        reached = axis_of[i] == slowest_axis || reachable[i].t_min <= end;
      }
      if (reached && !is_error(profiles_of_duration(axes, end, blocked, nullptr,
                                                    detail::Step2Resorts::WithoutSecondSearch))) {
        duration = end;
        return Result::Working;
      }
    }
  }
  if (duration < 0.0) return Result::ErrorSynchronization;
  std::size_t failed = 0;
  Result r = profiles_of_duration(axes, duration, {}, &failed, detail::Step2Resorts::All,
                                  duration == slowest ? early : EarlyArrival{});
  if (!is_error(r) || request.exact) return r;
  // A numerical hole of an axis' Step 2 (synchronization.hpp): slightly longer durations, the
  // axis that had none first.
  const std::span<const AxisDurations> all{reachable.data(), active};
  // Every profile of another duration, the axis that had none first (and `failed` the next one).
  const auto profiles_of = [&](double t) {
    std::array<bool, kMaxSynchronizedAxes> first{};
    first[failed] = true;
    r = profiles_of_duration(axes, t, first, &failed);
    if (!is_error(r)) duration = t;
    return !is_error(r);
  };
  double stretch = tolerance::kSynchronizationRetryFirst;
  double t = duration;
  for (int retry = 0; retry < tolerance::kSynchronizationRetries; ++retry) {
    if (request.step > 0.0) {
      t = multiple_at_or_after(std::nextafter(t, std::numeric_limits<double>::infinity()),
                               request.step);
    } else {
      t = duration * (1.0 + stretch);
      stretch *= tolerance::kSynchronizationRetryGrowth;
    }
    if (blocking(t, all)) break;
    if (profiles_of(t)) return r;
  }
  // Step 1's valid profiles can misstate a reachable interval: a tangent root split by rounding
  // into two valid profiles 1e-12 apart makes the one before them look like the start of an
  // interval that reaches them, where no profile lies between (a start 4.8e-8 m behind its
  // target, both at vmax: 3.9e-9 s, then only from 7318 s on). The synchronization then moves
  // on to the next valid profile of the axis that had none, at most kSynchronizationJumps times.
  t = duration;
  for (int jump = 0; jump < tolerance::kSynchronizationJumps; ++jump) {
    const AxisSolution& s = solutions[failed];
    double next = -1.0;
    for (std::size_t i = 0; i < s.valid_count && next < 0.0; ++i) {
      if (s.valid[i].duration > t) next = s.valid[i].duration;
    }
    if (next < 0.0) break;
    DurationRequest later = request;
    later.minimum = next;
    t = synchronization_time(all, later);
    if (t < 0.0) break;
    if (profiles_of(t)) return r;
  }
  return r;
}

Result fix_free_components(const AxisProblem& problem, const Profile& optimum, int attempt,
                           AxisProblem& fixed) noexcept {
  fixed = problem;
  fixed.free = {};
  if (!problem.free.any()) return validate_axis_problem(fixed, nullptr);
  const State end = optimum.final_state();
  const Limits& l = problem.limits;
  if (problem.free.velocity) fixed.target.v = attempt == 0 ? end.v : 0.0;
  if (problem.free.acceleration) fixed.target.a = attempt == 0 ? end.a : 0.0;
  // Projected only where the input check refuses the values themselves.
  if (!is_error(validate_axis_problem(fixed, nullptr))) return Result::Working;
  double& v = fixed.target.v;
  double& a = fixed.target.a;
  if (problem.free.acceleration) a = std::clamp(a, l.amin, l.amax);
  if (problem.interface == Interface::Position) {
    if (problem.free.velocity) v = std::clamp(v, l.vmin, l.vmax);
    // Arriving at (v, a) from inside: v - a |a| / (2 jmax) within the velocity limits.
    const double swing = a * std::abs(a) / (2 * l.jmax);
    if (problem.free.acceleration) {
      // Shrink the acceleration until its envelope is inside (a = 0: v within its limits).
      if (v - swing < l.vmin) a = std::sqrt(2 * l.jmax * std::max(v - l.vmin, 0.0));
      if (v - swing > l.vmax) a = -std::sqrt(2 * l.jmax * std::max(l.vmax - v, 0.0));
    } else if (problem.free.velocity) {
      v = std::clamp(v, l.vmin + swing, l.vmax + swing);
      v = std::clamp(v, l.vmin, l.vmax);
    }
  }
  return validate_axis_problem(fixed, nullptr);
}

}  // namespace otgen
