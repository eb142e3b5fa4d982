// Kröger's experiment (T. Kröger, "Online Trajectory Generation: Straight-Line
// Trajectories", IEEE T-RO 27(5), 2011, Sec. V; docs/method.md section 8): six axes
// (x, y, z, roll, pitch, yaw), z masked out, two sensor-triggered target switches, run in a
// 1 kHz loop through otgen::Generator<6>::update.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "otgen/otgen.hpp"

namespace kroeger {

constexpr std::size_t kAxes = 6;
constexpr std::size_t kZ = 2;  // the masked (force-controlled) axis
constexpr double kCycle = 0.001;
constexpr std::array<std::string_view, kAxes> kAxisNames = {"x", "y", "z", "roll", "pitch", "yaw"};
constexpr std::array<std::string_view, kAxes> kAxisUnits = {"mm", "mm", "mm", "deg", "deg", "deg"};
using Vector = std::array<double, kAxes>;
using States = std::array<otgen::State, kAxes>;

// The paper's numbers (and the limits it does not give; see experiment.cpp).
struct Setup {
  Vector start;     // P_0
  Vector target;    // P_0^trgt
  Vector midpoint;  // the target position of sensor event 1
  std::array<otgen::Limits, kAxes> limits;
  std::array<bool, kAxes> enabled;  // selection vector S: z masked
};
const Setup& setup();

// One synchronization mode of the experiment and its sensor-event times.
struct RunSpec {
  std::string name;  // "time", "phase": file names, plot titles
  otgen::Synchronization synchronization;
  std::array<double, 2> event_times;  // t of sensor events 1 and 2 [s]
};

// One control cycle: the state at t (the cycle's input) and what the generator did with it.
struct Row {
  double t = 0.0;
  States state{};
  Vector jerk{};  // mean jerk over [t, t + cycle]: (a(t + cycle) - a(t)) / cycle
  std::size_t segment = 0;
  otgen::Result result = otgen::Result::Working;
  bool planned = false;  // false for the final state's row and a failed cycle
  // The synchronization this cycle's trajectory got and, when phase synchronization was
  // asked for but not applied, why (Trajectory::synchronization_applied, phase_fallback).
  otgen::Synchronization sync = otgen::Synchronization::None;
  otgen::PhaseFallback fallback = otgen::PhaseFallback::None;
  bool target_moving = false;           // the segment's target was reached and moves on (see below)
  double planned_max_jerk_ratio = 0.0;  // max |j| / jmax over the planned profiles' phases
  double planned_duration = 0.0;        // of this cycle's trajectory (time to the target)
};

// The motion between two target switches.
struct Segment {
  std::string trigger = "";  // "start", "sensor event 1", "sensor event 2"
  double t_begin = 0.0;
  double t_end = 0.0;  // next switch or end of the run
  States target{};
  double planned_duration = 0.0;   // trajectory duration planned at t_begin
  std::size_t reference_axis = 0;  // the axis with the largest minimum duration at t_begin
  otgen::Synchronization sync = otgen::Synchronization::None;  // applied at t_begin
  otgen::PhaseFallback fallback = otgen::PhaseFallback::None;
  bool reached = false;  // the target state was reached within the segment
  double t_reached = 0.0;
  // Largest change of the predicted arrival t + planned duration over the segment's cycles
  // (before its target is reached): zero for a generator whose plans agree from cycle to
  // cycle, as the remainder of a time-optimal trajectory is again time-optimal.
  double arrival_drift = 0.0;
};

struct Run {
  RunSpec spec;
  std::vector<Row> rows;  // one per cycle, then the final state (t_end, result Finished)
  std::vector<Segment> segments;
  bool finished = false;  // reached the final target
  std::string error;      // the first failed cycle, empty if none
};

// Runs the experiment: 1 kHz cycles, each feeding output.new_state back as the current
// state; at the event times the target switches. A target with non-zero velocity that is
// reached before the next switch moves on with that velocity (the behaviour the Reflexxes
// library the paper used defaults to), so the generator keeps the motion going.
Run run_experiment(const RunSpec& spec);

// "time", "phase", ..., with the fallback reason when phase synchronization was asked for
// but not applied: "time (condition 1: collinearity)".
std::string sync_description(otgen::Synchronization sync, otgen::PhaseFallback fallback);

}  // namespace kroeger
