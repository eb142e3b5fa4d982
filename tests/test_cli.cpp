// Tests of the otgen command line tool: the binary is run as a user would run it (through
// the shell, in a fresh temporary directory), plus a few unit tests of its JSON reader.
// Tests marked "needs the solver" pass once the runtime's validate/solve are implemented.
#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "atomic_file.hpp"
#include "beul_table.hpp"
#include "cli_error.hpp"
#include "number_format.hpp"
#include "op_count_report.hpp"
#include "op_counts.hpp"
#include "verifier/verifier.hpp"

#ifndef OTGEN_CLI_PATH
#error "OTGEN_CLI_PATH must name the otgen executable"
#endif

namespace {

namespace fs = std::filesystem;
using namespace otgen::verify;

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
    // Appended piece by piece: "literal" + std::string trips GCC 12's -Wrestrict (a false
    // positive, GCC bug 105329) once enough of this is inlined.
    std::string command = "cd ";
    command.append(shell_quote(dir_.string())).append(" && ").append(env).append(" ");
    command.append(shell_quote(OTGEN_CLI_PATH));
    for (const std::string& arg : args) command.append(" ").append(shell_quote(arg));
    const fs::path out = fs::temp_directory_path() / (dir_.filename().string() + ".out");
    const fs::path err = fs::temp_directory_path() / (dir_.filename().string() + ".err");
    command.append(" >").append(shell_quote(out.string()));
    command.append(" 2>").append(shell_quote(err.string()));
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
      // Issue 8: rows sharing an id must be consecutive (else two result rows of one id).
      {"RepeatedId",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n" + kFig2Row + "\n",
       normal,
       {"problems.csv:4: field 'id'", "'fig2'", "line 2"}},
      // A file cut off inside its last number, without its final newline.
      {"TruncatedAfterThePoint",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,8.",
       normal,
       {"problems.csv:3: field 'jmax'", "'8.'"}},
      {"TruncatedInTheExponent",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1e",
       normal,
       {"problems.csv:3: field 'jmax'", "'1e'"}},
      {"TruncatedAfterTheExponentSign",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1e-",
       normal,
       {"problems.csv:3: field 'jmax'", "'1e-'"}},
      {"TruncatedAfterASign",
       true,
       good_rows() + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,-",
       normal,
       {"problems.csv:3: field 'jmax'", "'-'"}},
      // The same rule holds inside the file: a point needs digits after it.
      {"PointWithoutDigitsInsideTheFile",
       true,
       good_rows() + "b,time,position,0,0,0,0,5.,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'pf'", "'5.'"}},
      {"PointBeforeTheExponent",
       true,
       good_rows() + "b,time,position,0,0,0,0,5.e1,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'pf'", "'5.e1'"}},
      // Ids are copied into the outputs: control characters would break their lines.
      {"ControlCharacterInId",
       true,
       good_rows() + "b\x07"
                     "c,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'id'", "\\x07"}},
      {"TabInsideId",
       true,
       good_rows() + "b\tc,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'id'", "\\x09"}},
      {"DeleteInId",
       true,
       good_rows() + "b\x7f,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'id'", "\\x7f"}},
      {"NulInId",
       true,
       good_rows() + "b" + '\0' + "c,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:3: field 'id'", "\\x00"}},
      {"UnknownTargetMotion",
       true,
       std::string(kHeader) + ",target\n" +
           "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1,flying\n",
       normal,
       {"problems.csv:2: field 'target'", "'flying'", "fixed or moving"}},
      {"ExtraFieldAfterTarget",
       true,
       std::string(kHeader) + ",target,speed\n" +
           "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1,moving,3\n",
       normal,
       {"problems.csv:1: header", "'speed'"}},
      {"MissingTargetField",
       true,
       std::string(kHeader) + ",target\n" + "b,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n",
       normal,
       {"problems.csv:2: field 'target'", "missing"}},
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

INSTANTIATE_TEST_SUITE_P(CliBatch, BadInputTest, ::testing::ValuesIn(bad_input_cases()),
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

// A last line without its newline is fine when its last number is complete.
TEST_F(CliTest, LastLineWithoutNewlineIsAccepted) {
  write("problems.csv", good_rows() + "b,time,position,0,0,0,0,.5e1,0,0,1,-1,0.5,-0.5,1.0");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][0], "b");
  EXPECT_EQ(rows[1][2], rows[0][2]) << "the same problem as fig2, written differently";
}

