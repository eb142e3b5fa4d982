// Phase synchronization (homothetic, Kröger 2011) and the straight-line mode (Kröger Sec. VI):
// Condition 1's scale awareness, small hand-made problems through the Generator API, and the
// pos3_phase reference set against the reference generator's durations and paths (line_dev),
// every produced profile checked by the independent verifier.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "otgen/otgen.hpp"
#include "otgen/phase_synchronization.hpp"
#include "support/failure_log.hpp"
#include "support/reference_sets.hpp"
#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing {
namespace {

// ---------------------------------------------------------------------------------------
// Helpers

std::vector<AxisProblem> axis_problems(const ReferenceProblem& problem) {
  std::vector<AxisProblem> axes;
  for (const ReferenceAxis& a : problem.axes) axes.push_back({a.start, a.target, a.limits});
  return axes;
}

struct PhaseRun {
  Result result = Result::ErrorInvalidInput;
  PhaseOutcome outcome;
  double duration = 0.0;
  std::vector<Profile> profiles;
  std::vector<double> minima;
};

PhaseRun run_phase(const std::vector<AxisProblem>& axes, PhaseMode mode) {
  const std::size_t n = axes.size();
  PhaseRun run;
  run.profiles.resize(n);
  run.minima.resize(n);
  std::vector<AxisSolution> solutions(n);
  bool enabled[kMaxSynchronizedAxes];
  std::fill(enabled, enabled + n, true);
  const SynchronizationAxes sync_axes{axes, {enabled, n}, solutions, {}, run.profiles, run.minima};
  run.result = synchronize_phase(sync_axes, mode, run.duration, run.outcome);
  return run;
}

// Largest distance of the sampled path from the straight line through the start along the
// displacement (or, with none, along the farthest sampled point), relative to the extent of
// the motion: 0 for a homothetic trajectory up to rounding.
double relative_line_deviation(const std::vector<AxisProblem>& axes,
                               const std::vector<Profile>& profiles, double duration) {
  const std::size_t n = axes.size();
  std::vector<double> times;
  constexpr int kSamples = 200;
  for (int i = 0; i <= kSamples; ++i) times.push_back(duration * i / kSamples);
  // Phase boundaries too: the switching points of the reference.
  double t = 0.0;
  for (double h : profiles[0].t) times.push_back(t += h);
  std::vector<std::vector<double>> points;
  for (double time : times) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = profiles[k].at_time(time).p - axes[k].start.p;
    points.push_back(x);
  }
  const auto norm = [](const std::vector<double>& x) {
    double s = 0.0;
    for (double c : x) s += c * c;
    return std::sqrt(s);
  };
  std::vector<double> d(n);
  for (std::size_t k = 0; k < n; ++k) d[k] = axes[k].target.p - axes[k].start.p;
  double extent = norm(d);
  for (const auto& x : points) {
    if (norm(x) > extent) {
      extent = norm(x);
      if (norm(d) == 0.0) d = x;
    }
  }
  const double dn = norm(d);
  if (extent == 0.0 || dn == 0.0) return 0.0;
  double worst = 0.0;
  for (const auto& x : points) {
    double along = 0.0;
    for (std::size_t k = 0; k < n; ++k) along += x[k] * d[k] / dn;
    std::vector<double> r(n);
    for (std::size_t k = 0; k < n; ++k) r[k] = x[k] - along * d[k] / dn;
    worst = std::max(worst, norm(r) / extent);
  }
  return worst;
}

// Every axis' profile verified independently: final state reached, no limit exceeded, the
// duration the synchronized one. "" when all hold.
std::string verify_all(const std::vector<AxisProblem>& axes, const std::vector<Profile>& profiles,
                       double duration) {
  std::string message;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const VerifyReport report = verify_segments(profiles[k], axes[k].target, axes[k].limits);
    const double got = static_cast<double>(report.duration);
    if (!ok(report) || !durations_agree(got, duration)) {
      message += "axis " + std::to_string(k) + ": " + failures(report) +
                 format(" (duration %.17g of %.17g) ", got, duration);
    }
  }
  return message;
}

// The generator's axes and their profiles, for the checks above.
template <std::size_t N>
void axes_and_profiles(const InputParameter<N>& input, const Trajectory<N>& trajectory,
                       std::size_t count, std::vector<AxisProblem>& axes,
                       std::vector<Profile>& profiles) {
  for (std::size_t k = 0; k < count; ++k) {
    axes.push_back({input.current[k], input.target[k], input.limits[k]});
    profiles.push_back(trajectory.profile(k));
  }
}

// The homothetic motion built the reference generator's way: the slowest axis' optimum,
// scaled by the ratios, for every axis. The independent verifier's complaints ("" if none).
std::string homothetic_excess(const std::vector<AxisProblem>& axes) {
  const std::size_t n = axes.size();
  std::vector<AxisSolution> solutions(n);
  std::size_t ref = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (is_error(solve_axis(axes[k], solutions[k]))) return "axis not solved";
    if (solutions[k].optimal.duration > solutions[ref].optimal.duration) ref = k;
  }
  std::vector<double> ratios(n);
  bool enabled[kMaxSynchronizedAxes];
  std::fill(enabled, enabled + n, true);
  if (test_collinearity(axes.data(), enabled, n, ref, solutions[ref].optimal.duration,
                        ratios.data()) != Collinearity::Collinear) {
    return "not collinear";
  }
  std::string message;
  for (std::size_t k = 0; k < n; ++k) {
    Profile p;
    scale_profile(solutions[ref].optimal, axes[ref].target.p, ratios[k], axes[k].start,
                  axes[k].target.p, p);
    const VerifyReport report = verify_segments(p, axes[k].target, axes[k].limits);
    if (report.limit_violation > 1e-12) {
      message += "axis " + std::to_string(k) + " " + limit_kind_name(report.violation_kind) +
                 format(" exceeded by %.3g (relative) ", report.limit_violation);
    }
  }
  return message;
}

bool same_duration(double a, double b) { return durations_agree(a, b); }

