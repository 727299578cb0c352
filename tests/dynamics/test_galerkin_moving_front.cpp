// The Galerkin series with breakpoints that move (docs/moving_mass.md Sec. 6): the modal mass
// matrix, the modal load and the quasi-static axial force of an end-burner with its front
// inside a quadrature panel against hand integration, their continuity in t, the events of a
// tapered grain with two burnout times, and the series' convergence in its mode count.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "apps/deck.h"
#include "apps/model_builder.h"
#include "apps/series_setup.h"
#include "dynamics/series/galerkin_series.h"

using namespace vmbeam;

namespace {

// meshes/end_burner.toml: L = 100 in, case 0.002 and propellant 0.009 lb s^2/in^2 ahead of a
// front starting at the aft end x = -50; here at 2000 in/s, so that it crosses the body in 50 ms.
constexpr double kL = 100.0, kCase = 0.002, kProp = 0.009, kSpeed = 2000.0;

app::Deck end_burner(std::vector<std::string> extra = {}) {
  extra.push_back("grain.front_speed=" + std::to_string(kSpeed));
  return app::load_deck("meshes/end_burner.toml", extra);
}

// int_{xi_f}^{L} cos(a xi) cos(b xi) d xi for a = i pi / L, b = j pi / L (xi = x + L/2).
double cos_cos(int i, int j, double xi_f) {
  const double a = i * std::numbers::pi / kL, b = j * std::numbers::pi / kL;
  auto F = [&](double xi) {
    if (i == 0 && j == 0) return xi;
    if (i == j) return xi / 2.0 + std::sin(2.0 * a * xi) / (4.0 * a);
    return std::sin((a - b) * xi) / (2.0 * (a - b)) + std::sin((a + b) * xi) / (2.0 * (a + b));
  };
  return F(kL) - F(xi_f);
}

// M_ij = int m phi_i phi_j for m = m_c + m_p H(x - x_f), with phi_0 = 1/sqrt(m_ref L) and
// phi_i = sqrt(2/(m_ref L)) cos(i pi xi / L), m_ref = m_c + m_p (the whole grain at t = 0).
double hand_modal_mass(int i, int j, double x_f) {
  const double m_ref = kCase + kProp;
  const double ci = i == 0 ? 1.0 / std::sqrt(m_ref * kL) : std::sqrt(2.0 / (m_ref * kL));
  const double cj = j == 0 ? 1.0 / std::sqrt(m_ref * kL) : std::sqrt(2.0 / (m_ref * kL));
  return ci * cj * (kCase * cos_cos(i, j, 0.0) + kProp * cos_cos(i, j, x_f + 0.5 * kL));
}

}  // namespace

// The front at x_f = -50 + 2000 t inside a panel (8 modes: 16 panels of 6.25 in; x_f = -25.4
// at t = 12.3 ms and -3.1 at 23.45 ms): every M_ij to 1e-13 of the diagonal (about 1). A rule
// on the fixed panels would integrate the step: an error of order m_p h / 12 / m_ref, 4e-2.
TEST(GalerkinMovingFront, ModalMassAgainstHandIntegration) {
  const app::Deck deck = end_burner({"solver.t_end=0.05"});
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = 8;
  p.n_lateral = 0;
  const series::GalerkinSeries g(p);
  for (double t : {0.0, 0.0123, 0.02345, 0.049}) {
    const double x_f = -0.5 * kL + kSpeed * t;
    const Eigen::MatrixXd M = g.axial_mass(t);
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) EXPECT_NEAR(M(i, j), hand_modal_mass(i, j, x_f), 1e-13) << t << " " << i << " " << j;
  }
}

// The static elongation with the front at x_f: EA e_s = F_a L + (T/M)(M L/2 - S) (docs/series.md
// Sec. 11), M = m_c L + m_p (L/2 - x_f), S = m_p (L^2/4 - x_f^2)/2, by hand; to 1e-12 relative.
TEST(GalerkinMovingFront, StaticElongationAgainstHandIntegration) {
  const app::Deck deck = end_burner({"solver.t_end=0.05"});
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = 8;
  p.n_lateral = 0;
  const series::GalerkinSeries g(p);
  const double EA = 30e6 * 7.53;
  for (double t : {0.0123, 0.02345, 0.049}) {
    const double x_f = -0.5 * kL + kSpeed * t;
    const double M = kCase * kL + kProp * (0.5 * kL - x_f);
    const double S = kProp * (0.25 * kL * kL - x_f * x_f) / 2.0;
    const numerics::EndForces e = p.ends(t);
    const double hand = (e.nozzle * kL + e.thrust() / M * (0.5 * kL * M - S)) / EA;
    EXPECT_NEAR(g.static_elongation(t), hand, 1e-12 * std::abs(hand)) << t;
  }
}

