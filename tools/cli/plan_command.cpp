#include "plan_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "args.hpp"
#include "atomic_file.hpp"
#include "cli_error.hpp"
#include "gnuplot.hpp"
#include "number_format.hpp"
#include "otgen/axis.hpp"
#include "otgen/otgen.hpp"
#include "otgen/waypoints.hpp"
#include "profile_samples.hpp"
#include "sync_text.hpp"

namespace otgen::cli {

namespace {

std::string usage() {
  return fmt::format(
      "usage: otgen plan --start P,V,A --target P,V,A --limits VMAX,VMIN,AMAX,AMIN,JMAX\n"
      "                  [--interface position|velocity] [--samples FILE.csv] [--plot FILE.svg]\n"
      "       otgen plan (--start P,V,A --target P,V,A [--limits ...] [--interface I])...\n"
      "                  [--sync time|phase|straight_line|none] [--samples ...] [--plot ...]\n"
      "\n"
      "Plans the time-optimal single-axis profile and prints its case (control signs,\n"
      "reached limits, direction), the 7 phase durations and jerks, and the duration T.\n"
      "A degenerated start (outside the limits, or with an acceleration that carries the\n"
      "velocity over a limit) is first brought back inside by a brake pre-trajectory: then\n"
      "the lines 'brake' (its two durations) and 'brake_j' (their jerks) come first; T\n"
      "includes the brake.\n"
      "Several axes (at most {}): --start and --target once per axis, axis k (from 0) being\n"
      "the k-th occurrence; --limits and --interface once per axis or once for all axes.\n"
      "Prints 'axes' (their number), 'sync' (the synchronization applied, with the reason of\n"
      "a fallback to time synchronization, as in otgen batch's sync_applied column) and the\n"
      "common duration 'T', then each axis' lines prefixed with '[k] ', the first 'min_T'\n"
      "(the axis' own minimum duration).\n"
      "  --interface I       position (default): reach the target P,V,A; velocity: reach\n"
      "                      the target V,A only (the target P is ignored, the position free)\n"
      "  --sync S            several axes: time (default: all axes end together), phase\n"
      "                      (a straight line when Kroeger's conditions hold), straight_line\n"
      "                      or none (each axis on its own)\n"
      "  --target-motion M   fixed (default) or moving, once per axis or once for all: a\n"
      "                      moving target's P,V,A is its state now, and it moves on with\n"
      "                      constant acceleration A; the axes meet it at the earliest time\n"
      "  --target P,V,A      nan as V or A: that component is free (not constrained)\n"
      "  --waypoint P,V,A    a waypoint to pass before the target, once per axis (axis k of\n"
      "                      waypoint i is occurrence i * axes + k); repeat for more\n"
      "  --waypoint-motion M fixed (default) or moving, once per --waypoint or once for all\n"
      "                      (a moving waypoint's state is given at the start)\n"
      "                      With waypoints, 'legs' gives their number + 1 and each leg's\n"
      "                      lines are prefixed '[i.k] ' (leg i, axis k), 'begin' first.\n"
      "  --samples FILE.csv  write t,p,v,a,j at 1000 evenly spaced times (several axes:\n"
      "                      t,p_0,v_0,a_0,j_0,p_1,...)\n"
      "  --plot FILE.svg     plot p, v, a, j with gnuplot (gnuplot-nox), one curve per axis\n",
      kMaxSynchronizedAxes);
}

constexpr std::array<OptionSpec, 10> kOptions = {{
    {"target-motion", "--target-motion", "", true, true},
    {"waypoint", "--waypoint", "", true, true},
    {"waypoint-motion", "--waypoint-motion", "", true, true},
    {"start", "--start", "", true, true},
    {"target", "--target", "", true, true},
    {"limits", "--limits", "", true, true},
    {"interface", "--interface", "", true, true},
    {"sync", "--sync", "", true},
    {"samples", "--samples", "", true},
    {"plot", "--plot", "", true},
}};

Interface parse_interface(const std::optional<std::string>& word) {
  if (!word || *word == "position") return Interface::Position;
  if (*word == "velocity") return Interface::Velocity;
  throw CliError(fmt::format("otgen plan: option '--interface': unknown word '{}' (expected "
                             "position or velocity)",
                             *word),
                 kExitUsage);
}

Synchronization parse_sync(const std::optional<std::string>& word) {
  if (!word || *word == "time") return Synchronization::Time;
  if (*word == "phase") return Synchronization::Phase;
  if (*word == "straight_line") return Synchronization::StraightLine;
  if (*word == "none") return Synchronization::None;
  throw CliError(fmt::format("otgen plan: option '--sync': unknown word '{}' (expected time, "
                             "phase, straight_line or none)",
                             *word),
                 kExitUsage);
}

// The values of a per-axis option: one per axis, or (`shared`) one for all axes or none
// (then `axes` empty values; a required option reports itself missing when parsed).
// Throws CliError on any other count.
std::vector<std::optional<std::string>> per_axis_values(const ParsedArgs& parsed,
                                                        std::string_view key, std::size_t axes,
                                                        bool shared) {
  const std::vector<std::string> given = parsed.values(key);
  if (given.size() == axes) return {given.begin(), given.end()};
  // Missing altogether (shared, or with one axis): reported by parse_numbers if required.
  if ((shared || axes == 1) && given.size() <= 1) {
    return std::vector<std::optional<std::string>>(
        axes, given.empty() ? std::nullopt : std::optional<std::string>(given[0]));
  }
  throw CliError(
      fmt::format("otgen plan: option '--{}' given {} time{} for {} ax{} (one per "
                  "--start): give it {}",
                  key, given.size(), given.size() == 1 ? "" : "s", axes, axes == 1 ? "is" : "es",
                  shared ? "once for all axes or once per axis" : "once per axis"),
      kExitUsage);
}

// Parses "x,y,z" into exactly names.size() numbers ("nan"/"inf" included: the solver's
// input check reports them). `option` names the option in messages ("'--start'").
template <std::size_t N>
std::array<double, N> parse_numbers(const std::optional<std::string>& text, std::string_view key,
                                    const std::array<std::string_view, N>& names,
                                    const std::string& option) {
  if (!text) fail_missing_option("plan", fmt::format("--{} {}", key, fmt::join(names, ",")));
  std::array<double, N> values{};
  std::string_view rest = *text;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t comma = rest.find(',');
    const std::string_view word = rest.substr(0, comma);
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), values[i]);
    if (word.empty() || end != word.data() + word.size() || error != std::errc()) {
      throw CliError(fmt::format("otgen plan: option {}: field '{}': not a number: '{}'", option,
                                 names[i], word),
                     kExitUsage);
    }
    const bool last = i + 1 == N;
    if (last != (comma == std::string_view::npos)) {
      throw CliError(fmt::format("otgen plan: option {}: expected {} comma-separated numbers "
                                 "{}, got '{}'",
                                 option, N, fmt::join(names, ","), *text),
                     kExitUsage);
    }
    if (!last) rest = rest.substr(comma + 1);
  }
  return values;
}