// Issue 8: "-o DIR" used to fail only after the segments file had been renamed into place.
TEST_F(CliTest, OutputNamingADirectoryLeavesNothingBehind) {
  write("problems.csv", good_rows());
  fs::create_directory(dir_ / "out");
  const RunResult r = run({"batch", "problems.csv", "-o", "out", "--segments", "segments.csv"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("out: cannot write: is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::set<std::string>{"problems.csv"});
  EXPECT_TRUE(fs::is_empty(dir_ / "out"));
}

TEST_F(CliTest, SegmentsNamingADirectoryLeavesNothingBehind) {
  write("problems.csv", good_rows());
  write("results.csv", "earlier\n");
  fs::create_directory(dir_ / "segs");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segs"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("segs: cannot write: is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir_ / "results.csv"), "earlier\n");
  EXPECT_EQ(files(), (std::set<std::string>{"problems.csv", "results.csv"}));
}

// Two spellings of one file would share a temporary file.
TEST_F(CliTest, OutputAndSegmentsSpelledDifferentlyAreTheSameFile) {
  write("problems.csv", good_rows());
  fs::create_directory(dir_ / "sub");
  const RunResult r = run({"batch", "problems.csv", "-o", "r.csv", "--segments", "sub/../r.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("same file"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::set<std::string>{"problems.csv"});
}

TEST_F(CliTest, PlanPlotNamingADirectoryLeavesNoSamples) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  fs::create_directory(dir_ / "plot");
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--limits",
                           "1,-1,0.5,-0.5,1", "--samples", "s.csv", "--plot", "plot"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty());
}

// commit_together's rollback: a rename that fails after an earlier one succeeded (here the
// second temporary file vanished) puts the first target's earlier content back.
TEST_F(CliTest, CommitTogetherRestoresEarlierFilesWhenARenameFails) {
  write("a.csv", "earlier a\n");
  {
    otgen::cli::AtomicFile a(dir_ / "a.csv");
    otgen::cli::AtomicFile b(dir_ / "b.csv");
    a.stream() << "new a\n";
    b.stream() << "new b\n";
    b.close_stream();
    fs::remove(b.temp_path());
    otgen::cli::AtomicFile* both[] = {&a, &b};
    EXPECT_THROW(otgen::cli::commit_together(both), otgen::cli::CliError);
  }
  EXPECT_EQ(read_text(dir_ / "a.csv"), "earlier a\n");
  EXPECT_EQ(files(), std::set<std::string>{"a.csv"}) << "no copies or temporary files left";

  // A new target is removed again.
  {
    otgen::cli::AtomicFile c(dir_ / "c.csv");
    otgen::cli::AtomicFile d(dir_ / "d.csv");
    d.close_stream();
    fs::remove(d.temp_path());
    otgen::cli::AtomicFile* both[] = {&c, &d};
    EXPECT_THROW(otgen::cli::commit_together(both), otgen::cli::CliError);
  }
  EXPECT_EQ(files(), std::set<std::string>{"a.csv"});
}

TEST_F(CliTest, CommitTogetherWritesEveryFile) {
  write("a.csv", "earlier a\n");
  {
    otgen::cli::AtomicFile a(dir_ / "a.csv");
    otgen::cli::AtomicFile b(dir_ / "b.csv");
    a.stream() << "new a\n";
    b.stream() << "new b\n";
    otgen::cli::AtomicFile* both[] = {&a, &b};
    otgen::cli::commit_together(both);
  }
  EXPECT_EQ(read_text(dir_ / "a.csv"), "new a\n");
  EXPECT_EQ(read_text(dir_ / "b.csv"), "new b\n");
  EXPECT_EQ(files(), (std::set<std::string>{"a.csv", "b.csv"}));
}

// ---------------------------------------------------------------------------------------
// Never losing data: the input is not an output, interrupts leave nothing, and a missing
// output directory is found before the work.

TEST_F(CliTest, BatchRefusesToOverwriteItsInputHoweverSpelled) {
  write("problems.csv", good_rows());
  fs::create_directory(dir_ / "sub");
  fs::create_symlink("problems.csv", dir_ / "link.csv");
  fs::create_hard_link(dir_ / "problems.csv", dir_ / "hard.csv");
  const std::set<std::string> before = files();
  for (const std::vector<std::string>& outputs :
       std::vector<std::vector<std::string>>{{"-o", "problems.csv"},
                                             {"-o", "./sub/../problems.csv"},
                                             {"-o", "link.csv"},
                                             {"-o", "hard.csv"},
                                             {"-o", "r.csv", "--segments", "problems.csv"}}) {
    std::vector<std::string> args = {"batch", "problems.csv"};
    args.insert(args.end(), outputs.begin(), outputs.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << outputs[1];
    EXPECT_NE(r.err.find("is the input 'problems.csv'"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(dir_ / "problems.csv"), good_rows()) << outputs[1];
    EXPECT_EQ(files(), before) << outputs[1];
  }
}

// Checked before the input is even read: the error is the directory's, and names the
// user's path (no temporary file name).
TEST_F(CliTest, MissingOutputDirectoryIsReportedBeforeSolving) {
  write("problems.csv", good_rows() + "b,time,position,0,0,0,0,5,0,0,abc,-1,0.5,-0.5,1\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "nowhere/results.csv"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nowhere/results.csv: cannot write: directory 'nowhere' does not exist"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find(".tmp."), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::set<std::string>{"problems.csv"});

  const RunResult plan = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--limits",
                              "1,-1,0.5,-0.5,1", "--samples", "nowhere/s.csv"});
  EXPECT_EQ(plan.exit_code, 1);
  EXPECT_NE(plan.err.find("nowhere/s.csv: cannot write: directory 'nowhere' does not exist"),
            std::string::npos)
      << plan.err;
  EXPECT_EQ(plan.out, "") << "nothing solved";
}

TEST_F(CliTest, Utf8ByteOrderMarkIsAccepted) {
  write("problems.csv", "\xEF\xBB\xBF" + good_rows());
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][0], "fig2");
  EXPECT_EQ(rows[0][2], "7.5");
}

// A signal while outputs are staged (here: while a fake gnuplot is "plotting") removes the
// temporary files, and the process still dies of that signal.
class InterruptTest : public CliTest, public ::testing::WithParamInterface<int> {};

TEST_P(InterruptTest, RemovesTemporaryFilesAndDiesOfTheSignal) {
  const int signal_number = GetParam();
  const fs::path fake_bin = dir_ / "bin";
  fs::create_directories(fake_bin);
  write("bin/gnuplot", "#!/bin/sh\nexec sleep 10\n");
  fs::permissions(fake_bin / "gnuplot", fs::perms::owner_all);
  write("s.csv", "earlier samples\n");
  const std::string path = fake_bin.string() + ":/usr/bin:/bin";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // The child: default dispositions (a test runner may ignore SIGINT), then otgen.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (chdir(dir_.c_str()) != 0) _exit(127);
    // Not the test's output: the fake gnuplot outlives otgen and would hold ctest's pipe.
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd < 0 || dup2(null_fd, 1) < 0 || dup2(null_fd, 2) < 0) _exit(127);
    setenv("PATH", path.c_str(), 1);
    execl(OTGEN_CLI_PATH, "otgen", "plan", "--start", "0,0,0", "--target", "5,0,0", "--limits",
          "1,-1,0.5,-0.5,1", "--samples", "s.csv", "--plot", "p.svg", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the plot is being made: its script and the staged files exist.
  bool staged = false;
  const fs::path script = dir_ / ("p.svg.gp.tmp." + std::to_string(pid));
  for (int i = 0; i < 1500 && !staged; ++i) {  // up to 30 s (a loaded sanitizer build)
    std::error_code ignored;
    staged = fs::exists(script, ignored);
    if (!staged) usleep(20000);
  }
  EXPECT_TRUE(staged) << "otgen never staged its outputs";
  kill(pid, signal_number);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << "status " << status;
  EXPECT_EQ(files(), (std::set<std::string>{"bin/gnuplot", "s.csv"})) << "no temporary file left";
  EXPECT_EQ(read_text(dir_ / "s.csv"), "earlier samples\n");
}

INSTANTIATE_TEST_SUITE_P(CliSignals, InterruptTest, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) {
                           return info.param == SIGINT ? "SIGINT" : "SIGTERM";
                         });

// --threads splits the problems into chunks; the files are the same as with one thread, in
// the same order (calc_us, a time, aside).
TEST_F(CliTest, ThreadsGiveTheSameResultsInInputOrder) {
  fs::copy_file(fs::path(OTGEN_TEST_DATA_DIR) / "pos3_time.problems.csv", dir_ / "problems.csv");
  const auto without_times = [&](const std::string& name) {
    std::string text;
    for (std::vector<std::string> row : result_rows(name)) {
      row[3] = "";  // calc_us
      for (const std::string& field : row) text += field + ",";
      text += "\n";
    }
    return text;
  };
  ASSERT_EQ(run({"batch", "problems.csv", "-o", "r1.csv", "--segments", "s1.csv"}).exit_code, 0);
  for (const std::string threads : {"2", "3", "0"}) {
    const RunResult r = run(
        {"batch", "problems.csv", "-o", "rn.csv", "--segments", "sn.csv", "--threads", threads});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // EXPECT_TRUE, not EXPECT_EQ: gtest's diff of two large files runs out of memory.
    EXPECT_TRUE(without_times("rn.csv") == without_times("r1.csv")) << threads << " threads";
    EXPECT_TRUE(read_text(dir_ / "sn.csv") == read_text(dir_ / "s1.csv")) << threads << " threads";
  }
  const RunResult bad = run({"batch", "problems.csv", "-o", "rx.csv", "--threads", "-1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'--threads'"), std::string::npos) << bad.err;
}

