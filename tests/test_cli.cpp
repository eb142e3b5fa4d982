// Tests of the otgen command line tool: the binary is run as a user would run it (through
// the shell, in a fresh temporary directory), plus a few unit tests of its JSON reader.
// Tests marked "needs the solver" pass once the runtime's validate/solve are implemented.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_error.hpp"
#include "json_reader.hpp"
#include "op_counts.hpp"

#ifndef OTGEN_CLI_PATH
#error "OTGEN_CLI_PATH must name the otgen executable"
#endif

namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "id,sync,interface,dof,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax";
// Beul & Behnke Fig. 2: rest to rest over 5 with vmax 1, amax 0.5, jmax 1 (T = 7.5 s).
constexpr const char* kFig2Row = "fig2,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1";

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, separator);) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ =
        fs::temp_directory_path() / ("otgen_cli_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path write(const std::string& name, const std::string& content) const {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  // Runs otgen inside the test directory (so messages name the relative file names).
  // `env` is prepended to the command, e.g. "PATH=/nonexistent".
  RunResult run(const std::vector<std::string>& args, const std::string& env = "") const {
    std::string command =
        "cd " + shell_quote(dir_.string()) + " && " + env + " " + shell_quote(OTGEN_CLI_PATH);
    for (const std::string& arg : args) command += " " + shell_quote(arg);
    const fs::path out = fs::temp_directory_path() / (dir_.filename().string() + ".out");
    const fs::path err = fs::temp_directory_path() / (dir_.filename().string() + ".err");
    command += " >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string());
    const int status = std::system(command.c_str());
    RunResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out);
    result.err = read_text(err);
    fs::remove(out);
    fs::remove(err);
    return result;
  }

  // Every file in the test directory (recursively), relative to it.
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      if (entry.is_regular_file()) names.insert(fs::relative(entry.path(), dir_).string());
    }
    return names;
  }

  // The data rows of a results file, split into fields.
  std::vector<std::vector<std::string>> result_rows(const std::string& name) const {
    std::vector<std::vector<std::string>> rows;
    const std::vector<std::string> lines = lines_of(read_text(dir_ / name));
    for (std::size_t i = 1; i < lines.size(); ++i) rows.push_back(split(lines[i], ','));
    return rows;
  }

  fs::path dir_;
};

// ---------------------------------------------------------------------------------------
// File-level errors: non-zero exit, a message naming file/line/field, no output at all.

struct BadInputCase {
  std::string name;
  bool write_file;  // false: problems.csv does not exist
  std::string content;
  std::vector<std::string> args;      // after "batch"
  std::vector<std::string> expected;  // substrings of the error message
};

std::string good_rows() { return std::string(kHeader) + "\n" + kFig2Row + "\n"; }

std::vector<BadInputCase> bad_input_cases() {
  const std::vector<std::string> normal = {"problems.csv", "-o", "results.csv", "--segments",
                                           "segments.csv"};
  std::string wrong_header = kHeader;
  wrong_header.replace(wrong_header.find("vmax"), 4, "vmx");
  return {
      {"MissingFile", false, "", normal, {"problems.csv", "no such file"}},
      {"EmptyFile", true, "", normal, {"problems.csv", "empty"}},
      {"NoHeader", true, std::string(kFig2Row) + "\n", normal, {"problems.csv:1:", "'id'"}},
      {"WrongHeader",
       true,
       wrong_header + "\n" + kFig2Row + "\n",
       normal,
       {"problems.csv:1:", "'vmax'", "'vmx'"}},
      {"FieldNotANumber",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,abc,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'vmax': not a number: 'abc'"}},
      {"EmptyNumber",
       true,
       good_rows() + "b,time,position,0,0,0,0,,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3:", "field 'pf'"}},
      {"ShortRow",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1\n",
       normal,
       {"problems.csv:3:", "field 'vmin'", "short row"}},
      {"LongRow",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1,7\n",
       normal,
       {"problems.csv:3:", "too many fields"}},
      {"UnknownSync",
       true,
       good_rows() + "b,sometimes,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3:", "field 'sync'", "'sometimes'"}},
      {"UnknownInterface",
       true,
       good_rows() + "b,time,torque,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3:", "field 'interface'", "'torque'"}},
      {"AxisOutOfOrder",
       true,
       good_rows() + "fig2,time,position,2,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3:", "field 'dof'"}},
      {"ErrorAfterManyGoodRows",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                     "c,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                     "d,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1x\n",
       normal,
       {"problems.csv:5: field 'jmax': not a number: '1x'"}},
      {"UnknownOption",
       true,
       good_rows(),
       {"problems.csv", "-o", "results.csv", "--frobnicate"},
       {"'--frobnicate'"}},
      {"MissingOptionArgument", true, good_rows(), {"problems.csv", "-o"}, {"'-o'", "argument"}},
      {"MissingSegmentsArgument",
       true,
       good_rows(),
       {"problems.csv", "-o", "results.csv", "--segments"},
       {"'--segments'", "argument"}},
      {"MissingOutputOption", true, good_rows(), {"problems.csv"}, {"-o"}},
  };
}