// Kröger's literal Condition 2 (eq. 21): lambda_k times the reference's limits within axis k's
// limits, lower and upper swapped for a negative ratio. Sufficient, not necessary.
bool kroeger_scaled_limits_hold(const std::vector<AxisProblem>& axes, const PhaseOutcome& o) {
  const Limits& r = axes[o.reference].limits;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const double l = o.ratios[k];
    const Limits& a = axes[k].limits;
    const double tol = 1 + 1e-12;
    const double v_hi = l >= 0 ? l * r.vmax : l * r.vmin, v_lo = l >= 0 ? l * r.vmin : l * r.vmax;
    const double a_hi = l >= 0 ? l * r.amax : l * r.amin, a_lo = l >= 0 ? l * r.amin : l * r.amax;
    if (v_hi > a.vmax * tol || v_lo < a.vmin * tol || a_hi > a.amax * tol || a_lo < a.amin * tol ||
        std::abs(l) * r.jmax > a.jmax * tol) {
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Names

// A phase of no duration carries no jerk once scaled: the reference's jmax on it, times a ratio
// of 5.13, exceeded the other axis' jmax in a segment the limits' check skips (the independent
// verifier does not; ClosedLoop.MeasuredTwoAxes long, loop 10954, straight-line).
TEST(PhaseSynchronization, ScaledPhasesOfNoDurationCarryNoJerk) {
  Profile reference;
  reference.t = {0.5, 0.25, 0.5, 0.0, 0.0, 0.0, 0.0};
  reference.j = {1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0};
  reference.duration = 1.25;
  Profile scaled;
  scale_profile(reference, 0.0, 5.13, State{0.0, 0.0, 0.0}, 1.0, scaled);
  for (std::size_t k = 0; k < kPhases; ++k) {
    EXPECT_EQ(scaled.j[k], reference.t[k] > 0.0 ? 5.13 * reference.j[k] : 0.0) << "phase " << k;
  }
}

TEST(PhaseSynchronization, Names) {
  EXPECT_STREQ(synchronization_name(Synchronization::None), "none");
  EXPECT_STREQ(synchronization_name(Synchronization::Time), "time");
  EXPECT_STREQ(synchronization_name(Synchronization::TimeIfNecessary), "time_if_necessary");
  EXPECT_STREQ(synchronization_name(Synchronization::Phase), "phase");
  EXPECT_STREQ(synchronization_name(Synchronization::StraightLine), "straight_line");
  EXPECT_STREQ(phase_fallback_name(PhaseFallback::None), "none");
  EXPECT_STREQ(phase_fallback_name(PhaseFallback::Collinearity), "condition 1: collinearity");
  EXPECT_STREQ(phase_fallback_name(PhaseFallback::ScaledLimits), "condition 2: scaled limits");
  EXPECT_STREQ(phase_fallback_name(PhaseFallback::Duration), "condition 3: duration");
  EXPECT_EQ(std::string(phase_fallback_name(PhaseFallback::Unsupported)).find(','),
            std::string::npos);  // the CLI writes it into a CSV field
}

// ---------------------------------------------------------------------------------------
// Condition 1

// Three axes moving along d = (1, -0.375, 0.625) (and a near miss of relative size `miss`
// in the second axis' start velocity), everything multiplied by `length` and with time
// scaled by `time`: positions by length, velocities by length / time, and so on.
std::vector<AxisProblem> line_problem(double length, double time, double miss) {
  const double d[3] = {1.0, -0.375, 0.625};
  std::vector<AxisProblem> axes;
  const double v = length / time, a = length / (time * time), j = a / time;
  for (int k = 0; k < 3; ++k) {
    AxisProblem p;
    p.start = {(0.5 + k) * length, 0.75 * d[k] * v, -0.5 * d[k] * a};
    p.target = {p.start.p + 2.5 * d[k] * length, 0.25 * d[k] * v, 0.125 * d[k] * a};
    p.limits = {3 * v, -2 * v, 4 * a, -3 * a, 5 * j};
    axes.push_back(p);
  }
  axes[1].start.v *= 1 + miss;
  return axes;
}

Collinearity decide(const std::vector<AxisProblem>& axes, double time_scale, double* ratios) {
  const bool enabled[3] = {true, true, true};
  return test_collinearity(axes.data(), enabled, axes.size(), 0, time_scale, ratios);
}

TEST(PhaseSynchronization, CollinearityIsScaleAware) {
  for (const double miss : {0.0, 1e-15, 1e-9, 1e-3}) {
    double ratios_unit[3];
    const Collinearity unit = decide(line_problem(1, 1, miss), 1.0, ratios_unit);
    EXPECT_EQ(unit, miss <= 1e-15 ? Collinearity::Collinear : Collinearity::NotCollinear)
        << "miss " << miss;
    for (const double length : {1e-6, 1e6, 1e-12, 1e9}) {
      for (const double time : {1.0, 1e-3, 1e3}) {
        double ratios[3];
        EXPECT_EQ(decide(line_problem(length, time, miss), time, ratios), unit)
            << "miss " << miss << " length " << length << " time " << time;
        if (unit != Collinearity::Collinear) continue;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(ratios[k], ratios_unit[k], 1e-15);
      }
    }
  }
  // An absolute epsilon could not do this: at length 1e-6 the miss of 1e-9 is an absolute
  // velocity difference far below 1e-12, yet the decision is the same as at length 1.
  const std::vector<AxisProblem> tiny = line_problem(1e-6, 1, 1e-9);
  EXPECT_LT(std::abs(tiny[1].start.v - line_problem(1e-6, 1, 0)[1].start.v), 1e-15);
}

TEST(PhaseSynchronization, CollinearityRatiosAndSpecialCases) {
  double ratios[3];
  ASSERT_EQ(decide(line_problem(1, 1, 0), 1.0, ratios), Collinearity::Collinear);
  EXPECT_EQ(ratios[0], 1.0);
  EXPECT_DOUBLE_EQ(ratios[1], -0.375);
  EXPECT_DOUBLE_EQ(ratios[2], 0.625);

  // No displacement, moving states: the direction comes from the velocities/accelerations.
  std::vector<AxisProblem> moving = line_problem(1, 1, 0);
  for (AxisProblem& p : moving) p.target.p = p.start.p;
  ASSERT_EQ(decide(moving, 1.0, ratios), Collinearity::Collinear);
  EXPECT_DOUBLE_EQ(ratios[1], -0.375);
  moving[2].target.a *= 1.5;  // af off the line
  EXPECT_EQ(decide(moving, 1.0, ratios), Collinearity::NotCollinear);

  // An acceleration that is rounding only (an online loop passing a = 0: ~1e-14 of the
  // accelerations that made it) has no direction of its own; weighed by its share of the
  // path it cannot break the line. A real one off the line does.
  std::vector<AxisProblem> passing = line_problem(1, 1, 0);
  passing[0].start.a = 3e-14;
  passing[1].start.a = 2e-14;
  passing[2].start.a = -1e-14;
  EXPECT_EQ(decide(passing, 1.0, ratios), Collinearity::Collinear);
  passing[1].start.a = 1e-6;
  EXPECT_EQ(decide(passing, 1.0, ratios), Collinearity::NotCollinear);

  // Everything zero: at rest.
  std::vector<AxisProblem> rest = line_problem(1, 1, 0);
  for (AxisProblem& p : rest) p.target = p.start = State{p.start.p, 0, 0};
  EXPECT_EQ(decide(rest, 1.0, ratios), Collinearity::AtRest);

  // At the target after an online loop's last cycle: velocities of 1e-20 in no particular
  // direction, far below the resolution of the positions: nothing to synchronize either.
  std::vector<AxisProblem> arrived = rest;
  arrived[0].start.v = 1e-20;
  arrived[1].start.v = 3e-20;
  arrived[2].start.a = 1e-20;
  EXPECT_EQ(decide(arrived, 1.0, ratios), Collinearity::AtRest);
  for (AxisProblem& p : arrived) p.start.p = p.target.p = 0.0;  // at the origin it is a motion
  EXPECT_EQ(decide(arrived, 1.0, ratios), Collinearity::NotCollinear);

  // An axis that does not move at all lies on the line with ratio 0.
  std::vector<AxisProblem> still = line_problem(1, 1, 0);
  still[2].start = still[2].target = State{3, 0, 0};
  ASSERT_EQ(decide(still, 1.0, ratios), Collinearity::Collinear);
  EXPECT_EQ(ratios[2], 0.0);

  // The reference axis with no component along the line cannot carry it.
  const bool enabled[3] = {true, true, true};
  EXPECT_EQ(test_collinearity(still.data(), enabled, 3, 2, 1.0, ratios),
            Collinearity::NotCollinear);

  // Near the end of an online motion pf - p0 is a difference of two close, large positions
  // and only known to its rounding: that rounding alone does not break the line.
  std::vector<AxisProblem> far = line_problem(1e-9, 1, 0);
  for (AxisProblem& p : far) {
    const double dp = p.target.p - p.start.p;
    p.start.p += 1e3;
    p.target.p = p.start.p + dp;  // rounded: dp now carries errors of about 1e-13 (relative 1e-4)
  }
  EXPECT_EQ(decide(far, 1.0, ratios), Collinearity::Collinear);
}

// ---------------------------------------------------------------------------------------
// Through the Generator API

TEST(PhaseSynchronization, GeneratorRestToRestIsAStraightLine) {
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.synchronization = Synchronization::Phase;
  input.current = {State{0, 0, 0}, State{1, 0, 0}, State{-2, 0, 0}};
  input.target = {State{5, 0, 0}, State{-1, 0, 0}, State{-2, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  Trajectory<3> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Phase);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::None);
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);  // axis 0 is Beul & Behnke's Fig. 2
  std::vector<AxisProblem> axes;
  std::vector<Profile> profiles;
  axes_and_profiles(input, trajectory, 3, axes, profiles);
  EXPECT_LE(relative_line_deviation(axes, profiles, trajectory.duration()), 1e-12);
  EXPECT_EQ(verify_all(axes, profiles, trajectory.duration()), "");
  std::array<State, 3> s;
  trajectory.at_time(3.75, s);
  EXPECT_NEAR(s[0].v, 1.0, 1e-12);
  EXPECT_NEAR(s[1].v, -0.4, 1e-12);  // the ratio -2/5
  EXPECT_EQ(s[2].p, -2.0);

  // Time synchronization of the same problem reports itself, and None does.
  input.synchronization = Synchronization::Time;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::None);
  input.synchronization = Synchronization::None;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::None);
}

