// Free target components (issue 11): a final velocity and/or acceleration left open.
//
// The free optimum is checked independently of the runtime's own validation:
// - the independent verifier (tools/cli/verifier) integrates the profile's segments and
//   checks the constrained target components and every limit (a free component is compared
//   with the verifier's own integrated final value, i.e. not at all);
// - no fixed-target solve is faster: the fixed-target optimum (solve_axis with nothing free)
//   at the free components' optimal end values and at a scan of other end values over the
//   limits is never shorter than the free optimum (beyond 1e-9 of T, the duration policy of
//   the reference sets), and at the optimal end values it is the free optimum itself.
// Random property tests over many problems, OTGEN_LONG_TESTS=1 a hundred times as many.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "otgen/axis.hpp"
#include "otgen/otgen.hpp"
#include "support/fingerprint.hpp"
#include "support/sync_property.hpp"
#include "verifier/verifier.hpp"

namespace otgen {
namespace {

using testing::sync_property::Rng;

bool long_tests() {
  const char* v = std::getenv("OTGEN_LONG_TESTS");
  return v && std::string(v) == "1";
}

std::string describe(const AxisProblem& p) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "start (%.17g, %.17g, %.17g) target (%.17g, %.17g, %.17g) limits (%.17g, %.17g, "
                "%.17g, %.17g, %.17g) interface %d free v %d a %d",
                p.start.p, p.start.v, p.start.a, p.target.p, p.target.v, p.target.a, p.limits.vmax,
                p.limits.vmin, p.limits.amax, p.limits.amin, p.limits.jmax,
                static_cast<int>(p.interface), p.free.velocity, p.free.acceleration);
  return buf;
}

// The verifier's verdict on a profile of a problem with free components: the free target
// values replaced by the verifier's own integrated final values (so they are not compared),
// everything else as for a fixed target.
std::string verify_free(const AxisProblem& problem, const Profile& profile) {
  AxisProblem fixed = problem;
  fixed.free = {};
  const verify::VerifyReport first = verify::verify_profile(fixed, profile);
  if (problem.free.velocity) fixed.target.v = static_cast<double>(first.final_v);
  if (problem.free.acceleration) fixed.target.a = static_cast<double>(first.final_a);
  const verify::VerifyReport report = verify::verify_profile(fixed, profile);
  const verify::Tolerances tol = verify::tolerances_for(fixed);
  return verify::ok(report, tol) ? "" : verify::failures(report, tol);
}

// A fixed-target solve with the free components set to (v, a); nullopt where that target is
// not a valid input or has no profile.
std::optional<double> fixed_duration(const AxisProblem& problem, double v, double a) {
  AxisProblem fixed = problem;
  fixed.free = {};
  if (problem.free.velocity) fixed.target.v = v;
  if (problem.free.acceleration) fixed.target.a = a;
  if (is_error(validate_axis_problem(fixed, nullptr))) return std::nullopt;
  AxisSolution s;
  if (is_error(solve_axis(fixed, s))) return std::nullopt;
  return s.optimal.duration;
}

struct Census {
  std::size_t problems = 0, solved = 0, verified = 0, fixed_solves = 0, own_end_solves = 0;
  std::size_t faster_fixed = 0, own_end_mismatch = 0, errors = 0, unreachable = 0;
  std::size_t own_end_slower = 0, shared = 0;
  std::vector<std::string> failures;
  void fail(const std::string& what) {
    if (failures.size() < 10) failures.push_back(what);
  }
};

constexpr double kAgreement = verify::kDurationAgreement;

