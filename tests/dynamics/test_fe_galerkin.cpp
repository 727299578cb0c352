// The FE transient against the Galerkin series on meshes/tapered.toml: observed orders in mesh
// and in step (docs/series.md Sec. 11), and the rigid motion of the mean axes.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "apps/deck.h"
#include "apps/model_builder.h"
#include "apps/series_setup.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/rocket_transient.h"
#include "dynamics/series/galerkin_series.h"
#include "numerics/gauss_legendre.h"

using namespace vmbeam;

namespace {

// The tapered deck (meshes/tapered.toml): the paper's case section (L = 100 in, EA = 30e6 x
// 7.53 lb) with case mass 0.001 and a grain from 0.014 aft to 0.006 forward (lb s^2/in^2), so
// m(x, 0) = 0.011 - 8e-5 x; its points burn out between 2.5 s (aft) and 3 s (forward), the
// paper's end forces (p = 2000 psi, A_F = 36.4 in^2, A_T = 18.2 in^2, k_N = 0.236).
constexpr double kL = 100.0, kAlpha = 0.011, kBeta = -8e-5, kEA = 30e6 * 7.53;
const std::string kDeck = "meshes/tapered.toml";

app::Deck tapered(int elements) { return app::load_deck(kDeck, {"mesh.elements=" + std::to_string(elements)}); }

// The quasi-static displacement at t = 0 with u_s(-L/2) = 0: EA u_s' = F_a + (T/M) int m, for
// m = alpha + beta x, integrated by hand.
double static_displacement(double x, const numerics::EndForces& e) {
  const double M = kAlpha * kL, xi = x + 0.5 * kL;
  const double I = kAlpha * xi * xi / 2.0 + kBeta * ((x * x * x + kL * kL * kL / 8.0) / 3.0 - (kL * kL / 4.0) * xi) / 2.0;
  return (e.nozzle * xi + e.thrust() / M * I) / kEA;
}

// A smooth start: the static field plus 5e-3 in of the first rod mode, at rest. The data are
// compatible with the natural end conditions (EA u' = F at the ends), so the solution has no
// stress-wave fronts, and both methods converge at their asymptotic rates.
double initial_displacement(double x, const numerics::EndForces& e) {
  return static_displacement(x, e) + 5e-3 * std::cos(std::numbers::pi * (x + 0.5 * kL) / kL);
}

// Elongation compared at 30 times, every 0.1 ms to 3 ms (two first-mode periods).
std::vector<double> times() {
  std::vector<double> t;
  for (int k = 1; k <= 30; ++k) t.push_back(1e-4 * k);
  return t;
}

// The Galerkin elongation from the smooth start, the problem wired by app::galerkin_problem
// as `vmbeam series` wires it: q_i = int m_ref u0 phi_i, the expansion of u0 in the
// m_ref-orthonormal basis (the modes are complete, the rigid translation included).
std::vector<double> galerkin_elongation(int modes) {
  const app::Deck deck = tapered(10);
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = modes;
  p.n_lateral = 0;
  p.rtol = 1e-12;
  p.t_end = 0.003;
  const numerics::EndForces e0 = p.ends(0.0);
  const series::GalerkinSeries basis(p);
  const series::AxialModes& am = basis.axial_modes();
  series::GalerkinInitial ic;
  ic.q = Eigen::VectorXd::Zero(modes + 1);
  const numerics::GaussRule& r = numerics::gauss_legendre(8);
  for (int k = 0; k < 2000; ++k) {
    const double a = -0.5 * kL + kL * k / 2000.0, b = a + kL / 2000.0;
    for (int j = 0; j < r.size(); ++j) {
      const double x = 0.5 * (a + b) + 0.5 * (b - a) * r.points[j];
      const double w = 0.5 * (b - a) * r.weights[j] * am.m0() * initial_displacement(x, e0);
      ic.q[0] += w / std::sqrt(am.m0() * kL);
      for (int i = 1; i <= modes; ++i) ic.q[i] += w * am.phi(i, x);
    }
  }
  series::GalerkinSeries g(p, ic);
  std::vector<double> e;
  for (double t : times()) {
    g.advance_to(t);
    e.push_back(g.elongation());
  }
  return e;
}

// The FE elongation (linear bars, consistent mass, Newmark average acceleration) on the deck's
// body and loads, from the nodal values of the same start.
std::vector<double> fe_elongation(int elements, double dt) {
  const app::Deck deck = tapered(elements);
  const fem::Body body = app::build_body(deck);
  const dyn::RocketLoads loads(body, deck.flow.model);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  auto ia = dyn::make_integrator(dyn::Method::newmark, axial);
  const numerics::EndForces e0 = loads.at(0.0).ends;
  Eigen::VectorXd u0(axial.size());
  for (int i = 0; i < body.mesh().node_count(); ++i) u0[i] = initial_displacement(body.mesh().x[i], e0);
  ia->initialize(0.0, u0, Eigen::VectorXd::Zero(axial.size()));
  std::vector<double> e;
  double t = 0.0;
  for (double target : times()) {
    while (t < target - 1e-12) ia->step(t, std::min(dt, target - t));
    e.push_back(ia->u()[elements] - ia->u()[0]);
  }
  return e;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

// The reference: 64 modes at rtol 1e-12. Its own error, judged by 48 modes (4.1e-9 in from it;
// 24, 32 and 40 modes give 8.7e-8, 2.2e-8 and 1.1e-8), is below 1e-8 in, under 1 % of the
// smallest FE error measured below (1.3e-6 in).
class FeAgainstGalerkin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new std::vector<double>(galerkin_elongation(64));
    const double d48 = max_difference(galerkin_elongation(48), *reference_);
    ASSERT_LT(d48, 1e-8);
  }
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
  }
  static std::vector<double>* reference_;
};
std::vector<double>* FeAgainstGalerkin::reference_ = nullptr;