// Names the case in test listings (instead of the struct's bytes).
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

class BadInputTest : public CliTest, public ::testing::WithParamInterface<BadInputCase> {};

TEST_P(BadInputTest, FailsWithMessageAndNoOutput) {
  const BadInputCase& c = GetParam();
  std::set<std::string> before;
  if (c.write_file) {
    write("problems.csv", c.content);
    before.insert("problems.csv");
  }
  std::vector<std::string> args = {"batch"};
  args.insert(args.end(), c.args.begin(), c.args.end());
  const RunResult r = run(args);
  EXPECT_NE(r.exit_code, 0);
  for (const std::string& part : c.expected) {
    EXPECT_NE(r.err.find(part), std::string::npos) << "missing '" << part << "' in: " << r.err;
  }
  EXPECT_EQ(files(), before) << "no results, segments or temporary file may be left behind";
}

INSTANTIATE_TEST_SUITE_P(Batch, BadInputTest, ::testing::ValuesIn(bad_input_cases()),
                         [](const auto& info) { return info.param.name; });

TEST_F(CliTest, UnknownCommandIsAUsageError) {
  const RunResult r = run({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'frobnicate'"), std::string::npos) << r.err;
}

TEST_F(CliTest, FailedRunLeavesAnEarlierResultsFileUntouched) {
  write("problems.csv", good_rows() + "b,time,position,0,0,0,0,5,0,0,abc,-1,0.5,-0.5,1\n");
  write("results.csv", "earlier\n");
  EXPECT_NE(run({"batch", "problems.csv", "-o", "results.csv"}).exit_code, 0);
  EXPECT_EQ(read_text(dir_ / "results.csv"), "earlier\n");
  EXPECT_EQ(files(), (std::set<std::string>{"problems.csv", "results.csv"}));
}

// ---------------------------------------------------------------------------------------
// Problem-level errors: the problem's row gets the error status, the run goes on.

TEST_F(CliTest, HeaderOnlyFileGivesHeaderOnlyResults) {
  write("problems.csv", std::string(kHeader) + "\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir_ / "results.csv"), "id,status,duration,calc_us\n");
}

TEST_F(CliTest, UnsupportedProblemsAreReportedAndTheRunContinues) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "vel,time,velocity,0,0,0,0,0,1,0,1,-1,0.5,-0.5,1\n"
                            "m,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "m,time,position,1,0,0,0,2,0,0,1,-1,0.5,-0.5,1\n" +
                            kFig2Row + "\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(read_text(dir_ / "results.csv"));
  ASSERT_EQ(lines.size(), 4u);
  // A multi-axis problem adds the per-axis minimum durations.
  EXPECT_EQ(lines[0], "id,status,duration,calc_us,per_dof_min_durations");
  const auto rows = result_rows("results.csv");
  EXPECT_EQ(rows[0][0], "vel");
  EXPECT_EQ(rows[0][1], "unsupported");
  EXPECT_EQ(rows[0][2], "nan");
  EXPECT_EQ(rows[1][0], "m");
  EXPECT_EQ(rows[1][1], "unsupported");  // time synchronization is not implemented yet
  EXPECT_EQ(rows[2][0], "fig2");
}

TEST_F(CliTest, CrlfFilesAreAccepted) {
  write("problems.csv", std::string(kHeader) + "\r\n" + kFig2Row + "\r\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][0], "fig2");
}

// Needs the runtime's input validation.
TEST_F(CliTest, NegativeVmaxIsAProblemErrorAndTheNextProblemIsSolved) {
  write("problems.csv", std::string(kHeader) +
                            "\nbad,time,position,0,0,0,0,5,0,0,-1,-1,0.5,-0.5,1\n" + kFig2Row +
                            "\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "bad");
  EXPECT_EQ(rows[0][1], "ErrorVelocityLimit");
  EXPECT_EQ(rows[0][2], "nan");
  EXPECT_EQ(rows[1][0], "fig2");
  EXPECT_TRUE(rows[1][1] == "ok" || rows[1][1] == "unsupported") << rows[1][1];
}

// Needs the runtime's input validation.
TEST_F(CliTest, InvalidValuesGetTheirErrorStatus) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "nan,time,position,0,nan,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "inf,time,position,0,0,0,0,inf,0,0,1,-1,0.5,-0.5,1\n"
                            "overflow,time,position,0,0,0,0,1e999,0,0,1,-1,0.5,-0.5,1\n"
                            "amin,time,position,0,0,0,0,5,0,0,1,-1,0.5,0.5,1\n"
                            "jmax,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,0\n"
                            "unreachable,time,position,0,0,0,0,5,0.9,-1,1,-1,1,-1,1\n"
                            "timebad,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "timebad,time,position,1,0,0,0,5,0,0,1,0.5,0.5,-0.5,1\n" +
                            kFig2Row + "\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 8u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"nan", "ErrorNonFiniteInput"},      {"inf", "ErrorNonFiniteInput"},
      {"overflow", "ErrorNonFiniteInput"}, {"amin", "ErrorAccelerationLimit"},
      {"jmax", "ErrorJerkLimit"},          {"unreachable", "ErrorUnreachableTarget"},
      {"timebad", "ErrorVelocityLimit"},  // checked even though time sync is unsupported
  };
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(rows[i][0], expected[i].first);
    EXPECT_EQ(rows[i][1], expected[i].second) << "problem " << expected[i].first;
  }
  EXPECT_EQ(rows[7][0], "fig2");
}

// Needs the solver.
TEST_F(CliTest, BatchWritesDurationsAndSegments) {
  write("problems.csv", std::string(kHeader) + "\n" + kFig2Row + "\n");
  const RunResult r =
      run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segments.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0].size(), 4u);
  EXPECT_EQ(rows[0][1], "ok");
  EXPECT_NEAR(std::stod(rows[0][2]), 7.5, 1e-12);
  EXPECT_GE(std::stod(rows[0][3]), 0.0);  // calc_us

  const std::vector<std::string> lines = lines_of(read_text(dir_ / "segments.csv"));
  ASSERT_EQ(lines.size(), 8u);  // header + 7 non-zero phases (Fig. 2 uses all seven)
  EXPECT_EQ(lines[0], "id,dof,seg,t,j");
  const double expected_t[7] = {0.5, 1.5, 0.5, 2.5, 0.5, 1.5, 0.5};
  const double expected_j[7] = {1, 0, -1, 0, -1, 0, 1};
  for (std::size_t k = 0; k < 7; ++k) {
    const std::vector<std::string> f = split(lines[k + 1], ',');
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[0], "fig2");
    EXPECT_EQ(f[1], "0");
    EXPECT_EQ(f[2], std::to_string(k + 1));
    EXPECT_NEAR(std::stod(f[3]), expected_t[k], 1e-12);
    EXPECT_NEAR(std::stod(f[4]), expected_j[k], 1e-12);
  }
}