// ---------------------------------------------------------------------------------------
// Problem-level errors: the problem's row gets the error status, the run goes on.

TEST_F(CliTest, HeaderOnlyFileGivesHeaderOnlyResults) {
  write("problems.csv", std::string(kHeader) + "\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir_ / "results.csv"), "id,status,duration,calc_us\n");
}

// Phase synchronization (and the straight-line mode) through the runtime: the result says
// which synchronization was applied and, on a fallback to time synchronization, why.
TEST_F(CliTest, PhaseSynchronizationReportsTheSynchronizationApplied) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "mv,phase,velocity,0,0,0,0,0,1,0,1,-1,0.5,-0.5,1\n"
                            "mv,phase,velocity,1,0,0,0,0,-1,0,1,-1,0.5,-0.5,1\n"

                            "m,phase,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "m,phase,position,1,0,0,0,2,0,0,1,-1,0.5,-0.5,1\n"
                            "c2,phase,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "c2,phase,position,1,0,0,0,2,0,0,1,-1,0.5,-0.5,0.2\n"
                            "line,straight_line,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "line,straight_line,position,1,0,0,0,2,0,0,1,-1,0.5,-0.5,0.2\n"
                            "c1,phase,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "c1,phase,position,1,0,0.3,0,2,0,0,1,-1,0.5,-0.5,1\n"
                            "t,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "t,time,position,1,0,0,0,2,0,0,1,-1,0.5,-0.5,1\n"
                            "bad,phase,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "bad,phase,position,1,0,0,0,2,0,0,-1,-1,0.5,-0.5,1\n" +
                            kFig2Row + "\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(read_text(dir_ / "results.csv"));
  ASSERT_EQ(lines.size(), 9u);
  // A multi-axis problem adds the per-axis minimum durations and the synchronization.
  EXPECT_EQ(lines[0], "id,status,duration,calc_us,per_dof_min_durations,sync_applied");
  const auto rows = result_rows("results.csv");
  const std::vector<std::vector<std::string>> expected = {
      // Velocity-interface axes on one line in velocity space (ratio -1): phase-synchronized.
      {"mv", "ok", "2.5", "phase"},
      // On one line from rest: phase-synchronized in the slower axis' 7.5 s.
      {"m", "ok", "7.5", "phase"},
      // Axis 1's jerk limit is below 2/5 of axis 0's: condition 2 fails...
      {"c2", "ok", "7.5", "time (condition 2: scaled limits)"},
      // ... but the straight line at limits both axes keep exists (slower).
      {"line", "ok", "", "straight_line"},
      {"c1", "ok", "", "time (condition 1: collinearity)"},
      {"t", "ok", "7.5", "time"},
      {"bad", "ErrorVelocityLimit", "nan", ""},
  };
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 6u) << lines[i + 1];
    EXPECT_EQ(rows[i][0], expected[i][0]);
    EXPECT_EQ(rows[i][1], expected[i][1]) << lines[i + 1];
    if (!expected[i][2].empty()) {
      EXPECT_EQ(rows[i][2], expected[i][2]) << lines[i + 1];
    }
    EXPECT_EQ(rows[i][5], expected[i][3]) << lines[i + 1];
  }
  EXPECT_GT(std::stod(rows[3][2]), 7.5);  // the straight line is slower
  EXPECT_EQ(rows[7][0], "fig2");
  EXPECT_EQ(rows[7][5], "time");  // one axis: trivially synchronized
}

// A velocity-interface problem goes to the runtime (the CLI no longer answers it
// `unsupported` itself). Needs the runtime's velocity interface: a ramp to a = 1 in 1 s and
// back to 0 in 1 s gives v = 1, so T = 2 exactly.
TEST_F(CliTest, VelocityInterfaceIsSolvedByTheRuntime) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "vel,time,velocity,0,0,0,0,123,1,0,2,-2,1,-1,1\n"
                            "velnone,none,velocity,0,0,0,0,0,1,0,2,-2,1,-1,1\n"
                            "velnone,none,velocity,1,0,0,0,0,-1,0,2,-2,1,-1,1\n");
  const RunResult r =
      run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segments.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "vel");
  EXPECT_EQ(rows[0][1], "ok");
  EXPECT_NEAR(std::stod(rows[0][2]), 2.0, 1e-12);
  // Several axes without synchronization: each axis solved with the velocity interface.
  EXPECT_EQ(rows[1][0], "velnone");
  EXPECT_EQ(rows[1][1], "ok");
  EXPECT_NEAR(std::stod(rows[1][2]), 2.0, 1e-12);
  ASSERT_EQ(rows[1].size(), 6u);
  EXPECT_EQ(split(rows[1][4], ';').size(), 2u);
  EXPECT_EQ(rows[1][5], "none");

  // The target position (123) is ignored: the segments reach v = 1, a = 0 wherever.
  std::vector<std::string> lines = lines_of(read_text(dir_ / "segments.csv"));
  ASSERT_GE(lines.size(), 3u);
  double v = 0, a = 0, sum = 0;
  std::size_t seg = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i], ',');
    ASSERT_EQ(f.size(), 5u);
    if (f[0] != "vel") continue;
    EXPECT_EQ(f[2], std::to_string(++seg));
    const double t = std::stod(f[3]), j = std::stod(f[4]);
    v += t * (a + t * j / 2);
    a += t * j;
    sum += t;
  }
  EXPECT_EQ(seg, 2u);
  EXPECT_NEAR(sum, 2.0, 1e-12);
  EXPECT_NEAR(v, 1.0, 1e-12);
  EXPECT_NEAR(a, 0.0, 1e-12);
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
  ASSERT_EQ(rows[0].size(), 6u);
  EXPECT_EQ(rows[0][1], "ok");
  EXPECT_EQ(rows[0][5], "none");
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

