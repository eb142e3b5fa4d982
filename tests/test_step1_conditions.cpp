// The necessary conditions that let Step 1 skip a case (Step1Cases::SkipImpossible, the
// default; runtime/src/axis.cpp, may_be_valid) never change a result: every problem solved
// both ways gives the same status and the same valid profiles, bit for bit (durations, slots,
// phases, boundary states), the optimum included. Over the reference sets' axes, random
// problems inside the limits (symmetric and strongly asymmetric limits, targets at rest and
// moving), starts outside them (the brake), and remainders replanned from a profile's own
// states (the final pieces and the case boundaries, where the conditions are tightest).
// OTGEN_LONG_TESTS=1 runs a hundred times as many random problems.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "otgen/axis.hpp"
#include "otgen/types.hpp"
#include "support/reference_sets.hpp"
#include "support/splitmix_rng.hpp"

namespace otgen::testing {
namespace {

std::size_t count(std::size_t default_count) {
  const char* e = std::getenv("OTGEN_LONG_TESTS");
  return e != nullptr && std::string(e) == "1" ? 100 * default_count : default_count;
}

using Rng = SplitMixRng;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_state(const State& a, const State& b) {
  return same_bits(a.p, b.p) && same_bits(a.v, b.v) && same_bits(a.a, b.a);
}

bool same_profile(const Profile& a, const Profile& b) {
  bool same = same_bits(a.duration, b.duration) && a.slot == b.slot && a.signs == b.signs &&
              a.limits == b.limits && a.direction == b.direction && same_state(a.start, b.start);
  for (std::size_t k = 0; k < kPhases; ++k) {
    same = same && same_bits(a.t[k], b.t[k]) && same_bits(a.j[k], b.j[k]);
  }
  for (std::size_t k = 0; k < kBrakePhases; ++k) {
    same = same && same_bits(a.brake_t[k], b.brake_t[k]) && same_bits(a.brake_j[k], b.brake_j[k]);
  }
  for (std::size_t k = 0; k <= kPhases; ++k)
    same = same && same_state(a.boundary[k], b.boundary[k]);
  return same;
}

struct Comparison {
  std::size_t problems = 0, solved = 0, differing = 0;
  std::size_t cases_all = 0, cases_skipping = 0;
  std::string first_difference;
};

// Solves `p` both ways; records a difference. Returns the default solve's result.
Result compare(const AxisProblem& p, Comparison& c, AxisSolution& skipping) {
  AxisSolution all;
  const Result r_all = solve_axis(p, all, nullptr, Step1Cases::All);
  const Result r_skipping = solve_axis(p, skipping, nullptr, Step1Cases::SkipImpossible);
  ++c.problems;
  bool same = r_all == r_skipping;
  if (same && !is_error(r_all)) {
    ++c.solved;
    c.cases_all += all.cases_evaluated;
    c.cases_skipping += skipping.cases_evaluated;
    same = all.valid_count == skipping.valid_count && same_profile(all.optimal, skipping.optimal);
    for (std::size_t i = 0; same && i < all.valid_count; ++i) {
      same = same_profile(all.valid[i], skipping.valid[i]);
    }
  }
  if (!same && c.differing++ == 0) {
    c.first_difference = describe_axis(p.start, p.target, p.limits);
  }
  return r_skipping;
}

void expect_same(const Comparison& c, const char* what) {
  EXPECT_EQ(c.differing, 0u) << what << ": " << c.differing << " of " << c.problems
                             << " problems differ, the first: " << c.first_difference;
  EXPECT_GT(c.solved, c.problems / 2) << what;
  // (The conditions are worth having: they skip some cases.)
  EXPECT_LT(c.cases_skipping, c.cases_all) << what;
}

// A random problem: limits log-uniform over six decades, every third one strongly
// asymmetric; a start inside the limits (or, with `outside`, beyond them); a target at rest or
// moving, inside its envelope.
AxisProblem random_problem(Rng& rng, bool outside) {
  AxisProblem p;
  const double scale = rng.log_uniform(1e-3, 1e3);
  const bool asymmetric = rng.chance(1.0 / 3);
  p.limits.vmax = scale * rng.log_uniform(0.1, 10);
  p.limits.vmin = -p.limits.vmax * (asymmetric ? rng.log_uniform(1e-3, 1e3) : 1.0);
  p.limits.amax = scale * rng.log_uniform(0.1, 10);
  p.limits.amin = -p.limits.amax * (asymmetric ? rng.log_uniform(1e-3, 1e3) : 1.0);
  p.limits.jmax = scale * rng.log_uniform(0.1, 10);
  const Limits& l = p.limits;
  const auto state = [&](bool start) {
    State s;
    s.p = scale * rng.uniform(-10, 10);
    const double reach = outside && start ? 1.5 : 1.0;
    s.a = rng.chance(0.2) ? 0.0 : rng.uniform(l.amin, l.amax) * reach;
    s.v = rng.chance(0.2) ? 0.0 : rng.uniform(l.vmin, l.vmax) * reach;
    return s;
  };
  p.start = state(true);
  p.target = state(false);
  if (rng.chance(0.3)) p.target.v = p.target.a = 0.0;  // at rest
  if (rng.chance(0.1)) p.target.a = 0.0;
  if (rng.chance(0.1)) {  // on its envelope, at the velocity limit after its last ramp
    const bool up = rng.chance(0.5);
    p.target.a = rng.chance(0.5) ? 0.0 : rng.uniform(l.amin, l.amax);
    p.target.v = (up ? l.vmax : l.vmin) + p.target.a * std::abs(p.target.a) / (2 * l.jmax);
  }
  return p;
}

TEST(Step1Conditions, ReferenceSetAxesSolveTheSameWithTheConditions) {
  for (const char* name : {"pos1_inside", "pos1_zero", "pos3_time", "pos3_phase", "pos7_time",
                           "edge1", "edge3", "pos1_uniform"}) {
    Comparison c;
    AxisSolution solution;
    for (const ReferenceProblem& problem : reference_set(name).problems) {
      if (problem.interface != "position") continue;
      for (const ReferenceAxis& axis : problem.axes) {
        AxisProblem p;
        p.start = axis.start;
        p.target = axis.target;
        p.limits = axis.limits;
        compare(p, c, solution);
      }
    }
    expect_same(c, name);
  }
}

TEST(Step1Conditions, RandomProblemsSolveTheSameWithTheConditions) {
  Rng rng(20261224);
  Comparison inside, outside, replanned;
  AxisSolution solution;
  const std::size_t n = count(20000);
  for (std::size_t i = 0; i < n; ++i) {
    const bool beyond = i % 8 == 7;
    const AxisProblem p = random_problem(rng, beyond);
    const Result r = compare(p, beyond ? outside : inside, solution);
    if (is_error(r) || !(solution.optimal.duration > 0.0)) continue;
    // Remainders from the profile's own states, and from those of a profile of a longer
    // duration (Step 2, as a synchronized axis follows): anywhere along it (its case
    // boundaries) and inside each of its last three phases (the final pieces).
    Profile profiles[2] = {solution.optimal, {}};
    const bool slower = !is_error(solve_fixed_duration(
        p, solution.optimal.duration * (1.0 + rng.log_uniform(1e-3, 1.0)), profiles[1]));
    for (int k = 0; k < (slower ? 2 : 1); ++k) {
      const Profile& profile = profiles[k];
      double times[4] = {rng.uniform() * profile.duration, 0, 0, 0};
      double end = profile.duration;
      for (int phase = static_cast<int>(kPhases) - 1, n = 1; phase >= 0 && n < 4; --phase) {
        if (!(profile.t[phase] > 0.0)) continue;
        times[n++] = end - profile.t[phase] * rng.uniform();
        end -= profile.t[phase];
      }
      for (double time : times) {
        if (!(time > 0.0)) continue;
        AxisProblem rest = p;
        rest.start = profile.at_time(time);
        AxisSolution unused;
        compare(rest, replanned, unused);
      }
    }
  }
  // Remainders that are one piece exactly (the final hold, cruise and ramp): a target at the
  // end of a hold at the start's acceleration (zero: a cruise), or of a ramp from it.
  Comparison pieces;
  for (std::size_t i = 0; i < n / 4; ++i) {
    AxisProblem p = random_problem(rng, false);
    const Limits& l = p.limits;
    const double t = p.limits.amax / p.limits.jmax * rng.log_uniform(1e-3, 1.0);
    State& s = p.start;
    const int piece = static_cast<int>(i % 3);
    if (piece == 1) s.a = 0.0;  // a cruise
    if (piece == 1 && s.v == 0.0) s.v = 0.5 * l.vmax;
    const double j = piece == 2 ? (rng.chance(0.5) ? l.jmax : -l.jmax) : 0.0;
    p.target.p = s.p + t * (s.v + t * (s.a / 2 + t * j / 6));
    p.target.v = s.v + t * (s.a + t * j / 2);
    p.target.a = s.a + j * t;
    AxisSolution unused;
    compare(p, pieces, unused);
  }
  expect_same(pieces, "lone final pieces");
  expect_same(inside, "inside the limits");
  expect_same(outside, "starts outside the limits");
  expect_same(replanned, "remainders replanned from their own states");
}

}  // namespace
}  // namespace otgen::testing
