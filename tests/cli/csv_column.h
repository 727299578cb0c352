// Reads the CSV files vmbeam writes (a column, or all columns and rows), for the command-line tests.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vmbeam::test {

/// Column `name` of a CSV file with a header row (a test failure when the column is missing).
inline std::vector<double> column(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  int idx = -1, k = 0;
  for (std::string h; std::getline(hs, h, ','); ++k)
    if (h == name) idx = k;
  EXPECT_GE(idx, 0) << name << " in " << path;
  std::vector<double> v;
  if (idx < 0) return v;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (int i = 0; i <= idx; ++i) std::getline(ls, cell, ',');
    v.push_back(std::stod(cell));
  }
  return v;
}

/// The columns and rows of a CSV file with a header row.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  /// The index of column n (a test failure, and 0, when it is missing).
  std::size_t column(const std::string& n) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return k;
    ADD_FAILURE() << "no column " << n;
    return 0;
  }
};

inline Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) c.names.push_back(f);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string f; std::getline(ss, f, ',');) row.push_back(std::stod(f));
    c.rows.push_back(row);
  }
  return c;
}

}  // namespace vmbeam::test
