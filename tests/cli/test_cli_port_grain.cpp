// The port grain through the program: check and run on meshes/port_grain.toml against closed
// forms (the propellant, the burn law at the reported pressure, the paper's thrust formula,
// the uniform-chamber equilibrium), and the bad port decks (exit 2 naming key and value,
// nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using vmbeam::test::replace_once;
using vmbeam::test::run_vmbeam;
using vmbeam::test::write_deck;

namespace {

constexpr double kPi = std::numbers::pi;
// meshes/port_grain.toml
constexpr double kR = 5.0, kRp = 2.5, kRho = 1.632e-4, kA = 0.0267, kN = 0.35, kAT = 4.0, kL = 100.0, kCase = 0.002;

std::string deck_text() {
  std::ifstream in("meshes/port_grain.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string out_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vmbeam_port_" + name)).string();
}

// c* of the paper's gas (gamma 1.4, R 247176, T 5400): sqrt(R T / gamma) 1.2^3.
double c_star() { return std::sqrt(247176.0 * 5400.0 / 1.4) * std::pow(1.2, 3.0); }

void expect_refused(const std::string& name, const std::string& text, const std::string& named) {
  const std::string deck = write_deck("port_bad_" + name, text);
  const std::string dir = out_dir("bad_" + name);
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run " + deck + " -o " + dir);
  EXPECT_EQ(r.status, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find("vmbeam: error: " + named), std::string::npos) << name << ": expected " << named << ", got " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir)) << name;
}

std::string with(const std::string& from, const std::string& to) { return replace_once(deck_text(), from, to); }

}  // namespace

