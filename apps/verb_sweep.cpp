// `vmbeam sweep`: validates the study and every case's deck, shares the cases among the ranks,
// runs each rank's share on its cores and writes study.csv on rank 0.
#include "apps/verb_sweep.h"

#include <sched.h>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <thread>

#include "apps/deck.h"
#include "apps/input_error.h"
#include "apps/interrupt.h"
#include "apps/output_error.h"
#include "apps/output_folder.h"
#include "apps/output_target.h"
#include "apps/study.h"
#include "apps/study_table.h"
#include "apps/sweep_cases.h"
#include "apps/sweep_ranks.h"

namespace vmbeam::app {

namespace fs = std::filesystem;

namespace {

int parse_jobs(const std::string& text) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || v < 1 || v > 4096) throw InputError("--jobs", text, "must be a whole number of cases from 1 to 4096");
  return static_cast<int>(v);
}

// The cores this process may run on (its affinity mask, which a batch system or mpirun's
// binding narrows), shared among the ranks on the machine.
int default_jobs(int local_ranks) {
  cpu_set_t set;
  int cores = 0;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) cores = CPU_COUNT(&set);
  if (cores <= 0) cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, local_ranks));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("deck", path, "cannot be read");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Every case's deck validated before any case runs. A case refused on its own values is
// recorded as failed; a refusal that every case shares (an unknown or misspelt key, a bad
// override, a base deck that is wrong by itself) is the study's error, thrown as case 0's.
std::vector<CaseResult> refused_cases(const Study& study) {
  toml::table base;
  try {
    base = toml::parse(read_text(study.deck), study.deck);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << e.description() << " at line " << e.source().begin.line;
    throw InputError("deck", study.deck, "not valid TOML: " + os.str());
  }
  std::vector<CaseResult> refused;
  std::optional<InputError> first;
  const std::size_t n = study.case_count();
  for (std::size_t i = 0; i < n; ++i) {
    try {
      parse_deck(base, study.make_case(i).sets, study.deck);
    } catch (const InputError& e) {
      if (!first) first = e;
      CaseResult r;
      r.index = i;
      r.exit_status = 2;
      r.error_key = e.key();
      r.error_value = e.value();
      r.error_reason = e.reason();
      refused.push_back(std::move(r));
    }
  }
  if (refused.size() == n && first) throw *first;
  return refused;
}

std::string case_line(const Study& study, const CaseResult& r) {
  const StudyCase c = study.make_case(r.index);
  std::string inputs;
  for (std::size_t k = 0; k < study.parameters.size(); ++k) {
    inputs += (k ? ", " : "") + study.parameters[k].key + "=" + study.parameters[k].labels[c.value_index[k]];
  }
  if (r.done) return fmt::format("{} done ({})", study.case_name(r.index), inputs);
  const std::string error = r.error_key.empty() ? r.error_reason
                            : r.error_key + (r.error_value.empty() ? "" : " = " + r.error_value) + ": " + r.error_reason;
  return fmt::format("{} failed, exit {} ({}): {}", study.case_name(r.index), r.exit_status, inputs, error);
}

struct RawSweep {
  std::string study, out, jobs;
  std::vector<std::string> sets;
  bool json = false;
};

}  // namespace

