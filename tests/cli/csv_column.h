// Reads the columns of the CSV files vmbeam writes, for the command-line tests.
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

}  // namespace vmbeam::test
