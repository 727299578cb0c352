// The transient, series and compare verbs on the paper deck, and their refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"
#include "csv_column.h"

using vmbeam::test::column;
using vmbeam::test::run_vmbeam;

namespace {

namespace fs = std::filesystem;

std::string out_dir(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("vmbeam_run_" + name);
  fs::remove_all(p);
  return p.string();
}

}  // namespace

// From rest the elongation swings between 0 and about twice the static elongation
// 0.018015 in, with the first period within 0.1 % of 2 pi / w1 = 1.39562 ms, and the
// period shrinks as the mass burns (T ~ (1 - beta t)^(1/2)).
TEST(CliRun, PaperDeckElongationFromRest) {
  const std::string dir = out_dir("paper");
  const auto r = run_vmbeam("run meshes/paper.toml -o " + dir + " --set solver.t_end=0.015 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& e = j["elongation"];
  EXPECT_NEAR(e["min"].get<double>(), 0.0, 0.02 * 0.018015);
  EXPECT_NEAR(e["max"].get<double>(), 2.0 * 0.018015, 0.03 * 0.018015);
  EXPECT_NEAR(e["first_period"].get<double>(), 1.39562e-3, 0.001 * 1.39562e-3);
  EXPECT_LT(e["last_period"].get<double>(), e["first_period"].get<double>());
  // The outputs exist with the documented columns, one row per step plus the start.
  const auto t = column(dir + "/history.csv", "t");
  EXPECT_EQ(static_cast<long>(t.size()), j["steps"].get<long>() + 1);
  EXPECT_NEAR(t.back(), 0.015, 1e-15);
  const auto P_fwd = column(dir + "/history.csv", "P_fwd");
  EXPECT_GT(P_fwd.back(), 0.0);  // tension at the closure end
  EXPECT_TRUE(fs::exists(dir + "/shapes.csv"));
  EXPECT_TRUE(fs::exists(dir + "/summary.json"));
}

// Zero initial lateral conditions give y identically zero (the paper's Sec. 6.2 finding).
TEST(CliRun, NoLateralMotionWithoutLateralInitialConditions) {
  const std::string dir = out_dir("lateral0");
  const auto r = run_vmbeam("run meshes/paper.toml -o " + dir + " --set solver.t_end=0.003");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* c : {"y_aft", "y_mid", "y_fwd"})
    for (double y : column(dir + "/history.csv", c)) ASSERT_EQ(y, 0.0) << c;
}

// With an initial bending shape the lateral motion exists and stays bounded by its amplitude
// (energy is only exchanged with the slowly varying prestress): 5 %.
TEST(CliRun, InitialLateralModeOscillates) {
  const std::string dir = out_dir("lateral1");
  const auto r = run_vmbeam("run meshes/paper.toml -o " + dir +
                            " --set solver.t_end=0.006 --set initial.lateral_mode=1 --set initial.lateral_amplitude=0.01");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto y = column(dir + "/history.csv", "y_fwd");
  double ymax = 0.0, ymin = 0.0;
  for (double v : y) { ymax = std::max(ymax, v); ymin = std::min(ymin, v); }
  EXPECT_NEAR(std::max(ymax, -ymin), 0.01, 0.0005);
  EXPECT_LT(ymin, -0.005);  // it swings through zero
}

// Explicit central difference above its stability limit is refused: exit 2 naming
// solver.dt, and no output folder left behind.
TEST(CliRun, CentralDifferenceAboveLimitIsRefused) {
  const std::string dir = out_dir("cd_refused");
  const auto r = run_vmbeam("run meshes/paper.toml -o " + dir +
                            " --set solver.method=central-difference --set solver.dt=1e-5 --set mesh.elements=10");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("solver.dt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

// Bad run keys exit 2 with the key and leave no folder.
TEST(CliRun, BadRunKeys) {
  for (const std::string& set : {std::string("solver.t_end=3.0"), std::string("solver.dt=0"),
                                 std::string("solver.method=leapfrog")}) {
    const std::string dir = out_dir("bad");
    const auto r = run_vmbeam("run meshes/paper.toml -o " + dir + " --set " + set);
    EXPECT_EQ(r.status, 2) << set << ": " << r.err;
    const std::string key = set.substr(0, set.find('='));
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir)) << set;
  }
}

// The series writes the same columns at the same output times as run.
TEST(CliSeries, SameRowsAsRun) {
  const std::string a = out_dir("s_run"), b = out_dir("s_series");
  ASSERT_EQ(run_vmbeam("run meshes/paper.toml -o " + a + " --set solver.t_end=0.002 --set output.every=7").status, 0);
  const auto r = run_vmbeam("series meshes/paper.toml -o " + b + " --set solver.t_end=0.002 --set output.every=7");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto ta = column(a + "/history.csv", "t"), tb = column(b + "/history.csv", "t");
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_DOUBLE_EQ(ta[i], tb[i]);
  // The closed form's elongation at the end agrees with the FE within 3 % of the static value.
  const auto ea = column(a + "/history.csv", "elongation"), eb = column(b + "/history.csv", "elongation");
  EXPECT_NEAR(ea.back(), eb.back(), 0.03 * 0.018015);
}

