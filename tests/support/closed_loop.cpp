#include "support/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "verifier/verifier.hpp"

using namespace otgen::verify;  // the independent verifier

namespace otgen::testing::closed_loop {

namespace {

using sync_property::AxisCase;
using sync_property::Rng;
using sync_property::SyncProblem;

constexpr Synchronization kModes[] = {Synchronization::Time, Synchronization::Phase,
                                      Synchronization::StraightLine, Synchronization::None};

const char* mode_name(Synchronization s) { return synchronization_name(s); }

std::string verify(const AxisCase& c, const State& start, const Profile& profile,
                   bool degenerated) {
  const AxisProblem& p = c.problem;
  const VerifyReport report = verify_segments(profile, p.target, p.limits);
  Tolerances tol;
  tol.allow_start_excess = degenerated;
  if (p.interface == Interface::Velocity) {
    tol.compare_position = false;
    tol.check_velocity_limits = false;
  }
  if (!(profile.start.p == start.p && profile.start.v == start.v && profile.start.a == start.a)) {
    return "the profile does not start at the current state";
  }
  if (ok(report, tol)) return "";
  return failures(report, tol) + " [" + describe(report) + "]";
}

char buffer[256];

}  // namespace

Loop random_loop(std::uint64_t base_seed, std::size_t axes, std::size_t index,
                 double velocity_share, Feedback feedback) {
  Loop loop;
  loop.problem = sync_property::random_problem(base_seed, axes, index, velocity_share);
  Rng rng(sync_property::problem_seed(base_seed ^ 0x10095ull, axes, index));
  loop.sync = kModes[rng.integer(0, 3)];
  loop.cycle = rng.log_uniform(1.0 / 400.0, 1.0 / 5.0);  // times the first duration (below)
  loop.feedback = feedback;
  loop.noise_seed = sync_property::problem_seed(base_seed ^ 0x5e750ull, axes, index);
  // Unsynchronized, an axis that meets a target that moves on before the others are done moves
  // past it, and planned anew from a state read back there it has to come back (the target is
  // a state to reach): such loops are run time-synchronized when measured.
  bool moving_target = false;
  for (std::size_t k = 0; k < axes; ++k) {
    const State& target = loop.problem.axis[k].problem.target;
    moving_target = moving_target || target.v != 0.0 || target.a != 0.0;
  }
  if (feedback == Feedback::Measured && loop.sync == Synchronization::None && axes > 1 &&
      moving_target) {
    loop.sync = Synchronization::Time;
  }
  return loop;
}

LoopOutcome run_loop(const Loop& loop, bool trace) {
  LoopOutcome out;
  const std::size_t n = loop.problem.axes;
  auto input = std::make_unique<InputParameter<kDynamicDOFs>>(n);
  auto output = std::make_unique<OutputParameter<kDynamicDOFs>>();
  input->synchronization = loop.sync;
  bool any_degenerated = false;
  for (std::size_t k = 0; k < n; ++k) {
    const AxisCase& c = loop.problem.axis[k];
    input->current[k] = c.problem.start;
    input->target[k] = c.problem.target;
    input->limits[k] = c.problem.limits;
    input->interface[k] = c.problem.interface;
    any_degenerated = any_degenerated || c.degenerated;
  }
  // The cycle time, from the first plan's duration.
  auto first_storage = std::make_unique<Trajectory<kDynamicDOFs>>();
  const Trajectory<kDynamicDOFs>& first = *first_storage;
  const Result r0 =
      std::make_unique<Generator<kDynamicDOFs>>(1.0)->calculate(*input, *first_storage);
  auto fail = [&](const std::string& what, std::size_t cycle) {
    out.passed = false;
    std::snprintf(buffer, sizeof buffer, "cycle %zu (%s, %zu axes, cycle %.17g s): ", cycle,
                  mode_name(loop.sync), n, loop.cycle);
    out.failure = buffer + what;
    SyncProblem now = loop.problem;
    for (std::size_t k = 0; k < n; ++k) {
      now.axis[k].problem.start = input->current[k];
      now.axis[k].problem.target = input->target[k];
    }
    out.reproducer = sync_property::problem_csv(now, loop.sync);
    return out;
  };
  if (is_error(r0)) return fail(std::string("first plan: ") + result_name(r0), 0);
  out.first_duration = first.duration();
  const double cycle = out.first_duration > 0.0 ? loop.cycle * out.first_duration : 1e-3;
  auto generator_storage = std::make_unique<Generator<kDynamicDOFs>>(cycle);
  Generator<kDynamicDOFs>& generator = *generator_storage;
  out.expected_cycles =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(out.first_duration / cycle)));
  // (Measured: a state moved by a few ulps is another problem, whose remainder can differ by
  // far more than their ratio near the end: two ulps of a position of 35 m, 1.9e-10 m before a
  // target at rest reached by a final ramp at jmax = 580, add 9.9e-6 s, as the exact reference
  // confirms. The loop has to finish within a cycle of the first plan's prediction, or of the
  // prediction a reading moved: see below.)
  out.bellman_checked =
      loop.feedback == Feedback::Follow ||
      (loop.feedback == Feedback::Replan && (loop.sync == Synchronization::None || n == 1));
  const std::size_t arrival_slack = loop.feedback == Feedback::Measured ? 1 : 0;

  std::size_t expected_finish = out.expected_cycles;  // moved only by a reading (below)
  std::size_t max_cycles = out.expected_cycles + 2;
  const bool replan = loop.feedback == Feedback::Replan;
  const bool measured = loop.feedback == Feedback::Measured;
  Rng noise(loop.noise_seed);
  // A component read back within kMeasuredUlps of its commanded value.
  const auto read_back = [&noise](double x) {
    const int ulps = static_cast<int>(noise.integer(-kMeasuredUlps, kMeasuredUlps));
    const double toward = ulps < 0 ? -INFINITY : INFINITY;
    for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, toward);
    return x;
  };
  double previous = out.first_duration;  // the remaining duration planned last cycle
  std::vector<State> commanded(n);       // measured: the state commanded, before the reading
  // The cycle in which a plan made in `cycle_index` with `remaining` left finishes.
  const auto finish_cycle = [cycle](std::size_t cycle_index, double remaining) {
    const double cycles = std::max(1.0, std::ceil(remaining / cycle));
    return cycle_index - 1 + static_cast<std::size_t>(cycles);
  };
  bool finished = false;
  std::size_t hold = 0;
  const sync_property::SyncProblem& problem = loop.problem;
  bool resting_targets = true;  // an axis that meets its target stays there
  for (std::size_t k = 0; k < n; ++k) {
    const State& target = problem.axis[k].problem.target;
    const bool position = problem.axis[k].problem.interface == Interface::Position;
    resting_targets = resting_targets && target.a == 0.0 && (!position || target.v == 0.0);
  }
  for (std::size_t cycle_index = 1; cycle_index <= max_cycles + kHoldCycles; ++cycle_index) {
    Result r;
    if (replan) {
      // Memoryless: plan from the fed-back state every cycle.
      r = generator.calculate(*input, output->trajectory);
      if (!is_error(r)) {
        output->trajectory.at_time(cycle, output->new_state);
        output->new_calculation = true;
        output->time = cycle;
        r = output->trajectory.duration() <= cycle ? Result::Finished : Result::Working;
      }
    } else {
      r = generator.update(*input, *output);
    }
    const char* what = replan ? "calculate" : "update";
    if (is_error(r)) return fail(std::string(what) + " returned " + result_name(r), cycle_index);
    const Trajectory<kDynamicDOFs>& t = output->trajectory;
    const double remaining = t.duration() - (output->time - cycle);
    if (trace) {
      std::printf("cycle %zu: %s T=%.17g remaining %.17g%s", cycle_index, result_name(r),
                  t.duration(), remaining, output->new_calculation ? " (planned)" : "");
      for (std::size_t k = 0; k < n; ++k) {
        const Profile& p = t.profile(k);
        std::printf(" | %.17g,%.17g,%.17g %s/%s/%s brake %.3g", input->current[k].p,
                    input->current[k].v, input->current[k].a, control_signs_name(p.signs),
                    reached_limits_name(p.limits), direction_name(p.direction), p.brake_duration());
      }
      std::printf("\n");
    }
    if (output->new_calculation) {
      if (loop.feedback == Feedback::Follow && cycle_index > 1)
        return fail("the fed-back state was planned anew", cycle_index);
      for (std::size_t k = 0; k < n; ++k) {
        const std::string v =
            verify(problem.axis[k], input->current[k], t.profile(k), any_degenerated);
        if (!v.empty()) return fail("axis " + std::to_string(k) + ": " + v, cycle_index);
      }
    }
    if (!finished) {
      // Bellman: the plan ends when the previous one did.
      const double expected = cycle_index == 1 ? out.first_duration : previous - cycle;
      const double deviation = std::abs(remaining - expected) / std::max(out.first_duration, cycle);
      out.worst_bellman = std::max(out.worst_bellman, deviation);
      // Measured: a plan that moves the finish by more than a cycle is the reading's doing only
      // where the state commanded, planned from as it was, finishes as predicted (Bellman at the
      // commanded state; otherwise the generator is at fault). The prediction is then the new
      // plan's: the loop must keep to that.
      const std::size_t predicted = finish_cycle(cycle_index, remaining);
      const auto off = [&](std::size_t c) {
        return std::max(c, expected_finish) - std::min(c, expected_finish) > arrival_slack;
      };
      if (measured && cycle_index > 1 && output->new_calculation && off(predicted)) {
        auto as_commanded = std::make_unique<InputParameter<kDynamicDOFs>>(*input);
        for (std::size_t k = 0; k < n; ++k) as_commanded->current[k] = commanded[k];
        auto plan = std::make_unique<Trajectory<kDynamicDOFs>>();
        const Result rc =
            std::make_unique<Generator<kDynamicDOFs>>(cycle)->calculate(*as_commanded, *plan);
        if (is_error(rc)) {
          return fail(std::string("from the state commanded: ") + result_name(rc), cycle_index);
        }
        const std::size_t from_commanded = finish_cycle(cycle_index, plan->duration());
        if (off(from_commanded)) {
          std::snprintf(buffer, sizeof buffer,
                        "planned from the state commanded, finishes in cycle %zu; predicted %zu",
                        from_commanded, expected_finish);
          return fail(buffer, cycle_index);
        }
        ++out.reading_jumps;
        expected_finish = predicted;
        max_cycles = std::max(max_cycles, expected_finish + 2);
      }
      if (out.bellman_checked && deviation > kBellman) {
        std::snprintf(buffer, sizeof buffer, "Bellman: %.17g s remain, expected %.17g s", remaining,
                      expected);
        return fail(buffer, cycle_index);
      }
      previous = remaining;
      if (r == Result::Finished) {
        finished = true;
        out.cycles = cycle_index;
        const bool on_time = cycle_index + arrival_slack >= expected_finish &&
                             cycle_index <= expected_finish + arrival_slack;
        if ((out.bellman_checked || measured) && !on_time) {
          std::snprintf(buffer, sizeof buffer, "finished in cycle %zu, predicted %zu", cycle_index,
                        expected_finish);
          return fail(buffer, cycle_index);
        }
        // Memoryless replanning from past a moving target has to come back to it: only
        // targets that stay where they were met are held that way.
        if ((replan || measured) && !resting_targets) break;
      } else if (cycle_index >= max_cycles) {
        std::snprintf(buffer, sizeof buffer, "not finished after %zu cycles (predicted %zu)",
                      cycle_index, expected_finish);
        return fail(buffer, cycle_index);
      }
    } else {
      // Held: the target stays; an axis that met it moving moves on with its motion.
      if (r != Result::Finished) return fail("left the target while it was held", cycle_index);
      if (++hold == kHoldCycles) break;
    }
    for (std::size_t k = 0; k < n; ++k) {
      input->current[k] = output->new_state[k];
      commanded[k] = output->new_state[k];
      if (!measured) continue;
      input->current[k].p = read_back(input->current[k].p);
      input->current[k].v = read_back(input->current[k].v);
    }
  }
  return out;
}

}  // namespace otgen::testing::closed_loop