// The axes of the command line, in order. Throws CliError for a bad or missing option.
std::vector<AxisProblem> parse_axes(const ParsedArgs& parsed) {
  const std::size_t axes = std::max<std::size_t>(parsed.values("start").size(), 1);
  if (axes > kMaxSynchronizedAxes) {
    throw CliError(fmt::format("otgen plan: {} axes (--start given {} times): at most {}", axes,
                               axes, kMaxSynchronizedAxes),
                   kExitUsage);
  }
  const auto starts = per_axis_values(parsed, "start", axes, false);
  const auto targets = per_axis_values(parsed, "target", axes, false);
  const auto limits = per_axis_values(parsed, "limits", axes, true);
  const auto interfaces = per_axis_values(parsed, "interface", axes, true);
  // A single axis' messages stay as they were; an option given per axis names the axis.
  const auto option = [&](std::string_view key, std::size_t k) {
    return axes > 1 && parsed.values(key).size() == axes ? fmt::format("'--{}' (axis {})", key, k)
                                                         : fmt::format("'--{}'", key);
  };
  std::vector<AxisProblem> problems(axes);
  for (std::size_t k = 0; k < axes; ++k) {
    const auto s = parse_numbers<3>(starts[k], "start", {"p", "v", "a"}, option("start", k));
    const auto t = parse_numbers<3>(targets[k], "target", {"p", "v", "a"}, option("target", k));
    const auto l = parse_numbers<5>(limits[k], "limits", {"vmax", "vmin", "amax", "amin", "jmax"},
                                    option("limits", k));
    problems[k].start = {s[0], s[1], s[2]};
    problems[k].target = {t[0], t[1], t[2]};
    // nan as V or A: that component is free (not constrained).
    problems[k].free = {std::isnan(t[1]), std::isnan(t[2])};
    problems[k].limits = {l[0], l[1], l[2], l[3], l[4]};
    problems[k].interface = parse_interface(interfaces[k]);
  }
  return problems;
}