int sweep_main(int argc, char** argv) {
  if (argc > 2 && std::string_view(argv[2]) == "--case") return run_case_child(argc, argv);

  CLI::App app{"vmbeam sweep: a parameter study, each case `vmbeam run` into its own folder", "vmbeam sweep"};
  RawSweep raw;
  app.add_option("STUDY", raw.study, "study file (TOML): base deck and the swept keys")->required();
  app.add_option("--set", raw.sets, "override a deck key in every case: --set key=value (repeatable)");
  app.add_option("-o,--out", raw.out, "output folder (default ./out)");
  app.add_option("-j,--jobs", raw.jobs, "cases run at a time on each rank (default: its cores)");
  app.add_flag("--json", raw.json, "print the sweep's summary as one JSON object on stdout");
  try {
    app.parse(argc - 1, argv + 1);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  std::optional<SweepRanks> ranks;
  try {
    ranks.emplace(argc, argv);
  } catch (const InputError& e) {
    fmt::print(stderr, "vmbeam: error: {}\n", e.what());
    return 2;
  }
  const bool lead = ranks->rank() == 0;
  const std::string prefix = ranks->size() > 1 ? fmt::format("[rank {}] ", ranks->rank()) : "";

  // The study and every case's deck: the same on every rank, so each decides alike.
  Study study;
  std::vector<CaseResult> refused;
  int jobs = 0;
  try {
    jobs = raw.jobs.empty() ? default_jobs(ranks->local_size()) : parse_jobs(raw.jobs);
    study = load_study(raw.study, raw.sets);
    refused = refused_cases(study);
  } catch (const InputError& e) {
    if (lead) fmt::print(stderr, "vmbeam: error: {}\n", e.what());
    return 2;
  }
  const std::size_t n = study.case_count();

  // Rank 0 checks the output folder, finds the cases already complete and makes the folder.
  nlohmann::json plan{{"status", 0}};
  std::vector<CaseResult> previous;
  if (lead) {
    try {
      const OutputTarget target(raw.out);
      previous = completed_cases(study, target.path());
      std::error_code ec;
      fs::create_directories(target.path(), ec);
      if (ec) throw OutputError(target.path(), ec.message());
      remove_stale_case_staging(target.path());
      std::vector<std::size_t> done;
      for (const auto& r : previous) done.push_back(r.index);
      plan = {{"status", 0}, {"dir", target.path().string()}, {"done", done}};
    } catch (const InputError& e) {
      fmt::print(stderr, "vmbeam: error: {}\n", e.what());
      plan = {{"status", 2}};
    } catch (const std::exception& e) {
      fmt::print(stderr, "vmbeam: failed: {}\n", e.what());
      plan = {{"status", 1}};
    }
  }
  plan = nlohmann::json::parse(ranks->broadcast(plan.dump()));
  if (const int status = plan["status"].get<int>(); status != 0) return status;
  const fs::path dir = plan["dir"].get<std::string>();

  std::vector<bool> skip(n, false);
  for (const auto& i : plan["done"]) skip[i.get<std::size_t>()] = true;
  for (const auto& r : refused) skip[r.index] = true;
  std::vector<StudyCase> mine;
  for (std::size_t i = 0, j = 0; i < n; ++i) {
    if (skip[i]) continue;
    if (static_cast<int>(j++ % static_cast<std::size_t>(ranks->size())) == ranks->rank()) mine.push_back(study.make_case(i));
  }
  if (lead && !raw.json) {
    for (const auto& r : previous) fmt::print("{} already complete\n", study.case_name(r.index));
    for (const auto& r : refused) fmt::print("{}\n", case_line(study, r));
    std::fflush(stdout);
  }

  std::vector<CaseResult> ran;
  int signal = 0;
  {
    const InterruptGuard interrupts;
    try {
      run_cases(study, mine, dir, jobs, ranks->rank(), interrupts, [&](const CaseResult& r) {
        ran.push_back(r);
        if (!raw.json) {
          fmt::print("{}{}\n", prefix, case_line(study, r));
          std::fflush(stdout);
        }
      });
    } catch (const Interrupted& e) {
      signal = e.signal();
    }
  }
  signal = ranks->max(signal);
  if (signal != 0) {
    if (lead) {
      fmt::print(stderr, "vmbeam: {}; the finished cases are in {}: the same command resumes the study\n",
                 Interrupted(signal).what(), raw.out.empty() ? "out" : raw.out);
    }
    return Interrupted(signal).exit_status();
  }

  nlohmann::json mine_json = ran;
  const std::vector<std::string> gathered = ranks->gather(mine_json.dump());
  int status = 0;
  if (lead) {
    std::vector<CaseResult> all = previous;
    all.insert(all.end(), refused.begin(), refused.end());
    for (const auto& text : gathered) {
      for (const auto& j : nlohmann::json::parse(text)) all.push_back(j.get<CaseResult>());
    }
    std::sort(all.begin(), all.end(), [](const CaseResult& a, const CaseResult& b) { return a.index < b.index; });
    const auto failed = static_cast<std::size_t>(std::count_if(all.begin(), all.end(), [](const CaseResult& r) { return !r.done; }));
    try {
      OutputFolder folder{OutputTarget(dir.string())};
      CheckedFile csv = folder.create("study.csv");
      csv.write(study_csv(study, all));
      csv.close();
      folder.commit();
      const std::string shown = (raw.out.empty() ? std::string("out") : raw.out);
      if (raw.json) {
        fmt::print("{}\n", nlohmann::json{{"study", study.path}, {"out", shown}, {"cases", n},
                                          {"done", n - failed}, {"failed", failed},
                                          {"already_complete", previous.size()}}.dump());
      } else {
        fmt::print("Sweep of {} cases: {} done ({} already complete), {} failed; wrote {}/study.csv\n", n,
                   n - failed, previous.size(), failed, shown);
      }
      if (failed > 0) {
        fmt::print(stderr, "vmbeam: failed: {} of {} cases failed; {}/study.csv has their errors\n", failed, n, shown);
        status = 1;
      }
    } catch (const std::exception& e) {
      fmt::print(stderr, "vmbeam: failed: {}\n", e.what());
      status = 1;
    }
  }
  return ranks->broadcast(status);
}

}  // namespace vmbeam::app