// The optional `target` column: a moving target is met at the earliest time, in its state
// then; the fixed target at that state takes exactly as long (it is the same problem).
TEST_F(CliTest, BatchMeetsMovingTargets) {
  write("problems.csv", std::string(kHeader) +
                            ",target\n"
                            "m,time,position,0,0,0,0,1,0.5,0,1,-1,1,-1,1,moving\n"
                            "m,time,position,1,0,0,0,2,0,0,1,-1,1,-1,1,fixed\n"
                            "fast,none,position,0,0,0,0,1,1.5,0,1,-1,1,-1,1,moving\n");
  RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][1], "ok");
  EXPECT_EQ(rows[1][1], "ErrorTargetBeyondLimits");  // faster than the axis may move
  const double t = std::stod(rows[0][2]);
  write("fixed.csv", std::string(kHeader) + "\n" + "f,none,position,0,0,0,0," +
                         fmt::format("{:.17g}", 1 + 0.5 * t) + ",0.5,0,1,-1,1,-1,1\n");
  r = run({"batch", "fixed.csv", "-o", "fixed_results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  rows = result_rows("fixed_results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(std::stod(rows[0][2]), t, 1e-9 * t);
}

// NaN as vf or af: that target component is free. Passing 5 at any velocity is faster than
// arriving at rest; two such axes time-synchronized go through Generator.
TEST_F(CliTest, BatchLeavesNanTargetComponentsFree) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "rest,none,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "pass,none,position,0,0,0,0,5,nan,nan,1,-1,0.5,-0.5,1\n"
                            "two,time,position,0,0,0,0,5,nan,nan,1,-1,0.5,-0.5,1\n"
                            "two,time,position,1,0,0,0,2,nan,0,1,-1,0.5,-0.5,1\n");
  const RunResult r =
      run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segments.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) EXPECT_EQ(row[1], "ok") << row[0];
  EXPECT_NEAR(std::stod(rows[0][2]), 7.5, 1e-12);
  EXPECT_LT(std::stod(rows[1][2]), 7.5);
  EXPECT_NEAR(std::stod(rows[2][2]), std::stod(rows[1][2]), 1e-12);  // axis 0 is the slower
}

// A degenerated start (v0 = 2 beyond vmax = 1): the segments file starts with the brake
// pre-trajectory's segments, numbers all of them 1, 2, ..., and they sum to the duration
// and reach the target from the start. Needs the runtime's brake.
TEST_F(CliTest, SegmentsIncludeTheBrakeOfADegeneratedStart) {
  write("problems.csv",
        std::string(kHeader) + "\ndeg,time,position,0,0,2,0,5,0,0,1,-1,0.5,-0.5,1\n");
  const RunResult r =
      run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segments.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0][1], "ok") << "the runtime's brake is needed";
  const double duration = std::stod(rows[0][2]);

  const std::vector<std::string> lines = lines_of(read_text(dir_ / "segments.csv"));
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0], "id,dof,seg,t,j");
  // Integrated from the start state itself, so the brake segments must come first.
  double p = 0, v = 2, a = 0, sum = 0;
  double first_j = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i], ',');
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[0], "deg");
    EXPECT_EQ(f[1], "0");
    EXPECT_EQ(f[2], std::to_string(i)) << "seg is a running index";
    const double t = std::stod(f[3]), j = std::stod(f[4]);
    EXPECT_GT(t, 0.0);
    if (i == 1) first_j = j;
    p += t * (v + t * (a / 2 + t * j / 6));
    v += t * (a + t * j / 2);
    a += t * j;
    sum += t;
  }
  EXPECT_LT(first_j, 0.0) << "the brake first decelerates";
  EXPECT_NEAR(sum, duration, 1e-12 * std::max(1.0, duration));
  EXPECT_NEAR(p, 5.0, 1e-8);
  EXPECT_NEAR(v, 0.0, 1e-8);
  EXPECT_NEAR(a, 0.0, 1e-8);
}

// batch reuses one AxisSolution, as a control loop would: a problem without a brake after
// a degenerated one must not inherit its brake. Needs the runtime to reset the brake of a
// reused solution's profiles.
TEST_F(CliTest, NoBrakeIsCarriedOverToTheNextProblem) {
  write("problems.csv", std::string(kHeader) +
                            "\ndeg,time,position,0,0,2,0,5,0,0,1,-1,0.5,-0.5,1\n" + kFig2Row +
                            "\n");
  const RunResult r =
      run({"batch", "problems.csv", "-o", "results.csv", "--segments", "segments.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], "ok");
  EXPECT_NEAR(std::stod(rows[1][2]), 7.5, 1e-12);
  const double expected_t[7] = {0.5, 1.5, 0.5, 2.5, 0.5, 1.5, 0.5};
  std::size_t seg = 0;
  double sum = 0;
  for (const std::string& line : lines_of(read_text(dir_ / "segments.csv"))) {
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != 5 || f[0] != "fig2") continue;
    ASSERT_LT(seg, 7u) << "fig2 has 7 segments, no brake";
    EXPECT_NEAR(std::stod(f[3]), expected_t[seg], 1e-12) << "segment " << seg + 1;
    sum += std::stod(f[3]);
    ++seg;
  }
  EXPECT_EQ(seg, 7u);
  EXPECT_NEAR(sum, 7.5, 1e-12);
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
  const std::string svg = read_text(dir_ / "plan.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // Units on every axis, the limits drawn, a title in words.
  for (const char* text :
       {"time t [s]", "position p [u]", "velocity v [u/s]", "acceleration a [u/s^2]",
        "jerk j [u/s^3]", "length unit of the input", "limits vmax, vmin", "limits amax, amin",
        "limit +-jmax", "Time-optimal move from p = 0 to p = 5, T = 7.5 s"}) {
    EXPECT_NE(svg.find(text), std::string::npos) << "missing '" << text << "'";
  }
  EXPECT_EQ(files(), std::set<std::string>{"plan.svg"}) << "temporary files must be removed";
}

// Needs the runtime's velocity interface.
TEST_F(CliTest, PlanVelocityInterface) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "123,1,0", "--limits",
                           "2,-2,1,-1,1", "--interface", "velocity"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("interface  velocity"), std::string::npos) << r.out;
  const std::vector<double> T = plan_values(r.out, "T");
  ASSERT_EQ(T.size(), 1u) << r.out;
  EXPECT_NEAR(T[0], 2.0, 1e-12);
  EXPECT_TRUE(plan_values(r.out, "brake").empty()) << "no brake for a start inside the limits";
}

TEST_F(CliTest, PlanRejectsAnUnknownInterface) {
  std::vector<std::string> args = kFig2Plan;
  args.insert(args.end(), {"--interface", "torque"});
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'--interface'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'torque'"), std::string::npos) << r.err;
}

