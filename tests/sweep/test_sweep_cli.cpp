// `vmbeam sweep` as a user runs it: study.csv against the cases' own summary.json, failing cases
// recorded while the others finish, resume, bad studies refused before any case, interrupts.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <thread>

#include "../cli/cli_runner.h"
#include "sweep_support.h"

namespace {

namespace fs = std::filesystem;
using vmbeam::test::read_file;
using vmbeam::test::run_vmbeam;
using vmbeam::test::write_file;

fs::path make_study(const std::string& name, const std::string& body) {
  const fs::path dir = vmbeam::test::fresh_folder(name);
  write_file(dir / "base.toml", vmbeam::test::sweep_base_deck());
  write_file(dir / "study.toml", "deck = \"base.toml\"\n" + body);
  return dir;
}

std::string args(const fs::path& dir, const std::string& more = "") {
  return "sweep " + (dir / "study.toml").string() + " -o " + (dir / "out").string() + " " + more;
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_ino;
}

// Hidden entries the sweep stages cases in (".case_NNNN.partial-PID" and nested ones).
std::vector<std::string> staging_left(const fs::path& out) {
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    if (!n.empty() && n[0] == '.') left.push_back(n);
  }
  return left;
}

// A grid of 3 x 2: body.I = -1 is refused when its deck is read (no process runs), and
// solver.dt = 0.5 > t_end is refused by the transient's own set-up inside the case's process.
constexpr const char* kMixedStudy = R"(
[[parameter]]
key = "body.I"
values = [92.79, -1.0, 371.16]
[[parameter]]
key = "solver.dt"
values = [4.9e-5, 0.5]
)";

TEST(SweepCli, StudyCsvHoldsEachCaseInputsAndItsOwnSummaryAndFailuresDoNotStopOthers) {
  const fs::path dir = make_study("mixed", kMixedStudy);
  const auto r = run_vmbeam(args(dir, "-j 2"));
  EXPECT_EQ(r.status, 1) << r.err;  // some cases failed; study.csv is still written
  EXPECT_NE(r.err.find("4 of 6 cases failed"), std::string::npos) << r.err;
  const auto rows = vmbeam::test::read_study(dir / "out" / "study.csv");
  ASSERT_EQ(rows.size(), 6u);
  const double I[] = {92.79, -1.0, 371.16};
  const double dt[] = {4.9e-5, 0.5};
  int done = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("case"), std::to_string(i));
    // The inputs read back as the values the study gave (exactly: the same decimal text).
    EXPECT_EQ(std::stod(row.at("body.I")), I[i / 2]);
    EXPECT_EQ(std::stod(row.at("solver.dt")), dt[i % 2]);
    const fs::path folder = dir / "out" / ("case_000" + std::to_string(i));
    if (I[i / 2] < 0.0) {
      EXPECT_EQ(row.at("status"), "failed");
      EXPECT_EQ(row.at("exit_status"), "2");
      EXPECT_EQ(row.at("error_key"), "body.I");
      EXPECT_EQ(std::stod(row.at("error_value")), -1.0);
      EXPECT_FALSE(row.at("error_reason").empty());
      EXPECT_FALSE(fs::exists(folder));
    } else if (dt[i % 2] == 0.5) {
      EXPECT_EQ(row.at("status"), "failed");
      EXPECT_EQ(row.at("exit_status"), "2");
      EXPECT_EQ(row.at("error_key"), "solver.dt");
      EXPECT_EQ(std::stod(row.at("error_value")), 0.5);
      EXPECT_FALSE(fs::exists(folder));
    } else {
      ++done;
      EXPECT_EQ(row.at("status"), "done");
      EXPECT_EQ(row.at("folder"), folder.filename().string());
      EXPECT_EQ(row.at("exit_status"), "0");
      EXPECT_EQ(row.at("error_key"), "");
      ASSERT_TRUE(fs::exists(folder / "history.csv"));
      const auto summary = nlohmann::json::parse(read_file(folder / "summary.json"));
      std::map<std::string, nlohmann::json> flat;
      vmbeam::test::flatten(summary, "", flat);
      ASSERT_GT(flat.size(), 10u);
      // Every summary figure is in its column, the same double (tolerance 0: both are the
      // shortest text that reads back as it).
      for (const auto& [name, v] : flat) {
        ASSERT_TRUE(row.count(name)) << name;
        if (v.is_number()) {
          EXPECT_EQ(std::stod(row.at(name)), v.get<double>()) << name;
        } else if (v.is_string()) {
          EXPECT_EQ(row.at(name), v.get<std::string>()) << name;
        }
      }
      const auto record = nlohmann::json::parse(read_file(folder / "case.json"));
      EXPECT_EQ(record["set"].size(), 2u);
    }
  }
  EXPECT_EQ(done, 2);
  EXPECT_TRUE(staging_left(dir / "out").empty());

  // The case equals `vmbeam run` of the base deck with the same overrides, run on its own.
  const auto alone = run_vmbeam("run " + (dir / "base.toml").string() + " --set body.I=371.16 --set solver.dt=4.9e-5 --json -o " +
                                (dir / "alone").string());
  ASSERT_EQ(alone.status, 0) << alone.err;
  const auto j = nlohmann::json::parse(alone.out);
  EXPECT_NEAR(std::stod(rows[4].at("elongation.max")), j["elongation"]["max"].get<double>(), 1e-12 * j["elongation"]["max"].get<double>());
  EXPECT_EQ(std::stod(rows[4].at("steps")), j["steps"].get<double>());
}

