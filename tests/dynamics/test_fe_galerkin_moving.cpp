// The FE transient against the Galerkin series where the grain's breakpoints move or the grain
// is the port's (docs/moving_mass.md Sec. 6): an end-burner's front crossing elements, a tapered
// grain burning out point by point between two burnout times inside the run, and the port
// grain of meshes/port_grain.toml; observed orders in mesh and in step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

constexpr double kL = 100.0, kEA = 30e6 * 7.53;

// A deck and the linear m(x, 0) = alpha + beta x it starts from (all three start so: the
// end-burner's front and the tapered grain's burnout point are at an end, the port is uniform).
struct Case {
  std::string deck;
  std::vector<std::string> overrides;
  double alpha, beta;
  double t_last;  // the comparison times are t_last k / 20, k = 1..20
};

// The end-burner at 5000 in/s: the front crosses 10 in (1 to 8 elements) in 2 ms.
Case end_burner() { return {"meshes/end_burner.toml", {"grain.front_speed=5000"}, 0.011, 0.0, 0.002}; }
// The tapered deck with its points burning out between 1 ms (aft) and 2 ms (forward): the
// burnout point sweeps the whole body inside the run, and the run ends on the bare case.
Case tapered_sweep() {
  return {"meshes/tapered.toml", {"grain.burnout_time_aft=0.001", "grain.burnout_time_fwd=0.002"}, 0.011, -8e-5, 0.0025};
}
// The port deck with 10 stations, the same for every mesh of 10 n elements (the stations are
// on element nodes), so that FE and series see one grain; m(x, 0) = m_c + rho pi (R^2 - r_p^2).
// The aft face burns, so it is a breakpoint moving from t = 0, and the run of 5 ms holds a row
// of the burn (every 4.1 ms: the radii's second derivatives and the equilibrium pressure's
// slope jump there), an event of the series. k_N = 0: the nozzle's area jumps from pi r_p^2 to
// pi R^2 as the face leaves the aft end, a step in F_a at t = 0+ whose wave fronts would set
// the orders (1 and below, measured), not the methods.
Case port() {
  return {"meshes/port_grain.toml", {"grain.stations=10", "grain.burn_ends=\"aft\"", "flow.nozzle_coefficient=0"},
          0.002 + 1.632e-4 * std::numbers::pi * (25.0 - 6.25), 0.0, 0.005};
}

app::Deck load(const Case& c, int elements) {
  std::vector<std::string> o = c.overrides;
  o.push_back("mesh.elements=" + std::to_string(elements));
  o.push_back("solver.t_end=" + std::to_string(c.t_last));
  return app::load_deck(c.deck, o);
}

// The quasi-static displacement at t = 0 with u_s(-L/2) = 0: EA u_s' = F_a + (T/M) int m, for
// m = alpha + beta x, integrated by hand.
double static_displacement(const Case& c, double x, const numerics::EndForces& e) {
  const double M = c.alpha * kL, xi = x + 0.5 * kL;
  const double I = c.alpha * xi * xi / 2.0 + c.beta * ((x * x * x + kL * kL * kL / 8.0) / 3.0 - (kL * kL / 4.0) * xi) / 2.0;
  return (e.nozzle * xi + e.thrust() / M * I) / kEA;
}

// The smooth start of the tapered comparison (test_fe_galerkin.cpp): the static field plus
// 5e-3 in of the first rod mode, at rest; compatible with the natural end conditions.
double initial_displacement(const Case& c, double x, const numerics::EndForces& e) {
  return static_displacement(c, x, e) + 5e-3 * std::cos(std::numbers::pi * (x + 0.5 * kL) / kL);
}

std::vector<double> times(const Case& c) {
  std::vector<double> t;
  for (int k = 1; k <= 20; ++k) t.push_back(c.t_last * k / 20.0);
  return t;
}