TEST(PhaseSynchronization, FallbackReasons) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.synchronization = Synchronization::Phase;
  input.target = {State{5, 0, 0}, State{2, 0, 0}};
  input.limits.fill(Limits{1, -1, 0.5, -0.5, 1});
  Trajectory<2> trajectory;

  // Condition 1: the second axis starts moving across the line.
  input.current[1] = State{0, 0.3, 0};
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::Collinearity);
  input.synchronization = Synchronization::StraightLine;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::Collinearity);
  input.current[1] = State{};

  // Condition 2: the second axis' jerk limit is below 2/5 of the first one's. The straight
  // line is still possible, at the second axis' limits scaled up: slower.
  input.synchronization = Synchronization::Phase;
  input.limits[1].jmax = 0.2;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::ScaledLimits);
  const double time_synchronized = trajectory.duration();
  input.synchronization = Synchronization::StraightLine;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::StraightLine);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::None);
  EXPECT_GT(trajectory.duration(), time_synchronized);
  std::vector<AxisProblem> axes;
  std::vector<Profile> profiles;
  axes_and_profiles(input, trajectory, 2, axes, profiles);
  EXPECT_LE(relative_line_deviation(axes, profiles, trajectory.duration()), 1e-12);
  EXPECT_EQ(verify_all(axes, profiles, trajectory.duration()), "");
  input.limits[1].jmax = 1;

  // Unsupported: a degenerated start (beyond vmax), and a velocity-interface axis.
  input.synchronization = Synchronization::Phase;
  input.current = {State{0, 1.5, 0}, State{0, 0.6, 0}};
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::Unsupported);
  input.current = {State{}, State{}};
  input.interface[1] = Interface::Velocity;
  input.target[1] = State{0, 0.4, 0};
  EXPECT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Time);
  EXPECT_EQ(trajectory.phase_fallback(), PhaseFallback::Unsupported);

  // One enabled axis: trivially a line.
  input.interface[1] = Interface::Position;
  input.enabled[1] = false;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Phase);
  EXPECT_NEAR(trajectory.duration(), 7.5, 1e-12);

  // Input errors stay errors.
  input.enabled[1] = true;
  input.limits[1].vmax = -1;
  EXPECT_EQ(generator.calculate(input, trajectory), Result::ErrorVelocityLimit);
}

TEST(PhaseSynchronization, NothingToDo) {
  Generator<2> generator(0.001);
  InputParameter<2> input;
  input.synchronization = Synchronization::Phase;
  input.current = input.target = {State{1, 0, 0}, State{2, 0, 0}};
  input.limits.fill(Limits{1, -1, 1, -1, 1});
  Trajectory<2> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Phase);
  EXPECT_EQ(trajectory.duration(), 0.0);
}

