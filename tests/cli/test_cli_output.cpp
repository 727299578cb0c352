// Output folders that hold a complete result or nothing: failed writes, interrupts, a killed
// run's leftovers, the -o path checked before the run; the command line's verb and option
// checks; the progress bar's run-time estimate.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/mount.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "apps/checked_file.h"
#include "apps/output_error.h"
#include "apps/progress_bar.h"
#include "cli_runner.h"

using vmbeam::test::run_shell;
using vmbeam::test::run_vmbeam;
using vmbeam::test::start_vmbeam;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A fresh, empty folder for one test (ctest runs tests in parallel processes), removed at
// the end of the test.
struct Scratch {
  fs::path path;
  explicit Scratch(const std::string& name)
      : path(fs::temp_directory_path() / ("vmbeam_output_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Every entry under `dir` (hidden ones included), with the bytes of each file: two snapshots
// are equal only if nothing was added, removed or changed.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    s[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? read_text(e.path()) : "<folder>";
  return s;
}

// Staging folders `.NAME.partial-*` of the target `dir`, beside it and inside it.
std::vector<std::string> staging_folders(const fs::path& dir) {
  const std::string prefix = "." + dir.filename().string() + ".partial-";
  std::vector<std::string> found;
  for (const fs::path& where : {dir.parent_path(), dir}) {
    std::error_code ec;
    for (fs::directory_iterator it(where, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename().string().rfind(prefix, 0) == 0) found.push_back(it->path().string());
  }
  return found;
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// Rows of a CSV file after its header.
std::size_t rows(const fs::path& csv) { return lines(read_text(csv)) - 1; }

// A short run (41 steps, under 10 KB per file) whose files make the "earlier result".
const std::string short_run = " --set solver.t_end=0.0002";
// A run of about 200,000 steps (5 s here), with no output between t = 0 and the end, so
// only a check made every step can stop it early.
const std::vector<std::string> long_run_sets = {"--set", "solver.t_end=1", "--set", "output.every=10000000",
                                                "--set", "output.shape_times=[]"};

}  // namespace

// ---------------------------------------------------------------------------------------
// The checked writer.

// /dev/full fails every write with ENOSPC: the error carries the path and strerror(ENOSPC),
// whether the failure shows in a write (more than the 64 KiB buffer) or only at close.
TEST(CheckedFile, FullDeviceIsReportedWithPathAndReason) {
  using vmbeam::app::CheckedFile;
  using vmbeam::app::OutputError;
  {
    CheckedFile f("/dev/full");
    try {
      for (int i = 0; i < 10000; ++i) f.write(std::string(100, 'x'));
      FAIL() << "1 MB written to /dev/full without an error";
    } catch (const OutputError& e) {
      EXPECT_EQ(e.path(), fs::path("/dev/full"));
      EXPECT_EQ(e.reason(), std::strerror(ENOSPC));
      EXPECT_EQ(std::string(e.what()), std::string("/dev/full: ") + std::strerror(ENOSPC));
    }
  }
  CheckedFile f("/dev/full");
  f.write("t,x\n");  // buffered: nothing reaches the device yet
  try {
    f.close();
    FAIL() << "close() of a file on /dev/full succeeded";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.reason(), std::strerror(ENOSPC));
  }
}

// What is written arrives byte for byte, across several buffer refills (3 x 64 KiB plus a
// part), through both the text and the stream interfaces.
TEST(CheckedFile, WritesEveryByte) {
  const Scratch scratch("checked_bytes");
  const fs::path& dir = scratch.path;
  std::string expected;
  {
    vmbeam::app::CheckedFile f(dir / "a.csv");
    f.precision(12);
    for (int i = 0; i < 20000; ++i) {
      f.write("row,");
      f.write([&](std::ostream& os) { os << i * 0.1 << '\n'; });
      std::ostringstream ref;
      ref.precision(12);
      ref << "row," << i * 0.1 << '\n';
      expected += ref.str();
    }
    f.close();
  }
  ASSERT_GT(expected.size(), 3u * 65536u);
  EXPECT_EQ(read_text(dir / "a.csv"), expected);
}

// ---------------------------------------------------------------------------------------
// A failed write is exit 1 with the path and the reason, and leaves DIR as it was.

class FailedWrite : public ::testing::TestWithParam<std::string> {};

// Under a file-size limit (ulimit -f 64 is 64 blocks of 512 bytes in dash, 32 KiB; SIGXFSZ
// ignored, so write(2) fails with EFBIG) every verb's history file overflows. Before, the verb
// said it wrote its files and exited 0 with history.csv cut at 32 KiB.
TEST_P(FailedWrite, FileSizeLimitKeepsTheEarlierResult) {
  const std::string verb = GetParam();
  const Scratch base("fsize_" + verb);
  const fs::path dir = base.path / "out";
  ASSERT_EQ(run_vmbeam(verb + " meshes/paper.toml -o " + dir.string() + short_run).status, 0);
  const auto before = snapshot(dir);
  ASSERT_EQ(before.size(), 3u);

  const auto r = run_shell("sh -c 'trap \"\" XFSZ; ulimit -f 64; exec " + std::string(VMBEAM_EXE) + " " + verb +
                           " meshes/paper.toml -o " + dir.string() + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind("vmbeam: failed: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(std::string(": ") + std::strerror(EFBIG) + "\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".partial-"), std::string::npos) << "the path of the file that failed: " << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
  EXPECT_TRUE(staging_folders(dir).empty());
  EXPECT_TRUE(snapshot(dir) == before) << "the earlier result changed";
}

INSTANTIATE_TEST_SUITE_P(Verbs, FailedWrite, ::testing::Values("run", "series", "compare"));

// A tmpfs mounted for the test, unmounted at the end.
class SmallDisk {
 public:
  SmallDisk(const fs::path& where, const char* options) : where_(where) {
    fs::create_directories(where_);
    if (::mount("tmpfs", where_.c_str(), "tmpfs", 0, options) != 0) error_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (error_.empty()) ::umount(where_.c_str());
  }
  const std::string& error() const { return error_; }

 private:
  fs::path where_;
  std::string error_;
};

// The real full disk (64 KiB tmpfs; mounting needs root). Before, `run` exited 0 and left
// history.csv cut mid-row and summary.json empty in place of the earlier result.
TEST(FullDisk, KeepsTheEarlierResult) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a 64 KiB tmpfs needs root";
  const Scratch base("fulldisk");
  const fs::path mnt = base.path / "mnt";
  const SmallDisk disk(mnt, "size=64k");
  if (!disk.error().empty()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.error();
  for (const std::string verb : {"run", "series", "compare"}) {
    const fs::path dir = mnt / ("out_" + verb);
    ASSERT_EQ(run_vmbeam(verb + " meshes/paper.toml -o " + dir.string() + short_run).status, 0) << verb;
    const auto before = snapshot(dir);
    const auto r = run_vmbeam(verb + " meshes/paper.toml -o " + dir.string());
    EXPECT_EQ(r.status, 1) << verb << ": " << r.err;
    EXPECT_NE(r.err.find(std::string(": ") + std::strerror(ENOSPC) + "\n"), std::string::npos) << r.err;
    EXPECT_TRUE(staging_folders(dir).empty()) << verb;
    EXPECT_TRUE(snapshot(dir) == before) << verb << ": the earlier result changed";
    fs::remove_all(dir);  // room for the next verb's earlier result
  }
  // Into a folder that does not exist yet: it is not created.
  const auto r = run_vmbeam("run meshes/paper.toml -o " + (mnt / "new" / "out").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(mnt / "new"));
  EXPECT_TRUE(fs::is_empty(mnt)) << "a staging folder was left on the full disk";
}

// ---------------------------------------------------------------------------------------
// Interrupts.

struct Stopped {
  int status = -1;        // exit status, -1 if the process was killed by a signal
  double after_signal_s;  // from the signal to the end of the process
  std::string err;
};

// Starts `args`, waits until its staging folder for `dir` exists (the work is under way)
// and half a second more, then sends `sig` and waits for the process.
Stopped stop_during_run(const std::vector<std::string>& args, const fs::path& dir, int sig, const fs::path& logs) {
  const fs::path out = logs / "stdout.txt", err = logs / "stderr.txt";
  const pid_t pid = start_vmbeam(args, out.string(), err.string());
  EXPECT_GT(pid, 0);
  const auto t0 = Clock::now();
  while (staging_folders(dir).empty() && seconds_since(t0) < 30.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(staging_folders(dir).empty()) << "no staging folder appeared";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, sig);
  const auto t1 = Clock::now();
  int st = 0;
  ::waitpid(pid, &st, 0);
  Stopped s;
  s.after_signal_s = seconds_since(t1);
  s.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  s.err = read_text(err);
  return s;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// SIGINT half a second into a 5 s run with no output until its end: exit 130 within a step,
// one line on stderr, no staging folder, no DIR. Before, the process died of the signal and
// left `.out.partial-PID` behind.
TEST(Interrupt, SigintStopsTheRunAndRemovesTheStaging) {
  const Scratch scratch("sigint");
  const fs::path& base = scratch.path;
  const fs::path dir = base / "out";
  const auto s = stop_during_run(with({"run", "meshes/paper.toml", "-o", dir.string()}, long_run_sets), dir,
                                 SIGINT, base);
  EXPECT_EQ(s.status, 130) << s.err;
  // The run has about 4 s to go; the stop is asked before every step (25 us each).
  EXPECT_LT(s.after_signal_s, 2.0);
  EXPECT_EQ(lines(s.err), 1u) << s.err;
  EXPECT_NE(s.err.find("SIGINT"), std::string::npos) << s.err;
  EXPECT_TRUE(staging_folders(dir).empty());
  EXPECT_FALSE(fs::exists(dir));
}

// SIGTERM: exit 143, and an earlier result in DIR is left exactly as it was.
TEST(Interrupt, SigtermKeepsTheEarlierResult) {
  const Scratch scratch("sigterm");
  const fs::path& base = scratch.path;
  const fs::path dir = base / "out";
  ASSERT_EQ(run_vmbeam("run meshes/paper.toml -o " + dir.string() + short_run).status, 0);
  const auto before = snapshot(dir);
  const auto s = stop_during_run(with({"run", "meshes/paper.toml", "-o", dir.string()}, long_run_sets), dir,
                                 SIGTERM, base);
  EXPECT_EQ(s.status, 143) << s.err;
  EXPECT_LT(s.after_signal_s, 2.0);
  EXPECT_EQ(lines(s.err), 1u) << s.err;
  EXPECT_NE(s.err.find("SIGTERM"), std::string::npos) << s.err;
  EXPECT_TRUE(staging_folders(dir).empty());
  EXPECT_TRUE(snapshot(dir) == before);
}

// The series loop (7 s of output rows) and compare (the FE transient with the series in its
// observer) stop the same way.
TEST(Interrupt, SeriesAndCompareStop) {
  const Scratch scratch("sig_series");
  const fs::path& base = scratch.path;
  const std::vector<std::string> sets = {"--set", "solver.t_end=1", "--set", "output.shape_times=[]"};
  for (const auto& [verb, sig] : {std::pair<std::string, int>{"series", SIGINT}, {"compare", SIGTERM}}) {
    const fs::path dir = base / ("out_" + verb);
    const auto s = stop_during_run(with({verb, "meshes/paper.toml", "-o", dir.string()}, sets), dir, sig, base);
    EXPECT_EQ(s.status, 128 + sig) << verb << ": " << s.err;
    EXPECT_LT(s.after_signal_s, 2.0) << verb;
    EXPECT_EQ(lines(s.err), 1u) << s.err;
    EXPECT_TRUE(staging_folders(dir).empty()) << verb;
    EXPECT_FALSE(fs::exists(dir)) << verb;
  }
}

// SIGKILL cannot be handled: the killed run's staging folder stays, and the next run into the
// same DIR removes it, while a staging folder of a live process (this test's PID) is left
// alone. Into an existing DIR the same holds, and the next run replaces its own files and
// leaves the user's other files. Before, the killed runs' folders piled up.
TEST(Interrupt, SigkillLeftoversAreRemovedByTheNextRun) {
  const Scratch scratch("sigkill");
  const fs::path& base = scratch.path;
  const fs::path dir = base / "out";
  const fs::path live = base / (".out.partial-" + std::to_string(::getpid()));
  fs::create_directory(live);

  auto kill_a_run = [&] {
    const auto s = stop_during_run(with({"run", "meshes/paper.toml", "-o", dir.string()}, long_run_sets), dir,
                                   SIGKILL, base);
    EXPECT_EQ(s.status, -1);
    auto left = staging_folders(dir);
    std::erase(left, live.string());
    EXPECT_EQ(left.size(), 1u) << "the killed run's staging folder";
    return left;
  };

  // DIR does not exist: the killed run staged beside it.
  const auto stale = kill_a_run();
  auto r = run_vmbeam("run meshes/paper.toml -o " + dir.string() + short_run);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  EXPECT_TRUE(fs::exists(live));

  // DIR exists, with a file of the user's.
  std::ofstream(dir / "notes.txt") << "mine\n";
  const auto stale_inside = kill_a_run();
  r = run_vmbeam("run meshes/paper.toml -o " + dir.string() + " --set solver.t_end=0.0004");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& p : stale_inside) EXPECT_FALSE(fs::exists(p)) << p;
  EXPECT_EQ(read_text(dir / "notes.txt"), "mine\n");
  EXPECT_EQ(rows(dir / "history.csv"), 83u);  // 0.0004 / 4.9344e-6 = 81.06: t = 0 and 82 steps
  std::vector<std::string> left = staging_folders(dir);
  std::erase(left, live.string());
  EXPECT_TRUE(left.empty());
}

// ---------------------------------------------------------------------------------------
// The -o path, checked before any work.

// -o naming a file: exit 2 naming -o at once. Before, the 5 s transient ran first and the
// verb then failed with exit 1.
TEST(OutputPath, ExistingFileIsRefusedBeforeTheRun) {
  const Scratch scratch("opath_file");
  const fs::path& base = scratch.path;
  std::ofstream(base / "f") << "x";
  std::string sets;
  for (std::size_t i = 0; i < long_run_sets.size(); i += 2) sets += " --set '" + long_run_sets[i + 1] + "'";
  for (const fs::path& bad : {base / "f", base / "f" / "sub" / "out"}) {
    const auto t0 = Clock::now();
    const auto r = run_vmbeam("run meshes/paper.toml -o " + bad.string() + sets);
    // The transient alone takes about 5 s here; the check, milliseconds.
    EXPECT_LT(seconds_since(t0), 2.0) << bad;
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("vmbeam: error: -o = " + bad.string() + ": ", 0), 0u) << r.err;
  }
  EXPECT_EQ(read_text(base / "f"), "x");
}

// A folder that cannot be written (a read-only tmpfs as root, mode 0555 otherwise), as DIR
// or as the nearest existing ancestor: exit 2 naming -o. Before, `-o RO` ran the transient
// and failed with exit 1 at the final rename.
TEST(OutputPath, FolderThatCannotBeWritten) {
  const Scratch scratch("opath_ro");
  const fs::path& base = scratch.path;
  const fs::path ro = base / "ro";
  std::unique_ptr<SmallDisk> disk;
  if (::geteuid() == 0) {
    disk = std::make_unique<SmallDisk>(ro, "ro,size=64k");
    if (!disk->error().empty()) GTEST_SKIP() << "cannot mount a read-only tmpfs here: " << disk->error();
  } else {
    fs::create_directory(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                            fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  for (const fs::path& bad : {ro, ro / "a" / "out"}) {
    const auto r = run_vmbeam("run meshes/paper.toml -o " + bad.string() + short_run);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("vmbeam: error: -o = " + bad.string() + ": ", 0), 0u) << r.err;
  }
  if (!disk) fs::permissions(ro, fs::perms::owner_all);
}

// A run that fails (central difference above its stability limit, found in the first step)
// creates no parent folders: not `a/b` for `-o a/b/out`, not `out2` for `-o out2/`. The same
// paths then work for a good run: the whole folder appears, with no staging folder left.
TEST(OutputPath, FailingRunCreatesNoParents) {
  const Scratch scratch("opath_parents");
  const fs::path& base = scratch.path;
  const std::string unstable = " --set solver.method=central-difference --set solver.dt=1e-5";
  for (const std::string& given : {(base / "a" / "b" / "out").string(), (base / "out2").string() + "/"}) {
    const auto r = run_vmbeam("run meshes/paper.toml -o " + given + unstable);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(fs::is_empty(base)) << given << " left folders behind";
  }
  for (const std::string& given : {(base / "a" / "b" / "out").string(), (base / "out2").string() + "/"}) {
    const auto r = run_vmbeam("run meshes/paper.toml -o " + given + short_run);
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path dir = given.back() == '/' ? fs::path(given.substr(0, given.size() - 1)) : fs::path(given);
    EXPECT_EQ(rows(dir / "history.csv"), 42u) << given;  // 0.0002 / 4.9344e-6 = 40.5: 41 steps and t = 0
    EXPECT_TRUE(staging_folders(dir).empty());
  }
  EXPECT_EQ(snapshot(base).size(), 10u);  // a, a/b, a/b/out and its 3 files; out2 and its 3 files
}

// ---------------------------------------------------------------------------------------
// Verbs and options.

// A mistyped verb is named (before: "A subcommand is required").
TEST(CommandLine, UnknownVerbIsNamed) {
  const auto r = run_vmbeam("frobnicate meshes/paper.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown verb \"frobnicate\""), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// --time and --count: NaN, infinity, negatives, zero, fractions and text are exit 2 with a
// one-line message naming the option (before: `--time nan` exited 0 with modes.time, and the
// range errors printed the 309 digits of DBL_MAX). Valid values are used as given.
TEST(CommandLine, TimeAndCountAreChecked) {
  for (const std::string bad : {"nan", "inf", "-1", "1e400", "abc", "0.1x"}) {
    const auto r = run_vmbeam("modes meshes/paper.toml --json --time " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("vmbeam: error: --time = " + bad + ": ", 0), 0u) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
  for (const std::string bad : {"0", "-3", "2.5", "99999999999", "two"}) {
    const auto r = run_vmbeam("modes meshes/paper.toml --json --count " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("vmbeam: error: --count = " + bad + ": ", 0), 0u) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
  }
  const auto r = run_vmbeam("modes meshes/paper.toml --json --time 0.5 --count 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["time"].get<double>(), 0.5);
  EXPECT_EQ(j["axial_rad_s"].size(), 2u);
}

// ---------------------------------------------------------------------------------------
// The progress bar's run-time estimate.

// At a quarter of the run after 2 s the rate so far gives 8 s in all, 6 s to go (exact).
TEST(ProgressBar, EstimateFromTheRateSoFar) {
  const std::string line = vmbeam::app::progress_line(0.25, 0.0145, 2.0);
  EXPECT_NE(line.find(" 25.0 %"), std::string::npos) << line;
  EXPECT_NE(line.find("left 6.0 s, total 8.0 s"), std::string::npos) << line;
  EXPECT_LE(line.size(), 79u);
  EXPECT_EQ(vmbeam::app::format_duration(187.0), "3 min 07 s");
  EXPECT_EQ(vmbeam::app::format_duration(7500.0), "2 h 05 min");
}

// On a terminal (a pseudo-terminal here) the bar shows the estimated total, and it agrees
// with the wall time of the whole run measured here within 35 % (the rate is steady; start-up
// and the final writes are outside the estimate). Before, the bar had no total. The bar first
// draws after 1 s, so the run is made long enough (about 2.5 s on an idle machine) to draw.
TEST(ProgressBar, ShowsTheEstimatedTotalOnATerminal) {
  const Scratch base("bar");
  const fs::path dir = base.path / "out";
  int master = -1;
  const auto t0 = Clock::now();
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = dir.string();
    ::execl(VMBEAM_EXE, VMBEAM_EXE, "run", "meshes/paper.toml", "-o", out.c_str(), "--set", "solver.t_end=0.8",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  int st = 0;
  ::waitpid(pid, &st, 0);
  const double wall = seconds_since(t0);
  ::close(master);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << text;
  const std::regex total(R"(left ([0-9.]+) s, total ([0-9.]+) s)");
  std::vector<double> totals;
  for (std::sregex_iterator it(text.begin(), text.end(), total), end; it != end; ++it)
    totals.push_back(std::stod((*it)[2]));
  ASSERT_FALSE(totals.empty()) << "no estimated total in: " << text.substr(0, 400);
  EXPECT_NEAR(totals.back(), wall, 0.35 * wall);
}
