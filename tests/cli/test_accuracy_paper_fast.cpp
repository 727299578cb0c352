// meshes/paper_fast.toml against the exact solution of the paper case, and the mass-scheme keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using vmbeam::test::run_vmbeam;
using std::numbers::pi;

namespace {

// The paper's data (Sec. 5.3) and the closed forms of docs/validation.md Secs. 1-2, written
// out here from the paper, not read from the deck or the program.
struct PaperBar {
  double L = 100.0, EA = 30.0e6 * 7.53, m0 = 0.011, beta = 0.004 / 0.011;
  double F_f = 2000.0 * 36.4, F_a = 0.236 * 2000.0 * 36.4 * (1.0 - 18.2 / 36.4);
  double c = std::sqrt(EA / m0), w1 = pi * c / L, lambda = 2.0 * w1 / beta;
  double e_s = (F_a + F_f) * L / (2.0 * EA);  // the static elongation

  // t at which the first mode's phase lambda (1 - sqrt(1 - beta t)) reaches D (5.26).
  double t_of_phase(double D) const { return (1.0 - (1.0 - D / lambda) * (1.0 - D / lambda)) / beta; }
  // The k-th maximum as the midpoint of the crossings of e_s around it: F(D) = 0 at
  // D = (2k - 1) pi -+ pi/2.
  double maximum(int k) const { return 0.5 * (t_of_phase((2 * k - 1.5) * pi) + t_of_phase((2 * k - 0.5) * pi)); }
  // The exact elongation from rest: e_s - e_s (1 - beta t)^(1/4) F(D), F the triangle wave,
  // D with Hankel's first phase corrections; its neglected terms are O(1/lambda) = 4e-5 e_s.
  double elongation(double t) const {
    const double tau = std::sqrt(1.0 - beta * t);
    const double D = lambda * (1.0 - tau) - 1.0 / (8.0 * lambda) - 3.0 / (8.0 * lambda * tau);
    const double d = std::abs(std::fmod(D + pi, 2.0 * pi) - pi);
    return e_s - e_s * std::pow(1.0 - beta * t, 0.25) * (1.0 - 2.0 * d / pi);
  }
};

struct History {
  std::vector<double> t, e;
};

History read_history(const std::string& path) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) names.push_back(cell);
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t it = col("t"), ie = col("elongation");
  History h;
  if (it >= names.size() || ie >= names.size()) return h;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    h.t.push_back(row[it]);
    h.e.push_back(row[ie]);
  }
  return h;
}

// The maxima as the midpoints of the linearly interpolated up- and down-crossings of the
// static level, each pair counted after the signal has left a band of 0.25 e_s about it
// (the measure of docs/validation.md Sec. 1, as validation/report.py tracker_maxima).
std::vector<double> crossing_maxima(const History& h, double level) {
  const double band = 0.25 * std::abs(level);
  bool armed = false, above = false;
  std::vector<double> ups, maxima;
  for (std::size_t k = 1; k < h.t.size(); ++k) {
    if (!armed && std::abs(h.e[k] - level) > band) armed = true;
    const bool up = !above && h.e[k - 1] < level && level <= h.e[k];
    const bool down = above && h.e[k - 1] > level && level >= h.e[k];
    if (armed && (up || down)) {
      const double tc = h.t[k - 1] + (level - h.e[k - 1]) / (h.e[k] - h.e[k - 1]) * (h.t[k] - h.t[k - 1]);
      if (up) {
        ups.push_back(tc);
      } else if (!ups.empty()) {
        maxima.push_back(0.5 * (ups.back() + tc));
      }
      above = up;
      armed = false;
    }
  }
  return maxima;
}

}  // namespace

// The fast deck (20 elements, centroid bar mass, trapezoidal rule at Courant number 1 with the
// step following c(t)) against the exact solution: the 40th maximum within 0.01 % of the local
// period (measured +0.0004 %; meshes/paper.toml: -0.059 %), the elongation within 0.5 % of e_s
// over the whole run (measured 0.11 %, at the last step, which run shortens to land on t_end;
// 0.0074 % before it; meshes/paper.toml: 2.8 %), in 1,672 steps.
TEST(AccuracyPaperFast, FortiethMaximumWithinOneHundredthOfAPercent) {
  const std::string dir = "/tmp/vmbeam_accuracy_paper_fast";
  const auto r = run_vmbeam("run meshes/paper_fast.toml -o " + dir + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const History h = read_history(dir + "/history.csv");
  ASSERT_GT(h.t.size(), 1000u);
  const PaperBar b;
  const auto maxima = crossing_maxima(h, b.e_s);
  ASSERT_GE(maxima.size(), 40u);
  const double period = b.maximum(41) - b.maximum(40);
  const double phase40 = 100.0 * (maxima[39] - b.maximum(40)) / period;
  EXPECT_LT(std::abs(phase40), 0.01) << "phase error of the 40th maximum, % of a period";
  const double phase1 = 100.0 * (maxima[0] - b.maximum(1)) / (b.maximum(2) - b.maximum(1));
  EXPECT_LT(std::abs(phase1), 0.01);
  double worst = 0.0;
  for (std::size_t k = 0; k < h.t.size(); ++k) worst = std::max(worst, std::abs(h.e[k] - b.elongation(h.t[k])));
  EXPECT_LT(worst / b.e_s, 0.005) << "largest elongation error over the run, fraction of e_s";
}

// The mass-scheme key: an unknown name is exit 2 naming the key, the value and the four
// schemes; the centroid mass with the explicit method is exit 2 naming mesh.mass and its value.
TEST(AccuracyPaperFast, MassSchemeErrorsNameKeyAndValue) {
  const auto bad = run_vmbeam("check meshes/paper.toml --set mesh.mass=blend");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("mesh.mass = \"blend\""), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("consistent | lumped | blended | centroid"), std::string::npos) << bad.err;
  const auto cd = run_vmbeam("run meshes/paper_fast.toml -o /tmp/vmbeam_accuracy_cd --set solver.method=central-difference");
  EXPECT_EQ(cd.status, 2);
  EXPECT_NE(cd.err.find("mesh.mass = \"centroid\""), std::string::npos) << cd.err;
  EXPECT_NE(cd.err.find("unconditionally stable"), std::string::npos) << cd.err;
  for (const char* scheme : {"blended", "centroid"}) {
    const auto ok = run_vmbeam(std::string("check meshes/paper.toml --set mesh.mass=") + scheme);
    EXPECT_EQ(ok.status, 0) << scheme << ": " << ok.err;
  }
}

// `modes` and `check` on the fast deck: the frozen axial frequencies of the centroid bar are
// (2c/h) tan(k h / 2) (docs/accuracy.md (2.1)), to 1e-7 (the consistent share moves them by
// 1e-8 / (2 cos^2(kh/2)) at most; the modes' own accuracy is 1e-6 of the spectrum's scale).
TEST(AccuracyPaperFast, ModesOfTheCentroidBarFollowTheClosedForm) {
  const auto r = run_vmbeam("modes meshes/paper_fast.toml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const PaperBar b;
  const double h = b.L / 20.0;
  for (int i = 1; i <= 3; ++i) {
    const double closed = 2.0 * b.c / h * std::tan(i * pi / 40.0);
    EXPECT_NEAR(j["axial_rad_s"][i - 1].get<double>(), closed, 1e-7 * closed) << "mode " << i;
  }
  EXPECT_EQ(run_vmbeam("check meshes/paper_fast.toml").status, 0);
}
