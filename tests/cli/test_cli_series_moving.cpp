// `series` and `compare` on grains whose breakpoints move (an end-burner's front, a tapered
// grain between its two burnout times) and on the port grain: the Galerkin series of
// docs/moving_mass.md Sec. 6 end to end, with hand values of the mass and the centre of mass.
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
  const auto p = fs::temp_directory_path() / ("vmbeam_series_moving_" + name);
  fs::remove_all(p);
  return p.string();
}

// meshes/end_burner.toml with the front at x_f = -50 + v t: M = m_c L + m_p (L/2 - x_f) and
// S = m_p (L^2/4 - x_f^2)/2 (case 0.002, propellant 0.009, L = 100), by hand.
double end_burner_mass(double x_f) { return 0.002 * 100.0 + 0.009 * (50.0 - x_f); }
double end_burner_centre(double x_f) { return 0.009 * (2500.0 - x_f * x_f) / 2.0 / end_burner_mass(x_f); }

}  // namespace

// series on the end-burner, its front at 5000 in/s (10 in in 2 ms, across 10 elements): exit
// 0, the Galerkin series, every output row (dt 4.3e-6 to 2 ms: 466 steps and the start), and
// the mass and the rigid centre of mass x_cm + u(0) = S/M of every row at the hand values of
// the front's position (1e-9 relative, the history's 12 digits allow 1e-11).
TEST(CliSeriesMoving, EndBurnerSeries) {
  const std::string dir = out_dir("end_burner");
  const auto r = run_vmbeam("series meshes/end_burner.toml -o " + dir +
                            " --set grain.front_speed=5000 --set solver.t_end=0.002 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solution"], "galerkin");
  const auto t = column(dir + "/history.csv", "t");
  const auto M = column(dir + "/history.csv", "mass_total");
  const auto x_cm = column(dir + "/history.csv", "x_cm");
  const auto u_mid = column(dir + "/history.csv", "u_mid");
  ASSERT_EQ(t.size(), 467u);
  EXPECT_NEAR(t.back(), 0.002, 1e-12);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double x_f = -50.0 + 5000.0 * t[k];
    EXPECT_NEAR(M[k], end_burner_mass(x_f), 1e-9 * M[0]) << t[k];
    EXPECT_NEAR(x_cm[k] + u_mid[k], end_burner_centre(x_f), 1e-9 * 50.0) << t[k];
  }
  EXPECT_TRUE(fs::exists(dir + "/shapes.csv"));
  EXPECT_TRUE(fs::exists(dir + "/summary.json"));
  fs::remove_all(dir);
}

// compare on the same deck to 3 ms: exit 0, FE (100 elements, from rest) and series within 5 %
// of the elongation amplitude (measured 2.8 %: the step load's wave fronts on the mesh), and the
// rigid centre of mass the same in both histories to 1e-9 in at every row.
TEST(CliSeriesMoving, EndBurnerCompare) {
  const std::string dir = out_dir("end_burner_compare");
  const auto r = run_vmbeam("compare meshes/end_burner.toml -o " + dir +
                            " --set grain.front_speed=5000 --set solver.t_end=0.003 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["series_solution"], "galerkin");
  EXPECT_LT(j["elongation_max_rel_error"].get<double>(), 0.05);
  const auto a = column(dir + "/history_fe.csv", "x_cm"), b = column(dir + "/history_series.csv", "x_cm");
  const auto ua = column(dir + "/history_fe.csv", "u_mid"), ub = column(dir + "/history_series.csv", "u_mid");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 600u);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k] + ua[k], b[k] + ub[k], 1e-9) << k;
  fs::remove_all(dir);
}