// The single-axis lines; with several axes each line starts with `prefix` ("[k] ").
void print_profile(std::ostream& out, const Profile& profile, std::optional<std::size_t> valid,
                   Interface interface, std::string_view prefix = "") {
  if (interface == Interface::Velocity) fmt::print(out, "{}interface  velocity\n", prefix);
  if (profile.brake_duration() > 0.0) {
    fmt::print(out, "{}brake      {}\n", prefix, join_doubles(profile.brake_t, " "));
    fmt::print(out, "{}brake_j    {}\n", prefix, join_doubles(profile.brake_j, " "));
  }
  fmt::print(out, "{}signs      {}\n", prefix, control_signs_name(profile.signs));
  fmt::print(out, "{}limits     {}\n", prefix, reached_limits_name(profile.limits));
  fmt::print(out, "{}direction  {}\n", prefix, direction_name(profile.direction));
  fmt::print(out, "{}t1..t7     {}\n", prefix, join_doubles(profile.t, " "));
  fmt::print(out, "{}j1..j7     {}\n", prefix, join_doubles(profile.j, " "));
  fmt::print(out, "{}T          {}\n", prefix, format_double(profile.duration));
  const State end = profile.final_state();
  fmt::print(out, "{}final      p {} v {} a {}\n", prefix, format_double(end.p),
             format_double(end.v), format_double(end.a));
  // (Of the axis' own time-optimal problem: not printed for a moving target.)
  if (valid) fmt::print(out, "{}valid      {} profile{}\n", prefix, *valid, *valid == 1 ? "" : "s");
}

inline constexpr std::size_t kMaxPlanLegs = 16;
using PlanChain = WaypointTrajectory<kDynamicDOFs, kMaxPlanLegs>;

// What a plan yields: one profile per axis (the first leg's, with waypoints: then `chain`
// holds them all) and the data of the printout and plot.
struct Plan {
  std::vector<Profile> profiles;
  std::shared_ptr<const PlanChain> chain;
  double duration = 0.0;
  std::string title;
};

// One axis: the solver on its own, output as it always was. Returns nullopt (after the
// message on `err`) when the problem has no profile.
std::optional<Plan> plan_one_axis(const AxisProblem& problem, std::ostream& out,
                                  std::ostream& err) {
  const char* message = nullptr;
  if (const Result check = validate_axis_problem(problem, &message); is_error(check)) {
    fmt::print(err, "otgen plan: {}: {}\n", result_name(check), message ? message : "");
    return std::nullopt;
  }
  auto solution = std::make_unique<AxisSolution>();
  if (const Result r = solve_axis(problem, *solution); is_error(r)) {
    fmt::print(err, "otgen plan: no profile: {}\n", result_name(r));
    return std::nullopt;
  }
  const Profile& profile = solution->optimal;
  print_profile(out, profile, solution->valid_count, problem.interface);
  Plan plan;
  plan.profiles = {profile};
  plan.duration = profile.duration;
  // What was asked and what came out, in words first; the case names for who knows them.
  plan.title = fmt::format(
      "Time-optimal {} from p = {:.6g} to {}, T = {:.6g} s{} (case {} {} {})",
      problem.interface == Interface::Velocity ? "velocity change" : "move", problem.start.p,
      problem.interface == Interface::Velocity ? fmt::format("v = {:.6g}", problem.target.v)
                                               : fmt::format("p = {:.6g}", problem.target.p),
      profile.duration, profile.brake_duration() > 0.0 ? " after braking into the limits" : "",
      control_signs_name(profile.signs), reached_limits_name(profile.limits),
      direction_name(profile.direction));
  return plan;
}