// The Galerkin elongation from the smooth start (q_i = int m_ref u0 phi_i, the expansion in the
// m_ref-orthonormal basis), the problem wired as `vmbeam series` wires it.
std::vector<double> galerkin_elongation(const Case& c, int modes, double rtol = 1e-12) {
  const app::Deck deck = load(c, 10);
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = modes;
  p.n_lateral = 0;
  p.rtol = rtol;
  const numerics::EndForces e0 = p.ends(0.0);
  const series::GalerkinSeries basis(p);
  const series::AxialModes& am = basis.axial_modes();
  series::GalerkinInitial ic;
  ic.q = Eigen::VectorXd::Zero(modes + 1);
  const numerics::GaussRule& r = numerics::gauss_legendre(8);
  for (int k = 0; k < 1000; ++k) {
    const double a = -0.5 * kL + kL * k / 1000.0, b = a + kL / 1000.0;
    for (int j = 0; j < r.size(); ++j) {
      const double x = 0.5 * (a + b) + 0.5 * (b - a) * r.points[j];
      const double w = 0.5 * (b - a) * r.weights[j] * am.m0() * initial_displacement(c, x, e0);
      ic.q[0] += w / std::sqrt(am.m0() * kL);
      for (int i = 1; i <= modes; ++i) ic.q[i] += w * am.phi(i, x);
    }
  }
  series::GalerkinSeries g(p, ic);
  std::vector<double> e;
  for (double t : times(c)) {
    g.advance_to(t);
    e.push_back(g.elongation());
  }
  return e;
}

// The FE elongation (linear bars, consistent mass, Newmark average acceleration), from the
// nodal values of the same start.
std::vector<double> fe_elongation(const Case& c, int elements, double dt) {
  const app::Deck deck = load(c, elements);
  const fem::Body body = app::build_body(deck);
  const dyn::RocketLoads loads(body, deck.flow.model);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  auto ia = dyn::make_integrator(dyn::Method::newmark, axial);
  const numerics::EndForces e0 = loads.at(0.0).ends;
  Eigen::VectorXd u0(axial.size());
  for (int i = 0; i < body.mesh().node_count(); ++i) u0[i] = initial_displacement(c, body.mesh().x[i], e0);
  ia->initialize(0.0, u0, Eigen::VectorXd::Zero(axial.size()));
  std::vector<double> e;
  double t = 0.0;
  for (double target : times(c)) {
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

std::vector<double> orders(const std::vector<double>& err) {
  std::vector<double> o;
  for (std::size_t k = 0; k + 1 < err.size(); ++k) o.push_back(std::log2(err[k] / err[k + 1]));
  return o;
}

}  // namespace

// An end-burner's front crossing elements (5000 in/s, 10 in in 2 ms), from the smooth start.
// The series converges in its mode count N like N^-2 here: m jumps at the front, so u'' does,
// and the cosine coefficients of such a field fall like i^-3, their tail like N^-2 (measured
// against 96 modes: 2.6e-6, 6.8e-7, 3.2e-7, 1.5e-7 in with 16, 32, 48, 64 modes). The
// reference, 64 modes at rtol 1e-10 (rtol 1e-12 changes it by 1e-10 in), is then within about
// 2.5e-7 in of the limit, 5 % of the smallest FE error below (5e-6 in at 80 elements) and 8 %
// of the smallest time error: the order bands leave room for it.
class FeAgainstGalerkinEndBurner : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { reference_ = new std::vector<double>(galerkin_elongation(end_burner(), 64, 1e-10)); }
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
  }
  static std::vector<double>* reference_;
};
std::vector<double>* FeAgainstGalerkinEndBurner::reference_ = nullptr;

// Galerkin against itself in the mode count: max_t |e_16 - e_32| / max_t |e_32 - e_64| = 2^p
// with p the order of the N^-2 tail (the jump of u''); asserted in [1.7, 2.5] (rtol 1e-10,
// which moves e by 1e-10 in, against differences of 1e-6 in).
TEST_F(FeAgainstGalerkinEndBurner, SeriesConvergesInModeCountWithOrderTwo) {
  const auto e16 = galerkin_elongation(end_burner(), 16, 1e-10), e32 = galerkin_elongation(end_burner(), 32, 1e-10);
  const std::vector<double>& e64 = *reference_;
  const double p = std::log2(max_difference(e16, e32) / max_difference(e32, e64));
  std::printf("mode-count order %.4f (%.3e, %.3e)\n", p, max_difference(e16, e32), max_difference(e32, e64));
  EXPECT_GT(p, 1.7);
  EXPECT_LT(p, 2.5);
}

