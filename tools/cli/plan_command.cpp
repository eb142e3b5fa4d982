#include "plan_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <array>
#include <charconv>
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
#include "profile_samples.hpp"

namespace otgen::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: otgen plan --start P,V,A --target P,V,A --limits VMAX,VMIN,AMAX,AMIN,JMAX\n"
    "                  [--interface position|velocity] [--samples FILE.csv] [--plot FILE.svg]\n"
    "\n"
    "Plans the time-optimal single-axis profile and prints its case (control signs,\n"
    "reached limits, direction), the 7 phase durations and jerks, and the duration T.\n"
    "A degenerated start (outside the limits, or with an acceleration that carries the\n"
    "velocity over a limit) is first brought back inside by a brake pre-trajectory: then\n"
    "the lines 'brake' (its two durations) and 'brake_j' (their jerks) come first; T\n"
    "includes the brake.\n"
    "  --interface I       position (default): reach the target P,V,A; velocity: reach\n"
    "                      the target V,A only (the target P is ignored, the position free)\n"
    "  --samples FILE.csv  write t,p,v,a,j at 1000 evenly spaced times\n"
    "  --plot FILE.svg     plot p, v, a, j with gnuplot (gnuplot-nox)\n";

constexpr std::array<OptionSpec, 6> kOptions = {{
    {"start", "--start", "", true},
    {"target", "--target", "", true},
    {"limits", "--limits", "", true},
    {"interface", "--interface", "", true},
    {"samples", "--samples", "", true},
    {"plot", "--plot", "", true},
}};

Interface parse_interface(const ParsedArgs& parsed) {
  const std::optional<std::string> word = parsed.value("interface");
  if (!word || *word == "position") return Interface::Position;
  if (*word == "velocity") return Interface::Velocity;
  throw CliError(fmt::format("otgen plan: option '--interface': unknown word '{}' (expected "
                             "position or velocity)",
                             *word),
                 kExitUsage);
}

// Parses "x,y,z" into exactly names.size() numbers ("nan"/"inf" included: the solver's
// input check reports them).
template <std::size_t N>
std::array<double, N> parse_numbers(const ParsedArgs& parsed, std::string_view key,
                                    const std::array<std::string_view, N>& names) {
  const std::optional<std::string> text = parsed.value(key);
  const std::string option = fmt::format("--{}", key);
  if (!text) fail_missing_option("plan", fmt::format("{} {}", option, fmt::join(names, ",")));
  std::array<double, N> values{};
  std::string_view rest = *text;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t comma = rest.find(',');
    const std::string_view word = rest.substr(0, comma);
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), values[i]);
    if (word.empty() || end != word.data() + word.size() || error != std::errc()) {
      throw CliError(fmt::format("otgen plan: option '{}': field '{}': not a number: '{}'", option,
                                 names[i], word),
                     kExitUsage);
    }
    const bool last = i + 1 == N;
    if (last != (comma == std::string_view::npos)) {
      throw CliError(fmt::format("otgen plan: option '{}': expected {} comma-separated numbers "
                                 "{}, got '{}'",
                                 option, N, fmt::join(names, ","), *text),
                     kExitUsage);
    }
    if (!last) rest = rest.substr(comma + 1);
  }
  return values;
}

void print_profile(std::ostream& out, const Profile& profile, std::size_t valid_count,
                   Interface interface) {
  if (interface == Interface::Velocity) fmt::print(out, "interface  velocity\n");
  if (profile.brake_duration() > 0.0) {
    fmt::print(out, "brake      {}\n", join_doubles(profile.brake_t, " "));
    fmt::print(out, "brake_j    {}\n", join_doubles(profile.brake_j, " "));
  }
  fmt::print(out, "signs      {}\n", control_signs_name(profile.signs));
  fmt::print(out, "limits     {}\n", reached_limits_name(profile.limits));
  fmt::print(out, "direction  {}\n", direction_name(profile.direction));
  fmt::print(out, "t1..t7     {}\n", join_doubles(profile.t, " "));
  fmt::print(out, "j1..j7     {}\n", join_doubles(profile.j, " "));
  fmt::print(out, "T          {}\n", format_double(profile.duration));
  const State end = profile.final_state();
  fmt::print(out, "final      p {} v {} a {}\n", format_double(end.p), format_double(end.v),
             format_double(end.a));
  fmt::print(out, "valid      {} profile{}\n", valid_count, valid_count == 1 ? "" : "s");
}

}  // namespace

int run_plan(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  const ParsedArgs parsed = parse_args("plan", args, kOptions);
  if (parsed.has("help")) {
    out << kUsage;
    return kExitOk;
  }
  if (!parsed.positional.empty()) {
    throw CliError(fmt::format("otgen plan: unexpected argument '{}' (see 'otgen plan --help')",
                               parsed.positional[0]),
                   kExitUsage);
  }
  const auto start = parse_numbers<3>(parsed, "start", {"p", "v", "a"});
  const auto target = parse_numbers<3>(parsed, "target", {"p", "v", "a"});
  const auto limits = parse_numbers<5>(parsed, "limits", {"vmax", "vmin", "amax", "amin", "jmax"});
  const Interface interface = parse_interface(parsed);
  const std::optional<std::string> samples_path = parsed.value("samples");
  const std::optional<std::string> plot_path = parsed.value("plot");
  if (samples_path && plot_path &&
      std::filesystem::path(*samples_path) == std::filesystem::path(*plot_path)) {
    throw CliError("otgen plan: --samples and --plot name the same file", kExitUsage);
  }
  // Fail before solving if the plot cannot be made at all.
  if (plot_path && !find_gnuplot()) {
    throw CliError(fmt::format("{}: cannot plot: gnuplot not found in PATH (install gnuplot-nox)",
                               *plot_path));
  }

  AxisProblem problem;
  problem.start = {start[0], start[1], start[2]};
  problem.target = {target[0], target[1], target[2]};
  problem.limits = {limits[0], limits[1], limits[2], limits[3], limits[4]};
  problem.interface = interface;
  const char* message = nullptr;
  if (const Result check = validate_axis_problem(problem, &message); is_error(check)) {
    fmt::print(err, "otgen plan: {}: {}\n", result_name(check), message ? message : "");
    return kExitFailure;
  }
  auto solution = std::make_unique<AxisSolution>();
  if (const Result r = solve_axis(problem, *solution); is_error(r)) {
    fmt::print(err, "otgen plan: no profile: {}\n", result_name(r));
    return kExitFailure;
  }
  const Profile& profile = solution->optimal;
  print_profile(out, profile, solution->valid_count, interface);

  std::optional<AtomicFile> samples;
  if (samples_path || plot_path) {
    // Without --samples the plot still needs the data: a temporary file next to the plot.
    samples.emplace(samples_path ? std::filesystem::path(*samples_path)
                                 : std::filesystem::path(*plot_path).concat(".samples.csv"));
    write_samples(samples->stream(), profile);
    samples->close_stream();
  }
  if (plot_path) {
    const std::string title =
        fmt::format("{}{} {} {}{}, T = {:.6g} s",
                    interface == Interface::Velocity ? "velocity interface: " : "",
                    control_signs_name(profile.signs), reached_limits_name(profile.limits),
                    direction_name(profile.direction),
                    profile.brake_duration() > 0.0 ? " after a brake" : "", profile.duration);
    plot_samples_svg(samples->temp_path(), *plot_path, title);
  }
  if (samples_path) samples->commit();
  return kExitOk;
}

}  // namespace otgen::cli