TEST(SweepCli, ResumeSkipsCompleteCasesAndRunsTheMissingOnes) {
  const fs::path dir = make_study("resume", "[[parameter]]\nkey = \"body.I\"\nvalues = [92.79, 371.16, 1484.64]\n");
  const fs::path out = dir / "out";
  auto r = run_vmbeam(args(dir));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string first_csv = read_file(out / "study.csv");
  const ino_t kept = inode(out / "case_0000" / "summary.json");
  const std::string kept_text = read_file(out / "case_0000" / "summary.json");

  r = run_vmbeam(args(dir));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* c : {"case_0000", "case_0001", "case_0002"}) EXPECT_NE(r.out.find(std::string(c) + " already complete"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(out / "study.csv"), first_csv);  // same figures, read from the folders

  // A missing case runs again, and a dead process's staging folder is cleared away.
  fs::remove_all(out / "case_0001");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  fs::create_directories(out / (".case_0001.partial-" + std::to_string(dead)));
  r = run_vmbeam(args(dir));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("case_0001 done"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("case_0000 done"), std::string::npos) << r.out;
  EXPECT_EQ(inode(out / "case_0000" / "summary.json"), kept);
  EXPECT_EQ(read_file(out / "case_0000" / "summary.json"), kept_text);
  EXPECT_TRUE(fs::exists(out / "case_0001" / "summary.json"));
  EXPECT_TRUE(staging_left(out).empty());
  const auto rows = vmbeam::test::read_study(out / "study.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "done");

  // A folder that holds another study's case is refused, before any case runs.
  write_file(dir / "study.toml", "deck = \"base.toml\"\n[[parameter]]\nkey = \"body.I\"\nvalues = [10.0, 20.0, 30.0]\n");
  r = run_vmbeam(args(dir));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("-o = "), std::string::npos) << r.err;
  EXPECT_EQ(read_file(out / "case_0000" / "summary.json"), kept_text);
}

void expect_refused(const std::string& name, const std::string& study, const std::string& key, const std::string& more = "") {
  const fs::path dir = make_study("bad_" + name, study);
  const auto r = run_vmbeam(args(dir, more));
  EXPECT_EQ(r.status, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find("vmbeam: error: " + key), std::string::npos) << name << ": " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << name << ": something was written";
}

TEST(SweepCli, BadStudyIsExitTwoNamingTheKeyWithNothingWritten) {
  expect_refused("unknown_study_key", "[[parameter]]\nkey = \"body.I\"\nvals = [1.0]\n", "parameter.0.vals");
  // A key the deck does not have refuses every case: the study's error, not a failed case.
  expect_refused("unknown_deck_key", "[[parameter]]\nkey = \"body.Ix\"\nvalues = [1.0, 2.0]\n", "body.Ix");
  expect_refused("every_value_bad", "[[parameter]]\nkey = \"body.I\"\nvalues = [-1.0, -2.0]\n", "body.I");
  expect_refused("bad_set", "set = [\"nokey\"]\n[[parameter]]\nkey = \"body.I\"\nvalues = [1.0]\n", "--set");
  expect_refused("zip_lengths", "combine = \"zip\"\n[[parameter]]\nkey = \"body.I\"\nvalues = [1.0, 2.0]\n[[parameter]]\nkey = \"body.E\"\nvalues = [3.0e7]\n", "parameter.1.values");
  expect_refused("jobs", "[[parameter]]\nkey = \"body.I\"\nvalues = [1.0]\n", "--jobs", "-j 0");
  expect_refused("command_line_set", "[[parameter]]\nkey = \"body.I\"\nvalues = [1.0]\n", "mesh.elemnts", "--set mesh.elemnts=3");
  const auto r = run_vmbeam("sweep /nonexistent/study.toml -o /tmp/vmbeam_sweep_never");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("STUDY"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/vmbeam_sweep_never"));
}

TEST(SweepCli, InterruptLeavesFinishedCasesIntactAndNoHalfWrittenCase) {
  // Cases of about a second each, one at a time, so that the signal comes between cases'
  // starts and ends whatever the machine's load.
  const fs::path dir = make_study("interrupt",
                                  "set = [\"mesh.elements=100\", \"solver.t_end=0.1\", \"solver.dt=4.9344e-6\"]\n"
                                  "[[parameter]]\nkey = \"body.I\"\nvalues = [92.79, 164.96, 371.16, 1484.64]\n");
  const fs::path out = dir / "out";
  const pid_t pid = vmbeam::test::start_vmbeam({"sweep", (dir / "study.toml").string(), "-o", out.string(), "-j", "1"},
                                               (dir / "stdout.txt").string(), (dir / "stderr.txt").string());
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "case_0000") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(fs::exists(out / "case_0000"));
  ::kill(pid, SIGTERM);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 143) << read_file(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(out / "study.csv"));
  EXPECT_TRUE(staging_left(out).empty());
  int complete = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_TRUE(fs::exists(e.path() / "case.json")) << e.path();
    EXPECT_TRUE(nlohmann::json::parse(read_file(e.path() / "summary.json")).is_object()) << e.path();
    ++complete;
  }
  EXPECT_GE(complete, 1);
  EXPECT_LT(complete, 4);
  // The same command resumes: the finished cases are kept, the others run.
  const auto r = run_vmbeam(args(dir));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("case_0000 already complete"), std::string::npos) << r.out;
  EXPECT_EQ(vmbeam::test::read_study(out / "study.csv").size(), 4u);
}

}  // namespace