// One problem: solve with its free components, verify, and compare with the fixed-target
// solves at the optimum's own end values and at `scan` values of each free component.
void check_problem(const AxisProblem& problem, int scan, Census& census) {
  ++census.problems;
  AxisSolution solution;
  const Result r = solve_axis(problem, solution);
  // A fixed af with a free velocity is reachable iff some end velocity inside the limits can
  // arrive with it: af^2 / (2 jmax) <= vmax - vmin (checked here on its own, by that formula).
  const Limits& lim = problem.limits;
  const bool reachable =
      problem.interface != Interface::Position || !problem.free.velocity ||
      problem.free.acceleration ||
      problem.target.a * problem.target.a / (2 * lim.jmax) <= (lim.vmax - lim.vmin) * (1 - 1e-9);
  if (!reachable) {
    ++census.unreachable;
    if (r != Result::ErrorUnreachableTarget) {
      ++census.errors;
      census.fail(std::string("expected ErrorUnreachableTarget, got ") + result_name(r) + ": " +
                  describe(problem));
    }
    return;
  }
  if (is_error(r)) {
    // A start far outside the limits that the fixed-target solve (the free components fixed
    // to zero, projected) cannot answer either is the brake path's limit, counted apart.
    AxisProblem zero;
    AxisSolution fixed;
    if (!is_error(fix_free_components(problem, Profile{}, 1, zero)) &&
        is_error(solve_axis(zero, fixed))) {
      ++census.shared;
      return;
    }
    ++census.errors;
    census.fail(std::string(result_name(r)) + ": " + describe(problem));
    return;
  }
  ++census.solved;
  const Profile& p = solution.optimal;
  const std::string bad = verify_free(problem, p);
  if (!bad.empty()) {
    census.fail("verifier: " + bad + ": " + describe(problem));
    return;
  }
  ++census.verified;
  const double T = p.duration;
  const double slack = kAgreement * std::max(1.0, T);
  const Limits& l = problem.limits;
  const State end = p.final_state();
  // At the optimum's own end values the fixed-target optimum is the free one: it must not be
  // faster (it being slower is the fixed-target solver's miss, counted apart).
  if (const auto t = fixed_duration(problem, end.v, end.a)) {
    ++census.own_end_solves;
    if (*t > T + 1e-7 * std::max(1.0, T)) ++census.own_end_slower;
    if (*t < T - 1e-7 * std::max(1.0, T)) {
      ++census.own_end_mismatch;
      char buf[128];
      std::snprintf(buf, sizeof buf,
                    "fixed at own end (%.17g, %.17g): %.17g vs free %.17g: ", end.v, end.a, *t, T);
      census.fail(buf + describe(problem));
    }
  }
  // No other end value is faster.
  const bool position = problem.interface == Interface::Position;
  const int nv = problem.free.velocity && position ? scan : 1;
  const int na = problem.free.acceleration ? scan : 1;
  for (int i = 0; i < nv; ++i) {
    const double v = nv == 1 ? problem.target.v : l.vmin + (l.vmax - l.vmin) * i / (nv - 1);
    for (int k = 0; k < na; ++k) {
      const double a = na == 1 ? problem.target.a : l.amin + (l.amax - l.amin) * k / (na - 1);
      const auto t = fixed_duration(problem, v, a);
      if (!t) continue;
      ++census.fixed_solves;
      if (*t < T - slack) {
        ++census.faster_fixed;
        char buf[160];
        std::snprintf(buf, sizeof buf, "fixed (%.17g, %.17g) faster: %.17g < free %.17g: ", v, a,
                      *t, T);
        census.fail(buf + describe(problem));
      }
    }
  }
}