// Needs the runtime's brake: v0 = 2 beyond vmax = 1.
TEST_F(CliTest, PlanPrintsTheBrakeOfADegeneratedStart) {
  const RunResult r =
      run({"plan", "--start", "0,2,0", "--target", "5,0,0", "--limits", "1,-1,0.5,-0.5,1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> brake = plan_values(r.out, "brake");
  const std::vector<double> brake_j = plan_values(r.out, "brake_j");
  ASSERT_EQ(brake.size(), 2u) << r.out;
  ASSERT_EQ(brake_j.size(), 2u) << r.out;
  EXPECT_GT(brake[0] + brake[1], 0.0);
  const std::vector<double> t = plan_values(r.out, "t1..t7");
  const std::vector<double> T = plan_values(r.out, "T");
  ASSERT_EQ(t.size(), 7u) << r.out;
  ASSERT_EQ(T.size(), 1u) << r.out;
  double sum = brake[0] + brake[1];
  for (const double x : t) sum += x;
  EXPECT_NEAR(sum, T[0], 1e-12 * std::max(1.0, T[0])) << "T includes the brake";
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

// The rest of the line of `out` that starts with `key` and a space (e.g. "[1] T"), without
// the padding; nullopt without such a line.
std::optional<std::string> plan_text(const std::string& out, const std::string& key) {
  for (const std::string& line : lines_of(out)) {
    if (line.size() <= key.size() || line.compare(0, key.size(), key) != 0 ||
        line[key.size()] != ' ') {
      continue;
    }
    const std::size_t begin = line.find_first_not_of(' ', key.size());
    return begin == std::string::npos ? std::string() : line.substr(begin);
  }
  return std::nullopt;
}

// The number on the line `key` of `out` (NaN without one).
double plan_number(const std::string& out, const std::string& key) {
  const std::optional<std::string> text = plan_text(out, key);
  return text ? std::stod(*text) : std::nan("");
}

constexpr const char* kFig2Limits = "1,-1,0.5,-0.5,1";

// Three rest-to-rest axes, one --limits for all: time-synchronized (the default) in the
// slowest axis' own minimum (Fig. 2's 5 m: 7.5 s); every axis ends at T, at its target.
TEST_F(CliTest, PlanTimeSynchronizesThreeAxes) {
  const std::vector<double> targets = {5.0, 2.0, -1.0};
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--start", "0,0,0",
                           "--target", "2,0,0", "--start", "1,0,0", "--target", "-1,0,0",
                           "--limits", kFig2Limits, "--samples", "samples.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(plan_text(r.out, "axes"), "3") << r.out;
  EXPECT_EQ(plan_text(r.out, "sync"), "time") << r.out;
  const double T = plan_number(r.out, "T");
  EXPECT_NEAR(T, 7.5, 1e-12) << r.out;
  double slowest = 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::string axis = "[" + std::to_string(k) + "] ";
    const double min_T = plan_number(r.out, axis + "min_T");
    EXPECT_LE(min_T, T + 1e-12) << r.out;
    slowest = std::max(slowest, min_T);
    EXPECT_EQ(plan_number(r.out, axis + "T"), T) << "axis " << k << " ends at T\n" << r.out;
    EXPECT_TRUE(plan_text(r.out, axis + "signs")) << r.out;
    EXPECT_TRUE(plan_text(r.out, axis + "t1..t7")) << r.out;
    EXPECT_TRUE(plan_text(r.out, axis + "valid")) << r.out;
    std::istringstream final_state(plan_text(r.out, axis + "final").value_or(""));
    std::string p_word;
    double p = std::nan("");
    final_state >> p_word >> p;
    EXPECT_NEAR(p, targets[k], 1e-9) << r.out;
  }
  EXPECT_EQ(slowest, T) << "T is the slowest axis' minimum";
  EXPECT_LT(plan_number(r.out, "[1] min_T"), T) << "the 2 m axis alone is faster";

  const std::vector<std::string> lines = lines_of(read_text(dir_ / "samples.csv"));
  ASSERT_EQ(lines.size(), 1001u);
  EXPECT_EQ(lines[0], "t,p_0,v_0,a_0,j_0,p_1,v_1,a_1,j_1,p_2,v_2,a_2,j_2");
  const std::vector<std::string> first = split(lines[1], ',');
  const std::vector<std::string> last = split(lines.back(), ',');
  ASSERT_EQ(first.size(), 13u);
  ASSERT_EQ(last.size(), 13u);
  EXPECT_EQ(std::stod(first[0]), 0.0);
  EXPECT_NEAR(std::stod(first[9]), 1.0, 1e-12) << "axis 2 starts at 1";
  EXPECT_EQ(std::stod(last[0]), T);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    EXPECT_NEAR(std::stod(last[1 + 4 * k]), targets[k], 1e-9) << "p_" << k;
    EXPECT_NEAR(std::stod(last[2 + 4 * k]), 0.0, 1e-9) << "v_" << k;
    EXPECT_NEAR(std::stod(last[3 + 4 * k]), 0.0, 1e-9) << "a_" << k;
  }
  EXPECT_EQ(files(), std::set<std::string>{"samples.csv"});
}

// Collinear rest-to-rest axes (per-axis --limits, one --interface for all): phase.
TEST_F(CliTest, PlanPhaseSynchronizesCollinearAxes) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--limits", kFig2Limits,
                           "--start", "0,0,0", "--target", "2,0,0", "--limits", kFig2Limits,
                           "--interface", "position", "--sync", "phase"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(plan_text(r.out, "axes"), "2") << r.out;
  EXPECT_EQ(plan_text(r.out, "sync"), "phase") << r.out;
  EXPECT_NEAR(plan_number(r.out, "T"), 7.5, 1e-12) << r.out;
  EXPECT_NEAR(plan_number(r.out, "[1] T"), 7.5, 1e-12) << r.out;
  // Homothetic: the same phase durations on both axes.
  EXPECT_EQ(plan_text(r.out, "[0] t1..t7"), plan_text(r.out, "[1] t1..t7")) << r.out;
}

// A start velocity off the line: condition 1 fails, time synchronization instead (worded
// as otgen batch's sync_applied column).
TEST_F(CliTest, PlanReportsThePhaseFallback) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--start", "0,0.3,0",
                           "--target", "2,0,0", "--limits", kFig2Limits, "--sync", "phase"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(plan_text(r.out, "sync"), "time (condition 1: collinearity)") << r.out;
  EXPECT_NEAR(plan_number(r.out, "[1] T"), plan_number(r.out, "T"), 1e-12) << r.out;
}

// Without synchronization each axis keeps its own duration; T is the longest.
// A target 1 ahead moving away at 0.5 (limits 1): met at the earliest time, in its state then.
TEST_F(CliTest, PlanMeetsAMovingTarget) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "1,0.5,0", "--limits",
                           "1,-1,1,-1,1", "--target-motion", "moving"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double t = plan_number(r.out, "T");
  EXPECT_NEAR(plan_number(r.out, "[0] T"), t, 1e-12) << r.out;
  // Where the target is then: p = 1 + 0.5 T, v = 0.5.
  EXPECT_EQ(plan_text(r.out, "[0] final"),
            fmt::format("p {} v 0.5 a 0", otgen::cli::format_double(1 + 0.5 * t)))
      << r.out;
  const RunResult bad = run({"plan", "--start", "0,0,0", "--target", "1,2,0", "--limits",
                             "1,-1,1,-1,1", "--target-motion", "moving"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("ErrorTargetBeyondLimits"), std::string::npos) << bad.err;
}