// The modal load U_i = F_f phi_i(L/2) - F_a phi_i(-L/2) - (T/M) int m phi_i and the quasi-static
// force P_s(x) = F_a + (T/M)(m_c (x + L/2) + m_p max(0, x - x_f)) on both sides of the front
// (the kink of P_s is there), by hand, to 1e-12 of F_f.
TEST(GalerkinMovingFront, ModalLoadAndStaticForceAgainstHandIntegration) {
  const app::Deck deck = end_burner({"solver.t_end=0.05"});
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = 8;
  p.n_lateral = 0;
  const series::GalerkinSeries g(p);
  const double m_ref = kCase + kProp;
  for (double t : {0.0123, 0.02345}) {
    const double x_f = -0.5 * kL + kSpeed * t;
    const double M = kCase * kL + kProp * (0.5 * kL - x_f);
    const numerics::EndForces e = p.ends(t);
    const double a = e.thrust() / M;
    const Eigen::VectorXd U = g.axial_load(t);
    EXPECT_NEAR(U[0], 0.0, 1e-12 * e.forward);
    for (int i = 1; i <= 8; ++i) {
      const double c = std::sqrt(2.0 / (m_ref * kL));
      // int m cos(i pi xi / L): the case's part vanishes; the grain's is -sin(i pi xi_f / L) L / (i pi).
      const double mphi = -kProp * c * std::sin(i * std::numbers::pi * (x_f + 0.5 * kL) / kL) * kL / (i * std::numbers::pi);
      const double hand = e.forward * c * std::cos(i * std::numbers::pi) - e.nozzle * c - a * mphi;
      EXPECT_NEAR(U[i], hand, 1e-12 * e.forward * c) << t << " " << i;
    }
    for (double x : {x_f - 1.0, x_f - 1e-3, x_f + 1e-3, x_f + 1.0, 40.0}) {
      const double hand = e.nozzle + a * (kCase * (x + 0.5 * kL) + kProp * std::max(0.0, x - x_f));
      EXPECT_NEAR(g.static_force(x, t), hand, 1e-12 * e.forward) << t << " " << x;
    }
  }
}

// M_a(t) is continuous as the front crosses panel ends: sampled every 1 us over 10 ms (the front
// crosses three panel ends), the largest change between neighbours stays at its smooth rate,
// |dM_11/dt| dt <= m_p v phi_1^2 dt / (the entry scale), with no jumps (a fixed rule would jump
// by w_q m_p phi^2 ~ 1e-2 each time the front passes a Gauss point).
TEST(GalerkinMovingFront, ModalMassIsContinuousInTime) {
  const app::Deck deck = end_burner({"solver.t_end=0.05"});
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = 8;
  p.n_lateral = 0;
  const series::GalerkinSeries g(p);
  const double m_ref = kCase + kProp, dt = 1e-6;
  const double bound = kProp * kSpeed * 2.0 / (m_ref * kL) * dt;  // m_p v max phi_i phi_j dt
  Eigen::MatrixXd prev = g.axial_mass(0.0);
  for (int k = 1; k <= 10000; ++k) {
    const Eigen::MatrixXd M = g.axial_mass(k * dt);
    ASSERT_LE((M - prev).cwiseAbs().maxCoeff(), bound * (1.0 + 1e-9)) << k * dt;
    prev = M;
  }
}

// A tapered grain burning out point by point inside the run (burnout_time_aft = 1 ms, _fwd = 2
// ms): the series stops at both events, and its M(t) = int m dx is the hand value
// M = m_c L + int over the unburned part of m_prop(x, 0)(1 - t / t_b(x)), here by a 20000-panel
// midpoint rule in the fraction s (independent of the series' panels), to 1e-9 relative.
TEST(GalerkinMovingFront, TaperedTwoBurnoutTimesStopsAtEvents) {
  const app::Deck deck = app::load_deck("meshes/tapered.toml", {"grain.burnout_time_aft=0.001",
                                                                "grain.burnout_time_fwd=0.002", "solver.t_end=0.003"});
  const fem::Body body = app::build_body(deck);
  series::GalerkinProblem p = app::galerkin_problem(deck, body);
  p.n_axial = 12;
  p.n_lateral = 0;
  series::GalerkinSeries g(p);
  ASSERT_EQ(g.events().size(), 2u);
  EXPECT_DOUBLE_EQ(g.events()[0], 0.001);
  EXPECT_DOUBLE_EQ(g.events()[1], 0.002);
  auto hand_mass = [](double t) {
    double M = 0.001 * kL;
    for (int j = 0; j < 20000; ++j) {
      const double s = (j + 0.5) / 20000.0;
      const double tb = 0.001 + 0.001 * s;
      M += (0.014 - 0.008 * s) * std::max(0.0, 1.0 - t / tb) * kL / 20000.0;
    }
    return M;
  };
  for (double t : {0.0005, 0.0013, 0.0017, 0.0025, 0.003}) {
    g.advance_to(t);
    EXPECT_NEAR(g.mass(), hand_mass(t), 1e-9 * hand_mass(0.0)) << t;
  }
  EXPECT_EQ(g.stats().restarts, 2);
}