// A random problem: limits over a few decades, a start inside them, a target within them,
// one of the free sets of the interface.
AxisProblem random_problem(Rng& rng) {
  AxisProblem p;
  Limits& l = p.limits;
  // Limits over two decades, one problem in five over six.
  const double range = rng.chance(0.2) ? 1e3 : 10;
  l.vmax = rng.log_uniform(1 / range, range);
  l.vmin = rng.chance(0.5) ? -l.vmax : -rng.log_uniform(1 / range, range);
  l.amax = rng.log_uniform(1 / range, range);
  l.amin = rng.chance(0.5) ? -l.amax : -rng.log_uniform(1 / range, range);
  l.jmax = rng.log_uniform(1 / range, range);
  p.interface = rng.chance(0.2) ? Interface::Velocity : Interface::Position;
  // A start inside the limits (its envelope too), sometimes at rest; one in ten outside them
  // (the brake first).
  // (Outside only with limits over two decades: the wide ones make envelope excesses of 1e4
  // that the fixed-target solve does not always answer either.)
  const bool outside = range < 100 && rng.chance(0.1);
  for (;;) {
    const double out = outside ? 1.5 : 1.0;
    p.start.a = rng.chance(0.3) ? 0.0 : out * rng.uniform(l.amin, l.amax);
    p.start.v = rng.chance(0.3) ? 0.0 : out * rng.uniform(l.vmin, l.vmax);
    const double envelope = p.start.v + p.start.a * std::abs(p.start.a) / (2 * l.jmax);
    if (outside || p.interface == Interface::Velocity || (envelope < l.vmax && envelope > l.vmin)) {
      break;
    }
  }
  p.start.p = rng.uniform(-5, 5);
  p.target.p = rng.chance(0.1) ? p.start.p : rng.uniform(-5, 5);
  p.target.v = rng.chance(0.4) ? 0.0 : rng.uniform(l.vmin, l.vmax);
  p.target.a = rng.chance(0.4) ? 0.0 : rng.uniform(l.amin, l.amax);
  if (p.interface == Interface::Velocity) {
    p.free = {false, true};
  } else {
    const int which = rng.integer(0, 2);
    p.free = {which != 1, which != 0};
  }
  // A fixed component's target must be one the input check accepts.
  if (p.interface == Interface::Position && !p.free.velocity) {
    p.target.a = 0.0;  // (free a: ignored anyway)
  } else if (p.interface == Interface::Position && !p.free.acceleration) {
    p.target.v = 0.0;  // (free v: ignored)
  }
  return p;
}

void report(const char* name, const Census& c) {
  std::printf(
      "[%s] problems %zu, solved %zu, verified %zu, fixed-target solves %zu (faster: %zu), "
      "own-end solves %zu (faster: %zu, slower: %zu), unreachable targets %zu, no profile as for "
      "the fixed target %zu, errors %zu\n",
      name, c.problems, c.solved, c.verified, c.fixed_solves, c.faster_fixed, c.own_end_solves,
      c.own_end_mismatch, c.own_end_slower, c.unreachable, c.shared, c.errors);
  for (const std::string& f : c.failures) std::printf("  %s\n", f.c_str());
}

TEST(FreeComponents, BeulFigureTwoWithFreeAcceleration) {
  // Beul & Behnke's Fig. 2 (0 to 5, vmax 1, amax 0.5, jmax 1: 7.5 s with the full target):
  // with the final acceleration free the last ramp goes and the profile ends on amin: from
  // the cruise a ramp of 0.5 s (v 1 -> 7/8) and a hold at -0.5 of 1.75 s (-> 0), covering
  // d = 1/2 - 1/48 + 7/8 * 7/4 - 1/4 * (7/4)^2; the cruise covers the rest of 5 - 1.25 - d.
  AxisProblem p{{0, 0, 0}, {5, 0, 0}, {1, -1, 0.5, -0.5, 1}};
  p.free.acceleration = true;
  AxisSolution s;
  ASSERT_EQ(solve_axis(p, s), Result::Working);
  const double d = 0.5 - 1.0 / 48 + 7.0 / 8 * 1.75 - 0.25 * 1.75 * 1.75;
  EXPECT_NEAR(s.optimal.duration, 2.5 + (5 - 1.25 - d) + 2.25, 1e-12);
  EXPECT_NEAR(s.optimal.final_state().a, -0.5, 1e-12);
  EXPECT_EQ(s.optimal.final_state().v, 0.0);
  EXPECT_EQ(s.optimal.final_state().p, 5.0);
  EXPECT_EQ(verify_free(p, s.optimal), "");
}

TEST(FreeComponents, FreeVelocityAndAccelerationFromRest) {
  // Only the position: ramp up to amax (1 s), hold, ramp down onto the cruise at vmax.
  AxisProblem p{{0, 0, 0}, {5, 0, 0}, {1, -1, 0.5, -0.5, 1}};
  p.free = {true, true};
  AxisSolution s;
  ASSERT_EQ(solve_axis(p, s), Result::Working);
  // First half of Fig. 2 (2.5 s to reach vmax, covering 1.25), then 3.75 at vmax.
  EXPECT_NEAR(s.optimal.duration, 2.5 + 3.75, 1e-12);
  EXPECT_NEAR(s.optimal.final_state().v, 1.0, 1e-12);
  EXPECT_EQ(verify_free(p, s.optimal), "");
  // A short move: one ramp onto amax, p = t^3 / 6 at t = 1/2.
  p.target.p = 1.0 / 48;
  ASSERT_EQ(solve_axis(p, s), Result::Working);
  EXPECT_NEAR(s.optimal.duration, 0.5, 1e-12);
}