// Several axes through Generator<kDynamicDOFs>. Each axis is first checked and solved on
// its own (its message names the axis; its 'valid' line counts its own time-optimal
// profiles). Returns nullopt (after the message on `err`) when there is no trajectory.
// A moving target's axis is not solved on its own (its target is where the target will be).
std::optional<Plan> plan_axes(const std::vector<AxisProblem>& problems,
                              const std::vector<TargetMotion>& motions, Synchronization sync,
                              std::ostream& out, std::ostream& err) {
  const std::size_t axes = problems.size();
  std::vector<std::optional<std::size_t>> valid_counts(axes);
  auto solution = std::make_unique<AxisSolution>();
  for (std::size_t k = 0; k < axes; ++k) {
    if (motions[k] == TargetMotion::Moving || problems[k].free.any()) continue;
    const char* message = nullptr;
    if (const Result check = validate_axis_problem(problems[k], &message); is_error(check)) {
      fmt::print(err, "otgen plan: axis {}: {}: {}\n", k, result_name(check),
                 message ? message : "");
      return std::nullopt;
    }
    if (const Result r = solve_axis(problems[k], *solution); is_error(r)) {
      fmt::print(err, "otgen plan: axis {}: no profile: {}\n", k, result_name(r));
      return std::nullopt;
    }
    valid_counts[k] = solution->valid_count;
  }

  InputParameter<kDynamicDOFs> input(axes);
  for (std::size_t k = 0; k < axes; ++k) {
    input.current[k] = problems[k].start;
    input.target[k] = problems[k].target;
    input.limits[k] = problems[k].limits;
    input.interface[k] = problems[k].interface;
    input.target_motion[k] = motions[k];
    input.free[k] = problems[k].free;
  }
  input.synchronization = sync;
  // Large (a solution per possible axis): on the heap. The cycle time is not used here.
  auto generator = std::make_unique<Generator<kDynamicDOFs>>(0.001);
  auto trajectory = std::make_unique<Trajectory<kDynamicDOFs>>();
  if (const Result r = generator->calculate(input, *trajectory); is_error(r)) {
    fmt::print(err, "otgen plan: no trajectory: {}\n", result_name(r));
    return std::nullopt;
  }
  const std::string sync_text =
      sync_applied_text(trajectory->synchronization_applied(), trajectory->phase_fallback());
  fmt::print(out, "axes       {}\n", axes);
  fmt::print(out, "sync       {}\n", sync_text);
  fmt::print(out, "T          {}\n", format_double(trajectory->duration()));
  Plan plan;
  for (std::size_t k = 0; k < axes; ++k) {
    const std::string prefix = fmt::format("[{}] ", k);
    fmt::print(out, "{}min_T      {}\n", prefix,
               format_double(trajectory->independent_min_durations()[k]));
    print_profile(out, trajectory->profile(k), valid_counts[k], problems[k].interface, prefix);
    plan.profiles.push_back(trajectory->profile(k));
  }
  plan.duration = trajectory->duration();
  plan.title =
      fmt::format("{} axes, {} synchronization, T = {:.6g} s", axes, sync_text, plan.duration);
  return plan;
}