// Needs the solver.
TEST_F(CliTest, SyncNoneSolvesEveryAxisOnItsOwn) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "m,none,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "m,none,position,1,0,0,0,-2,0,0,1,-1,0.5,-0.5,1\n");
  const RunResult r =
      run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segments.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0].size(), 5u);
  EXPECT_EQ(rows[0][1], "ok");
  const std::vector<std::string> per_dof = split(rows[0][4], ';');
  ASSERT_EQ(per_dof.size(), 2u);
  EXPECT_NEAR(std::stod(per_dof[0]), 7.5, 1e-12);
  EXPECT_LT(std::stod(per_dof[1]), 7.5);
  EXPECT_EQ(rows[0][2], per_dof[0]);  // the duration is the longest axis'
  // Both axes have segments, axis 0 first; a zero jerk is written "0", never "-0".
  const std::string segments = read_text(dir_ / "segments.csv");
  EXPECT_NE(segments.find("m,0,1,"), std::string::npos) << segments;
  EXPECT_NE(segments.find("m,1,1,"), std::string::npos) << segments;
  EXPECT_LT(segments.find("m,0,1,"), segments.find("m,1,1,"));
  EXPECT_EQ(segments.find(",-0\n"), std::string::npos) << segments;
}

// ---------------------------------------------------------------------------------------
// otgen plan

// The value on the line of `out` that starts with `key` (e.g. "T").
std::vector<double> plan_values(const std::string& out, const std::string& key) {
  for (const std::string& line : lines_of(out)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word != key) continue;
    std::vector<double> values;
    for (double x; in >> x;) values.push_back(x);
    return values;
  }
  return {};
}