TEST(FreeComponents, VelocityInterfaceFreeAcceleration) {
  AxisProblem p{{0, 0, 0}, {0, 2, 0}, {1, -1, 0.5, -0.5, 1}, Interface::Velocity};
  p.free.acceleration = true;
  AxisSolution s;
  ASSERT_EQ(solve_axis(p, s), Result::Working);
  // 0.5 s to amax (v 0.125), then a hold at 0.5 for 3.75 s.
  EXPECT_NEAR(s.optimal.duration, 4.25, 1e-12);
  EXPECT_EQ(verify_free(p, s.optimal), "");
  Census c;
  check_problem(p, 41, c);
  EXPECT_EQ(c.verified, 1u);
  EXPECT_EQ(c.faster_fixed, 0u);
}

TEST(FreeComponents, FreeValuesAreIgnored) {
  // A free component's target value is not read, NaN included, and nothing free is an error.
  AxisProblem p{{0, 0.3, 0.1}, {2, 0, 0}, {1, -1, 0.5, -0.5, 1}};
  p.free = {true, true};
  AxisSolution a, b;
  ASSERT_EQ(solve_axis(p, a), Result::Working);
  p.target.v = std::nan("");
  p.target.a = 1e9;
  ASSERT_EQ(solve_axis(p, b), Result::Working);
  EXPECT_EQ(a.optimal.duration, b.optimal.duration);
  p.free = {};
  EXPECT_TRUE(is_error(solve_axis(p, b)));
  // The velocity interface leaves only its acceleration free.
  AxisProblem q{{0, 0, 0}, {0, 1, 0}, {1, -1, 0.5, -0.5, 1}, Interface::Velocity};
  q.free.velocity = true;
  EXPECT_EQ(solve_axis(q, b), Result::ErrorInvalidInput);
}

TEST(FreeComponents, RandomProblemsNoFixedTargetFaster) {
  Rng rng(20261220);
  const std::size_t n = long_tests() ? 500000 : 5000;
  Census c;
  for (std::size_t i = 0; i < n; ++i) check_problem(random_problem(rng), 21, c);
  report("free components", c);
  EXPECT_EQ(c.errors, 0u);
  EXPECT_EQ(c.verified + c.unreachable + c.shared, c.problems);
  EXPECT_EQ(c.faster_fixed, 0u);
  EXPECT_EQ(c.own_end_mismatch, 0u);
}

// fix_free_components: the fixed target keeps the constrained components, takes the free
// optimum's end values where the input check accepts them (attempt 0) or zero (attempt 1),
// projected onto the accepted targets otherwise, and is always accepted itself.
TEST(FreeComponents, FixFreeComponentsGivesAValidFixedTarget) {
  Rng rng(1112026);
  std::size_t checked = 0, projected = 0;
  for (int i = 0; i < 2000; ++i) {
    const AxisProblem p = random_problem(rng);
    AxisSolution own;
    if (is_error(solve_axis(p, own))) continue;
    for (int attempt = 0; attempt < kFreeAttempts; ++attempt) {
      AxisProblem f;
      ASSERT_EQ(fix_free_components(p, own.optimal, attempt, f), Result::Working) << describe(p);
      ++checked;
      EXPECT_FALSE(f.free.any());
      EXPECT_EQ(f.start.p, p.start.p);
      EXPECT_EQ(f.target.p, p.target.p);
      if (!p.free.velocity) {
        EXPECT_EQ(f.target.v, p.target.v) << describe(p);
      }
      if (!p.free.acceleration) {
        EXPECT_EQ(f.target.a, p.target.a) << describe(p);
      }
      const State wanted = attempt == 0 ? own.optimal.final_state() : State{};
      AxisProblem as_wanted = p;
      as_wanted.free = {};
      if (p.free.velocity) as_wanted.target.v = wanted.v;
      if (p.free.acceleration) as_wanted.target.a = wanted.a;
      if (!is_error(validate_axis_problem(as_wanted, nullptr))) {
        EXPECT_EQ(f.target.v, as_wanted.target.v) << describe(p);
        EXPECT_EQ(f.target.a, as_wanted.target.a) << describe(p);
      } else {
        ++projected;
      }
    }
  }
  std::printf("[fix_free_components] %zu fixed targets, %zu of them projected\n", checked,
              projected);
  EXPECT_GT(checked, 3000u);
}

