// The outcome of each case of a study and the study.csv table made of them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/study.h"

namespace vmbeam::app {

/// What became of one case: done (its folder holds the run's outputs) or failed, with the
/// error's parts as the typed error carried them.
struct CaseResult {
  std::size_t index = 0;
  bool done = false;
  int exit_status = 0;       ///< the status `vmbeam run` would have ended with (0 when done)
  std::string error_key;     ///< InputError key, ParameterError parameter or the failing path
  std::string error_value;   ///< the offending value as text
  std::string error_reason;  ///< why
  nlohmann::json summary;    ///< the case's summary.json (done cases)
};

void to_json(nlohmann::json& j, const CaseResult& r);
void from_json(const nlohmann::json& j, CaseResult& r);

/// The scalar entries of a JSON object under dotted names ("elongation.max"); arrays are left
/// out (they do not fit one cell).
std::vector<std::pair<std::string, nlohmann::json>> flatten_summary(const nlohmann::json& j);

/// One CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

/// The text of study.csv: a header, then one row per case in index order (`results` sorted
/// by index, one per case). Columns: case, folder, status, the parameters' keys, exit_status,
/// error_key, error_value, error_reason, then the union of the summary figures by name.
std::string study_csv(const Study& study, const std::vector<CaseResult>& results);

}  // namespace vmbeam::app