// The series refuses what it cannot represent, naming the key.
TEST(CliSeries, RefusesNonUniformBodies) {
  const auto r = run_vmbeam("series meshes/paper.toml -o " + out_dir("s_bad") +
                            " --set flow.gimbal_angle=0.01");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("flow.gimbal_angle"), std::string::npos) << r.err;
}

// A step schedule: 1e-6 s to 1 ms, then 2e-6 s to 3 ms (1000 + 1000 steps, +-1 for the
// round-off of the switching time), the elongation still within 1 % of the constant-step run.
TEST(CliRun, VariableStepSchedule) {
  const std::string a = out_dir("sched"), b = out_dir("sched_ref");
  const auto r = run_vmbeam("run meshes/paper.toml -o " + a + " --json --set solver.t_end=0.003 --set solver.dt=0"
                            " --set 'solver.dt_schedule={times=[0.0, 0.001], values=[1e-6, 2e-6]}'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["steps"].get<double>(), 2000.0, 1.0);
  EXPECT_NEAR(j["dt_min"].get<double>(), 1e-6, 1e-12);
  EXPECT_NEAR(j["dt_max"].get<double>(), 2e-6, 1e-12);
  ASSERT_EQ(run_vmbeam("run meshes/paper.toml -o " + b + " --set solver.t_end=0.003 --set solver.dt=1e-6").status, 0);
  const auto ea = column(a + "/history.csv", "elongation"), eb = column(b + "/history.csv", "elongation");
  EXPECT_NEAR(ea.back(), eb.back(), 0.01 * 0.018015);
  // A schedule that does not start at 0 is refused naming the key.
  const auto bad = run_vmbeam("run meshes/paper.toml -o " + out_dir("sched_bad") + " --set solver.dt=0"
                              " --set 'solver.dt_schedule={times=[0.001], values=[1e-6]}'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("solver.dt_schedule.times"), std::string::npos) << bad.err;
}

// One source of truth for the burn: a mass-flow history drives the grain, so the body's
// mass falls by exactly what the history burns (M(t) = M0 - 0.3 t here, to 1e-12).
TEST(CliRun, MassFlowHistoryDrivesTheGrain) {
  const std::string deck = vmbeam::test::write_deck("history_grain", R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.002
[grain]
m0 = 0.011
[mesh]
elements = 20
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
[flow.mass_flow]
shape = "rectangular"
rate = 0.3
burn_time = 2.0
[solver]
dt = 1e-5
t_end = 0.01
)");
  const std::string dir = out_dir("history_grain");
  const auto r = run_vmbeam("run " + deck + " -o " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = column(dir + "/history.csv", "t"), M = column(dir + "/history.csv", "mass_total");
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(M[i], 1.1 - 0.3 * t[i], 1e-12) << t[i];
}

// Every method runs the paper deck; over the first 3 ms (two axial periods) each period
// lies within 0.5 % of 2 pi / w1 (central difference on 10 elements: its coarse mesh
// lengthens the period by about 2 %, so its band is 3 %).
TEST(CliRun, EveryMethodRunsThePaperDeck) {
  const std::vector<std::pair<std::string, double>> cases = {
      {"--set solver.method=hht --set solver.alpha=-0.1", 0.005},
      {"--set solver.method=generalized-alpha --set solver.rho_inf=0.9", 0.005},
      {"--set solver.method=central-difference --set solver.dt=0 --set mesh.elements=10", 0.03}};
  for (const auto& [args, tol] : cases) {
    const auto r = run_vmbeam("run meshes/paper.toml -o " + out_dir("method") + " --json --set solver.t_end=0.003 " + args);
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["elongation"]["first_period"].get<double>(), 1.39562e-3, tol * 1.39562e-3) << args;
  }
}

// The paper's resonance study (end of Sec. 6.2): a chamber pressure oscillating near the
// first axial frequency drives the elongation far above the step response (here more than
// twice in 30 ms with a 5 % oscillation), while one far from it does not (within 5 %).
TEST(CliRun, PressureOscillationNearTheAxialFrequencyResonates) {
  auto max_elongation = [](const std::string& omega) {
    const auto r = run_vmbeam("run meshes/paper.toml -o " + out_dir("osc") + " --json --set solver.t_end=0.03"
                              " --set 'flow.chamber_pressure={p0=2000.0, amplitude=0.05, frequency=" + omega + "}'");
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out)["elongation"]["max"].get<double>();
  };
  const double step = 2.0 * 0.018015;
  EXPECT_GT(max_elongation("4502.06"), 2.0 * step);
  EXPECT_NEAR(max_elongation("1000.0"), step, 0.05 * step);
}

// A pressure that starts at zero (ignition ramp) is not mistaken for a divergence: the
// divergence scale and the elongation level come from the run's largest end force.
TEST(CliRun, IgnitionRampRuns) {
  const auto r = run_vmbeam("run meshes/paper.toml -o " + out_dir("ignition") +
                            " --json --set flow.ignition_time=0.002 --set solver.t_end=0.006");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["static_elongation"].get<double>(), 0.018015, 1e-5);
  // A ramp over 1.4 periods excites far less than the step's factor 2 (here 1.17): below 1.5.
  EXPECT_LT(j["elongation"]["max_over_static"].get<double>(), 1.5);
}
