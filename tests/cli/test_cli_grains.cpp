// The grain kinds through the program: check and run on meshes/tapered.toml and
// meshes/end_burner.toml against hand integration, the uniform grain written as a table and as
// a tapered grain (the same run to 1e-12), and the bad grain decks (exit 2 naming the key).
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
  return (std::filesystem::temp_directory_path() / ("vmbeam_grains_" + name)).string();
}

nlohmann::json check_json(const std::string& deck) {
  const auto r = run_vmbeam("check " + deck + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// meshes/tapered.toml: m0(x) = 0.010 - 8e-5 x, t_b(x) = 2.75 + 0.005 x on [-50, 50], case 0.001.
// int m0 / t_b dx in closed form: m0 / t_b = (0.010 - 8e-5 x) / (2.75 + 0.005 x)
// = -0.016 + 0.054 / (2.75 + 0.005 x), so the integral is -1.6 + 10.8 ln(3 / 2.5).
double tapered_deck_rate() { return -0.016 * 100.0 + 0.054 / 0.005 * std::log(3.0 / 2.5); }

}  // namespace

// check reports every grain: propellant mass, its centre, the mass it burns per unit time, the
// burnout and depletion times, against hand integration (1e-12 relative, 1e-10 for the rate's
// logarithm); the nozzle's mass flow is the grain's.
TEST(CliGrains, CheckReportsTheTaperedGrain) {
  const auto j = check_json("meshes/tapered.toml");
  EXPECT_NEAR(j["mass_total"].get<double>(), 1.1, 1e-12);
  // S = int x m0 dx = -8e-5 * 2 * 50^3 / 3 = -20/3; the case is centred.
  EXPECT_NEAR(j["center_of_mass"].get<double>(), (-20.0 / 3.0) / 1.1, 1e-12);
  const auto& g = j["grains"][0];
  EXPECT_EQ(g["kind"], "tapered");
  EXPECT_EQ(g["key"], "grain");
  EXPECT_NEAR(g["propellant_mass"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(g["propellant_center"].get<double>(), -20.0 / 3.0, 1e-12);
  EXPECT_NEAR(g["mass_flow"].get<double>(), tapered_deck_rate(), 1e-10 * tapered_deck_rate());
  EXPECT_EQ(g["burnout_time"].get<double>(), 3.0);
  EXPECT_EQ(g["depletion_time"].get<double>(), 2.5);
  EXPECT_EQ(j["burnout_time"].get<double>(), 3.0);
  EXPECT_NEAR(j["mass_at_burnout"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(j["flow"]["mass_flow_total"].get<double>(), tapered_deck_rate(), 1e-10 * tapered_deck_rate());
  // The largest wave speed is where the grain is thinnest: sqrt(EA / (0.001 + 0.006)).
  EXPECT_NEAR(j["wave_speed"].get<double>(), std::sqrt(30e6 * 7.53 / 0.007), 1e-9);
}

TEST(CliGrains, CheckReportsTheEndBurner) {
  const auto j = check_json("meshes/end_burner.toml");
  EXPECT_NEAR(j["mass_total"].get<double>(), 1.1, 1e-12);
  EXPECT_NEAR(j["center_of_mass"].get<double>(), 0.0, 1e-12);
  const auto& g = j["grains"][0];
  EXPECT_EQ(g["kind"], "end-burner");
  EXPECT_NEAR(g["propellant_mass"].get<double>(), 0.9, 1e-12);
  EXPECT_NEAR(g["mass_flow"].get<double>(), 0.009 * 0.5, 1e-15);
  EXPECT_NEAR(g["burnout_time"].get<double>(), 200.0, 1e-12);
  EXPECT_EQ(g["depletion_time"].get<double>(), 0.0);
  EXPECT_NEAR(j["flow"]["mass_flow_total"].get<double>(), 0.0045, 1e-15);
  EXPECT_NEAR(j["mass_at_burnout"].get<double>(), 0.2, 1e-12);
  const auto text = run_vmbeam("check meshes/end_burner.toml");
  EXPECT_NE(text.out.find("grain of segment 0"), std::string::npos) << text.out;
}

// run on both decks: M(t) of the history is the closed form at every row (1e-11, the last of the
// 12 digits history.csv writes): the tapered grain loses t int m0 / t_b dx before any point
// burns out, the end-burner m_p v t.
TEST(CliGrains, RunGivesTheMassHistoryOfEachDeck) {
  struct Case {
    std::string deck;
    double rate;
  };
  for (const Case& c : {Case{"meshes/tapered.toml", tapered_deck_rate()}, Case{"meshes/end_burner.toml", 0.0045}}) {
    const std::string dir = out_dir("run_" + std::filesystem::path(c.deck).stem().string());
    std::filesystem::remove_all(dir);
    const auto r = run_vmbeam("run " + c.deck + " -o " + dir + " --set output.every=20");
    ASSERT_EQ(r.status, 0) << r.err;
    const Csv h = read_csv(dir + "/history.csv");
    const std::size_t t = h.column("t"), m = h.column("mass_total");
    ASSERT_GT(h.rows.size(), 50u);
    for (const auto& row : h.rows) EXPECT_NEAR(row[m], 1.1 - c.rate * row[t], 1e-11) << c.deck << " t = " << row[t];
  }
}

// The paper deck with its uniform grain written as a table [[m0, m0], [0, 0]] over [0, 2.75]
// (through the quadrature path) and as a tapered grain with equal ends (the scaled unit
// matrices): every history column agrees with the uniform run to 1e-12 of the column's largest
// value (the axial forces to 1e-12 of the largest force: P = EA u_x is a difference quotient),
// beyond the rounding of the 12 digits history.csv writes (1e-11 of each value).
TEST(CliGrains, UniformGrainAsTableAndTaperedGivesTheSameRun) {
  std::ifstream in("meshes/paper.toml");
  const std::string paper((std::istreambuf_iterator<char>(in)), {});
  const std::string uniform_grain = "[grain]\nm0 = 0.011          # lb s^2/in^2, initial total mass per length, case included\n"
                                    "burn_rate = 0.004   # lb s/in^2, mass per length per second (the paper's m-dot_C)\n";
  ASSERT_NE(paper.find(uniform_grain), std::string::npos);
  const std::vector<std::string> grains{
      "[grain]\nkind = \"table\"\nx = [-50.0, 50.0]\nt = [0.0, 2.75]\nmass = [[0.011, 0.011], [0.0, 0.0]]\n",
      "[grain]\nkind = \"tapered\"\npropellant_mass_aft = 0.011\npropellant_mass_fwd = 0.011\nburnout_time = 2.75\n"};
  const std::string sets = " --set mesh.elements=20 --set solver.t_end=0.005 --set 'output.shape_times=[0.0025]'";
  const std::string ref_dir = out_dir("uniform_ref");
  std::filesystem::remove_all(ref_dir);
  ASSERT_EQ(run_vmbeam("run meshes/paper.toml -o " + ref_dir + sets).status, 0);
  const Csv ref = read_csv(ref_dir + "/history.csv");
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const std::string deck = write_deck("uniform_as_" + std::to_string(k), vmbeam::test::replace_once(paper, uniform_grain, grains[k]));
    const std::string dir = out_dir("uniform_as_" + std::to_string(k));
    std::filesystem::remove_all(dir);
    const auto r = run_vmbeam("run " + deck + " -o " + dir + sets);
    ASSERT_EQ(r.status, 0) << r.err;
    const Csv h = read_csv(dir + "/history.csv");
    ASSERT_EQ(h.names, ref.names);
    ASSERT_EQ(h.rows.size(), ref.rows.size());
    double force_scale = 0.0;
    for (const auto& row : ref.rows)
      for (const char* p : {"P_aft", "P_mid", "P_fwd"}) force_scale = std::max(force_scale, std::abs(row[ref.column(p)]));
    for (std::size_t c = 0; c < ref.names.size(); ++c) {
      double scale = 0.0, worst = 0.0;
      for (const auto& row : ref.rows) scale = std::max(scale, std::abs(row[c]));
      if (ref.names[c].rfind("P_", 0) == 0) scale = force_scale;
      for (std::size_t i = 0; i < ref.rows.size(); ++i) {
        const double printed = 1e-11 * std::max(std::abs(h.rows[i][c]), std::abs(ref.rows[i][c]));
        worst = std::max(worst, std::abs(h.rows[i][c] - ref.rows[i][c]) - printed);
      }
      EXPECT_LE(worst, 1e-12 * scale) << grains[k] << " column " << ref.names[c];
    }
  }
}

namespace {

// A deck with a table grain that the bad-input cases edit: [-50, 50], case mass 0.001.
std::string table_deck(const std::string& grain) {
  return R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.001
[mesh]
elements = 10
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
[solver]
dt = 4.0e-6
t_end = 0.0004
)" + grain;
}

const std::string kGoodTable =
    "[grain]\nkind = \"table\"\nx = [-50.0, 0.0, 50.0]\nt = [0.0, 1.0, 2.0]\n"
    "mass = [[0.012, 0.010, 0.008], [0.006, 0.005, 0.004], [0.0, 0.0, 0.0]]\n";

// `run` ends with exit 2, a message naming the key and value, and no output folder.
void expect_refused(const std::string& name, const std::string& deck_text, const std::string& named,
                    const std::string& extra = "") {
  const std::string deck = write_deck("grain_bad_" + name, deck_text);
  const std::string dir = out_dir("bad_" + name);
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run " + deck + " -o " + dir + extra);
  EXPECT_EQ(r.status, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find("vmbeam: error: " + named), std::string::npos) << name << ": expected " << named << ", got " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir)) << name;
}

std::string with(const std::string& from, const std::string& to) { return vmbeam::test::replace_once(kGoodTable, from, to); }

}  // namespace

TEST(CliGrains, GoodTableDeckRuns) {
  const std::string dir = out_dir("good_table");
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run " + write_deck("grain_good_table", table_deck(kGoodTable)) + " -o " + dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/history.csv"));
}

