#include "apps/sweep_cases.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <fstream>
#include <string_view>
#include <thread>

#include "apps/checked_file.h"
#include "apps/deck.h"
#include "apps/input_error.h"
#include "apps/interrupt.h"
#include "apps/output_error.h"
#include "apps/verbs.h"

extern char** environ;

namespace vmbeam::app {

namespace fs = std::filesystem;

namespace {

// The descriptor on which a case's child reports its error to the sweep.
constexpr int kReportFd = 3;

bool process_ended(long pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

std::string staging_name(const std::string& case_name, long pid) {
  return "." + case_name + ".partial-" + std::to_string(pid);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  return nlohmann::json::parse(in, nullptr, false);  // discarded (is_discarded) when not JSON
}

// The child's report of a failure, on the sweep's descriptor.
void report(int exit_status, const std::string& key, const std::string& value, const std::string& reason) {
  if (::fcntl(kReportFd, F_GETFD) == -1) return;
  const nlohmann::json j{{"exit_status", exit_status}, {"error_key", key}, {"error_value", value},
                         {"error_reason", reason.substr(0, 4000)}};
  const std::string text = j.dump();
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(kReportFd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
}

std::string signal_name(int sig) {
  const char* s = ::strsignal(sig);
  return s ? s : "signal " + std::to_string(sig);
}

}  // namespace

nlohmann::json case_record(const Study& study, const StudyCase& c, int rank) {
  return nlohmann::json{{"case", c.index}, {"deck", study.deck}, {"set", c.sets}, {"rank", rank}};
}

std::vector<CaseResult> completed_cases(const Study& study, const fs::path& dir) {
  std::vector<CaseResult> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  const std::size_t n = study.case_count();
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("case_", 0) != 0) continue;
    const std::string_view digits = std::string_view(name).substr(5);
    std::size_t index = 0;
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (err != std::errc() || end != digits.data() + digits.size()) continue;
    const std::string where = (dir / name).string();
    if (index >= n || study.case_name(index) != name) {
      throw InputError("-o", where, "is not a case of this study (it has " + std::to_string(n) +
                                        " cases); use another output folder");
    }
    const nlohmann::json record = read_json(entry.path() / "case.json");
    nlohmann::json summary = read_json(entry.path() / "summary.json");
    if (!record.is_object() || !summary.is_object()) {
      throw InputError("-o", where, "is not a complete case of a sweep (no case.json or summary.json); move it away or use another output folder");
    }
    const StudyCase c = study.make_case(index);
    const nlohmann::json want = case_record(study, c, 0);
    if (record.value("deck", nlohmann::json()) != want["deck"] || record.value("set", nlohmann::json()) != want["set"]) {
      throw InputError("-o", where, "was run with other inputs (" + record.value("set", nlohmann::json()).dump() +
                                        " on " + record.value("deck", nlohmann::json()).dump() +
                                        ") than this study's case " + std::to_string(index) + " (" +
                                        want["set"].dump() + "); use another output folder");
    }
    CaseResult r;
    r.index = index;
    r.done = true;
    r.summary = std::move(summary);
    out.push_back(std::move(r));
  }
  return out;
}

void remove_stale_case_staging(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".partial-");
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const std::string_view digits = std::string_view(name).substr(at + 9);
    long pid = 0;
    const auto [p, err] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (err != std::errc() || p != digits.data() + digits.size()) continue;
    if (pid == ::getpid() || !process_ended(pid)) continue;
    std::error_code ignore;
    fs::remove_all(it->path(), ignore);
  }
}