// The control loop: replanning every cycle from the sampled state keeps the line. The state
// one cycle ahead is collinear again up to rounding (pf - p0 too, which near the end is the
// difference of two close positions), and the scaled profiles are anchored at the targets,
// so the rounding of one cycle is not carried into the next.
TEST(PhaseSynchronization, ControlLoopStaysOnTheLine) {
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.synchronization = Synchronization::Phase;
  // Axis 0 is Api.ControlLoopReachesTheTarget's problem; the others move 1/2 and 3/2 as far.
  input.current = {State{0, 0.3, -0.2}, State{1, -0.15, 0.1}, State{-2, 0.45, -0.3}};
  input.target = {State{2, 0, 0}, State{0, 0, 0}, State{1, 0, 0}};
  input.limits = {Limits{1, -1.5, 2, -1, 3}, Limits{2, -2, 2, -2, 3}, Limits{3, -3, 3, -3, 6}};
  const std::array<State, 3> start = input.current;
  OutputParameter<3> output;
  int cycles = 0, off_line = 0;
  double worst = 0.0;
  Result r = Result::Working;
  while (r == Result::Working && cycles < 100000) {
    r = generator.update(input, output);
    ASSERT_FALSE(is_error(r)) << "cycle " << cycles << ": " << result_name(r);
    if (output.trajectory.synchronization_applied() != Synchronization::Phase) ++off_line;
    // The commanded point stays on the line from the start to the target.
    const double s = (output.new_state[0].p - start[0].p) / (input.target[0].p - start[0].p);
    for (std::size_t k = 1; k < 3; ++k) {
      const double want = start[k].p + s * (input.target[k].p - start[k].p);
      worst = std::max(worst, std::abs(output.new_state[k].p - want));
    }
    input.current = output.new_state;
    ++cycles;
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_EQ(off_line, 0) << "cycles that fell back to time synchronization, of " << cycles;
  // Memoryless: each cycle's ratios and states carry that cycle's rounding, and nothing ties
  // a cycle to the first one's line but the targets (measured: 2.1e-14 over 3057 cycles, for
  // a motion 2 to 3 long). With the scaled profiles anchored at the starts instead, the
  // offsets added up until Condition 1 failed near the end (cycle 2987 of 3300 in a problem
  // of this kind).
  std::printf("[ control loop ] %d cycles, largest distance from the line %.3g\n", cycles, worst);
  EXPECT_LE(worst, 1e-13) << "largest distance from the line over " << cycles << " cycles";
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(output.new_state[k].p, input.target[k].p, 1e-12);
}

// Kröger's Sec. V motion (5 of 6 axes, z masked), from rest to rest at 1 kHz: through the
// acceleration ramps, where the accelerations pass zero and are rounding only (they must not
// break Condition 1: weighed by their share of the path they are nothing), and the long
// cruise of the reference axis y at its velocity limit.
TEST(PhaseSynchronization, ControlLoopThroughACruise) {
  Generator<6> generator(0.001);
  InputParameter<6> input;
  input.synchronization = Synchronization::Phase;
  const double start[6] = {-600, -400, 58, 0, -80, 0}, target[6] = {-400, 300, 58, -20, -50, -40};
  const Limits translation{100, -100, 100, -100, 250}, rotation{20, -20, 20, -20, 50};
  input.limits = {translation, translation, translation, rotation, rotation, rotation};
  input.enabled = {true, true, false, true, true, true};
  for (std::size_t k = 0; k < 6; ++k) {
    input.current[k] = {start[k], 0, 0};
    input.target[k] = {target[k], 0, 0};
  }
  OutputParameter<6> output;
  int cycles = 0, off_line = 0;
  double worst = 0.0;
  Result r = Result::Working;
  while (r == Result::Working && cycles < 100000) {
    r = generator.update(input, output);
    ASSERT_FALSE(is_error(r)) << "cycle " << cycles << ": " << result_name(r);
    if (output.trajectory.synchronization_applied() != Synchronization::Phase) ++off_line;
    const double s = (output.new_state[1].p - start[1]) / (target[1] - start[1]);
    for (std::size_t k : {0, 3, 4, 5}) {
      worst = std::max(worst,
                       std::abs(output.new_state[k].p - (start[k] + s * (target[k] - start[k]))));
    }
    input.current = output.new_state;
    ++cycles;
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_NEAR(cycles, 8400, 1);  // the planned 8.4 s (the last cycle may end on it)
  EXPECT_EQ(off_line, 0) << "cycles that fell back to time synchronization, of " << cycles;
  std::printf("[ control loop ] %d cycles, largest distance from the line %.3g mm\n", cycles,
              worst);
  EXPECT_LE(worst, 1e-10);  // measured 1.1e-12 mm on a 730 mm line
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(output.new_state[k].p, target[k], 1e-9);
}

// ---------------------------------------------------------------------------------------
// The pos3_phase reference set: ids col-* have exactly collinear states (dyadic numbers),
// ncol-* generic ones. The reference's path is straight (line_dev about 0) where it applied
// phase synchronization, and not where it fell back to time synchronization.

constexpr double kReferenceStraight = 1e-9;  // line_dev of a straight reference path

bool is_col(const ReferenceProblem& p) { return p.id.rfind("col-", 0) == 0; }

// Whether a straight line from start to target can keep every axis' limits, judged
// independently of the runtime from the line's own limits (every axis' limits over its
// displacement ratio, in the coordinate of the axis that moves farthest): +1 clearly
// possible, -1 clearly not (the start's or target's velocity envelope beyond those limits by
// more than 1e-9 relative), 0 on the edge. `why` says what is in the way.
int line_feasible(const std::vector<AxisProblem>& axes, std::string& why) {
  std::size_t m = 0;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const double d = std::abs(axes[k].target.p - axes[k].start.p);
    if (d > std::abs(axes[m].target.p - axes[m].start.p)) m = k;
  }
  const double dm = axes[m].target.p - axes[m].start.p;
  Limits l{INFINITY, -INFINITY, INFINITY, -INFINITY, INFINITY};
  for (const AxisProblem& a : axes) {
    const double r = (a.target.p - a.start.p) / dm;
    if (r == 0.0) continue;
    const Limits& b = a.limits;
    l.vmax = std::min(l.vmax, (r > 0 ? b.vmax : b.vmin) / r);
    l.vmin = std::max(l.vmin, (r > 0 ? b.vmin : b.vmax) / r);
    l.amax = std::min(l.amax, (r > 0 ? b.amax : b.amin) / r);
    l.amin = std::max(l.amin, (r > 0 ? b.amin : b.amax) / r);
    l.jmax = std::min(l.jmax, b.jmax / std::abs(r));
  }
  const State& s = axes[m].start;
  const State& f = axes[m].target;
  // Relative excess of a velocity over the line's velocity limits (> 0: beyond).
  const auto excess = [&](double v) { return std::max(v / l.vmax - 1, v / l.vmin - 1); };
  const double start = excess(s.v + s.a * std::abs(s.a) / (2 * l.jmax));
  const double target = std::max(
      {excess(f.v - f.a * std::abs(f.a) / (2 * l.jmax)), f.a / l.amax - 1, f.a / l.amin - 1});
  why = format("start envelope %.3g, target envelope %.3g (relative excess)", start, target);
  const double worst = std::max(start, target);
  return worst > 1e-9 ? -1 : worst < -1e-9 ? 1 : 0;
}

TEST(PhaseSynchronization, Pos3PhaseHomotheticAgainstReference) {
  const ReferenceSet& set = reference_set("pos3_phase");
  FailureLog failures("pos3_phase, phase synchronization");
  std::size_t col = 0, col_straight = 0, ncol = 0;
  std::size_t phase = 0, phase_match = 0, strict_kroeger_fails = 0;
  std::size_t reference_exceeds = 0;
  std::map<std::string, std::size_t> reasons;  // col-* the reference did not keep straight
  std::size_t fallback = 0, fallback_match = 0, fallback_step2 = 0;
  std::size_t ncol_fallback = 0, ncol_match = 0, ncol_step2 = 0;
  std::size_t profiles_verified = 0;
  double worst_line = 0.0, worst_duration = 0.0;
  std::string excess_examples;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& ref = set.results[i];
    ASSERT_TRUE(ref.is_ok() && ref.has_line_dev) << problem.id;
    const std::vector<AxisProblem> axes = axis_problems(problem);
    const bool collinear = is_col(problem);
    const bool reference_straight = collinear && ref.line_dev <= kReferenceStraight;
    col += collinear ? 1 : 0;
    ncol += collinear ? 0 : 1;
    col_straight += reference_straight ? 1 : 0;

    const PhaseRun run = run_phase(axes, PhaseMode::Homothetic);
    const PhaseOutcome& o = run.outcome;
    if (run.result == Result::ErrorSynchronization) {
      // A fallback whose time synchronization's Step 2 does not cover an axis yet: counted.
      (collinear ? fallback_step2 : ncol_step2) += 1;
    } else if (is_error(run.result)) {
      failures.add(problem.id, std::string("synchronize_phase: ") + result_name(run.result));
      continue;
    }
    const bool solved = !is_error(run.result);
    if (solved) {
      const std::string verified = verify_all(axes, run.profiles, run.duration);
      profiles_verified += axes.size();
      if (!verified.empty()) failures.add(problem.id, verified);
      worst_duration = std::max(
          worst_duration, std::abs(run.duration - ref.duration) / std::max(1.0, ref.duration));
    }
    const bool match = solved && same_duration(run.duration, ref.duration);

    if (o.applied == Synchronization::Phase) {
      const double dev = relative_line_deviation(axes, run.profiles, run.duration);
      worst_line = std::max(worst_line, dev);
      if (dev > 1e-9)
        failures.add(problem.id, format("phase-synchronized, but line deviation %.3g", dev));
      if (!reference_straight) {
        failures.add(problem.id, "phase-synchronized where the reference is not straight");
      }
      ++phase;
      phase_match += match ? 1 : 0;
      strict_kroeger_fails += kroeger_scaled_limits_hold(axes, o) ? 0 : 1;
      if (!match) {
        failures.add(problem.id,
                     format("phase duration %.17g, reference %.17g", run.duration, ref.duration));
      }
      continue;
    }
    if (o.applied != Synchronization::Time) {
      failures.add(problem.id, std::string("applied ") + synchronization_name(o.applied));
      continue;
    }
    if (!collinear) {
      if (o.fallback != PhaseFallback::Collinearity) {
        failures.add(problem.id,
                     std::string("ncol-* fallback: ") + phase_fallback_name(o.fallback));
      }
      ++ncol_fallback;
      ncol_match += match ? 1 : 0;
      if (solved && !match) {
        failures.add(problem.id, format("time-synchronized %.17g, reference %.17g", run.duration,
                                        ref.duration));
      }
      continue;
    }
    if (o.fallback != PhaseFallback::ScaledLimits && o.fallback != PhaseFallback::Duration) {
      failures.add(problem.id, std::string("col-* fallback: ") + phase_fallback_name(o.fallback));
    }
    if (reference_straight) {
      // The reference kept the line where Condition 2 says an axis would leave its limits:
      // the homothetic motion must then fail the independent verifier.
      const std::string excess = homothetic_excess(axes);
      if (excess.empty()) {
        failures.add(problem.id, "fell back, but the homothetic motion keeps every limit");
      } else {
        ++reference_exceeds;
        excess_examples += "    " + problem.id + ": " + excess +
                           (match ? "; time-synchronized in the reference's duration\n"
                                  : format("; time-synchronized in %.17g, reference %.17g\n",
                                           run.duration, ref.duration));
      }
      continue;
    }
    ++reasons[phase_fallback_name(o.fallback)];
    ++fallback;
    fallback_match += match ? 1 : 0;
    if (solved && !match) {
      failures.add(problem.id,
                   format("time-synchronized %.17g, reference %.17g", run.duration, ref.duration));
    }
  }
  std::string reason_list;
  for (const auto& [reason, n] : reasons) reason_list += " " + reason + ": " + std::to_string(n);
  std::printf(
      "[ pos3_phase ] %zu col-* problems, %zu of them straight in the reference; %zu ncol-*\n"
      "[ pos3_phase ] reference straight: %zu phase-synchronized (%zu durations match), %zu "
      "fall back because the reference's line exceeds a limit:\n%s"
      "[ pos3_phase ] %zu of the phase-synchronized fail Kroeger's literal Condition 2 (eq. 21) "
      "and keep every limit all the same\n"
      "[ pos3_phase ] col-*, reference not straight: %zu fall back (%s), %zu of them solved "
      "by time synchronization (%zu durations match), %zu with ErrorSynchronization\n"
      "[ pos3_phase ] ncol-*: %zu fall back for condition 1, %zu solved (%zu durations "
      "match), %zu with ErrorSynchronization\n"
      "[ pos3_phase ] worst relative line deviation %.3g, worst relative duration difference "
      "%.3g, %zu profiles verified\n",
      col, col_straight, ncol, phase, phase_match, reference_exceeds, excess_examples.c_str(),
      strict_kroeger_fails, fallback, reason_list.c_str() + (reason_list.empty() ? 0 : 1),
      fallback - fallback_step2, fallback_match, fallback_step2, ncol_fallback,
      ncol_fallback - ncol_step2, ncol_match, ncol_step2, worst_line, worst_duration,
      profiles_verified);
  EXPECT_EQ(col + ncol, set.size());
  EXPECT_GT(phase, 0u);
  // Time synchronization's Step 2 is still being completed: a floor on the fallbacks it
  // solves (measured: all of them), not to hide the rest.
  EXPECT_GE((fallback - fallback_step2) * 100, fallback * 95);
  EXPECT_GE((ncol_fallback - ncol_step2) * 100, ncol_fallback * 95);
  failures.report();
}

