// The planar flight model through the program (docs/planar.md, README "Planar flight"):
// meshes/gimbal_turn.toml's check and run, the history columns of each model, and the
// refused planar and gimbal-schedule keys (exit 2 naming the key and value, no folder).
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

using vmbeam::test::Csv;
using vmbeam::test::read_csv;
using vmbeam::test::run_vmbeam;
using vmbeam::test::write_deck;

namespace {

std::string out_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vmbeam_planar_" + name)).string();
}

const std::string kStraightHeader =
    "t,mass_total,X,Xdot,Xddot,thrust,pressure,u_aft,u_mid,u_fwd,elongation,y_aft,y_mid,y_fwd,P_aft,P_mid,P_fwd,energy,x_cm";

}  // namespace

// check reports the planar settings: the model, I_cm = m0 L^3 / 12 = 916.667, the jet damping
// D = q L^3 / 6 = 666.667 and D / I = 2 beta = 0.727273 (P.8), the gimbal arm -L/2 and the
// angular acceleration of the largest angle, -(L/2) T sin(0.005) / I (1e-9 relative).
TEST(CliPlanar, CheckReportsThePlanarSettings) {
  const auto r = run_vmbeam("check meshes/gimbal_turn.toml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["flight"];
  EXPECT_EQ(j["model"], "planar");
  EXPECT_NEAR(j["inertia_cm"].get<double>(), 0.011 * 1e6 / 12.0, 1e-9 * 916.7);
  EXPECT_NEAR(j["jet_damping"].get<double>(), 0.004 * 1e6 / 6.0, 1e-9 * 666.7);
  EXPECT_NEAR(j["jet_damping_rate"].get<double>(), 2.0 * 0.004 / 0.011, 1e-9);
  EXPECT_EQ(j["gimbal_arm"].get<double>(), -50.0);
  const double T = 2000.0 * 36.4 * (1.0 - 0.236 * 0.5);
  const double alpha = -50.0 * T * std::sin(0.005) / (0.011 * 1e6 / 12.0);
  EXPECT_NEAR(j["gimbal_angular_acceleration"].get<double>(), alpha, 1e-9 * std::abs(alpha));
  const auto text = run_vmbeam("check meshes/gimbal_turn.toml");
  EXPECT_NE(text.out.find("flight model           planar"), std::string::npos) << text.out;
}

// run on the turn deck: today's columns first in their order, then Y, Ydot, theta, theta_dot,
// flight_path_angle; theta starts at pi/2 (1e-11, the 12 digits written), turns toward -Y, and the flight path angle
// lags the attitude. The straight model's history keeps exactly today's header.
TEST(CliPlanar, RunWritesThePlanarColumnsAndTheStraightHeaderIsUnchanged) {
  const std::string dir = out_dir("turn");
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run meshes/gimbal_turn.toml -o " + dir + " --set solver.t_end=0.1 --set output.every=40");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir + "/history.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, kStraightHeader + ",Y,Ydot,theta,theta_dot,flight_path_angle");
  const Csv h = read_csv(dir + "/history.csv");
  const std::size_t th = h.column("theta"), fp = h.column("flight_path_angle"), Y = h.column("Y");
  EXPECT_NEAR(h.rows.front()[th], M_PI / 2, 1e-11);  // the 12 digits history.csv writes
  EXPECT_LT(h.rows.back()[th], M_PI / 2 - 0.01);
  EXPECT_GT(h.rows.back()[fp], h.rows.back()[th]);
  EXPECT_LT(h.rows.back()[Y], 0.0);

  const std::string sdir = out_dir("straight");
  std::filesystem::remove_all(sdir);
  const auto s = run_vmbeam("run meshes/paper.toml -o " + sdir + " --set solver.t_end=1e-4");
  ASSERT_EQ(s.status, 0) << s.err;
  std::ifstream sin(sdir + "/history.csv");
  std::getline(sin, header);
  EXPECT_EQ(header, kStraightHeader);
}

namespace {

void expect_refused(const std::string& name, const std::string& set, const std::string& named) {
  const std::string dir = out_dir("bad_" + name);
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run meshes/paper.toml -o " + dir + " --set solver.t_end=1e-4 " + set);
  EXPECT_EQ(r.status, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find("vmbeam: error: " + named), std::string::npos) << name << ": expected " << named << ", got " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir)) << name;
}

}  // namespace

TEST(CliPlanar, BadPlanarAndGimbalKeysAreRefused) {
  expect_refused("flight", "--set 'model.flight=\"curved\"'", "model.flight = \"curved\": must be one of straight | planar");
  expect_refused("rate_straight", "--set flight.theta_rate0=0.5", "flight.theta_rate0 = 0.5: needs model.flight");
  expect_refused("vel_straight", "--set flight.lateral_velocity0=2", "flight.lateral_velocity0 = 2: needs model.flight");
  const std::string planar = "--set 'model.flight=\"planar\"' ";
  expect_refused("times_start", planar + "--set 'flow.gimbal_angle.times=[0.1, 0.2]' --set 'flow.gimbal_angle.values=[0, 0.01]'",
                 "flow.gimbal_angle.times[0] = 0.1: must start at 0");
  expect_refused("times_order", planar + "--set 'flow.gimbal_angle.times=[0, 0.2, 0.2]' --set 'flow.gimbal_angle.values=[0, 0.01, 0]'",
                 "flow.gimbal_angle.times[2] = 0.2: must increase strictly");
  expect_refused("lengths", planar + "--set 'flow.gimbal_angle.times=[0, 0.2]' --set 'flow.gimbal_angle.values=[0, 0.01, 0]'",
                 "flow.gimbal_angle.values = 3 values");
  expect_refused("too_large", planar + "--set 'flow.gimbal_angle.times=[0, 0.2]' --set 'flow.gimbal_angle.values=[0, 2]'",
                 "flow.gimbal_angle.values[1] = 2: must satisfy");
  expect_refused("values_only", planar + "--set 'flow.gimbal_angle.values=[0, 0.01]'", "flow.gimbal_angle.times: needed with");
}