// Mesh: n = 10, 20, 40, 80 elements with dt = 2.5e-7 s (the time error, (w dt)^2 / 12 of the
// phase, is then below 1e-3 of the spatial one). The error max_t |e_FE - e_G| falls by 4 per
// halving: observed orders within [1.9, 2.1] (measured 1.93, 1.97, 2.01). The consistent-mass linear bar's frequencies are
// high by (k h)^2 / 24 + O((k h)^4) (from its dispersion relation (w h / c)^2 =
// 12 (1 - cos k h) / (2 + cos k h)), so the phase error and the elongation error are O(h^2);
// the band leaves room for the O(h^4) term at n = 10 (about 1 %) and the reference's error.
TEST_F(FeAgainstGalerkin, ObservedOrderInMesh) {
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) err.push_back(max_difference(fe_elongation(n, 2.5e-7), *reference_));
  EXPECT_LT(err.back(), 1e-5);  // 80 elements: 8.2e-6 in of a 1.8e-2 in static elongation
  for (std::size_t k = 0; k + 1 < err.size(); ++k) {
    const double order = std::log2(err[k] / err[k + 1]);
    EXPECT_GT(order, 1.9) << k;
    EXPECT_LT(order, 2.1) << k;
  }
}

// Step: dt = 2e-5, 1e-5, 5e-6, 2.5e-6 s on 800 elements (whose spatial error, about 8e-8 in
// from the h^2 law of the mesh test, is 6.5 % of the smallest time error, 1.3e-6 in). Newmark's average-acceleration rule lengthens the
// period by (w dt)^2 / 12 (Newmark 1959; Hughes 2000, Sec. 9.1), so the error is O(dt^2):
// observed orders within [1.9, 2.15] (measured 1.97, 2.05, 2.06), the upper margin for the
// spatial error at the finest step.
TEST_F(FeAgainstGalerkin, ObservedOrderInStep) {
  std::vector<double> err;
  for (double dt : {2e-5, 1e-5, 5e-6, 2.5e-6}) err.push_back(max_difference(fe_elongation(800, dt), *reference_));
  for (std::size_t k = 0; k + 1 < err.size(); ++k) {
    const double order = std::log2(err[k] / err[k + 1]);
    EXPECT_GT(order, 1.9) << k;
    EXPECT_LT(order, 2.15) << k;
  }
}

// From rest, the rigid motion of the mean axes: the FE transient's X and Xdot (docs/moving_mass.md)
// agree with the Galerkin series' within 1e-8 in and 1e-5 in/s over 10 ms, while both differ
// from the rigid solution of (5.8) alone, X_frame = int_0^t (t - s) T / M(s) ds, by the
// mean-axis drift c(t), 2.6e-6 in at the end (the deck burns 0.4 % of its mass in 10 ms): the drift is physics both methods carry
// (docs/moving_mass.md Sec. 3), not a discretization error.
TEST(FeAgainstGalerkinRigid, MeanAxesMoveAlikeInBothMethods) {
  const app::Deck deck = tapered(100);
  const fem::Body body = app::build_body(deck);
  const dyn::RocketLoads loads(body, deck.flow.model);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {}, false);
  dyn::TransientOptions opt;
  opt.step.dt = 1e-6;
  opt.t_end = 0.01;
  opt.output_every = 1000;
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = 20;
  p.n_lateral = 0;
  p.gravity_axial = 0.0;
  p.rtol = 1e-10;
  p.t_end = 0.01;
  series::GalerkinSeries g(p);
  const double T = p.ends(0.0).thrust();
  double last_drift = 0.0;
  dyn::run_transient(axial, lateral, Eigen::VectorXd::Zero(lateral.size()), opt, [&](const dyn::TransientView& v) {
    g.advance_to(v.t);
    EXPECT_NEAR(v.rigid->X, g.X(), 1e-8) << v.t;
    EXPECT_NEAR(v.rigid->Xdot, g.Xdot(), 1e-5) << v.t;
    EXPECT_NEAR(v.rigid->Xddot, g.Xddot(), 1e-9 * std::abs(g.Xddot())) << v.t;
    // M(s) of the deck's grain by the midpoint rule in the fraction sigma = (x + L/2) / L.
    auto M_of = [](double s_k) {
      double M = 0.001 * kL;
      for (int j = 0; j < 1000; ++j) {
        const double sigma = (j + 0.5) / 1000.0;
        M += (0.014 - 0.008 * sigma) * std::max(1.0 - s_k / (2.5 + 0.5 * sigma), 0.0) * kL / 1000.0;
      }
      return M;
    };
    double X_frame = 0.0;
    const int K = 2000;
    for (int k = 0; k < K; ++k) {
      const double s_k = v.t * (k + 0.5) / K;
      X_frame += (v.t - s_k) * T / M_of(s_k) * v.t / K;
    }
    last_drift = g.X() - X_frame;
  });
  EXPECT_GT(last_drift, 1e-6);
}