// Two axes through two waypoints: three legs, each ending where its waypoint is.
TEST_F(CliTest, PlanThroughWaypoints) {
  const RunResult r =
      run({"plan", "--start", "0,0,0", "--target", "3,0,0", "--start", "0,0,0", "--target",
           "-1,0,0", "--limits", "1,-1,1,-1,1", "--waypoint", "1,0.5,0", "--waypoint", "2,0,0",
           "--waypoint", "2,0.5,0", "--waypoint", "0,-0.5,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(plan_number(r.out, "legs"), 3.0) << r.out;
  EXPECT_EQ(plan_text(r.out, "[0.0] final"), "p 1 v 0.5 a 0") << r.out;
  EXPECT_EQ(plan_text(r.out, "[0.1] final"), "p 2 v 0 a 0") << r.out;
  EXPECT_EQ(plan_text(r.out, "[1.1] final"), "p 0 v -0.5 a 0") << r.out;
  EXPECT_EQ(plan_text(r.out, "[2.0] final"), "p 3 v 0 a 0") << r.out;
  // Time-synchronized legs begin together.
  EXPECT_EQ(plan_number(r.out, "[1.0] begin"), plan_number(r.out, "[1.1] begin")) << r.out;
  const RunResult odd =
      run({"plan", "--start", "0,0,0", "--target", "3,0,0", "--start", "0,0,0", "--target",
           "-1,0,0", "--limits", "1,-1,1,-1,1", "--waypoint", "1,0.5,0"});
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.err.find("once per axis for each waypoint"), std::string::npos) << odd.err;
}

TEST_F(CliTest, PlanWithoutSynchronization) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--start", "0,0,0",
                           "--target", "2,0,0", "--limits", kFig2Limits, "--sync", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(plan_text(r.out, "sync"), "none") << r.out;
  EXPECT_NEAR(plan_number(r.out, "T"), 7.5, 1e-12) << r.out;
  EXPECT_EQ(plan_number(r.out, "[1] T"), plan_number(r.out, "[1] min_T")) << r.out;
  EXPECT_LT(plan_number(r.out, "[1] T"), 7.5) << r.out;
}

// Needs gnuplot: one curve per axis, no temporary files left.
TEST_F(CliTest, PlanPlotsSeveralAxes) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--start", "0,0,0",
                           "--target", "2,0,0", "--limits", kFig2Limits, "--plot", "plan.svg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = read_text(dir_ / "plan.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("axis 1"), std::string::npos) << "a curve per axis";
  EXPECT_EQ(files(), std::set<std::string>{"plan.svg"}) << "temporary files must be removed";
}

struct PlanUsageCase {
  std::string name;
  std::vector<std::string> args;  // after "plan"; --samples and --plot are appended
  std::vector<std::string> messages;
};

void PrintTo(const PlanUsageCase& c, std::ostream* os) { *os << c.name; }

class PlanUsageErrorTest : public CliTest, public ::testing::WithParamInterface<PlanUsageCase> {};

std::vector<PlanUsageCase> plan_usage_cases() {
  const std::vector<std::string> two_axes = {"--start", "0,0,0", "--target", "5,0,0",
                                             "--start", "0,0,0", "--target", "2,0,0"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = two_axes;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  std::vector<std::string> too_many;
  for (int k = 0; k < 33; ++k) too_many.insert(too_many.end(), {"--start", "0,0,0"});
  return {
      {"TargetMissingForAnAxis",
       {"--start", "0,0,0", "--target", "5,0,0", "--start", "0,0,0", "--limits", kFig2Limits},
       {"'--target' given 1 time for 2 axes", "once per axis"}},
      {"ThreeLimitsForTwoAxes",
       with({"--limits", kFig2Limits, "--limits", kFig2Limits, "--limits", kFig2Limits}),
       {"'--limits' given 3 times for 2 axes", "once for all axes or once per axis"}},
      {"TwoInterfacesForThreeAxes",
       {"--start", "0,0,0", "--target", "5,0,0", "--start", "0,0,0", "--target", "2,0,0", "--start",
        "0,0,0", "--target", "1,0,0", "--limits", kFig2Limits, "--interface", "position",
        "--interface", "velocity"},
       {"'--interface' given 2 times for 3 axes"}},
      {"UnknownSync",
       with({"--limits", kFig2Limits, "--sync", "diagonal"}),
       {"'--sync'", "'diagonal'", "time, phase, straight_line or none"}},
      {"BadNumberNamesTheAxis",
       with({"--limits", kFig2Limits, "--limits", "1,-1,0.5,x,1"}),
       {"'--limits' (axis 1)", "'amin'"}},
      {"BadSharedNumberNamesNoAxis",
       with({"--limits", "1,-1,0.5,x,1"}),
       {"option '--limits': field 'amin'"}},
      {"TooManyAxes", too_many, {"33 axes", "at most 32"}},
  };
}

TEST_P(PlanUsageErrorTest, FailsWithMessageAndNoOutput) {
  std::vector<std::string> args = {"plan"};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  args.insert(args.end(), {"--samples", "samples.csv"});
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  for (const std::string& message : GetParam().messages) {
    EXPECT_NE(r.err.find(message), std::string::npos) << "want '" << message << "' in " << r.err;
  }
  EXPECT_TRUE(files().empty());
}

INSTANTIATE_TEST_SUITE_P(CliPlan, PlanUsageErrorTest, ::testing::ValuesIn(plan_usage_cases()),
                         [](const auto& info) { return info.param.name; });

// An axis' invalid limits name the axis; nothing is planned or written.
TEST_F(CliTest, PlanNamesTheAxisOfAnInvalidProblem) {
  const RunResult r = run({"plan", "--start", "0,0,0", "--target", "5,0,0", "--limits", kFig2Limits,
                           "--start", "0,0,0", "--target", "2,0,0", "--limits", "-1,-1,0.5,-0.5,1",
                           "--samples", "samples.csv"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("axis 1: ErrorVelocityLimit"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(files().empty());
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
                                         "m-0,phase,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n" +
                                         "m-0,phase,position,1,0,0,0,1,0,0,1,-1,0.5,-0.5,1\n");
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
  // The phase-synchronized set is solved (both axes on one line: phase-synchronized in 7.5 s).
  EXPECT_NE(accuracy.find("| multi | 1 | 0 | 0 | 1 | 1 | 1 |"), std::string::npos) << accuracy;
  EXPECT_NE(r.out.find("accuracy.md"), std::string::npos) << r.out;
}

// The cells of the accuracy table's row for `set` (between the '|'), or empty.
std::vector<std::string> accuracy_row(const std::string& markdown, const std::string& set) {
  for (const std::string& line : lines_of(markdown)) {
    if (!line.starts_with("| " + set + " | ")) continue;
    std::vector<std::string> cells;
    for (std::string cell : split(line, '|')) {
      const std::size_t begin = cell.find_first_not_of(' ');
      const std::size_t end = cell.find_last_not_of(' ');
      cells.push_back(begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1));
    }
    return {cells.begin() + 1, cells.end() - (line.ends_with("|") ? 1 : 0)};
  }
  return {};
}

constexpr const char* kNewFamiliesJson = R"([
  {"solver": "position_step1_uddu_acc0_acc1_vel", "case": "UDDU ACC0_ACC1_VEL", "step": 1,
   "degree": 0, "candidates": 1,
   "ops": {"add": 10, "mul": 8, "div": 3, "sqrt": 0, "other": 0, "total": 21},
   "per_switching_time": {"t1": 1, "t2": 4, "t3": 1, "t4": 12, "t5": 1, "t6": 4, "t7": 1}},
  {"solver": "velocity_step1_ud_acc0", "case": "UD ACC0", "step": 1, "degree": 0, "candidates": 1,
   "ops": {"add": 6, "mul": 5, "div": 1, "sqrt": 0, "other": 0, "total": 12},
   "per_switching_time": {"t1": 1, "t2": 10, "t3": 1, "t4": 0, "t5": 0, "t6": 0, "t7": 0}},
  {"solver": "velocity_step1_ud_none", "case": "UD NONE", "step": 1, "degree": 0, "candidates": 1,
   "ops": {"add": 7, "mul": 5, "div": 1, "sqrt": 1, "other": 0, "total": 14},
   "per_switching_time": {"t1": 3, "t2": 0, "t3": 11, "t4": 0, "t5": 0, "t6": 0, "t7": 0}},
  {"solver": "position_brake_vel_to_vmax", "case": "brake VEL_TO_VMAX", "step": 1, "degree": 0,
   "candidates": 1, "ops": {"add": 3, "mul": 3, "div": 0, "sqrt": 1, "other": 1, "total": 8},
   "per_switching_time": {"t1": 8, "t2": 0, "t3": 0, "t4": 0, "t5": 0, "t6": 0, "t7": 0}}
]
)";

