// Running the cases of a sweep: each in a child process of its own, staged and renamed into place.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "apps/study.h"
#include "apps/study_table.h"

namespace vmbeam::app {

class InterruptGuard;

/// The case.json a case folder holds: which deck and overrides made it, and the rank that ran it.
nlohmann::json case_record(const Study& study, const StudyCase& c, int rank);

/// The cases already complete in `dir` (a case_NNNN folder whose case.json names the same deck
/// and overrides), as done results with their summary.json. A case folder of another study, or
/// one without its case.json and summary.json, is an InputError naming -o: resuming over it
/// would mix two studies.
std::vector<CaseResult> completed_cases(const Study& study, const std::filesystem::path& dir);

/// Removes the staging folders (".NAME.partial-PID", at any depth of nesting) that processes
/// which no longer run left in `dir`: a case killed by SIGKILL cannot clean up after itself.
void remove_stale_case_staging(const std::filesystem::path& dir);

/// Runs cases as child processes of this program (`vmbeam sweep --case ...`), at most `jobs` at
/// a time, and reports each result through `on_result` as it arrives. A child per case keeps one
/// case's crash or exhausted memory from taking the others with it. On SIGINT or SIGTERM (the
/// guard's request) the running children are told to stop (SIGTERM), waited for, and
/// Interrupted is thrown; cases that completed meanwhile are reported first.
void run_cases(const Study& study, const std::vector<StudyCase>& cases, const std::filesystem::path& dir,
               int jobs, int rank, const InterruptGuard& interrupts,
               const std::function<void(const CaseResult&)>& on_result);

/// The child's side: `vmbeam sweep --case DECK CASE_DIR INDEX RANK [SET]...` runs `vmbeam run`
/// on the deck with the overrides into a hidden staging folder beside CASE_DIR, adds case.json
/// and renames it to CASE_DIR; on failure it writes the typed error as JSON on descriptor 3.
/// Returns the exit status.
int run_case_child(int argc, char** argv);

}  // namespace vmbeam::app