// The whole decision (Conditions 1-3, both modes) does not depend on the units: every
// pos3_phase problem scaled in length by 1e-6 and 1e6 (positions, velocities, accelerations,
// jerks and limits alike) gets the same synchronization, for the same reason, and the same
// duration.
TEST(PhaseSynchronization, Pos3PhaseDecisionIsScaleInvariant) {
  const ReferenceSet& set = reference_set("pos3_phase");
  FailureLog failures("pos3_phase scaled");
  std::size_t compared = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const std::vector<AxisProblem> axes = axis_problems(set.problems[i]);
    for (const PhaseMode mode : {PhaseMode::Homothetic, PhaseMode::StraightLine}) {
      const PhaseRun unit = run_phase(axes, mode);
      for (const double length : {1e-6, 1e6}) {
        std::vector<AxisProblem> scaled = axes;
        for (AxisProblem& a : scaled) {
          for (State* s : {&a.start, &a.target}) *s = {s->p * length, s->v * length, s->a * length};
          a.limits = {a.limits.vmax * length, a.limits.vmin * length, a.limits.amax * length,
                      a.limits.amin * length, a.limits.jmax * length};
        }
        const PhaseRun run = run_phase(scaled, mode);
        ++compared;
        if (run.result != unit.result || run.outcome.applied != unit.outcome.applied ||
            run.outcome.fallback != unit.outcome.fallback ||
            !same_duration(run.duration, unit.duration)) {
          failures.add(set.problems[i].id,
                       format("length x %g: ", length) + synchronization_name(run.outcome.applied) +
                           " (" + phase_fallback_name(run.outcome.fallback) + ") instead of " +
                           synchronization_name(unit.outcome.applied) + " (" +
                           phase_fallback_name(unit.outcome.fallback) + ")");
        }
      }
    }
  }
  EXPECT_EQ(compared, 4 * set.size());
  failures.report();
}

