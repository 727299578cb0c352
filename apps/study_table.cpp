#include "apps/study_table.h"

#include <map>
#include <set>

namespace vmbeam::app {

void to_json(nlohmann::json& j, const CaseResult& r) {
  j = nlohmann::json{{"index", r.index},           {"done", r.done},
                     {"exit_status", r.exit_status}, {"error_key", r.error_key},
                     {"error_value", r.error_value}, {"error_reason", r.error_reason},
                     {"summary", r.summary}};
}

void from_json(const nlohmann::json& j, CaseResult& r) {
  j.at("index").get_to(r.index);
  j.at("done").get_to(r.done);
  j.at("exit_status").get_to(r.exit_status);
  j.at("error_key").get_to(r.error_key);
  j.at("error_value").get_to(r.error_value);
  j.at("error_reason").get_to(r.error_reason);
  r.summary = j.at("summary");
}

namespace {

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) flatten(*it, name, out);
    else if (!it->is_array()) out.emplace_back(name, *it);
  }
}

std::string cell(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();  // numbers as the shortest text that reads back exactly, like summary.json
}

}  // namespace

std::vector<std::pair<std::string, nlohmann::json>> flatten_summary(const nlohmann::json& j) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  if (j.is_object()) flatten(j, "", out);
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string study_csv(const Study& study, const std::vector<CaseResult>& results) {
  std::set<std::string> names;  // sorted, so the columns do not depend on which case came first
  std::vector<std::map<std::string, std::string>> figures(results.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (const auto& [name, v] : flatten_summary(results[i].summary)) {
      names.insert(name);
      figures[i][name] = cell(v);
    }
  }
  std::string out = "case,folder,status";
  for (const auto& p : study.parameters) out += "," + csv_field(p.key);
  out += ",exit_status,error_key,error_value,error_reason";
  for (const auto& n : names) out += "," + csv_field(n);
  out += "\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    const StudyCase c = study.make_case(r.index);
    out += std::to_string(r.index) + "," + (r.done ? study.case_name(r.index) : "") + "," +
           (r.done ? "done" : "failed");
    for (std::size_t k = 0; k < study.parameters.size(); ++k) {
      out += "," + csv_field(study.parameters[k].labels[c.value_index[k]]);
    }
    out += "," + std::to_string(r.exit_status) + "," + csv_field(r.error_key) + "," +
           csv_field(r.error_value) + "," + csv_field(r.error_reason);
    for (const auto& n : names) {
      const auto f = figures[i].find(n);
      out += "," + (f == figures[i].end() ? std::string() : csv_field(f->second));
    }
    out += "\n";
  }
  return out;
}

}  // namespace vmbeam::app