// check on the port deck: the propellant rho_p pi (R^2 - r_p^2) L (1e-12); at ignition the
// chamber pressure within 2 % of the uniform-chamber equilibrium (a rho_p A_b c* / A_T)^(1/(1-n))
// (the bore's drop moves it by about gamma M_N^2 / (2 (1 - n)), 1.2 % here), the head end burning at a p_c^n and
// faster than the nozzle end, the thrust of (6.20) T = p A_F (1 - k_N) + k_N p A_T with
// A_F = pi r_p^2 (1e-9); a progressive burn; zero pressure at burnout.
TEST(CliPortGrain, CheckReportsThePortGrain) {
  const auto r = run_vmbeam("check meshes/port_grain.toml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double M0 = kRho * kPi * (kR * kR - kRp * kRp) * kL;
  EXPECT_NEAR(j["grains"][0]["propellant_mass"].get<double>(), M0, 1e-12 * M0);
  EXPECT_EQ(j["grains"][0]["kind"], "port");
  EXPECT_NEAR(j["mass_total"].get<double>(), M0 + kCase * kL, 1e-12);
  const auto& p = j["port"];
  const auto& ig = p["ignition"];
  const double pc = ig["chamber_pressure"].get<double>();
  const double closed = std::pow(kA * kRho * 2.0 * kPi * kRp * kL * c_star() / kAT, 1.0 / (1.0 - kN));
  EXPECT_NEAR(pc, closed, 0.02 * closed);
  EXPECT_GT(pc, closed);  // the throat sees the lower stagnation pressure of the nozzle end
  EXPECT_NEAR(ig["burn_rate_head"].get<double>(), kA * std::pow(pc, kN), 1e-12 * kA * std::pow(pc, kN));
  EXPECT_GT(ig["burn_rate_head"].get<double>(), ig["burn_rate_nozzle"].get<double>());
  EXPECT_LT(ig["nozzle_pressure"].get<double>(), pc);
  const double AF = kPi * kRp * kRp;
  const double T = pc * AF * (1.0 - 0.236) + 0.236 * pc * kAT;
  EXPECT_NEAR(ig["thrust"].get<double>(), T, 1e-9 * T);
  EXPECT_NEAR(j["thrust"].get<double>(), T, 1e-9 * T);
  EXPECT_NEAR(j["flow"]["chamber_pressure"].get<double>(), pc, 1e-9 * pc);
  // The gas at the nozzle is what the grain makes at ignition.
  EXPECT_NEAR(j["flow"]["mass_flow_total"].get<double>(), ig["mass_flow"].get<double>(), 1e-6 * ig["mass_flow"].get<double>());
  EXPECT_NEAR(j["grains"][0]["mass_flow"].get<double>(), ig["mass_flow"].get<double>(), 1e-6 * ig["mass_flow"].get<double>());
  EXPECT_GT(p["web_burnout"]["chamber_pressure"].get<double>(), 2.0 * pc);
  EXPECT_EQ(p["burnout"]["chamber_pressure"].get<double>(), 0.0);
  EXPECT_GT(p["burnout"]["time"].get<double>(), p["web_burnout"]["time"].get<double>());
}

// run on the port deck: the mass falls at the grain's rate (M(t) = M(0) - Mdot t to 1e-3 of
// the burned mass over 0.01 s), and the pressure column is the equilibrium pressure, rising as
// the progressive port grows: d ln p / dt = (d ln A_b / dt) / (1 - n) = r_dot / ((1 - n) r_p)
// from (G4.9) (to 2e-4 of p over 0.01 s, where it rises by 0.2 %).
TEST(CliPortGrain, RunFollowsTheBurn) {
  const auto c = run_vmbeam("check meshes/port_grain.toml --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const auto j = nlohmann::json::parse(c.out);
  const double mdot = j["port"]["ignition"]["mass_flow"].get<double>();
  const double pc = j["port"]["ignition"]["chamber_pressure"].get<double>();
  const double rdot = 0.5 * (j["port"]["ignition"]["burn_rate_head"].get<double>() +
                             j["port"]["ignition"]["burn_rate_nozzle"].get<double>());
  const std::string dir = out_dir("run");
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run meshes/port_grain.toml -o " + dir + " --set output.every=100");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir + "/history.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
  auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string f; std::getline(ss, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  ASSERT_GT(rows.size(), 2u);
  const double M0 = rows.front()[col("mass_total")];
  for (const auto& row : rows) {
    const double t = row[col("t")];
    EXPECT_NEAR(row[col("mass_total")], M0 - mdot * t, 1e-3 * mdot * t + 1e-12) << t;
    EXPECT_NEAR(row[col("pressure")], pc * (1.0 + rdot * t / ((1.0 - kN) * kRp)), 2e-4 * pc) << t;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliPortGrain, BadPortDecksAreRefused) {
  expect_refused("port_at_outer", with("port_radius = 2.5", "port_radius = 5.0"), "grain.port_radius = 5");
  expect_refused("port_above_outer", with("port_radius = 2.5", "port_radius = 6.0"), "grain.port_radius = 6");
  expect_refused("exponent_one", with("pressure_exponent = 0.35", "pressure_exponent = 1.0"), "grain.pressure_exponent = 1");
  expect_refused("exponent_above", with("pressure_exponent = 0.35", "pressure_exponent = 1.2"), "grain.pressure_exponent = 1.2");
  expect_refused("negative_density", with("density = 1.632e-4", "density = -1.632e-4"), "grain.density = -0.0001632");
  expect_refused("zero_rate", with("rate_coefficient = 0.0267", "rate_coefficient = 0.0"), "grain.rate_coefficient = 0");
  expect_refused("negative_outer", with("outer_radius = 5.0", "outer_radius = -5.0"), "grain.outer_radius = -5");
  expect_refused("missing_density", with("density = 1.632e-4", ""), "grain.density");
  expect_refused("ends", with("burn_ends = \"none\"", "burn_ends = \"sides\""), "grain.burn_ends = \"sides\"");
  expect_refused("stations", with("stations = 32", "stations = 0"), "grain.stations = 0");
  expect_refused("flow_area_given", with("throat_area = 4.0", "throat_area = 4.0\nflow_area = 19.6"), "flow.flow_area = 19.6");
  expect_refused("throat_above_port", with("throat_area = 4.0", "throat_area = 20.0"), "flow.throat_area = 20");
  expect_refused("c_star", with("# characteristic_velocity = 53357.0", "characteristic_velocity = -5.0"),
                 "gas.characteristic_velocity = -5");
  expect_refused("c_star_unused",
                 replace_once(with("# characteristic_velocity = 53357.0", "characteristic_velocity = 5.0e4"),
                              "chamber_pressure = \"equilibrium\"", "chamber_pressure = 1000"),
                 "gas.characteristic_velocity = 50000");
  expect_refused("ramp", with("nozzle_coefficient = 0.236", "nozzle_coefficient = 0.236\nignition_time = 0.01"),
                 "flow.ignition_time = 0.01");
  expect_refused("no_case_with_ends", replace_once(with("burn_ends = \"none\"", "burn_ends = \"both\""), "case_mass = 0.002", "case_mass = 0.0"),
                 "body.case_mass = 0");
  expect_refused("pressure_word", with("chamber_pressure = \"equilibrium\"", "chamber_pressure = \"balanced\""),
                 "flow.chamber_pressure = \"balanced\"");
  // "equilibrium" needs a port grain.
  expect_refused("equilibrium_without_port", R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
[grain]
m0 = 0.011
burn_rate = 0.004
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = "equilibrium"
[solver]
dt = 4.0e-6
t_end = 1.0e-4
)", "flow.chamber_pressure = \"equilibrium\"");
  // One port grain, and no other burning grain beside it.
  const std::string segments = R"(
[[segment]]
length = 50.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.002
grain = { m0 = 0.011, burn_rate = 0.004 }
[[segment]]
length = 50.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.002
grain = { kind = "port", outer_radius = 5.0, port_radius = 2.5, density = 1.632e-4, rate_coefficient = 0.0267, pressure_exponent = 0.35 }
[flow]
throat_area = 4.0
chamber_pressure = "equilibrium"
[solver]
dt = 4.0e-6
t_end = 1.0e-4
)";
  expect_refused("beside_uniform", segments, "segment.0.grain.kind = \"uniform\"");
  expect_refused("two_ports",
                 replace_once(segments, "grain = { m0 = 0.011, burn_rate = 0.004 }",
                              "grain = { kind = \"port\", outer_radius = 5.0, port_radius = 2.5, density = 1.632e-4, "
                              "rate_coefficient = 0.0267, pressure_exponent = 0.35 }"),
                 "segment.1.grain.kind = \"port\"");
}