TEST(PhaseSynchronization, Pos3PhaseStraightLine) {
  const ReferenceSet& set = reference_set("pos3_phase");
  FailureLog failures("pos3_phase, straight-line mode");
  std::size_t col = 0, kept = 0, kept_slower = 0, infeasible = 0, edge = 0, ncol_fallback = 0;
  std::size_t ncol_solved = 0;
  double worst_line = 0.0, slowest = 1.0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const ReferenceProblem& problem = set.problems[i];
    const ReferenceResult& ref = set.results[i];
    const std::vector<AxisProblem> axes = axis_problems(problem);
    const PhaseRun run = run_phase(axes, PhaseMode::StraightLine);
    const PhaseOutcome& o = run.outcome;
    if (!is_col(problem)) {
      if (o.applied == Synchronization::Time && o.fallback == PhaseFallback::Collinearity) {
        ++ncol_fallback;
      } else {
        failures.add(problem.id, "ncol-* straight-line mode not falling back for condition 1");
      }
      if (run.result == Result::ErrorSynchronization) continue;
      ++ncol_solved;
      if (is_error(run.result)) {
        failures.add(problem.id, result_name(run.result));
        continue;
      }
      const std::string verified = verify_all(axes, run.profiles, run.duration);
      if (!verified.empty()) failures.add(problem.id, verified);
      continue;
    }
    ++col;
    std::string why;
    const int feasible = line_feasible(axes, why);
    if (o.applied != Synchronization::StraightLine) {
      // Only where no straight line keeps every axis' limits (the start would overshoot a
      // limit along the line, or the target cannot be approached along it without crossing
      // one): condition 2 then, and time synchronization.
      if (feasible == 1 || o.fallback != PhaseFallback::ScaledLimits) {
        failures.add(problem.id, std::string("straight line not kept: ") +
                                     phase_fallback_name(o.fallback) + "; " + why);
      }
      infeasible += feasible == -1 ? 1 : 0;
      edge += feasible == 0 ? 1 : 0;
      if (!is_error(run.result)) {
        const std::string verified = verify_all(axes, run.profiles, run.duration);
        if (!verified.empty()) failures.add(problem.id, "fallback: " + verified);
      }
      continue;
    }
    if (feasible == -1) failures.add(problem.id, "straight line kept where none fits: " + why);
    edge += feasible == 0 ? 1 : 0;
    ++kept;
    if (run.result != Result::Working) {
      failures.add(problem.id, result_name(run.result));
      continue;
    }
    const std::string verified = verify_all(axes, run.profiles, run.duration);
    if (!verified.empty()) failures.add(problem.id, verified);
    const double dev = relative_line_deviation(axes, run.profiles, run.duration);
    worst_line = std::max(worst_line, dev);
    if (dev > 1e-9) failures.add(problem.id, format("straight line, deviation %.3g", dev));
    // Never faster than the time-synchronized optimum; as fast where the reference's
    // phase synchronization holds.
    if (run.duration < ref.duration && !same_duration(run.duration, ref.duration)) {
      failures.add(problem.id, format("straight line %.17g faster than the synchronized %.17g",
                                      run.duration, ref.duration));
    }
    if (ref.line_dev <= kReferenceStraight && !same_duration(run.duration, ref.duration) &&
        homothetic_excess(axes).empty()) {
      failures.add(problem.id, format("straight line %.17g slower than the reference's %.17g",
                                      run.duration, ref.duration));
    }
    if (!same_duration(run.duration, ref.duration)) {
      ++kept_slower;
      slowest = std::max(slowest, run.duration / ref.duration);
    }
  }
  std::printf(
      "[ pos3_phase ] straight-line mode: %zu of %zu col-* kept straight (%zu slower than "
      "time-synchronized, by up to a factor %.3g); %zu fall back where no straight line keeps "
      "every axis' limits, %zu on the edge; ncol-*: %zu fall back for condition 1 (%zu solved)\n"
      "[ pos3_phase ] straight-line mode: worst relative line deviation %.3g\n",
      kept, col, kept_slower, slowest, infeasible, edge, ncol_fallback, ncol_solved, worst_line);
  EXPECT_GT(kept, 0u);
  failures.report();
}

// ---------------------------------------------------------------------------------------
// Velocity interface: the line in the space of velocities and accelerations

// Axes with the velocity interface along d: v0 = d_k v0, vf = d_k vf, a0 = d_k a0,
// af = d_k af; target positions arbitrary (ignored).
std::vector<AxisProblem> velocity_line(const std::vector<double>& d, double v0, double vf,
                                       double a0, double af, const Limits& limits) {
  std::vector<AxisProblem> axes;
  for (std::size_t k = 0; k < d.size(); ++k) {
    axes.push_back({State{0.5 * static_cast<double>(k), d[k] * v0, d[k] * a0},
                    State{-7.0, d[k] * vf, d[k] * af}, limits, Interface::Velocity});
  }
  return axes;
}

Tolerances velocity_tolerances() {
  Tolerances tol;
  tol.compare_position = false;
  tol.check_velocity_limits = false;
  return tol;
}

// Every axis verified with the velocity interface's tolerances (final v and a, acceleration
// and jerk limits) at the synchronized duration; "" when all hold.
std::string verify_all_velocity(const std::vector<AxisProblem>& axes,
                                const std::vector<Profile>& profiles, double duration) {
  const Tolerances tol = velocity_tolerances();
  std::string message;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const VerifyReport report = verify_segments(profiles[k], axes[k].target, axes[k].limits);
    const double got = static_cast<double>(report.duration);
    if (!ok(report, tol) || !durations_agree(got, duration)) {
      message += "axis " + std::to_string(k) + ": " + failures(report, tol) +
                 format(" (duration %.17g of %.17g) ", got, duration);
    }
  }
  return message;
}

