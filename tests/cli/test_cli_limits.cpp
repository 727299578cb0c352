// Values at the edge of range, derived quantities and the work a deck asks for: each is
// refused at deck time with exit 2 naming the key, before any work and with no output.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cli_runner.h"

using vmbeam::test::run_vmbeam;
using vmbeam::test::write_deck;

namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("vmbeam_limits_" + name);
  fs::remove_all(p);
  return p.string();
}

// `vmbeam VERB DECK ARGS -o DIR`: exit 2 naming `key`, a short message (no 309-digit
// number), nothing on stdout, no output folder, and refused within `seconds`.
void expect_refused(const std::string& verb, const std::string& deck, const std::string& args,
                    const std::string& key, double seconds = 5.0) {
  const std::string dir = fresh_dir("refused");
  const auto start = std::chrono::steady_clock::now();
  const bool writes = verb == "run" || verb == "series" || verb == "compare";
  const auto r = run_vmbeam(verb + " " + deck + " " + args + (writes ? " -o " + dir : ""));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  EXPECT_NE(r.err.find(key), std::string::npos) << args << ": should name " << key << ", got: " << r.err;
  EXPECT_LT(r.err.size(), 500u) << r.err;
  EXPECT_FALSE(std::regex_search(r.err, std::regex("[0-9]{25}"))) << "a long digit string: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(dir)) << args;
  EXPECT_LT(wall, seconds) << args << ": refused only after " << wall << " s";
}

const std::string kPaper = "meshes/paper.toml";

}  // namespace

// Issue list: each of these ran into the solvers and ended with exit 1 and a message that
// named no key ("not positive definite", "TridiagEigen", "density = 0", "acceleration = -nan").
TEST(CliLimits, ExtremeInputsNameTheirKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"body.length=1e300", "body.length"},
      {"body.E=1e300", "body.E"},
      {"flow.chamber_pressure=1e300", "flow.chamber_pressure"},
      {"body.E=1e308", "body.E"},
      {"body.area=1e308", "body.area"},
      {"body.I=1e308", "body.I"},
      {"body.E=1e-320", "body.E"},
      {"body.area=1e-320", "body.area"},
      {"body.I=1e-320", "body.I"},
      {"flow.chamber_pressure=1e-320", "flow.chamber_pressure"},
      {"flow.flow_area=1e308", "flow.flow_area"},
      {"grain.burn_rate=1e308", "grain.burn_rate"},
      {"solver.dt=1e-300", "solver.dt"},
      {"solver.t_end=1e300", "solver.t_end"},
      {"flight.gravity=inf", "flight.gravity"},
  };
  for (const auto& [set, key] : cases) expect_refused("run", kPaper, "--set " + set, key);
}

TEST(CliLimits, NotANumberIsRefusedWhereverItIsGiven) {
  expect_refused("run", kPaper, "--set initial.lateral_mode=1 --set initial.lateral_amplitude=nan",
                 "initial.lateral_amplitude");
  expect_refused("run", kPaper, "--set 'output.shape_times=[0.0, nan]'", "output.shape_times[1]");
  expect_refused("check", kPaper, "--set flow.throat_area=-inf", "flow.throat_area");
}

// A deck with no grain and no case mass has no mass: README says exit 2.
TEST(CliLimits, ZeroMassIsBadInput) {
  const std::string deck = write_deck("massless", R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
[mesh]
elements = 10
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
)");
  expect_refused("check", deck, "", "body.case_mass");
  expect_refused("run", deck, "--set solver.t_end=1e-4 --set solver.dt=1e-6", "body.case_mass");
}

// Representable inputs whose products are not: 10 elements on a 1e-140 long body give
// element eigenvalues EA / (m h^2) ~ 1e295 and EI / (m h^4) ~ 1e570; the length dominates.
TEST(CliLimits, DerivedQuantitiesNameTheDominantInput) {
  expect_refused("check", kPaper, "--set body.length=1e-140", "body.length");
  const auto r = run_vmbeam("check " + kPaper + " --set body.length=1e-140");
  EXPECT_NE(r.err.find("element eigenvalue"), std::string::npos) << r.err;
  // 1e9 psi in the paper's chamber strains the case 161-fold: outside the linear theory.
  expect_refused("check", kPaper, "--set flow.chamber_pressure=1e9", "flow.chamber_pressure");
  // An initial deflection of the whole length is not a small perturbation (paper 6.1).
  expect_refused("run", kPaper, "--set initial.lateral_mode=1 --set initial.lateral_amplitude=100",
                 "initial.lateral_amplitude");
}

// The work a deck asks for is bounded before it starts.
TEST(CliLimits, WorkIsBoundedBeforeItStarts) {
  // 1e12 steps: refused at once, naming the step and solver.max_steps.
  expect_refused("run", kPaper, "--set solver.dt=1e-12 --set solver.t_end=1", "solver.dt", 2.0);
  expect_refused("series", kPaper, "--set solver.dt=1e-12 --set solver.t_end=1", "solver.dt", 2.0);
  expect_refused("run", kPaper, "--set solver.max_steps=100", "solver.max_steps", 2.0);
  expect_refused("run", kPaper, "--set solver.max_steps=0", "solver.max_steps", 2.0);
  // 1e8 elements need about 400 GB: refused from the element count, before the mesh exists.
  expect_refused("check", kPaper, "--set mesh.elements=100000000", "mesh.elements", 2.0);
  expect_refused("modes", kPaper, "--set mesh.elements=100000000", "mesh.elements", 2.0);
  // The automatic explicit step follows the element bound: 0.9 x 2 / 4.6e7 at 100 elements,
  // so a 1 s run needs 2.6e7 steps; with max_steps = 1e6 it is refused.
  expect_refused("run", kPaper,
                 "--set solver.method=central-difference --set solver.dt=0 --set solver.t_end=1 "
                 "--set solver.max_steps=1000000",
                 "solver.max_steps", 2.0);
}