// Mesh: 10, 20, 40, 80 elements at dt = 2.5e-7 s; max_t |e_FE - e_G| falls by 4 per halving:
// orders in [1.8, 2.2] (measured 1.99, 1.99, 2.01; 5.0e-6 in at 80 elements). The front inside
// an element is integrated exactly (docs/grains.md Sec. 3), so it keeps the consistent-mass
// bar's (k h)^2 / 24 frequency error the order of the whole solution.
TEST_F(FeAgainstGalerkinEndBurner, ObservedOrderInMesh) {
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) err.push_back(max_difference(fe_elongation(end_burner(), n, 2.5e-7), *reference_));
  EXPECT_LT(err.back(), 8e-6);
  for (double o : orders(err)) {
    std::printf("end-burner mesh order %.4f\n", o);
    EXPECT_GT(o, 1.8);
    EXPECT_LT(o, 2.2);
  }
}

// Step: dt = 2e-5, 1e-5, 5e-6 s on 1600 elements (spatial error about 1e-8 in by the mesh
// law; the smallest time error is 3.2e-6 in):
// Newmark's (w dt)^2 / 12 period error, orders in [1.8, 2.2].
TEST_F(FeAgainstGalerkinEndBurner, ObservedOrderInStep) {
  std::vector<double> err;
  for (double dt : {2e-5, 1e-5, 5e-6}) err.push_back(max_difference(fe_elongation(end_burner(), 1600, dt), *reference_));
  for (double o : orders(err)) {
    std::printf("end-burner step order %.4f\n", o);
    EXPECT_GT(o, 1.8);
    EXPECT_LT(o, 2.2);
  }
}

// The tapered grain burning out point by point from 1 ms (aft) to 2 ms (forward): m keeps a
// kink at the moving burnout point (the series' reference, 32 modes at rtol 1e-11, is within
// 2.3e-8 in of 96 modes, 0.3 % of the smallest FE error) and M(t) has kinks at the two events, where the series restarts.
// Orders in mesh within [1.8, 2.2] (measured 2.08, 1.93, 1.96; 8e-6 in at 80 elements).
TEST(FeAgainstGalerkinTaperedSweep, ObservedOrderInMesh) {
  const auto ref = galerkin_elongation(tapered_sweep(), 32, 1e-11);
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) err.push_back(max_difference(fe_elongation(tapered_sweep(), n, 2.5e-7), ref));
  EXPECT_LT(err.back(), 1.2e-5);
  for (double o : orders(err)) {
    std::printf("tapered mesh order %.4f\n", o);
    EXPECT_GT(o, 1.8);
    EXPECT_LT(o, 2.2);
  }
}

// The port grain (meshes/port_grain.toml, equilibrium pressure, 10 stations, the aft face
// burning): both methods take the grain's own m(x, t) and the pressure and flow areas of its
// burn; the series splits its panels at the face and stops at the burn's row. The reference,
// 32 modes at rtol 1e-11, is within 2.1e-9 in of 64 modes. Orders in mesh within [1.9, 2.1]
// (measured 1.98, 2.00, 2.00; 1.2e-5 in at 80 elements) and in step within [1.85, 2.15]
// (measured 1.96, 2.00, 2.02).
TEST(FeAgainstGalerkinPort, ObservedOrderInMeshAndStep) {
  const auto ref = galerkin_elongation(port(), 32, 1e-11);
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) err.push_back(max_difference(fe_elongation(port(), n, 2.5e-7), ref));
  EXPECT_LT(err.back(), 2e-5);
  for (double o : orders(err)) {
    std::printf("port mesh order %.4f\n", o);
    EXPECT_GT(o, 1.9);
    EXPECT_LT(o, 2.1);
  }
  // Step: 2e-5 to 2.5e-6 s on 1600 elements (spatial error about 3e-8 in by the mesh law, 3 %
  // of the smallest time error).
  err.clear();
  for (double dt : {2e-5, 1e-5, 5e-6, 2.5e-6}) err.push_back(max_difference(fe_elongation(port(), 1600, dt), ref));
  for (double o : orders(err)) {
    std::printf("port step order %.4f\n", o);
    EXPECT_GT(o, 1.85);
    EXPECT_LT(o, 2.15);
  }
}
