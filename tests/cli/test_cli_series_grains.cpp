// `series` and `compare` on a non-uniform grain (the Galerkin series, docs/series.md Sec. 11) and the history's x_cm column.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "csv_column.h"

using vmbeam::test::column;
using vmbeam::test::run_vmbeam;

namespace {

namespace fs = std::filesystem;

std::string out_dir(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("vmbeam_series_grains_" + name);
  fs::remove_all(p);
  return p.string();
}

// meshes/tapered.toml at t = 0: m = 0.011 - 8e-5 x on [-50, 50], so M = 1.1 and
// S = int m x dx = -8e-5 L^3 / 12; the body starts at rest (u = 0).
constexpr double kXcm0 = -8e-5 * 1e6 / 12.0 / 1.1;

}  // namespace

// The tapered deck runs the Galerkin series: summary says so, the history has x_cm, which
// starts at the hand centre of mass (-6.06 in) less the series' u(0) at rest (its modal
// truncation, 6.5e-6 in with the deck's 20 terms: tolerance 2e-5 in), and whose rigid part
// x_cm + u(0) = S/M moves forward as the heavier aft end burns faster.
TEST(CliSeriesGrains, TaperedDeckGetsTheGalerkinSeries) {
  const std::string dir = out_dir("tapered");
  const auto r = run_vmbeam("series meshes/tapered.toml -o " + dir + " --set solver.t_end=0.004 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solution"], "galerkin");
  EXPECT_GT(j["integration"]["steps"].get<long>(), 0);
  const auto t = column(dir + "/history.csv", "t");
  const auto x_cm = column(dir + "/history.csv", "x_cm");
  const auto u_mid = column(dir + "/history.csv", "u_mid");
  ASSERT_GT(t.size(), 100u);
  ASSERT_EQ(x_cm.size(), t.size());
  EXPECT_NEAR(x_cm.front(), kXcm0, 2e-5);
  EXPECT_NEAR(x_cm.front() + u_mid.front(), kXcm0, 1e-10);
  EXPECT_GT(x_cm.back() + u_mid.back(), kXcm0 + 1e-3);
  fs::remove_all(dir);
}

// compare on the tapered deck: FE (100 elements, from rest) and Galerkin series agree on the
// elongation within 3 % of its amplitude (measured 1.9 %: the step load's wave fronts on the
// mesh), x_cm starts at the hand value in the FE history (1e-10 in), and the rigid part
// x_cm + u(0) = S/M is the same in both to 1e-9 in at every output: the centre of mass of the
// mass present, from two independent quadratures of the same grain.
TEST(CliSeriesGrains, CompareOnTheTaperedDeck) {
  const std::string dir = out_dir("compare");
  const auto r = run_vmbeam("compare meshes/tapered.toml -o " + dir + " --set solver.t_end=0.003 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["series_solution"], "galerkin");
  EXPECT_LT(j["elongation_max_rel_error"].get<double>(), 0.03);
  const auto a = column(dir + "/history_fe.csv", "x_cm"), b = column(dir + "/history_series.csv", "x_cm");
  const auto ua = column(dir + "/history_fe.csv", "u_mid"), ub = column(dir + "/history_series.csv", "u_mid");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  EXPECT_NEAR(a.front(), kXcm0, 1e-10);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k] + ua[k], b[k] + ub[k], 1e-9) << k;
  fs::remove_all(dir);
}

