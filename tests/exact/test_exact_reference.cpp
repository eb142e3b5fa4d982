// otgen against its exact reference (exact_solver.hpp: the derive library's case equations on
// the exact rational inputs at 60 digits, every valid profile, the true minimum duration).
//
// - The root isolation of the reference on polynomials with known roots (close, rational,
//   repeated, at zero).
// - Random problems (random_axis_problems.hpp: 10^4 by default, 10^5 with
//   OTGEN_LONG_TESTS=1): otgen's profile is the fastest valid one, |T - T*| <= 1e-12 T*
//   (or faster within the positions' resolution, counted: see within_position_resolution), and
//   its exactly integrated final state is within kFinalStateUlps of the target. Why 1e-12:
//   otgen works in doubles on inputs normalized with rounding, so a duration carries
//   about kappa * 1e-16 of error, kappa the duration's condition number; 1e-12 (4500 ulps)
//   allows kappa up to 1e4, the runtime's own tolerance of a duration (tolerances.hpp,
//   fixed-duration profiles: 1e-12), while any other valid profile of the problem is
//   further away, unless it is the same profile on a case boundary. Every failure is printed
//   as a problem-file line (tests/data/README.md) for `otgen batch`.
// - The known reproducer rev12591 (otgen 20.66 s, a valid 4.9e-8 s profile).
// - The checked-in files tests/data/exact/NAME.exact.csv are current: a sample of rows (all
//   with OTGEN_LONG_TESTS=1) recomputed; and the reference is never slower than Ruckig's
//   durations in NAME.reference.csv (a longer exact minimum would be a profile it missed).
#include <cln/real.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "exact_accuracy.hpp"
#include "exact_csv.hpp"
#include "exact_problem.hpp"
#include "exact_reference_file.hpp"
#include "exact_solver.hpp"
#include "otgen/axis.hpp"
#include "problem_file.hpp"
#include "random_axis_problems.hpp"
#include "real_roots.hpp"
#include "reference_file.hpp"
#include "runtime_profile_check.hpp"
#include "verifier/verifier.hpp"

#ifndef OTGEN_TEST_DATA_DIR
#error "OTGEN_TEST_DATA_DIR must name tests/data (set by tests/exact/CMakeLists.txt)"
#endif

