// The end-burner's front crossing elements in the FE transient: M(t) stays exact and the
// elongation history converges with the mesh at the same observed order as for a uniform grain
// with the same M(t), its error no more than a small factor above the uniform grain's. Without
// the element integrals split at the front, M(t) jumps by up to 1.2 % each time the front
// crosses a Gauss point, and the elongation error at 10 to 80 elements is 3.5 to 11 times the
// uniform grain's (docs/grains.md, Sec. 5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

using vmbeam::test::run_vmbeam;
using vmbeam::test::write_deck;

namespace {

// The body of meshes/end_burner.toml, the pressure ramped over the whole run so the response
// is mostly the slowly growing static elongation with a small oscillation about it; the
// front moves 2000 in/s, crossing 4 of 10 elements (32 of 80) in the 0.02 s of the run.
std::string deck(const std::string& grain) {
  return R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
case_mass = 0.002
)" + grain + R"(
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
ignition_time = 0.02
[solver]
method = "newmark"
dt = 1.0e-6
t_end = 0.02
[output]
every = 10
)";
}

constexpr double kMassRate = 0.009 * 2000.0;  // m_p v, and the uniform grain's 0.18 x 100
const std::string kEndBurner = "[grain]\nkind = \"end-burner\"\npropellant_mass = 0.009\nburn_from = \"aft\"\nfront_speed = 2000.0\n";
const std::string kUniform = "[grain]\npropellant_mass = 0.009\nburn_rate = 0.18\n";

struct History {
  std::vector<double> t, mass, elongation;
};

History run(const std::string& name, const std::string& grain, int elements) {
  const std::string path = write_deck("order_" + name, deck(grain));
  const auto dir = std::filesystem::temp_directory_path() / ("vmbeam_order_" + name + "_" + std::to_string(elements));
  std::filesystem::remove_all(dir);
  const auto r = run_vmbeam("run " + path + " -o " + dir.string() + " --set mesh.elements=" + std::to_string(elements));
  EXPECT_EQ(r.status, 0) << r.err;
  History h;
  std::ifstream in(dir / "history.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t,mass_total,", 0), 0u) << line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string f; std::getline(ss, f, ',');) row.push_back(std::stod(f));
    h.t.push_back(row[0]);
    h.mass.push_back(row[1]);
    h.elongation.push_back(row[10]);
  }
  std::filesystem::remove_all(dir);
  return h;
}

// rms over the output times of the elongation's difference from the reference, over the
// reference's largest elongation.
double rms_error(const History& h, const History& ref) {
  EXPECT_EQ(h.t.size(), ref.t.size());
  double sum = 0.0, amplitude = 0.0;
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    sum += (h.elongation[k] - ref.elongation[k]) * (h.elongation[k] - ref.elongation[k]);
    amplitude = std::max(amplitude, std::abs(ref.elongation[k]));
  }
  return std::sqrt(sum / ref.t.size()) / amplitude;
}

// Least-squares slope of -log(error) against log(elements).
double observed_order(const std::vector<int>& n, const std::vector<double>& e) {
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    mx += std::log(n[k]) / n.size();
    my += std::log(e[k]) / n.size();
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    sxy += (std::log(n[k]) - mx) * (std::log(e[k]) - my);
    sxx += (std::log(n[k]) - mx) * (std::log(n[k]) - mx);
  }
  return -sxy / sxx;
}

}  // namespace

TEST(EndBurnerOrder, FrontCrossingElementsKeepsMassExactAndTheOrderOfTheUniformGrain) {
  const std::vector<int> meshes{10, 20, 40, 80};
  const int reference = 320;
  const History ref_eb = run("end_burner", kEndBurner, reference);
  const History ref_u = run("uniform", kUniform, reference);
  std::vector<double> e_eb, e_u;
  for (int n : meshes) {
    const History eb = run("end_burner", kEndBurner, n);
    const History u = run("uniform", kUniform, n);
    // M(t) = M0 - m_p v t at every output time, to the 12 digits history.csv writes.
    double worst = 0.0;
    for (std::size_t k = 0; k < eb.t.size(); ++k) worst = std::max(worst, std::abs(eb.mass[k] - (1.1 - kMassRate * eb.t[k])));
    EXPECT_LT(worst, 1e-11) << n << " elements";
    e_eb.push_back(rms_error(eb, ref_eb));
    e_u.push_back(rms_error(u, ref_u));
    // Measured 1.5 to 1.8 times the uniform grain's with the split (3.5 to 11 without).
    EXPECT_LT(e_eb.back(), 2.5 * e_u.back()) << n << " elements: " << e_eb.back() << " against " << e_u.back();
    std::printf("%3d elements: rms elongation error %.3e (end-burner), %.3e (uniform)\n", n, e_eb.back(), e_u.back());
  }
  // The order over 20 to 80 elements (the coarsest mesh is before the asymptotic range):
  // measured 1.68 for the end-burner and 1.72 for the uniform grain.
  const std::vector<int> fine(meshes.begin() + 1, meshes.end());
  const double p_eb = observed_order(fine, std::vector<double>(e_eb.begin() + 1, e_eb.end()));
  const double p_u = observed_order(fine, std::vector<double>(e_u.begin() + 1, e_u.end()));
  std::printf("observed order: %.3f (end-burner), %.3f (uniform)\n", p_eb, p_u);
  EXPECT_GT(p_u, 1.5);
  EXPECT_NEAR(p_eb, p_u, 0.15);
}