const std::vector<std::string> kFig2Plan = {"plan",  "--start",  "0,0,0",          "--target",
                                            "5,0,0", "--limits", "1,-1,0.5,-0.5,1"};

// Needs the solver.
TEST_F(CliTest, PlanBeulBehnkeFigure2) {
  const RunResult r = run(kFig2Plan);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> T = plan_values(r.out, "T");
  ASSERT_EQ(T.size(), 1u) << r.out;
  EXPECT_NEAR(T[0], 7.5, 1e-12);
  const std::vector<double> t = plan_values(r.out, "t1..t7");
  const std::vector<double> expected = {0.5, 1.5, 0.5, 2.5, 0.5, 1.5, 0.5};
  ASSERT_EQ(t.size(), expected.size()) << r.out;
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], expected[k], 1e-12) << "t" << k + 1;
  EXPECT_NE(r.out.find("UDDU"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ACC0_ACC1_VEL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("UP"), std::string::npos) << r.out;
}

// Needs the solver.
TEST_F(CliTest, PlanWritesSamples) {
  std::vector<std::string> args = kFig2Plan;
  args.insert(args.end(), {"--samples", "samples.csv"});
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(read_text(dir_ / "samples.csv"));
  ASSERT_EQ(lines.size(), 1001u);
  EXPECT_EQ(lines[0], "t,p,v,a,j");
  const std::vector<std::string> last = split(lines.back(), ',');
  ASSERT_EQ(last.size(), 5u);
  EXPECT_NEAR(std::stod(last[0]), 7.5, 1e-12);
  EXPECT_NEAR(std::stod(last[1]), 5.0, 1e-9);
  EXPECT_NEAR(std::stod(last[2]), 0.0, 1e-9);
}

// Needs the solver (and gnuplot).
TEST_F(CliTest, PlanPlotsSvg) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  std::vector<std::string> args = kFig2Plan;
  args.insert(args.end(), {"--plot", "plan.svg"});
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir_ / "plan.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(files(), std::set<std::string>{"plan.svg"}) << "temporary files must be removed";
}

TEST_F(CliTest, PlanWithoutGnuplotFailsClearly) {
  std::vector<std::string> args = kFig2Plan;
  args.insert(args.end(), {"--plot", "plan.svg"});
  const RunResult r = run(args, "PATH=/nonexistent");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty());
}

TEST_F(CliTest, PlanRejectsABadLimitsField) {
  const RunResult r =
      run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--limits", "1,-1,abc,-0.5,1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("'--limits'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'amax'"), std::string::npos) << r.err;
}

TEST_F(CliTest, PlanRejectsAShortState) {
  const RunResult r =
      run({"plan", "--start", "0,0", "--target", "5,0,0", "--limits", "1,-1,0.5,-0.5,1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("'--start'"), std::string::npos) << r.err;
}

TEST_F(CliTest, PlanRequiresLimits) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--limits"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------
// otgen report

constexpr const char* kOpCountsJson = R"([
  {"solver": "position_step1_uddu_acc0_acc1_vel", "case": "UDDU ACC0_ACC1_VEL", "step": 1,
   "degree": 0, "candidates": 1,
   "ops": {"add": 10, "mul": 8, "div": 3, "sqrt": 0, "other": 0, "total": 21},
   "per_switching_time": {"t1": 1, "t2": 4, "t3": 1, "t4": 12, "t5": 1, "t6": 4, "t7": 1}}
]
)";

constexpr const char* kBeulTable =
    "# comment\n"
    "row,ours,t1,t2,t3,t4,t5,t6,t7,neq,total,note\n"
    "Case 1,UDDU ACC0_ACC1_VEL,3,14,1,89,1,13,2,1,123,\n"
    "Synchronized Case 5,fixed duration VEL,,,,,,,,,,no analytical solution found\n";

class ReportTest : public CliTest {
 protected:
  void write_inputs(const std::string& json = kOpCountsJson) {
    write("gen/op_counts.json", json);
    write("data/beul_table3.csv", kBeulTable);
    write("data/tiny.problems.csv", std::string(kHeader) + "\n" +
                                        "p-0,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n" +
                                        "p-1,time,velocity,0,0,0,0,0,1,0,1,-1,0.5,-0.5,1\n");
    write("data/tiny.reference.csv", "id,status,duration\np-0,ok,7.5\np-1,ok,2\n");
    write("data/multi.problems.csv", std::string(kHeader) + "\n" +
                                         "m-0,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n" +
                                         "m-0,time,position,1,0,0,0,1,0,0,1,-1,0.5,-0.5,1\n");
    write("data/multi.reference.csv",
          "id,status,duration,per_dof_min_durations\nm-0,ok,7.5,7.5;3\n");
  }
  RunResult run_report() const {
    return run({"report", "--generated", "gen", "--data", "data", "--out", "out"});
  }
};

