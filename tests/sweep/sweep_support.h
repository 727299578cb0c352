// Helpers of the sweep tests: study files, study.csv read back, summary.json flattened.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vmbeam::test {

/// A small valid deck for sweeps: the paper's body on 10 elements, 40 Newmark steps.
inline const std::string& sweep_base_deck() {
  static const std::string deck = R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
[grain]
m0 = 0.011
burn_rate = 0.004
[mesh]
elements = 10
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
[solver]
dt = 4.9e-5
t_end = 0.002
)";
  return deck;
}

/// A fresh, empty temporary folder for one test.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("vmbeam_sweep_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// RFC 4180 rows of a CSV text (quoted fields with doubled quotes).
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field), field.clear();
    } else if (c == '\n') {
      row.push_back(field), field.clear();
      rows.push_back(row), row.clear();
    } else {
      field += c;
    }
    any = true;
  }
  if (any && (!field.empty() || !row.empty())) row.push_back(field), rows.push_back(row);
  return rows;
}

/// study.csv as one map per row, column name to cell.
inline std::vector<std::map<std::string, std::string>> read_study(const std::filesystem::path& p) {
  const auto rows = parse_csv(read_file(p));
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::map<std::string, std::string> m;
    for (std::size_t k = 0; k < rows[0].size() && k < rows[i].size(); ++k) m[rows[0][k]] = rows[i][k];
    out.push_back(m);
  }
  return out;
}

/// The scalar leaves of a JSON object by dotted name (arrays left out).
inline void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, nlohmann::json>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) flatten(*it, name, out);
    else if (!it->is_array()) out[name] = *it;
  }
}

}  // namespace vmbeam::test
