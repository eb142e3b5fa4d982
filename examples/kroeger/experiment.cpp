#include "experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace kroeger {

namespace {

double planned_max_jerk_ratio(const otgen::Trajectory<kAxes>& trajectory) {
  double ratio = 0.0;
  for (std::size_t k = 0; k < kAxes; ++k) {
    if (!setup().enabled[k]) continue;
    const otgen::Profile& profile = trajectory.profile(k);
    const double jmax = setup().limits[k].jmax;
    for (std::size_t i = 0; i < otgen::kPhases; ++i) {
      if (profile.t[i] > 0.0) ratio = std::max(ratio, std::abs(profile.j[i]) / jmax);
    }
    for (std::size_t i = 0; i < otgen::kBrakePhases; ++i) {
      if (profile.brake_t[i] > 0.0) ratio = std::max(ratio, std::abs(profile.brake_j[i]) / jmax);
    }
  }
  return ratio;
}

Setup make_setup() {
  Setup s;
  // Sec. V: from P_0 to P_0^trgt, mm and roll-pitch-yaw angles in degrees.
  s.start = {-600.0, -400.0, 58.0, 0.0, -80.0, 0.0};
  s.target = {-400.0, 300.0, 58.0, -20.0, -50.0, -40.0};
  // Sensor event 1 sets the target position "(P_0^trgt - P_0) / 2". Read literally that is
  // the point (100, 350, 0, -10, 15, -20), off the line P_0 -> P_0^trgt, and the paper's
  // phase-synchronized path could not stay straight through the switch (Condition 1 would
  // fail). The midpoint P_0 + (P_0^trgt - P_0) / 2 keeps it straight, as Fig. 7 shows.
  for (std::size_t k = 0; k < kAxes; ++k) s.midpoint[k] = (s.start[k] + s.target[k]) / 2;
  // The paper gives no limits. Translational (mm, mm/s, mm/s^2, mm/s^3) and rotational
  // (deg, deg/s, ...) limits with the same v : a : j ratios, so that y, the longest move
  // relative to its limits, is the reference axis and the scaled limits of the other axes
  // stay inside their own (Condition 2).
  const otgen::Limits translation{100.0, -100.0, 100.0, -100.0, 250.0};
  const otgen::Limits rotation{20.0, -20.0, 20.0, -20.0, 50.0};
  s.limits = {translation, translation, translation, rotation, rotation, rotation};
  s.enabled = {true, true, false, true, true, true};
  return s;
}

std::size_t reference_axis(const otgen::Trajectory<kAxes>& trajectory) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < kAxes; ++k) {
    if (!setup().enabled[k]) continue;
    if (!setup().enabled[best] ||
        trajectory.independent_min_durations()[k] > trajectory.independent_min_durations()[best]) {
      best = k;
    }
  }
  return best;
}

}  // namespace

const Setup& setup() {
  static const Setup s = make_setup();
  return s;
}

std::string sync_description(otgen::Synchronization sync, otgen::PhaseFallback fallback) {
  std::string text = otgen::synchronization_name(sync);
  if (fallback != otgen::PhaseFallback::None) {
    text += fmt::format(" ({})", otgen::phase_fallback_name(fallback));
  }
  return text;
}