// Through waypoints (calculate_waypoints): every leg's axes with their begin and profile.
std::optional<Plan> plan_waypoints(const std::vector<AxisProblem>& problems,
                                   const std::vector<TargetMotion>& motions,
                                   const std::vector<Waypoint<kDynamicDOFs>>& waypoints,
                                   Synchronization sync, std::ostream& out, std::ostream& err) {
  const std::size_t axes = problems.size();
  if (waypoints.size() + 1 > kMaxPlanLegs) {
    throw CliError(
        fmt::format("otgen plan: {} waypoints: at most {}", waypoints.size(), kMaxPlanLegs - 1),
        kExitUsage);
  }
  auto input = std::make_unique<InputParameter<kDynamicDOFs>>(axes);
  for (std::size_t k = 0; k < axes; ++k) {
    input->current[k] = problems[k].start;
    input->target[k] = problems[k].target;
    input->limits[k] = problems[k].limits;
    input->interface[k] = problems[k].interface;
    input->target_motion[k] = motions[k];
    input->free[k] = problems[k].free;
  }
  input->synchronization = sync;
  auto generator = std::make_unique<Generator<kDynamicDOFs>>(0.001);
  auto chain = std::make_shared<PlanChain>();
  auto scratch = std::make_unique<InputParameter<kDynamicDOFs>>();
  auto leg = std::make_unique<Trajectory<kDynamicDOFs>>();
  if (const Result r = calculate_waypoints(*generator, *input, waypoints, *chain, *scratch, *leg);
      is_error(r)) {
    fmt::print(err, "otgen plan: no trajectory through the waypoints: {}\n", result_name(r));
    return std::nullopt;
  }
  fmt::print(out, "axes       {}\n", axes);
  fmt::print(out, "legs       {}\n", chain->leg_count());
  fmt::print(out, "T          {}\n", format_double(chain->duration()));
  for (std::size_t i = 0; i < chain->leg_count(); ++i) {
    for (std::size_t k = 0; k < axes; ++k) {
      const std::string prefix = fmt::format("[{}.{}] ", i, k);
      fmt::print(out, "{}begin      {}\n", prefix, format_double(chain->leg_begin(i, k)));
      print_profile(out, chain->profile(i, k), std::nullopt, problems[k].interface, prefix);
    }
  }
  Plan plan;
  for (std::size_t k = 0; k < axes; ++k) plan.profiles.push_back(chain->profile(0, k));
  plan.duration = chain->duration();
  plan.chain = chain;
  plan.title =
      fmt::format("{} ax{} through {} waypoint{}, T = {:.6g} s", axes, axes == 1 ? "is" : "es",
                  waypoints.size(), waypoints.size() == 1 ? "" : "s", plan.duration);
  return plan;
}

TargetMotion parse_motion(const std::optional<std::string>& word, std::string_view option) {
  if (!word || *word == "fixed") return TargetMotion::Fixed;
  if (*word == "moving") return TargetMotion::Moving;
  throw CliError(fmt::format("otgen plan: option '--{}': unknown word '{}' (expected fixed or "
                             "moving)",
                             option, *word),
                 kExitUsage);
}

// The waypoints of the command line: --waypoint given a multiple of the axis count times,
// --waypoint-motion once per waypoint or once for all.
std::vector<Waypoint<kDynamicDOFs>> parse_waypoints(const ParsedArgs& parsed, std::size_t axes) {
  const std::vector<std::string> given = parsed.values("waypoint");
  if (given.size() % axes != 0) {
    throw CliError(fmt::format("otgen plan: option '--waypoint' given {} times for {} ax{}: "
                               "give it once per axis for each waypoint",
                               given.size(), axes, axes == 1 ? "is" : "es"),
                   kExitUsage);
  }
  std::vector<Waypoint<kDynamicDOFs>> waypoints(given.size() / axes);
  const auto motions = per_axis_values(parsed, "waypoint-motion", waypoints.size(), true);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    for (std::size_t k = 0; k < axes; ++k) {
      const std::string option = fmt::format("'--waypoint' ({} of waypoint {})", k, i);
      const auto w = parse_numbers<3>(given[i * axes + k], "waypoint", {"p", "v", "a"}, option);
      waypoints[i].state[k] = {w[0], w[1], w[2]};
      waypoints[i].free[k] = {std::isnan(w[1]), std::isnan(w[2])};
      waypoints[i].motion[k] = parse_motion(motions[i], "waypoint-motion");
    }
  }
  return waypoints;
}

}  // namespace