// Several axes through Generator, some with free components, time-synchronized (also with
// TimeIfNecessary, phase synchronization and a minimum duration): every ok trajectory ends
// at every axis' constrained components within its limits (the verifier), and the
// synchronized axes end together.
struct SyncCensus {
  std::size_t problems = 0, ok = 0, wrong = 0, not_together = 0, errors = 0, free_axes = 0;
  std::size_t attempt0 = 0, fallback = 0;  // time-synchronized with free axes: which attempt
  std::size_t shared = 0;                  // no profile, as for an axis' fixed target
  std::vector<std::string> failures;
};

void check_synchronized(Rng& rng, Synchronization sync, double minimum, SyncCensus& c) {
  const std::size_t n = static_cast<std::size_t>(rng.integer(1, 7));
  Generator<kDynamicDOFs> generator(0.001);
  InputParameter<kDynamicDOFs> input(n);
  input.synchronization = sync;
  input.minimum_duration = minimum;
  std::vector<AxisProblem> problems(n);
  for (std::size_t k = 0; k < n; ++k) {
    AxisProblem& p = problems[k];
    p = random_problem(rng);
    if (rng.chance(0.3)) p.free = {};  // fixed targets beside the free ones
    if (p.free.any()) ++c.free_axes;
    if (!p.free.any() && p.interface == Interface::Position) {
      p.target.v = 0.0;  // (a fixed target that the input check accepts)
      p.target.a = 0.0;
    }
    if (p.free.velocity && !p.free.acceleration && p.interface == Interface::Position) {
      // A reachable acceleration (see check_problem).
      const Limits& l = p.limits;
      p.target.a = std::clamp(p.target.a, -std::sqrt(2 * l.jmax * (l.vmax - l.vmin)) / 2,
                              std::sqrt(2 * l.jmax * (l.vmax - l.vmin)) / 2);
    }
    input.current[k] = p.start;
    input.target[k] = p.target;
    input.limits[k] = p.limits;
    input.interface[k] = p.interface;
    input.free[k] = p.free;
  }
  ++c.problems;
  Trajectory<kDynamicDOFs> trajectory;
  const Result r = generator.calculate(input, trajectory);
  std::string what;
  for (const AxisProblem& p : problems) {
    AxisSolution alone;  // (which axis' own Step 1 fails, for the diagnosis)
    const Result own = solve_axis(p, alone);
    what += "\n    " + describe(p) + (is_error(own) ? std::string(" ") + result_name(own) : "");
  }
  if (is_error(r)) {
    // (As in check_problem: where an axis' fixed-target solve, its free components fixed to
    // zero, has no profile either, the brake path's limit, counted apart.)
    for (const AxisProblem& p : problems) {
      AxisProblem zero;
      AxisSolution fixed;
      if (!is_error(fix_free_components(p, Profile{}, 1, zero)) &&
          is_error(solve_axis(zero, fixed))) {
        ++c.shared;
        return;
      }
    }
    ++c.errors;
    if (c.failures.size() < 10) {
      c.failures.push_back(std::string(result_name(r)) + " (" + synchronization_name(sync) + ")" +
                           what);
    }
    return;
  }
  ++c.ok;
  bool wrong = false, apart = false;
  // Each axis' own minimum is its Step-1 optimum, the free one for a free axis.
  for (std::size_t k = 0; k < n; ++k) {
    AxisSolution own;
    if (!is_error(solve_axis(problems[k], own)) &&
        !verify::durations_agree(trajectory.independent_min_durations()[k], own.optimal.duration)) {
      wrong = true;
      if (c.failures.size() < 10)
        c.failures.push_back("axis " + std::to_string(k) + ": own minimum");
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Profile& p = trajectory.profile(k);
    const std::string bad = verify_free(problems[k], p);
    if (!bad.empty()) {
      wrong = true;
      if (c.failures.size() < 10) c.failures.push_back("axis " + std::to_string(k) + ": " + bad);
    }
    // Time and phase: every axis; TimeIfNecessary: the axes whose target is not at rest (a
    // free component counts as not at rest); None: none (each takes the minimum on its own).
    const bool at_rest =
        !problems[k].free.any() && problems[k].target.v == 0.0 && problems[k].target.a == 0.0;
    const bool together = sync == Synchronization::Time || sync == Synchronization::Phase ||
                          (sync == Synchronization::TimeIfNecessary && !at_rest);
    if (together &&
        std::abs(p.duration - trajectory.duration()) > 1e-9 * std::max(1.0, p.duration)) {
      apart = true;
    }
    if ((together || sync == Synchronization::None) && p.duration < minimum * (1 - 1e-12)) {
      apart = true;
    }
  }
  // The method: time synchronization with the free components fixed where each free axis'
  // own optimum ends (attempt 0) gives this trajectory's duration whenever it succeeds;
  // otherwise the fallback (attempt 1) gave it.
  bool any_free = false;
  for (const AxisProblem& p : problems) any_free = any_free || p.free.any();
  // (One axis alone takes its own free optimum: nothing is fixed.)
  if (sync == Synchronization::Time && any_free && !wrong && n > 1) {
    InputParameter<kDynamicDOFs> fixed = input;
    bool fixable = true;
    for (std::size_t k = 0; k < n; ++k) {
      if (!problems[k].free.any()) continue;
      AxisSolution own;
      AxisProblem f;
      fixable = fixable && !is_error(solve_axis(problems[k], own)) &&
                !is_error(fix_free_components(problems[k], own.optimal, 0, f));
      fixed.target[k] = f.target;
      fixed.free[k] = {};
    }
    Generator<kDynamicDOFs> other(0.001);
    Trajectory<kDynamicDOFs> t0;
    if (fixable && !is_error(other.calculate(fixed, t0))) {
      ++c.attempt0;
      if (t0.duration() != trajectory.duration()) {
        wrong = true;
        if (c.failures.size() < 10) c.failures.push_back("not the fixed-target duration");
      }
    } else {
      ++c.fallback;
    }
  }
  if (wrong) {
    ++c.wrong;
    if (c.failures.size() < 10) c.failures.push_back("wrong ok:" + what);
  }
  if (apart) {
    ++c.not_together;
    if (c.failures.size() < 10) c.failures.push_back("not synchronized:" + what);
  }
}

TEST(FreeComponents, SynchronizedAxesWithFreeComponents) {
  Rng rng(7112026);
  const std::size_t n = long_tests() ? 100000 : 1000;
  SyncCensus c;
  for (std::size_t i = 0; i < n; ++i) {
    const int mode = rng.integer(0, 3);
    const Synchronization sync = mode == 0   ? Synchronization::Time
                                 : mode == 1 ? Synchronization::TimeIfNecessary
                                 : mode == 2 ? Synchronization::Phase
                                             : Synchronization::None;
    const double minimum = rng.chance(0.3) ? rng.uniform(0.0, 20.0) : 0.0;
    check_synchronized(rng, sync, minimum, c);
  }
  std::printf(
      "[free components, synchronized] problems %zu (free axes %zu), ok %zu, wrong %zu, not "
      "together %zu, no profile as for a fixed target %zu, errors %zu; time-synchronized with "
      "free axes: at their own optima's end values %zu, by the fallback %zu\n",
      c.problems, c.free_axes, c.ok, c.wrong, c.not_together, c.shared, c.errors, c.attempt0,
      c.fallback);
  for (const std::string& f : c.failures) std::printf("  %s\n", f.c_str());
  EXPECT_EQ(c.wrong, 0u);
  EXPECT_EQ(c.not_together, 0u);
  EXPECT_EQ(c.errors, 0u);
}

// Online: Generator::update planned anew every cycle (the commanded state fed back one ulp
// off) with free components: the loop finishes, without an error, at the constrained
// components (to the cycle's own rounding), with the axes synchronized. (Unsynchronized, an
// axis that passes its target at a free velocity moves on, as any axis whose target moves
// does, and a loop planned anew every cycle brings it back: it finishes with the last axis
// only when that one is the only one.)
TEST(FreeComponents, ClosedLoopEndsAtTheConstrainedComponents) {
  for (const Synchronization sync :
       {Synchronization::Time, Synchronization::TimeIfNecessary, Synchronization::Phase}) {
    Generator<3> generator(0.001);
    InputParameter<3> input;
    input.synchronization = sync;
    input.limits.fill({1.0, -1.0, 0.5, -0.5, 1.0});
    input.current = {State{0, 0.2, 0}, {0, 0, 0.1}, {1, -0.1, 0}};
    input.target = {State{2, 0, 0}, {-1, 0.3, 0}, {0.5, 0.2, 0}};
    input.free[0] = {true, true};
    input.free[1] = {false, true};
    input.free[2] = {true, false};
    OutputParameter<3> output;
    Result r = Result::Working;
    std::size_t cycles = 0;
    double first = -1.0;  // the first plan's duration: replanning must not prolong it
    for (; cycles < 100000 && r == Result::Working; ++cycles) {
      r = generator.update(input, output);
      if (first < 0.0) first = output.trajectory.duration();
      for (std::size_t k = 0; k < 3; ++k) {
        input.current[k] = output.new_state[k];
        input.current[k].p = std::nextafter(input.current[k].p, -1e9);
      }
    }
    ASSERT_EQ(r, Result::Finished) << synchronization_name(sync) << " after " << cycles;
    // (new_state is a cycle ahead, past the end: the trajectory's own end is compared.)
    std::array<State, 3> end;
    output.trajectory.at_time(output.trajectory.duration(), end);
    EXPECT_NEAR(end[0].p, 2.0, 1e-9) << synchronization_name(sync);
    EXPECT_NEAR(end[1].p, -1.0, 1e-9) << synchronization_name(sync);
    EXPECT_NEAR(end[1].v, 0.3, 1e-9) << synchronization_name(sync);
    EXPECT_NEAR(end[2].p, 0.5, 1e-9) << synchronization_name(sync);
    EXPECT_NEAR(end[2].a, 0.0, 1e-9) << synchronization_name(sync);
    EXPECT_LE(static_cast<double>(cycles), std::ceil(first / 0.001) + 2)
        << synchronization_name(sync);
    std::printf("[closed loop, %s] %zu cycles, first plan %.6f s\n", synchronization_name(sync),
                cycles, first);
  }
}

// Nothing free gives exactly today's results: the fingerprint of every bit of solve_axis'
// and Generator's results on seeded random problems equals the one commit a04f74c's runtime
// gave, or the one a later change of the fixed-target results moved it to, computed without
// free components (tests/data/free_none_fingerprint.txt says which).
TEST(FreeComponents, NothingFreeGivesTodaysResultsBitForBit) {
  std::ifstream file(std::string(OTGEN_TEST_DATA_DIR) + "/free_none_fingerprint.txt");
  ASSERT_TRUE(file) << "tests/data/free_none_fingerprint.txt";
  std::string line;
  std::vector<std::pair<std::size_t, std::string>> expected;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::size_t problems = 0;
    std::string hash;
    in >> problems >> hash;
    expected.emplace_back(problems, hash);
  }
  ASSERT_EQ(expected.size(), 2u);
  const auto& [problems, hash] = expected[long_tests() ? 1 : 0];
  char got[32];
  std::snprintf(got, sizeof got, "%016llx",
                static_cast<unsigned long long>(testing::results_fingerprint(problems)));
  EXPECT_EQ(std::string(got), hash) << problems << " problems";
}

}  // namespace
}  // namespace otgen