TEST_F(ReportTest, WritesBothTables) {
  write_inputs();
  const RunResult r = run_report();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string op_counts = read_text(dir_ / "out/op_counts.md");
  EXPECT_NE(op_counts.find("position_step1_uddu_acc0_acc1_vel"), std::string::npos);
  EXPECT_NE(op_counts.find("21 / 123"), std::string::npos) << op_counts;  // total beside B&B
  EXPECT_NE(op_counts.find("12 / 89"), std::string::npos) << op_counts;   // t4 beside B&B
  EXPECT_NE(op_counts.find("Synchronized Case 5"), std::string::npos);    // unmatched row
  const std::string accuracy = read_text(dir_ / "out/accuracy.md");
  EXPECT_NE(accuracy.find("| tiny | 2 |"), std::string::npos) << accuracy;
  // The multi-axis set is all unsupported for now: listed with its count only.
  EXPECT_NE(accuracy.find("| multi | 1 | 1 |"), std::string::npos) << accuracy;
  EXPECT_NE(r.out.find("accuracy.md"), std::string::npos) << r.out;
}

TEST_F(ReportTest, MalformedJsonFailsWithPositionAndWritesNothing) {
  write_inputs("[\n  {\"solver\": \"x\",\n   \"case\" \"UDDU\"}\n]\n");
  const RunResult r = run_report();
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("op_counts.json:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(ReportTest, MissingOpCountsFails) {
  write_inputs();
  fs::remove(dir_ / "gen/op_counts.json");
  const RunResult r = run_report();
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("op_counts.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// ---------------------------------------------------------------------------------------
// Unit tests of the JSON reader and the op-count schema.

using otgen::cli::CliError;

std::string error_of(const std::string& json) {
  try {
    otgen::cli::parse_op_counts(json, "op_counts.json");
  } catch (const CliError& error) {
    return error.what();
  }
  return "";
}

TEST(OpCountsReader, ReadsTheDocumentedFormat) {
  const auto solvers = otgen::cli::parse_op_counts(kOpCountsJson, "op_counts.json");
  ASSERT_EQ(solvers.size(), 1u);
  EXPECT_EQ(solvers[0].solver, "position_step1_uddu_acc0_acc1_vel");
  EXPECT_EQ(solvers[0].case_name, "UDDU ACC0_ACC1_VEL");
  EXPECT_EQ(solvers[0].ops.total, 21);
  EXPECT_EQ(solvers[0].per_switching_time[3], 12);
}

TEST(OpCountsReader, RejectsSchemaErrorsWithPositions) {
  std::string json = kOpCountsJson;
  json.replace(json.find("\"degree\": 0"), 11, "\"degree\": -1");
  EXPECT_NE(error_of(json).find("op_counts.json:3:"), std::string::npos) << error_of(json);
  EXPECT_NE(error_of(json).find("'degree'"), std::string::npos) << error_of(json);

  json = kOpCountsJson;
  json.replace(json.find("\"t7\": 1"), 7, "\"t8\": 1");
  EXPECT_NE(error_of(json).find("'t7'"), std::string::npos) << error_of(json);

  EXPECT_NE(error_of("{}").find("expected an array"), std::string::npos);
  EXPECT_NE(error_of("[1,]").find("op_counts.json:1:4:"), std::string::npos) << error_of("[1,]");
  EXPECT_NE(error_of("[] x").find("after the JSON value"), std::string::npos);
}

TEST(JsonReader, ParsesStringsNumbersAndLiterals) {
  const auto v =
      otgen::cli::parse_json(R"({"a": "x\"\u00e9\n", "b": -1.5e2, "c": [true, null]})", "test");
  ASSERT_EQ(v.kind, otgen::cli::JsonValue::Kind::Object);
  EXPECT_EQ(v.find("a")->string, "x\"\xc3\xa9\n");
  EXPECT_EQ(v.find("b")->number, -150.0);
  EXPECT_EQ(v.find("c")->array.size(), 2u);
  EXPECT_THROW(otgen::cli::parse_json("01", "test"), CliError);
  EXPECT_THROW(otgen::cli::parse_json(R"({"a": 1, "a": 2})", "test"), CliError);
  EXPECT_THROW(otgen::cli::parse_json("\"unterminated", "test"), CliError);
}

}  // namespace