// Largest |a_k(t) - lambda_k a_ref(t)| and |v_k(t) - lambda_k v_ref(t)| over sampled times
// (and the phase boundaries), relative to the largest |a| and |v| of the reference: 0 for a
// straight line in velocity/acceleration space up to rounding.
double proportionality_error(const std::vector<Profile>& profiles, const PhaseOutcome& o,
                             double duration) {
  std::vector<double> times;
  for (int i = 0; i <= 200; ++i) times.push_back(duration * i / 200);
  double t = 0.0;
  for (double h : profiles[o.reference].t) times.push_back(t += h);
  double scale_v = 0.0, scale_a = 0.0;
  for (double time : times) {
    const State r = profiles[o.reference].at_time(time);
    scale_v = std::max(scale_v, std::abs(r.v));
    scale_a = std::max(scale_a, std::abs(r.a));
  }
  double worst = 0.0;
  for (double time : times) {
    const State r = profiles[o.reference].at_time(time);
    for (std::size_t k = 0; k < profiles.size(); ++k) {
      const State s = profiles[k].at_time(time);
      const double lambda = o.ratios[k];
      if (scale_a > 0.0) worst = std::max(worst, std::abs(s.a - lambda * r.a) / scale_a);
      if (scale_v > 0.0) worst = std::max(worst, std::abs(s.v - lambda * r.v) / scale_v);
    }
  }
  return worst;
}

TEST(PhaseSynchronization, VelocityInterfaceCollinearIsPhaseSynchronized) {
  // vf = 1.5 beyond vmax = 1: the velocity limits do not constrain the velocity interface.
  const std::vector<AxisProblem> axes =
      velocity_line({1.0, -0.5, 0.8}, 0.2, 1.5, 0.1, -0.2, Limits{1, -1, 1, -1, 1});
  const PhaseRun run = run_phase(axes, PhaseMode::Homothetic);
  ASSERT_EQ(run.result, Result::Working);
  EXPECT_EQ(run.outcome.applied, Synchronization::Phase);
  EXPECT_EQ(run.outcome.fallback, PhaseFallback::None);
  EXPECT_EQ(run.outcome.reference, 0u);
  EXPECT_DOUBLE_EQ(run.outcome.ratios[1], -0.5);
  EXPECT_DOUBLE_EQ(run.outcome.ratios[2], 0.8);
  EXPECT_EQ(run.duration, *std::max_element(run.minima.begin(), run.minima.end()));
  EXPECT_GT(run.duration, 0.0);
  EXPECT_EQ(verify_all_velocity(axes, run.profiles, run.duration), "");
  EXPECT_LE(proportionality_error(run.profiles, run.outcome, run.duration), 1e-12);
  // The positions follow from the starts, on the line through them.
  for (std::size_t k = 0; k < axes.size(); ++k) {
    EXPECT_EQ(run.profiles[k].boundary[0].p, axes[k].start.p);
  }

  // Through the Generator API too.
  Generator<3> generator(0.001);
  InputParameter<3> input;
  input.synchronization = Synchronization::Phase;
  for (std::size_t k = 0; k < 3; ++k) {
    input.current[k] = axes[k].start;
    input.target[k] = axes[k].target;
    input.limits[k] = axes[k].limits;
    input.interface[k] = Interface::Velocity;
  }
  Trajectory<3> trajectory;
  ASSERT_EQ(generator.calculate(input, trajectory), Result::Working);
  EXPECT_EQ(trajectory.synchronization_applied(), Synchronization::Phase);
  EXPECT_EQ(trajectory.duration(), run.duration);
}

TEST(PhaseSynchronization, VelocityInterfaceCollinearityIsScaleAware) {
  // v0, vf, a0, af only (the positions, all different, do not count); a near miss of
  // relative size `miss` in axis 1's vf; lengths and times scaled: the same decision.
  const auto problem = [](double length, double time, double miss) {
    const double v = length / time, a = length / (time * time);
    std::vector<AxisProblem> axes =
        velocity_line({1.0, -0.375, 0.625}, 0.75 * v, 0.25 * v, -0.5 * a, 0.125 * a,
                      Limits{3 * v, -2 * v, 4 * a, -3 * a, 5 * a / time});
    axes[1].target.v *= 1 + miss;
    return axes;
  };
  for (const double miss : {0.0, 1e-15, 1e-9, 1e-3}) {
    double ratios[3];
    const Collinearity unit = decide(problem(1, 1, miss), 1.0, ratios);
    EXPECT_EQ(unit, miss <= 1e-15 ? Collinearity::Collinear : Collinearity::NotCollinear)
        << "miss " << miss;
    for (const double length : {1e-6, 1e6, 1e-12, 1e9}) {
      for (const double time : {1.0, 1e-3, 1e3}) {
        EXPECT_EQ(decide(problem(length, time, miss), time, ratios), unit)
            << "miss " << miss << " length " << length << " time " << time;
      }
    }
  }
  // Everything zero (positions different): at rest.
  std::vector<AxisProblem> rest = problem(1, 1, 0);
  for (AxisProblem& p : rest) p.start.v = p.start.a = p.target.v = p.target.a = 0.0;
  double ratios[3];
  EXPECT_EQ(decide(rest, 1.0, ratios), Collinearity::AtRest);
}

TEST(PhaseSynchronization, VelocityInterfaceFallbacks) {
  // (b) Not collinear: vf of axis 1 off the line. Time synchronization.
  std::vector<AxisProblem> axes =
      velocity_line({1.0, -0.5, 0.8}, 0.2, 1.5, 0.1, -0.2, Limits{1, -1, 1, -1, 1});
  axes[1].target.v += 0.3;
  PhaseRun run = run_phase(axes, PhaseMode::Homothetic);
  ASSERT_EQ(run.result, Result::Working);
  EXPECT_EQ(run.outcome.applied, Synchronization::Time);
  EXPECT_EQ(run.outcome.fallback, PhaseFallback::Collinearity);
  EXPECT_EQ(verify_all_velocity(axes, run.profiles, run.duration), "");
  run = run_phase(axes, PhaseMode::StraightLine);
  ASSERT_EQ(run.result, Result::Working);
  EXPECT_EQ(run.outcome.fallback, PhaseFallback::Collinearity);
  EXPECT_EQ(verify_all_velocity(axes, run.profiles, run.duration), "");
  // Collinear velocities, an acceleration off the line.
  axes = velocity_line({1.0, -0.5, 0.8}, 0.2, 1.5, 0.1, -0.2, Limits{1, -1, 1, -1, 1});
  axes[2].start.a = 0.0;
  EXPECT_EQ(run_phase(axes, PhaseMode::Homothetic).outcome.fallback, PhaseFallback::Collinearity);

  // (c) Position and velocity axes mixed, on one line otherwise: Unsupported.
  axes = velocity_line({1.0, -0.5}, 0.0, 0.5, 0.0, 0.0, Limits{1, -1, 1, -1, 1});
  axes[1].interface = Interface::Position;
  axes[1].target = State{2.0, -0.25, 0.0};
  for (const PhaseMode mode : {PhaseMode::Homothetic, PhaseMode::StraightLine}) {
    run = run_phase(axes, mode);
    ASSERT_EQ(run.result, Result::Working);
    EXPECT_EQ(run.outcome.applied, Synchronization::Time);
    EXPECT_EQ(run.outcome.fallback, PhaseFallback::Unsupported);
  }
  // A velocity axis starting beyond an acceleration limit (a brake): Unsupported.
  axes = velocity_line({1.0, -0.5}, 0.0, 0.5, 1.2, 0.0, Limits{1, -1, 1, -1, 1});
  EXPECT_EQ(run_phase(axes, PhaseMode::Homothetic).outcome.fallback, PhaseFallback::Unsupported);
}