Run run_experiment(const RunSpec& spec) {
  const Setup& s = setup();
  Run run;
  run.spec = spec;

  otgen::Generator<kAxes> generator(kCycle);
  otgen::InputParameter<kAxes> input;
  input.limits = s.limits;
  input.enabled = s.enabled;
  input.synchronization = spec.synchronization;
  for (std::size_t k = 0; k < kAxes; ++k) {
    input.current[k] = {s.start[k], 0.0, 0.0};
    input.target[k] = {s.target[k], 0.0, 0.0};
  }
  otgen::OutputParameter<kAxes> output;

  const std::array<long, 2> event_cycles = {std::lround(spec.event_times[0] / kCycle),
                                            std::lround(spec.event_times[1] / kCycle)};
  std::size_t events_done = 0;
  run.segments.push_back({.trigger = "start", .target = input.target});
  bool segment_planned = false;
  // A reached target with non-zero velocity moves on: p(t) = p_reached + v (t - t_reached).
  bool target_moving = false;

  constexpr long kMaxCycles = 200000;  // 200 s: far beyond the experiment
  for (long i = 0;; ++i) {
    const double t = static_cast<double>(i) * kCycle;
    if (events_done < event_cycles.size() && i == event_cycles[events_done]) {
      // Sensor event: the target switches (the generator is memoryless: nothing else to do).
      run.segments.back().t_end = t;
      for (std::size_t k = 0; k < kAxes; ++k) {
        if (!s.enabled[k]) continue;
        input.target[k] = events_done == 0 ? otgen::State{s.midpoint[k], -input.current[k].v, 0.0}
                                           : otgen::State{s.target[k], 0.0, 0.0};
      }
      ++events_done;
      run.segments.push_back({.trigger = fmt::format("sensor event {}", events_done),
                              .t_begin = t,
                              .target = input.target});
      segment_planned = false;
      target_moving = false;
    }
    Segment& segment = run.segments.back();
    if (target_moving) {
      for (std::size_t k = 0; k < kAxes; ++k) {
        if (!s.enabled[k]) continue;
        input.target[k].p = segment.target[k].p + segment.target[k].v * (t - segment.t_reached);
      }
    }

    Row row;
    row.t = t;
    row.state = input.current;
    row.segment = run.segments.size() - 1;
    row.target_moving = target_moving;
    row.result = generator.update(input, output);
    if (otgen::is_error(row.result)) {
      run.error = fmt::format("t = {:.3f} s ({}): {}; the cycle's input (p, v, a):", t,
                              segment.trigger, otgen::result_name(row.result));
      for (std::size_t k = 0; k < kAxes; ++k) {
        if (!s.enabled[k]) continue;
        const otgen::State& c = input.current[k];
        const otgen::State& g = input.target[k];
        run.error += fmt::format(
            "\n      {:<5} current {:.17g}, {:.17g}, {:.17g}  target {:.17g}, "
            "{:.17g}, {:.17g}",
            kAxisNames[k], c.p, c.v, c.a, g.p, g.v, g.a);
      }
      run.rows.push_back(row);
      segment.t_end = t;
      return run;
    }
    row.planned = true;
    row.sync = output.trajectory.synchronization_applied();
    row.fallback = output.trajectory.phase_fallback();
    row.planned_max_jerk_ratio = planned_max_jerk_ratio(output.trajectory);
    row.planned_duration = output.trajectory.duration();
    for (std::size_t k = 0; k < kAxes; ++k) {
      row.jerk[k] = (output.new_state[k].a - input.current[k].a) / kCycle;
    }
    run.rows.push_back(row);

    if (!segment_planned) {
      segment.planned_duration = output.trajectory.duration();
      segment.reference_axis = reference_axis(output.trajectory);
      segment.sync = row.sync;
      segment.fallback = row.fallback;
      segment_planned = true;
    }
    if (!target_moving) {
      const double drift = t + row.planned_duration - (segment.t_begin + segment.planned_duration);
      segment.arrival_drift = std::max(segment.arrival_drift, std::abs(drift));
    }
    if (row.result == otgen::Result::Finished && !target_moving) {
      if (!segment.reached) {
        segment.reached = true;
        segment.t_reached = t + output.trajectory.duration();
      }
      if (events_done == event_cycles.size()) {
        // The final target: one more row with the state reached, and done.
        Row last;
        last.t = t + kCycle;
        last.state = output.new_state;
        last.segment = row.segment;
        last.result = otgen::Result::Finished;
        run.rows.push_back(last);
        segment.t_end = last.t;
        run.finished = true;
        return run;
      }
      bool has_velocity = false;
      for (std::size_t k = 0; k < kAxes; ++k) has_velocity |= segment.target[k].v != 0.0;
      target_moving = has_velocity;
    }
    input.current = output.new_state;
    if (i == kMaxCycles) {
      run.error = fmt::format("the final target is not reached within {} cycles", kMaxCycles);
      segment.t_end = t;
      return run;
    }
  }
}

}  // namespace kroeger