int run_plan(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  const ParsedArgs parsed = parse_args("plan", args, kOptions);
  if (parsed.has("help")) {
    out << usage();
    return kExitOk;
  }
  if (!parsed.positional.empty()) {
    throw CliError(fmt::format("otgen plan: unexpected argument '{}' (see 'otgen plan --help')",
                               parsed.positional[0]),
                   kExitUsage);
  }
  const std::vector<AxisProblem> problems = parse_axes(parsed);
  // Checked with one axis too (where every synchronization holds trivially).
  const Synchronization sync = parse_sync(parsed.value("sync"));
  const std::optional<std::string> samples_path = parsed.value("samples");
  const std::optional<std::string> plot_path = parsed.value("plot");
  if (samples_path && plot_path && same_file(*samples_path, *plot_path)) {
    throw CliError("otgen plan: --samples and --plot name the same file", kExitUsage);
  }
  // Fail before solving if an output cannot be written or the plot cannot be made at all.
  if (samples_path) check_output_directory(*samples_path);
  if (plot_path) check_output_directory(*plot_path);
  if (plot_path && !find_gnuplot()) {
    throw CliError(fmt::format("{}: cannot plot: gnuplot not found in PATH (install gnuplot-nox)",
                               *plot_path));
  }

  std::vector<TargetMotion> motions;
  for (const auto& word : per_axis_values(parsed, "target-motion", problems.size(), true)) {
    motions.push_back(parse_motion(word, "target-motion"));
  }
  const std::vector<Waypoint<kDynamicDOFs>> waypoints = parse_waypoints(parsed, problems.size());
  const bool moving =
      std::find(motions.begin(), motions.end(), TargetMotion::Moving) != motions.end();
  // One axis to a fixed target: the solver on its own; anything else through Generator.
  const bool free = std::any_of(problems.begin(), problems.end(),
                                [](const AxisProblem& a) { return a.free.any(); });
  const bool several = problems.size() > 1 || moving || free || !waypoints.empty();
  const std::optional<Plan> plan =
      !waypoints.empty() ? plan_waypoints(problems, motions, waypoints, sync, out, err)
      : several          ? plan_axes(problems, motions, sync, out, err)
                         : plan_one_axis(problems[0], out, err);
  if (!plan) return kExitFailure;

  // Both outputs are staged first and committed together: a failure leaves neither.
  std::optional<AtomicFile> samples;
  std::optional<AtomicFile> plot;
  if (plot_path) plot.emplace(*plot_path);
  if (samples_path || plot_path) {
    // Without --samples the plot still needs the data: a temporary file next to the plot.
    samples.emplace(samples_path ? std::filesystem::path(*samples_path)
                                 : std::filesystem::path(*plot_path).concat(".samples.csv"));
    if (plan->chain) {
      const PlanChain& chain = *plan->chain;
      write_samples(
          samples->stream(), problems.size(), plan->duration,
          [&](std::size_t k, double t, double* jerk) { return chain.at_time(k, t, jerk); });
    } else if (several) {
      write_samples(samples->stream(), plan->profiles, plan->duration);
    } else {
      write_samples(samples->stream(), plan->profiles[0]);
    }
    samples->close_stream();
  }
  if (plot) {
    PlotLabels labels{plan->title, {}, {}};
    for (const AxisProblem& axis : problems) {
      labels.limits.push_back(axis.limits);
      labels.velocity_limited.push_back(axis.interface == Interface::Position);
    }
    plot_samples_svg(samples->temp_path(), *plot, labels);
  }
  std::vector<AtomicFile*> outputs;
  if (samples_path) outputs.push_back(&*samples);
  if (plot) outputs.push_back(&*plot);
  commit_together(outputs);
  return kExitOk;
}

}  // namespace otgen::cli