TEST(PhaseSynchronization, VelocityInterfaceStraightLine) {
  // (d) Axis 0 (the slowest: 3 s to v = 2 at a = 1, j = 1) is the reference. Axis 1 (ratio
  // -0.5) has |amin| = 0.4 (alone it needs 2.9 s): the reference's optimum scaled needs
  // a = -0.5 there, Condition 2 fails; the line at the tightened limits exists.
  std::vector<AxisProblem> axes =
      velocity_line({1.0, -0.5, 0.8}, 0.0, 2.0, 0.0, 0.0, Limits{1, -1, 1, -1, 1});
  axes[1].limits.amax = 0.4;
  axes[1].limits.amin = -0.4;
  const PhaseRun homothetic = run_phase(axes, PhaseMode::Homothetic);
  ASSERT_EQ(homothetic.result, Result::Working);
  EXPECT_EQ(homothetic.outcome.fallback, PhaseFallback::ScaledLimits);
  EXPECT_EQ(verify_all_velocity(axes, homothetic.profiles, homothetic.duration), "");
  const PhaseRun line = run_phase(axes, PhaseMode::StraightLine);
  ASSERT_EQ(line.result, Result::Working);
  EXPECT_EQ(line.outcome.applied, Synchronization::StraightLine);
  EXPECT_EQ(line.outcome.fallback, PhaseFallback::None);
  EXPECT_GT(line.duration, homothetic.duration);
  EXPECT_EQ(verify_all_velocity(axes, line.profiles, line.duration), "");
  EXPECT_LE(proportionality_error(line.profiles, line.outcome, line.duration), 1e-12);
  EXPECT_EQ(line.outcome.reference, 0u);
  // The line's acceleration limit is 0.4 / 0.5 = 0.8 for the reference (jerk 1): from rest
  // to v = 2 takes 0.8 s + 0.8 s of ramps and 1.7 s at a = 0.8 (the 1-D optimum, 3.3 s).
  EXPECT_NEAR(homothetic.duration, 3.0, 1e-12);
  EXPECT_NEAR(line.duration, 3.3, 1e-12);
  // Where Condition 2 holds, the straight line is the homothetic motion.
  axes[1].limits.amax = 1;
  axes[1].limits.amin = -1;
  const PhaseRun same = run_phase(axes, PhaseMode::StraightLine);
  EXPECT_EQ(same.outcome.applied, Synchronization::StraightLine);
  EXPECT_EQ(same.duration, run_phase(axes, PhaseMode::Homothetic).duration);
}

TEST(PhaseSynchronization, VelocityInterfaceRandomCollinear) {
  // (e) Random collinear velocity-axis problems (fixed seed): ratios random, some negative
  // and some zero, limits per axis random. Every one succeeds and verifies; Phase (or
  // StraightLine), or a fallback for Condition 2 or 3, never Collinearity or Unsupported.
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  constexpr int kProblems = 3000;
  std::map<std::string, int> counts;
  FailureLog failures("velocity-interface random collinear");
  for (int i = 0; i < kProblems; ++i) {
    const std::size_t n = 2 + static_cast<std::size_t>(i % 3);
    std::vector<double> d(n);
    for (double& x : d) {
      x = unit(rng) < 0.05 ? 0.0 : uniform(0.05, 2.0) * (unit(rng) < 0.4 ? -1 : 1);
    }
    d[0] = uniform(0.5, 2.0);  // at least one axis moves
    std::vector<Limits> limits(n);
    double a_room = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      limits[k] = {uniform(0.5, 3), -uniform(0.5, 3), uniform(0.5, 3), -uniform(0.5, 3),
                   uniform(0.5, 5)};
      if (d[k] != 0.0) {
        a_room = std::min(a_room, std::min(limits[k].amax, -limits[k].amin) / std::abs(d[k]));
      }
    }
    const auto pick_a = [&]() { return unit(rng) < 0.3 ? 0.0 : uniform(-0.95, 0.95) * a_room; };
    const double v0 = unit(rng) < 0.3 ? 0.0 : uniform(-3, 3);
    const double vf = uniform(-3, 3);
    const double a0 = pick_a(), af = pick_a();
    std::vector<AxisProblem> axes = velocity_line(d, v0, vf, a0, af, limits[0]);
    for (std::size_t k = 0; k < n; ++k) axes[k].limits = limits[k];
    for (const PhaseMode mode : {PhaseMode::Homothetic, PhaseMode::StraightLine}) {
      const std::string where =
          "problem " + std::to_string(i) + (mode == PhaseMode::Homothetic ? " phase" : " line");
      const PhaseRun run = run_phase(axes, mode);
      if (run.result != Result::Working) {
        failures.add(where, std::string("result ") + result_name(run.result));
        continue;
      }
      const PhaseOutcome& o = run.outcome;
      ++counts[std::string(mode == PhaseMode::Homothetic ? "phase: " : "line: ") +
               synchronization_name(o.applied) + " / " + phase_fallback_name(o.fallback)];
      const std::string bad = verify_all_velocity(axes, run.profiles, run.duration);
      if (!bad.empty()) failures.add(where, bad);
      if (o.applied == Synchronization::Time) {
        if (o.fallback == PhaseFallback::Collinearity || o.fallback == PhaseFallback::Unsupported ||
            o.fallback == PhaseFallback::None ||
            (mode == PhaseMode::StraightLine && o.fallback != PhaseFallback::ScaledLimits)) {
          failures.add(where, std::string("fallback ") + phase_fallback_name(o.fallback));
        }
        continue;
      }
      const double err = proportionality_error(run.profiles, o, run.duration);
      if (!(err <= 1e-10)) failures.add(where, format("not proportional: %.3g", err, 0.0, 0.0));
      const double slowest = *std::max_element(run.minima.begin(), run.minima.end());
      if (mode == PhaseMode::Homothetic ? run.duration != slowest : run.duration < slowest) {
        failures.add(where, format("duration %.17g, slowest axis %.17g", run.duration, slowest));
      }
    }
  }
  std::string summary;
  for (const auto& [name, count] : counts)
    summary += "  " + name + ": " + std::to_string(count) + "\n";
  std::printf("velocity-interface phase synchronization, %d problems:\n%s", kProblems,
              summary.c_str());
  failures.report();
}

}  // namespace
}  // namespace otgen::testing