TEST(CliGrains, BadTablesAreRefused) {
  expect_refused("x_order", table_deck(with("x = [-50.0, 0.0, 50.0]", "x = [-50.0, 0.0, 0.0]")), "grain.x[2] = 0");
  expect_refused("x_cover_aft", table_deck(with("x = [-50.0, 0.0, 50.0]", "x = [-40.0, 0.0, 50.0]")), "grain.x[0] = -40");
  expect_refused("x_cover_fwd", table_deck(with("x = [-50.0, 0.0, 50.0]", "x = [-50.0, 0.0, 49.0]")), "grain.x[2] = 49");
  expect_refused("t_order", table_deck(with("t = [0.0, 1.0, 2.0]", "t = [0.0, 1.0, 0.5]")), "grain.t[2] = 0.5");
  expect_refused("t_start", table_deck(with("t = [0.0, 1.0, 2.0]", "t = [0.1, 1.0, 2.0]")), "grain.t[0] = 0.1");
  expect_refused("row_length", table_deck(with("[0.006, 0.005, 0.004]", "[0.006, 0.005]")), "grain.mass[1] = 2 values");
  expect_refused("row_count", table_deck(with(", [0.0, 0.0, 0.0]]", "]")), "grain.mass = 2 rows");
  expect_refused("negative", table_deck(with("[0.006, 0.005, 0.004]", "[0.006, -0.005, 0.004]")), "grain.mass[1][1] = -0.005");
  expect_refused("increasing", table_deck(with("[0.006, 0.005, 0.004]", "[0.006, 0.011, 0.004]")), "grain.mass[1][1] = 0.011");
  expect_refused("not_burned_out", table_deck(with("[0.0, 0.0, 0.0]]", "[0.0, 0.001, 0.0]]")), "grain.mass[2][1] = 0.001");
  expect_refused("not_rows", table_deck(with("mass = [[0.012, 0.010, 0.008], [0.006, 0.005, 0.004], [0.0, 0.0, 0.0]]", "mass = 3")),
                 "grain.mass = 3");
  expect_refused("not_numbers", table_deck(with("[0.006, 0.005, 0.004]", "[0.006, \"a\", 0.004]")), "grain.mass[1]");
  expect_refused("x_missing", table_deck(with("x = [-50.0, 0.0, 50.0]\n", "")), "grain.x");
  // No case mass and a zero in the first row: the mass per length vanishes there at t = 0.
  expect_refused("zero_at_start",
                 vmbeam::test::replace_once(table_deck(vmbeam::test::replace_once(with("[[0.012, 0.010, 0.008]", "[[0.012, 0.0, 0.008]"),
                                                                                   "[0.006, 0.005, 0.004]", "[0.006, 0.0, 0.004]")),
                                            "case_mass = 0.001\n", ""),
                 "body.case_mass = 0");
  // A table covers a segment in body coordinates: the second segment [0, 50] needs x up to 50.
  const std::string segments = R"(
[[segment]]
length = 50.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.001
[[segment]]
length = 50.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.001
grain = { kind = "table", x = [-10.0, 40.0], t = [0.0, 1.0], mass = [[0.01, 0.01], [0.0, 0.0]] }
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
[solver]
dt = 4.0e-6
t_end = 0.0004
)";
  expect_refused("segment_cover", segments, "segment.1.grain.x[1] = 40");
  // One source of the burn: a table and a flow history are two.
  expect_refused("with_history",
                 table_deck(kGoodTable) + "[flow.mass_flow]\nshape = \"rectangular\"\nrate = 0.5\nburn_time = 1.0\n",
                 "flow.mass_flow.shape");
}