// A tapered grain burning out point by point inside the run (1 ms aft, 2 ms forward): series
// exits 0, restarts at the two burnout times, and its mass at 3 ms is the case's alone, 0.1 (1e-12 relative), and at 1.5 ms the
// hand value 0.1 + L int_{1/2}^1 (0.014 - 0.008 s)(1 - 1.5e-3 / (1e-3 (1 + s))) ds.
TEST(CliSeriesMoving, TaperedBetweenItsBurnoutTimes) {
  const std::string dir = out_dir("tapered_sweep");
  const auto r = run_vmbeam("series meshes/tapered.toml -o " + dir +
                            " --set grain.burnout_time_aft=0.001 --set grain.burnout_time_fwd=0.002"
                            " --set solver.t_end=0.003 --set solver.dt=5e-6 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  // The two burnout times are the series' events: it stops and restarts at each.
  EXPECT_EQ(nlohmann::json::parse(r.out)["integration"]["restarts"].get<long>(), 2);
  const auto t = column(dir + "/history.csv", "t");
  const auto M = column(dir + "/history.csv", "mass_total");
  ASSERT_EQ(t.size(), 601u);
  EXPECT_NEAR(M.back(), 0.1, 1e-12);
  // int_{1/2}^1 (0.014 - 0.008 s)(1 - 1.5 / (1 + s)) ds in closed form:
  // int (a - b s) ds - 1.5 int (a - b s)/(1 + s) ds, (a - b s)/(1 + s) = -b + (a + b)/(1 + s).
  const double a = 0.014, b = 0.008;
  const double I1 = a * 0.5 - b * (1.0 - 0.25) / 2.0;
  const double I2 = -b * 0.5 + (a + b) * std::log(2.0 / 1.5);
  const double hand = 0.1 + 100.0 * (I1 - 1.5 * I2);
  EXPECT_NEAR(M[300], hand, 1e-10) << t[300];
  fs::remove_all(dir);
}

// compare on the port grain (equilibrium pressure, its m(x, t) from the radial burn) with both
// end faces burning (breakpoints moving from t = 0) to 2 ms: exit 0, both histories complete, the same chamber pressure and thrust in both (one flow model),
// the elongations within 5 % of the amplitude (measured 3.5 % over 10 ms).
TEST(CliSeriesMoving, PortGrainCompare) {
  const std::string dir = out_dir("port");
  const auto r = run_vmbeam("compare meshes/port_grain.toml -o " + dir +
                            " --set 'grain.burn_ends=\"both\"' --set solver.t_end=0.002 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["series_solution"], "galerkin");
  EXPECT_LT(j["elongation_max_rel_error"].get<double>(), 0.05);
  const auto pa = column(dir + "/history_fe.csv", "pressure"), pb = column(dir + "/history_series.csv", "pressure");
  const auto Ta = column(dir + "/history_fe.csv", "thrust"), Tb = column(dir + "/history_series.csv", "thrust");
  const auto Ma = column(dir + "/history_fe.csv", "mass_total"), Mb = column(dir + "/history_series.csv", "mass_total");
  ASSERT_EQ(pa.size(), pb.size());
  ASSERT_GT(pa.size(), 400u);
  for (std::size_t k = 0; k < pa.size(); ++k) {
    EXPECT_NEAR(pa[k], pb[k], 1e-9 * pa[0]) << k;
    EXPECT_NEAR(Ta[k], Tb[k], 1e-9 * Ta[0]) << k;
    EXPECT_NEAR(Ma[k], Mb[k], 1e-10 * Ma[0]) << k;
  }
  fs::remove_all(dir);
}

// Bad input on these decks is still exit 2 naming the key, with no output folder: the series'
// own key, and an element-model key that compare checks after setting the series up (before
// the change the series refused the deck first, naming grain.kind).
TEST(CliSeriesMoving, BadInputStillNamesTheKey) {
  const std::string dir = out_dir("bad");
  auto r = run_vmbeam("series meshes/end_burner.toml -o " + dir + " --set series.terms=500");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("series.terms"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  r = run_vmbeam("compare meshes/port_grain.toml -o " + dir + " --set 'series.form=\"asymptotic\"'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("series.form"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  r = run_vmbeam("compare meshes/end_burner.toml -o " + dir +
                 " --set 'solver.method=\"central-difference\"' --set solver.dt=1e-4");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("solver.dt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}