namespace {

struct Child {
  pid_t pid = -1;
  int report_fd = -1;
  StudyCase c;
  std::chrono::steady_clock::time_point start;
};

CaseResult failed(std::size_t index, int status, std::string key, std::string value, std::string reason) {
  CaseResult r;
  r.index = index;
  r.exit_status = status;
  r.error_key = std::move(key);
  r.error_value = std::move(value);
  r.error_reason = std::move(reason);
  return r;
}

// Starts the child of one case; its stdout (the run's own summary) goes to /dev/null, its
// stderr stays the sweep's, and its report comes back on a pipe.
Child spawn_case(const fs::path& exe, const Study& study, const StudyCase& c, const fs::path& dir, int rank) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw OutputError::from_errno("pipe", errno);
  // The write end is moved to descriptor 3 in the child; keep it off 3 here so that dup2 does
  // clear its close-on-exec flag.
  if (fds[1] == kReportFd) {
    const int moved = ::fcntl(fds[1], F_DUPFD_CLOEXEC, kReportFd + 1);
    ::close(fds[1]);
    fds[1] = moved;
  }
  std::vector<std::string> words{exe.string(), "sweep", "--case", study.deck,
                                 (dir / study.case_name(c.index)).string(), std::to_string(c.index),
                                 std::to_string(rank)};
  words.insert(words.end(), c.sets.begin(), c.sets.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&files, fds[1], kReportFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // SIGTERM is how the sweep stops a case; it must not stay ignored in the child.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  Child child;
  const int err = ::posix_spawn(&child.pid, exe.c_str(), &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  ::close(fds[1]);
  if (err != 0) {
    ::close(fds[0]);
    throw OutputError::from_errno(exe, err);
  }
  child.report_fd = fds[0];
  child.c = c;
  child.start = std::chrono::steady_clock::now();
  return child;
}

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace

void run_cases(const Study& study, const std::vector<StudyCase>& cases, const fs::path& dir, int jobs, int rank,
               const InterruptGuard& interrupts, const std::function<void(const CaseResult&)>& on_result) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<Child> running;
  std::size_t next = 0;
  bool stopping = false;
  auto last_term = std::chrono::steady_clock::now();
  while ((!stopping && next < cases.size()) || !running.empty()) {
    if (!stopping && interrupts.requested()) {
      stopping = true;
      last_term = std::chrono::steady_clock::time_point{};
    }
    // A child may miss one SIGTERM (its run resets the stop request when it begins), so the
    // request is repeated until every child has ended.
    if (stopping && std::chrono::steady_clock::now() - last_term > std::chrono::milliseconds(500)) {
      for (const Child& ch : running) ::kill(ch.pid, SIGTERM);
      last_term = std::chrono::steady_clock::now();
    }
    while (!stopping && static_cast<int>(running.size()) < jobs && next < cases.size()) {
      const StudyCase& c = cases[next++];
      try {
        running.push_back(spawn_case(exe, study, c, dir, rank));
      } catch (const OutputError& e) {
        on_result(failed(c.index, 1, e.path().string(), "", "the case could not be started: " + e.reason()));
      }
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int st = 0;
      if (::waitpid(it->pid, &st, WNOHANG) != it->pid) {
        ++it;
        continue;
      }
      reaped = true;
      const std::string text = read_all(it->report_fd);
      ::close(it->report_fd);
      const int status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      const std::size_t index = it->c.index;
      it = running.erase(it);
      if (status == 0) {
        CaseResult r;
        r.index = index;
        r.summary = read_json(dir / study.case_name(index) / "summary.json");
        r.done = r.summary.is_object();
        if (!r.done) r = failed(index, 1, (dir / study.case_name(index) / "summary.json").string(), "", "missing after the case completed");
        on_result(r);
        continue;
      }
      // A case stopped because the sweep was: not a result; it runs again when the sweep resumes.
      if (stopping && (status == 128 + SIGINT || status == 128 + SIGTERM)) continue;
      const nlohmann::json j = text.empty() ? nlohmann::json() : nlohmann::json::parse(text, nullptr, false);
      if (j.is_object()) {
        on_result(failed(index, status, j.value("error_key", ""), j.value("error_value", ""), j.value("error_reason", "")));
      } else if (WIFSIGNALED(st)) {
        on_result(failed(index, status, "", "", "the case's process was ended by " + signal_name(WTERMSIG(st))));
      } else {
        on_result(failed(index, status, "", "", "the case's process ended with status " + std::to_string(status) + " and no report"));
      }
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (stopping) interrupts.throw_if_requested();
}

int run_case_child(int argc, char** argv) {
  if (argc < 7) {
    report(2, "sweep --case", "", "internal use: DECK CASE_DIR INDEX RANK [SET]...");
    return 2;
  }
  const std::string deck_path = argv[3];
  const fs::path case_dir = argv[4];
  const long index = std::atol(argv[5]);
  const int rank = std::atoi(argv[6]);
  std::vector<std::string> sets(argv + 7, argv + argc);
  const fs::path stage = case_dir.parent_path() / staging_name(case_dir.filename().string(), ::getpid());
  // Held from before the staging folder exists until after the rename, so a stop never
  // leaves a half-written folder behind.
  const InterruptGuard interrupts;
  auto remove_stage = [&] {
    std::error_code ec;
    fs::remove_all(stage, ec);
  };
  try {
    const Deck deck = load_deck(deck_path, sets);
    interrupts.throw_if_requested();
    VerbOptions opt;
    opt.json = true;  // the summary goes to stdout (/dev/null), and no progress bar
    opt.out.emplace(stage.string());
    verb_run(deck, opt);
    CheckedFile record(stage / "case.json");
    record.write(nlohmann::json{{"case", index}, {"deck", deck_path}, {"set", sets}, {"rank", rank}}.dump(2) + "\n");
    record.close();
    interrupts.throw_if_requested();
    if (::rename(stage.c_str(), case_dir.c_str()) != 0) throw OutputError::from_errno(case_dir, errno);
    sync_folder(case_dir.parent_path());
    return 0;
  } catch (const Interrupted& e) {
    remove_stage();
    report(e.exit_status(), "", "", e.what());
    return e.exit_status();
  } catch (const InputError& e) {
    remove_stage();
    report(2, e.key(), e.value(), e.reason());
    return 2;
  } catch (const numerics::ParameterError& e) {
    remove_stage();
    report(1, e.parameter(), e.value(), e.reason_with([](const std::string& p) { return p; }));
    return 1;
  } catch (const OutputError& e) {
    remove_stage();
    report(1, e.path().string(), "", e.reason());
    return 1;
  } catch (const std::exception& e) {
    remove_stage();
    report(1, "", "", e.what());
    return 1;
  }
}

}  // namespace vmbeam::app