TEST(CliGrains, BadTaperedAndEndBurnerGrainsAreRefused) {
  const std::string tapered =
      "[grain]\nkind = \"tapered\"\npropellant_mass_aft = 0.014\npropellant_mass_fwd = 0.006\nburnout_time = 2.0\n";
  auto tap = [&](const std::string& from, const std::string& to) { return table_deck(vmbeam::test::replace_once(tapered, from, to)); };
  expect_refused("kind", table_deck("[grain]\nkind = \"conical\"\n"), "grain.kind = \"conical\"");
  expect_refused("tap_negative", tap("propellant_mass_aft = 0.014", "propellant_mass_aft = -0.014"),
                 "grain.propellant_mass_aft = -0.014");
  expect_refused("tap_missing_mass", tap("propellant_mass_fwd = 0.006\n", ""), "grain.propellant_mass_fwd");
  expect_refused("tap_no_time", tap("burnout_time = 2.0\n", ""), "grain.burnout_time");
  expect_refused("tap_one_end", tap("burnout_time = 2.0", "burnout_time_aft = 2.0"), "grain.burnout_time_fwd");
  expect_refused("tap_both", tap("burnout_time = 2.0", "burnout_time = 2.0\nburnout_time_aft = 2.0\nburnout_time_fwd = 3.0"),
                 "grain.burnout_time = 2");
  expect_refused("tap_zero_time", tap("burnout_time = 2.0", "burnout_time = 0.0"), "grain.burnout_time = 0");
  expect_refused("tap_unknown_key", tap("burnout_time = 2.0", "burnout_time = 2.0\nburn_rate = 0.1"), "grain.burn_rate");
  // No case mass: the aft end burns out at 2 s, so a run to 2.5 s is refused before it starts.
  expect_refused("tap_depleted",
                 vmbeam::test::replace_once(tap("burnout_time = 2.0", "burnout_time_aft = 2.0\nburnout_time_fwd = 3.0"),
                                            "case_mass = 0.001\n", ""),
                 "solver.t_end = 2.5", " --set solver.t_end=2.5 --set solver.dt=0.01");
  const std::string end_burner =
      "[grain]\nkind = \"end-burner\"\npropellant_mass = 0.009\nburn_from = \"aft\"\nfront_speed = 0.5\n";
  auto eb = [&](const std::string& from, const std::string& to) { return table_deck(vmbeam::test::replace_once(end_burner, from, to)); };
  expect_refused("eb_face", eb("burn_from = \"aft\"", "burn_from = \"side\""), "grain.burn_from = \"side\"");
  expect_refused("eb_speed", eb("front_speed = 0.5", "front_speed = 0"), "grain.front_speed = 0");
  expect_refused("eb_both", eb("front_speed = 0.5", "front_speed = 0.5\nburnout_time = 200"), "grain.burnout_time = 200");
  expect_refused("eb_none", eb("front_speed = 0.5\n", ""), "grain.front_speed");
  expect_refused("eb_no_case", vmbeam::test::replace_once(eb("", ""), "case_mass = 0.001\n", ""), "body.case_mass = 0");
  expect_refused("eb_zero_mass", eb("propellant_mass = 0.009", "propellant_mass = 0"), "grain.propellant_mass = 0");
}