// Newmark: 2 beta >= gamma >= 1/2 is unconditionally stable (Hughes 2000, Sec. 9.1), so
// beta = 0.3, gamma = 0.6 runs (it was refused as below (gamma + 1/2)^2 / 4 = 0.3025);
// beta = 0 is the explicit member, stable for omega_max dt <= 2.
TEST(CliLimits, NewmarkParameterSets) {
  const std::string dir = fresh_dir("newmark");
  const auto ok = run_vmbeam("run " + kPaper + " -o " + dir +
                             " --set solver.beta=0.3 --set solver.gamma=0.6 --set solver.t_end=0.002 --json");
  EXPECT_EQ(ok.status, 0) << ok.err;
  expect_refused("run", kPaper, "--set solver.beta=0 --set solver.dt=1e-6", "solver.dt", 2.0);
  expect_refused("run", kPaper, "--set solver.gamma=0.4", "solver.gamma", 2.0);
  expect_refused("run", kPaper, "--set solver.beta=-0.1", "solver.beta", 2.0);
  expect_refused("check", kPaper, "--set solver.method=hht --set solver.alpha=0.1", "solver.alpha", 2.0);
  expect_refused("check", kPaper, "--set solver.rho_inf=1.5", "solver.rho_inf", 2.0);
}

// Explicit Newmark (beta = 0, gamma = 1/2) is central difference (Hughes 2000, Sec. 9.1.3):
// at the same step the two give the same elongation history to round-off.
TEST(CliLimits, ExplicitNewmarkIsCentralDifference) {
  const std::string common = " --set mesh.elements=10 --set solver.t_end=2e-3 --set solver.dt=2e-7 --set output.every=10";
  const std::string a = fresh_dir("newmark0"), b = fresh_dir("cd");
  const auto ra = run_vmbeam("run " + kPaper + " -o " + a + common + " --set solver.beta=0 --json");
  const auto rb = run_vmbeam("run " + kPaper + " -o " + b + common + " --set solver.method=central-difference --json");
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  auto elongation = [](const std::string& dir) {
    std::ifstream in(dir + "/history.csv");
    std::string line;
    std::getline(in, line);
    std::stringstream hs(line);
    int column = 0;
    for (std::string h; std::getline(hs, h, ',') && h != "elongation";) ++column;
    std::vector<double> e;
    while (std::getline(in, line)) {
      std::stringstream ls(line);
      std::string cell;
      for (int i = 0; i <= column; ++i) std::getline(ls, cell, ',');
      e.push_back(std::stod(cell));
    }
    return e;
  };
  const auto ea = elongation(a), eb = elongation(b);
  ASSERT_EQ(ea.size(), eb.size());
  ASSERT_GT(ea.size(), 100u);
  double peak = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < ea.size(); ++i) {
    peak = std::max(peak, std::abs(eb[i]));
    diff = std::max(diff, std::abs(ea[i] - eb[i]));
  }
  EXPECT_GT(peak, 0.03);               // about twice the static 0.018 in
  EXPECT_LT(diff, 1e-9 * peak) << diff;  // the same scheme, up to round-off
}

// A shape time after the end is said on stderr; the run itself completes.
TEST(CliLimits, ShapeTimeAfterTheEndIsWarned) {
  const std::string dir = fresh_dir("shape");
  const auto r = run_vmbeam("run " + kPaper + " -o " + dir + " --set solver.t_end=1e-4 --set 'output.shape_times=[0.0, 0.5]' --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: output.shape_times[1] = 0.5 is after solver.t_end"), std::string::npos) << r.err;
}

// A mesh whose frequencies double precision cannot resolve to 1e-6 (a 1000:1 graded 60,000
// element body: its smallest elements are 3e-4 in long) is refused naming the element count,
// by `modes` and by `check` (which reports modes too); before, `modes` printed a first bending
// frequency of 4409 rad/s (1133.6 is right) with exit 0. In the [[segment]] form the key is
// the segment's.
TEST(CliLimits, MeshTooFineForTheModesIsBadInput) {
  const std::string graded = "--set mesh.elements=60000 --set mesh.grading=1000";
  expect_refused("modes", kPaper, graded + " --count 3", "mesh.elements", 120.0);
  expect_refused("check", kPaper, graded, "mesh.elements", 120.0);
  const std::string deck = write_deck("one_segment", R"(
[[segment]]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
elements = 60000
grading = 1000
[segment.grain]
m0 = 0.011
burn_rate = 0.004
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
)");
  expect_refused("modes", deck, "--count 3", "segment.0.elements", 120.0);
}