namespace otgen::exact {
namespace {

namespace fs = std::filesystem;

// otgen's duration against the exact minimum, relative (see the file comment).
constexpr double kDurationTolerance = 1e-12;
// otgen's final state against the target, in ulps of the quantity's magnitude along the
// motion (runtime_profile_check.hpp).
constexpr double kFinalStateUlps = 1e4;
constexpr std::uint64_t kSeed = 0x0e8ac7;
constexpr std::size_t kMaxPrinted = 20;

// How many failures to print: kMaxPrinted, or OTGEN_EXACT_PRINTED when set (all of a census).
std::size_t max_printed() {
  const char* e = std::getenv("OTGEN_EXACT_PRINTED");
  return e != nullptr ? std::strtoul(e, nullptr, 10) : kMaxPrinted;
}

bool long_tests() {
  const char* e = std::getenv("OTGEN_LONG_TESTS");
  return e != nullptr && std::string(e) == "1";
}

const ExactSolver& solver() {
  static const ExactSolver s;
  return s;
}

cln::cl_R sum_of(double hi, double lo) { return exact(hi) + exact(lo); }

// ---- Root isolation -------------------------------------------------------------------------

std::vector<cln::cl_RA> from_roots(const std::vector<cln::cl_RA>& roots) {
  std::vector<cln::cl_RA> p{1};
  for (const cln::cl_RA& r : roots) {  // p *= (u - r)
    std::vector<cln::cl_RA> q(p.size() + 1, 0);
    for (std::size_t k = 0; k < p.size(); ++k) {
      q[k + 1] = q[k + 1] + p[k];
      q[k] = q[k] - r * p[k];
    }
    p = q;
  }
  return p;
}

void expect_roots(const std::vector<cln::cl_RA>& coefficients,
                  const std::vector<cln::cl_RA>& expected, double relative) {
  const RealRoots found = real_roots(coefficients, cln::float_format(60));
  ASSERT_EQ(found.roots.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const cln::cl_R error = cln::abs(found.roots[k] - expected[k]);
    EXPECT_TRUE(error <= cln::abs(expected[k]) * exact(relative) || cln::zerop(error))
        << "root " << k << " off by " << cln::double_approx(error);
  }
}

TEST(ExactRealRoots, SeparatesRootsCloserThanDoublePrecision) {
  // Two roots 1e-30 apart: the 60-digit Newton steps lose the 30 digits of their separation
  // (the derivative is 1e-30 there), which still leaves them 1e-15 of it apart.
  const cln::cl_RA third = cln::cl_RA(1) / 3;
  const cln::cl_RA close = third + exact(1e-30);
  const cln::cl_RA seven_fifths = cln::cl_RA(7) / 5;
  expect_roots(from_roots({close, third, -2, seven_fifths}), {-2, third, close, seven_fifths},
               1e-45);
  expect_roots(from_roots({third, -2, seven_fifths}), {-2, third, seven_fifths}, 1e-58);
}

TEST(ExactRealRoots, RepeatedZeroAndIrrationalRoots) {
  // (u - 1/3)^2 u (u^2 - 2): a double root, a root at zero, two irrational ones.
  const cln::cl_RA third = cln::cl_RA(1) / 3;
  std::vector<cln::cl_RA> p = from_roots({third, third, 0});
  std::vector<cln::cl_RA> times(p.size() + 2, 0);
  for (std::size_t k = 0; k < p.size(); ++k) {  // * (u^2 - 2)
    times[k + 2] = times[k + 2] + p[k];
    times[k] = times[k] - 2 * p[k];
  }
  const RealRoots found = real_roots(times, cln::float_format(60));
  ASSERT_EQ(found.roots.size(), 4u);
  const cln::cl_R root2 = cln::sqrt(cln::cl_float(2, cln::float_format(60)));
  EXPECT_LE(cln::double_approx(cln::abs(found.roots[0] + root2)), 1e-55);
  EXPECT_TRUE(cln::zerop(found.roots[1]));
  EXPECT_LE(cln::double_approx(cln::abs(found.roots[2] - third)), 1e-55);
  EXPECT_LE(cln::double_approx(cln::abs(found.roots[3] - root2)), 1e-55);
}

TEST(ExactRealRoots, NoRealRootsAndIdenticallyZero) {
  EXPECT_TRUE(real_roots({1, 0, 1}, cln::float_format(60)).roots.empty());  // u^2 + 1
  EXPECT_TRUE(real_roots({0, 0, 0}, cln::float_format(60)).identically_zero);
  EXPECT_TRUE(real_roots({5}, cln::float_format(60)).roots.empty());
}

// ---- otgen against the reference ------------------------------------------------------------

struct Comparison {
  std::string failure;  // empty: otgen's profile is the fastest and lands on the target
  bool not_fastest = false;
  double duration_ulps = 0;
  ProfileUlps final_ulps;
  ExactStatus exact_status = ExactStatus::NoProfile;
};

std::string describe(const ExactSolution& e) {
  std::string out;
  for (const ExactProfile& p : e.valid) {
    out += (out.empty() ? "" : ", ") + decimal(p.duration, 17) + " s (" + p.case_name +
           (p.down ? " down)" : " up)");
  }
  return "exact valid profiles: " + out;
}

Comparison compare_with_exact(const AxisProblem& problem) {
  Comparison c;
  const ExactSolution e = solver().solve(exact_problem(problem));
  c.exact_status = e.status;
  if (e.status != ExactStatus::Solved) {
    c.failure = std::string("the exact reference has no profile: ") + exact_status_name(e.status);
    return c;
  }
  AxisSolution solution;
  const Result result = solve_axis(problem, solution);
  if (is_error(result)) {
    c.failure = std::string("solve_axis returned ") + result_name(result) + "; " + describe(e);
    return c;
  }
  const double T = solution.optimal.duration;
  const cln::cl_R& minimum = e.optimal().duration;
  const cln::cl_R error = exact(T) - minimum;
  const double error_d = cln::double_approx(error);
  const double minimum_d = cln::double_approx(minimum);
  c.duration_ulps = cln::zerop(error) ? 0.0 : std::fabs(error_d) / ulp(minimum_d);
  char text[256];
  if (!(std::fabs(error_d) <= kDurationTolerance * minimum_d)) {
    c.not_fastest = error_d > 0;
    std::snprintf(text, sizeof text, "otgen %.17g s (%s/%s/%s), exact minimum %s s (rel. %+.3g); ",
                  T, control_signs_name(solution.optimal.signs),
                  reached_limits_name(solution.optimal.limits),
                  direction_name(solution.optimal.direction), decimal(minimum, 20).c_str(),
                  minimum_d > 0 ? error_d / minimum_d : INFINITY);
    c.failure = std::string(c.not_fastest ? "otgen is not the fastest: "
                                          : "otgen is faster than "
                                            "the exact minimum: ") +
                text + describe(e);
  }
  c.final_ulps = profile_ulps(problem, solution.optimal);
  if (!(c.final_ulps.worst() <= kFinalStateUlps)) {
    std::snprintf(text, sizeof text,
                  "final state off by %.3g / %.3g / %.3g ulps (p / v / a), phases discontinuous "
                  "by up to %.3g / %.3g / %.3g ulps",
                  c.final_ulps.target.p, c.final_ulps.target.v, c.final_ulps.target.a,
                  c.final_ulps.continuity.p, c.final_ulps.continuity.v, c.final_ulps.continuity.a);
    c.failure += (c.failure.empty() ? "" : "; ") + std::string(text);
  }
  return c;
}

double percentile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  return x[static_cast<std::size_t>(q * static_cast<double>(x.size() - 1))];
}

// otgen takes a target within the positions' own resolution as met where a motion ends
// there (the lone final cases near a remainder's end, runtime/src/axis.cpp: 2 ulps of the
// positions' magnitude, and the rounding of the sum p0 + dp): a profile faster than the exact
// minimum whose exactly integrated motion ends within that of the target is counted, not
// failed; one that misses by more is a failure.
constexpr double kPositionResolutionUlps = 4.0;

bool within_position_resolution(const Comparison& c) {
  return c.failure.starts_with("otgen is faster") &&
         c.final_ulps.continuity.p <= kPositionResolutionUlps &&
         c.final_ulps.worst() <= kFinalStateUlps;
}

TEST(ExactReference, OtgenIsTheFastestValidProfileOnRandomProblems) {
  const std::size_t problems = long_tests() ? 100000 : 10000;
  std::vector<double> duration_ulps, final_ulps;
  double worst_final = 0;
  std::size_t failures = 0, not_fastest = 0, faster = 0, final_off = 0, unsolved = 0, printed = 0;
  std::size_t within_resolution = 0;
  std::string worst_final_line;
  for (std::size_t i = 0; i < problems; ++i) {
    const RandomAxisProblem r = random_axis_problem(kSeed, i);
    const Comparison c = compare_with_exact(r.problem);
    duration_ulps.push_back(c.duration_ulps);
    final_ulps.push_back(c.final_ulps.worst());
    if (c.final_ulps.worst() > worst_final) {
      worst_final = c.final_ulps.worst();
      worst_final_line = problem_line("exact-" + std::to_string(i), r.problem);
    }
    if (c.failure.empty()) continue;
    if (within_position_resolution(c)) {
      if (within_resolution++ < 3) {
        std::printf("faster within the positions' resolution, problem %zu: %s\n", i,
                    c.failure.c_str());
      }
      continue;
    }
    ++failures;
    not_fastest += c.not_fastest ? 1 : 0;
    faster += c.failure.starts_with("otgen is faster") ? 1 : 0;
    final_off += c.final_ulps.worst() > kFinalStateUlps ? 1 : 0;
    unsolved += c.failure.starts_with("otgen is") || c.final_ulps.worst() > kFinalStateUlps ? 0 : 1;
    if (printed++ < max_printed()) {
      ADD_FAILURE() << "problem " << i << " (" << r.kind << "): " << c.failure << "\n"
                    << kProblemHeader << "\n"
                    << problem_line("exact-" + std::to_string(i), r.problem);
    }
  }
  std::printf(
      "%zu random problems: %zu failed: %zu with otgen not the fastest, "
      "%zu faster than the exact "
      "minimum, %zu final states off by more than %.0f ulps, %zu unsolved (otgen or reference)\n"
      "  duration error in ulps: worst %.3g, p99.9 %.3g, p99 %.3g, median %.3g\n"
      "  final-state error in ulps: worst %.3g, p99.9 %.3g, p99 %.3g, median %.3g; worst:\n  %s\n"
      "  faster than the exact minimum within the positions' resolution (not failed): %zu\n",
      problems, failures, not_fastest, faster, final_off, kFinalStateUlps, unsolved,
      percentile(duration_ulps, 1.0), percentile(duration_ulps, 0.999),
      percentile(duration_ulps, 0.99), percentile(duration_ulps, 0.5), worst_final,
      percentile(final_ulps, 0.999), percentile(final_ulps, 0.99), percentile(final_ulps, 0.5),
      worst_final_line.c_str(), within_resolution);
  EXPECT_EQ(failures, 0u);
}

TEST(ExactReference, KnownReproducerRev12591) {
  // otgen returned 20.66 s (a cruise at vmin); 4.9e-8 s profiles exist. The target lies
  // beyond its arrival envelope by rounding (vf - af^2 / (2 jmax) < vmin by 1e-16 relative),
  // so the reference widens vmin to it and the fastest profile cruises there (UDDU VEL
  // down); without the widening only a slightly longer UDDU NONE profile would be valid.
  AxisProblem p{{1.0714923673610886e-08, -0.21802165017273398, 0},
                {0, -0.21802165011640737, 0.0059812699061584018},
                {0.15564097807647218, -0.21802165017273398, 0.025139504812046288,
                 -0.159420799600932, 317572.71413616056}};
  const ExactSolution e = solver().solve(exact_problem(p));
  ASSERT_EQ(e.status, ExactStatus::Solved);
  EXPECT_TRUE(e.widened);
  EXPECT_NEAR(cln::double_approx(e.optimal().duration), 4.9146145190054757e-08, 1e-22);
  EXPECT_EQ(e.optimal().case_name, "UDDU VEL");
  EXPECT_TRUE(e.optimal().down);
  const Comparison c = compare_with_exact(p);
  EXPECT_TRUE(c.failure.empty()) << c.failure << "\n"
                                 << kProblemHeader << "\n"
                                 << problem_line("rev12591", p);
}

// ---- otgen report's table against the exact reference ---------------------------------------

cli::ExactReference exact_row(const cli::Problem& problem) {
  const ExactSolution e = solver().solve(exact_problem(problem.axes[0]));
  cli::ExactReference r;
  r.id = problem.id;
  r.status = exact_status_name(e.status);
  if (e.status == ExactStatus::Solved)
    split_double(e.optimal().duration, r.duration_hi, r.duration_lo);
  return r;
}

TEST(ExactReport, CountsUlpsAndDurationsOffTheExactMinimum) {
  std::vector<cli::Problem> problems(3);
  problems[0].axes.push_back({{0, 0, 0}, {5, 0, 0}, {1, -1, 0.5, -0.5, 1}});
  problems[1].axes.push_back({{0.5, 0.25, -0.125}, {-3, 0.5, 0.25}, {2, -1.5, 1, -0.75, 3}});
  problems[2].axes.push_back({{0, 3, 0}, {5, 0, 0}, {1, -1, 0.5, -0.5, 1}});  // v0 beyond vmax
  for (std::size_t i = 0; i < problems.size(); ++i) problems[i].id = "p-" + std::to_string(i);
  std::vector<cli::ExactReference> rows;
  for (const cli::Problem& p : problems) rows.push_back(exact_row(p));
  ASSERT_EQ(rows[2].status, "start_outside");

  const cli::ExactAccuracy same = cli::evaluate_exact_set("s", problems, rows, "rows");
  EXPECT_EQ(same.compared, 2u);
  EXPECT_EQ(same.exact_unsolved, 1u);
  EXPECT_EQ(same.not_fastest + same.faster, 0u);
  EXPECT_LT(same.worst_duration_ulps, 64.0);
  EXPECT_LT(std::max({same.worst_p_ulps, same.worst_v_ulps, same.worst_a_ulps}), 64.0);

  // An exact minimum 1e-9 shorter makes otgen not the fastest; 1e-9 longer, faster.
  rows[0].duration_hi *= 1 - 1e-9;
  rows[1].duration_hi *= 1 + 1e-9;
  const cli::ExactAccuracy off = cli::evaluate_exact_set("s", problems, rows, "rows");
  EXPECT_EQ(off.not_fastest, 1u);
  EXPECT_EQ(off.faster, 1u);
  EXPECT_GT(off.worst_duration_ulps, 1e6);
  EXPECT_EQ(off.not_fastest_ids.size(), 2u);
}

// ---- The checked-in exact reference files ---------------------------------------------------

std::vector<std::string> exact_sets(const fs::path& dir) {
  std::vector<std::string> names;
  constexpr std::string_view kSuffix = ".exact.csv";
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (file.ends_with(kSuffix)) names.push_back(file.substr(0, file.size() - kSuffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ExactReference, CheckedInFilesAreCurrent) {
  const fs::path data = OTGEN_TEST_DATA_DIR;
  const std::vector<std::string> sets = exact_sets(data / "exact");
  ASSERT_FALSE(sets.empty()) << "no NAME.exact.csv in " << (data / "exact").string();
  const std::size_t sample = long_tests() ? 0 : 250;  // rows per set; 0: all
  for (const std::string& name : sets) {
    const std::vector<cli::Problem> problems =
        cli::read_problem_file(data / (name + ".problems.csv"));
    const std::vector<cli::ExactReference> rows =
        cli::read_exact_reference_file(data / "exact" / (name + ".exact.csv"));
    const std::vector<cli::ReferenceResult> ruckig =
        cli::read_reference_file(data / (name + ".reference.csv"));
    ASSERT_EQ(rows.size(), problems.size()) << name;
    ASSERT_EQ(ruckig.size(), problems.size()) << name;
    const std::size_t stride = sample == 0 ? 1 : std::max<std::size_t>(1, rows.size() / sample);
    std::size_t checked = 0, failed = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const cli::ExactReference& row = rows[i];
      ASSERT_EQ(row.id, problems[i].id) << name << " row " << i;
      if (row.ok() && ruckig[i].ok()) {
        // Ruckig's profile is valid (tests/data/README.md), so the exact minimum is at most
        // its duration: a longer one would be a profile the reference missed.
        const double T = row.duration_hi + row.duration_lo;
        EXPECT_TRUE(T <= ruckig[i].duration || verify::durations_agree(T, ruckig[i].duration))
            << name << " " << row.id << ": exact " << T << ", Ruckig " << ruckig[i].duration;
      }
      if (i % stride != 0) continue;
      ++checked;
      if (problems[i].axes.size() != 1) {
        EXPECT_EQ(row.status, "unsupported") << name << " " << row.id;
        continue;
      }
      const ExactSolution e = solver().solve(exact_problem(problems[i].axes[0]));
      std::string why;
      if (row.status != exact_status_name(e.status)) {
        why = "status " + row.status + ", now " + exact_status_name(e.status);
      } else if (e.status == ExactStatus::Solved) {
        const ExactProfile& p = e.optimal();
        const cln::cl_R stored = sum_of(row.duration_hi, row.duration_lo);
        if (!(cln::abs(stored - p.duration) <= cln::abs(p.duration) * exact(1e-30))) {
          why = "duration " + decimal(stored, 32) + ", now " + decimal(p.duration, 32);
        } else if (row.case_name != p.case_name || row.direction != (p.down ? "down" : "up")) {
          why = "case " + row.case_name + " " + row.direction + ", now " + p.case_name;
        } else if (row.valid_profiles != e.valid.size()) {
          why = "valid profiles " + std::to_string(row.valid_profiles) + ", now " +
                std::to_string(e.valid.size());
        }
      }
      if (!why.empty() && failed++ < kMaxPrinted) {
        ADD_FAILURE() << data.string() << "/exact/" << name << ".exact.csv:" << row.line << " ("
                      << row.id << ") is not current: " << why
                      << " (regenerate it: tests/data/exact/README.md)";
      }
    }
    std::printf("%s: %zu of %zu rows recomputed, %zu differ\n", name.c_str(), checked, rows.size(),
                failed);
  }
}

}  // namespace
}  // namespace otgen::exact