TEST_F(ReportTest, ListsVelocityAndBrakeSolversWithoutABeulMatch) {
  write_inputs(kNewFamiliesJson);
  write("data/beul_table3.csv",
        std::string(kBeulTable) +
            "Degenerated Case 1,degenerated ACC0_ACC1_VEL,2,13,1,84,1,14,2,1,117,\n");
  const RunResult r = run_report();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_text(dir_ / "out/op_counts.md");
  for (const std::string row :
       {"| `velocity_step1_ud_acc0` | UD ACC0 | 1 |", "| `velocity_step1_ud_none` | UD NONE | 1 |",
        "| `position_brake_vel_to_vmax` | brake VEL_TO_VMAX | 1 |"}) {
    const std::size_t at = md.find(row);
    ASSERT_NE(at, std::string::npos) << row << "\n" << md;
    const std::string line = md.substr(at, md.find('\n', at) - at);
    EXPECT_TRUE(line.ends_with("| — |")) << line;  // no Beul & Behnke row beside it
    EXPECT_EQ(line.find(" / "), std::string::npos) << line;
  }
  EXPECT_NE(md.find("21 / 123"), std::string::npos) << md;  // the position case still matches
  // The Degenerated row stays among the cases without an otgen solver, with the reason.
  const std::size_t unmatched = md.find("without an otgen solver");
  ASSERT_NE(unmatched, std::string::npos) << md;
  EXPECT_GT(md.find("| Degenerated Case 1 |"), unmatched) << md;
  EXPECT_NE(md.find("pre-trajectory", unmatched), std::string::npos) << md;
  EXPECT_NE(r.out.find("4 solvers"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 beside a Beul & Behnke case"), std::string::npos) << r.out;
}

// Needs the runtime's velocity interface: a velocity-only set has no position error to
// report, and the text explains what is compared.
TEST_F(ReportTest, VelocitySetComparesVelocityAndAccelerationOnly) {
  write_inputs();
  write("data/vel.problems.csv", std::string(kHeader) + "\n" +
                                     "v-0,time,velocity,0,0,0,0,123,1,0,2,-2,1,-1,1\n" +
                                     "v-1,time,velocity,0,0,0,0,0,-1,0,2,-2,1,-1,1\n");
  write("data/vel.reference.csv", "id,status,duration\nv-0,ok,2\nv-1,ok,2\n");
  const RunResult r = run_report();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = read_text(dir_ / "out/accuracy.md");
  const std::vector<std::string> row = accuracy_row(md, "vel");
  ASSERT_EQ(row.size(), 17u) << md;
  EXPECT_EQ(row[4], "2") << "ok";
  EXPECT_EQ(row[6], "2") << "match";
  EXPECT_EQ(row[12], "—") << "max Δp: the position is free";
  EXPECT_EQ(row[15], "0") << "max limit excess";
  EXPECT_EQ(row[16], "0") << "malformed";
  EXPECT_NE(md.find("position is free"), std::string::npos);
  EXPECT_NE(md.find("brake"), std::string::npos);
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
// Unit tests of the long-double profile check (hand-made profiles: no solver needed).

otgen::AxisProblem degenerated_problem() {
  otgen::AxisProblem problem;
  problem.start = {0, 2, 0};  // v0 = 2 beyond vmax = 1
  problem.limits = {1, -1, 0.5, -0.5, 1};
  return problem;
}

// Brake: j = -1 for 0.5 s (a -> amin), then hold amin for 1.75 s (v -> vmax = 1); then
// phase 1 brings a back to 0 and phase 4 cruises. The target is the exact end state.
otgen::Profile braked_profile(otgen::AxisProblem& problem) {
  otgen::Profile profile;
  profile.start = problem.start;
  profile.brake_t = {0.5, 1.75};
  profile.brake_j = {-1, 0};
  profile.t = {0.5, 0, 0, 1, 0, 0, 0};
  profile.j = {1, 0, 0, 0, 0, 0, 0};
  profile.duration = 3.75;
  double p = problem.start.p, v = problem.start.v, a = problem.start.a;
  const auto step = [&](double t, double j) {
    p += t * (v + t * (a / 2 + t * j / 6));
    v += t * (a + t * j / 2);
    a += t * j;
  };
  for (std::size_t k = 0; k < 2; ++k) step(profile.brake_t[k], profile.brake_j[k]);
  for (std::size_t k = 0; k < 7; ++k) step(profile.t[k], profile.j[k]);
  problem.target = {p, v, a};
  return profile;
}

// What otgen report takes from the verifier: from the problem's start, the brake first, the
// profile's duration against its segments, the excess beyond the start's own.
TEST(ReportProfileCheck, IntegratesTheBrakeFirstAndSeparatesTheStartExcess) {
  otgen::AxisProblem problem = degenerated_problem();
  const otgen::Profile profile = braked_profile(problem);
  EXPECT_EQ(problem.target.v, 0.875);
  const VerifyReport c = verify_profile(problem, profile);
  EXPECT_FALSE(c.duration_mismatch);
  EXPECT_LT(c.error_p, 1e-12);
  EXPECT_LT(c.error_v, 1e-12);
  EXPECT_LT(c.error_a, 1e-12);
  EXPECT_EQ(c.start_violation, 1.0);       // (2 - 1) / 1
  EXPECT_EQ(excess_beyond_start(c), 0.0);  // v only falls from its start value
  EXPECT_TRUE(ok(c, tolerances_for(problem))) << failures(c, tolerances_for(problem));

  // Without the brake segments the durations no longer sum to T and the target is missed.
  otgen::Profile no_brake = profile;
  no_brake.brake_t = {0, 0};
  const VerifyReport d = verify_profile(problem, no_brake);
  EXPECT_TRUE(d.duration_mismatch);
  EXPECT_GT(d.error_v, 0.1);
  EXPECT_NE(failures(d, tolerances_for(problem)).find("the profile says 3.75"), std::string::npos);

  // The problem's start counts, not the one the profile carries.
  otgen::Profile moved = profile;
  moved.start.v = 0;
  EXPECT_EQ(verify_profile(problem, moved).error_v, c.error_v);
}

TEST(ReportProfileCheck, ReportsExcessBeyondTheStartsOwn) {
  otgen::AxisProblem problem = degenerated_problem();
  otgen::Profile profile;
  profile.brake_t = {0.5, 0};  // accelerates first: v rises from 2 to 2.125, then to 2.25
  profile.brake_j = {1, 0};
  profile.t = {0.5, 0, 0, 0, 0, 0, 0};
  profile.j = {-1, 0, 0, 0, 0, 0, 0};
  profile.duration = 1.0;
  const VerifyReport c = verify_profile(problem, profile);
  EXPECT_FALSE(c.duration_mismatch);
  EXPECT_NEAR(excess_beyond_start(c), 0.25, 1e-15);  // (2.25 - 2) / vmax

  // Inside the limits but a0 carries v over vmax: v0 + a0^2 / (2 jmax) is unavoidable.
  problem.start = {0, 0.9, 0.5};
  profile.brake_t = {0, 0};
  profile.t = {0.5, 0, 0, 0, 0, 0, 0};
  profile.j = {-1, 0, 0, 0, 0, 0, 0};
  profile.duration = 0.5;
  const VerifyReport d = verify_profile(problem, profile);
  ASSERT_FALSE(d.checkpoints.empty());
  EXPECT_NEAR(d.checkpoints.front().committed[0], 0.025, 1e-15);
  EXPECT_NEAR(excess_beyond_start(d), 0.0, 1e-15);
}

TEST(ReportProfileCheck, VelocityInterfaceIgnoresPositionAndVelocityLimits) {
  otgen::AxisProblem problem;
  problem.start = {0, 0, 0};
  problem.target = {123, 3, 0};  // the position is free; v = 3 is beyond vmax = 1
  problem.limits = {1, -1, 1, -1, 1};
  problem.interface = otgen::Interface::Velocity;
  otgen::Profile profile;
  profile.t = {1, 2, 1, 0, 0, 0, 0};
  profile.j = {1, 0, -1, 0, 0, 0, 0};
  profile.duration = 4;
  const VerifyReport c = verify_profile(problem, profile);
  EXPECT_TRUE(ok(c, tolerances_for(problem))) << failures(c, tolerances_for(problem));
  EXPECT_LT(c.error_v, 1e-15);
  EXPECT_EQ(excess_beyond_start(c, /*check_velocity_limits=*/false), 0.0);
  // The acceleration limit still counts.
  problem.limits.amax = 0.5;
  EXPECT_NEAR(excess_beyond_start(verify_profile(problem, profile), false), 1.0, 1e-15);
  // The same profile with the position interface misses p and exceeds vmax.
  problem.interface = otgen::Interface::Position;
  problem.limits.amax = 1;
  const VerifyReport d = verify_profile(problem, profile);
  EXPECT_FALSE(ok(d, tolerances_for(problem)));
  EXPECT_GT(d.error_p, 100.0);
  EXPECT_NEAR(excess_beyond_start(d), 2.0, 1e-12);  // less the rounding the verifier allows
}

TEST(OpCountReport, NewFamiliesNeverMatchABeulRow) {
  const std::vector<otgen::cli::BeulRow> beul = {
      {"Case 7", "UDDU ACC0", {}, {}, {}, ""},
      {"Degenerated Case 1", "degenerated ACC0_ACC1_VEL", {}, {}, {}, ""}};
  otgen::cli::SolverOpCounts s;
  s.step = 1;
  s.solver = "position_step1_uddu_acc0";
  s.case_name = "UDDU ACC0";
  EXPECT_EQ(otgen::cli::match_beul_row(s, beul), &beul[0]);
  s.solver = "velocity_step1_uddu_acc0";  // even if a velocity case were named alike
  EXPECT_EQ(otgen::cli::match_beul_row(s, beul), nullptr);
  s.solver = "position_brake_acc_to_amax";
  s.case_name = "brake ACC_TO_AMAX";
  EXPECT_EQ(otgen::cli::match_beul_row(s, beul), nullptr);
  s.solver = "position_step1_something_new";
  s.case_name = "SOMETHING NEW";
  EXPECT_EQ(otgen::cli::match_beul_row(s, beul), nullptr);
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

// Schema errors name the entry and the key; syntax errors the line and column.
TEST(OpCountsReader, RejectsSchemaErrorsNamingWhere) {
  std::string json = kOpCountsJson;
  json.replace(json.find("\"degree\": 0"), 11, "\"degree\": -1");
  EXPECT_NE(error_of(json).find("entry 0 ('position_step1_uddu_acc0_acc1_vel')"), std::string::npos)
      << error_of(json);
  EXPECT_NE(error_of(json).find("'degree'"), std::string::npos) << error_of(json);

  json = kOpCountsJson;
  json.replace(json.find("\"t7\": 1"), 7, "\"t8\": 1");
  EXPECT_NE(error_of(json).find("'t7'"), std::string::npos) << error_of(json);

  EXPECT_NE(error_of("{}").find("expected an array"), std::string::npos);
  EXPECT_NE(error_of("[1,]").find("op_counts.json:1:4:"), std::string::npos) << error_of("[1,]");
  EXPECT_NE(error_of("[] x").find("op_counts.json:1:"), std::string::npos) << error_of("[] x");
  EXPECT_NE(error_of(R"([{"solver": "a", "solver": "b"}])").find("'solver' appears twice"),
            std::string::npos);
}

}  // namespace

// Time-synchronized axes end together: the faster axis gets a profile of the slower one's
// minimum (Beul & Behnke's Fig. 2 limits: 7.5 s for the 5 m axis).
TEST_F(CliTest, TimeSynchronizedAxesShareTheDuration) {
  write("problems.csv", std::string(kHeader) +
                            "\n"
                            "m,time,position,0,0,0,0,5,0,0,1,-1,0.5,-0.5,1\n"
                            "m,time,position,1,0,0,0,1,0,0,1,-1,0.5,-0.5,1\n");
  const RunResult r = run({"batch", "problems.csv", "-o", "results.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = result_rows("results.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][1], "ok");
  EXPECT_EQ(rows[0][2], "7.5");
}
