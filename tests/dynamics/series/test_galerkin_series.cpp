// The Galerkin series of a non-uniform body (docs/series.md Sec. 11): its integrator, its modal
// matrices, its mean axes and end forces, and the uniform body's closed form as a special case.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dynamics/series/dormand_prince.h"
#include "dynamics/series/galerkin_series.h"
#include "dynamics/series/quasi_static.h"
#include "dynamics/series/series_solution.h"
#include "numerics/gauss_legendre.h"
#include "series_test_deck.h"

namespace vmbeam::series {
namespace {

// A tapered body on the paper's case section: m = c + (a + b x)(1 - t/t_b), from 0.017 aft to
// 0.011 forward (lb s^2/in^2), burning out in 0.05 s; paper end forces (Sec. 5.3).
constexpr double kCase = 0.002, kA = 0.012, kB = -6e-5, kTb = 0.05;

double taper_mass(double x, double t) { return kCase + (kA + kB * x) * (1.0 - t / kTb); }

GalerkinProblem taper_problem(int n_axial, int n_lateral = 0) {
  const SeriesProblem d = test::paper_deck();
  GalerkinProblem p;
  p.L = d.L;
  p.EA = d.EA;
  p.EI = d.EI;
  p.mass = taper_mass;
  numerics::EndForces e;
  e.forward = d.F_f;
  e.nozzle = d.F_a;
  p.ends = [e](double) { return e; };
  p.n_axial = n_axial;
  p.n_lateral = n_lateral;
  p.t_end = 0.02;
  return p;
}

// Composite Gauss integral of f over [-L/2, L/2], 400 panels of 8 points: an independent rule.
template <class F>
double reference_integral(F&& f, double L) {
  const numerics::GaussRule& r = numerics::gauss_legendre(8);
  double s = 0.0;
  for (int p = 0; p < 400; ++p) {
    const double a = -0.5 * L + L * p / 400.0, b = a + L / 400.0;
    for (int k = 0; k < r.size(); ++k) s += 0.5 * (b - a) * r.weights[k] * f(0.5 * (a + b) + 0.5 * (b - a) * r.points[k]);
  }
  return s;
}

}  // namespace

// Tolerance proportionality of the adaptive Dormand-Prince pair on y'' = -w^2 y over ten
// periods: the global error stays below 100 rtol of the amplitude, and dividing rtol by 100
// divides it by 20 to 500 (a fifth-order pair with local error control gives global errors
// roughly proportional to the tolerance: Hairer et al. 1993, Sec. II.4; the band allows the
// step-size controller's discrete choices).
TEST(SeriesGalerkin, DormandPrinceErrorFollowsTheTolerance) {
  const double w = 2.0 * std::numbers::pi * 10.0;
  auto error_at = [&](double rtol) {
    AdaptiveOptions opt;
    opt.rtol = rtol;
    opt.scale = Eigen::Vector2d(1.0, w);
    DormandPrince dp([w](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
      dy[0] = y[1];
      dy[1] = -w * w * y[0];
    }, 0.0, Eigen::Vector2d(1.0, 0.0), opt);
    dp.advance_to(1.0);
    EXPECT_DOUBLE_EQ(dp.time(), 1.0);
    return std::abs(dp.state()[0] - std::cos(w * 1.0));
  };
  const double e6 = error_at(1e-6), e8 = error_at(1e-8), e10 = error_at(1e-10);
  EXPECT_LT(e6, 100 * 1e-6);
  EXPECT_LT(e8, 100 * 1e-8);
  EXPECT_LT(e10, 100 * 1e-10);
  EXPECT_GT(e6 / e8, 20.0);
  EXPECT_LT(e6 / e8, 500.0);
  EXPECT_GT(e8 / e10, 20.0);
  EXPECT_LT(e8 / e10, 500.0);
}

// For the paper's uniform body the modal mass matrix is (1 - beta t) I, so the Galerkin
// equations uncouple into the paper's (5.17) and (5.31): with the elastic lateral basis the
// Galerkin series reproduces the closed form (Bessel axial, Frobenius lateral) within 1e-8 of
// the static elongation and of the lateral amplitude over 5 ms (3.6 axial periods), the
// integration's tolerance being 1e-12.
TEST(SeriesGalerkin, UniformBodyReproducesTheClosedForm) {
  const SeriesProblem d = test::paper_deck(20, 2);
  const double amp = 0.01;
  const FreeFreeBeamModes beam(d.L, d.EI, d.m0, 2);
  InitialFields f;
  f.y0 = [&](double x) { return amp * beam.psi(1, x) * std::sqrt(d.m0 * d.L) / 2.0; };
  const SeriesSolution closed(d, f, 0.006);

  GalerkinProblem p;
  p.L = d.L;
  p.EA = d.EA;
  p.EI = d.EI;
  const double m0 = d.m0, beta = d.beta;
  p.mass = [m0, beta](double, double t) { return m0 * (1.0 - beta * t); };
  numerics::EndForces e;
  e.forward = d.F_f;
  e.nozzle = d.F_a;
  p.ends = [e](double) { return e; };
  p.n_axial = 20;
  p.n_lateral = 2;
  p.lateral_rigid_modes = false;
  p.rtol = 1e-12;
  p.t_end = 0.006;
  GalerkinInitial ic;
  // eta_1 = int m0 y0 psi_1 = amp sqrt(m0 L) / 2 (psi_1 is m0-normalized).
  ic.eta = Eigen::Vector2d(amp * std::sqrt(d.m0 * d.L) / 2.0, 0.0);
  GalerkinSeries g(p, ic);
  const double e_s = quasi_static_elongation(d);
  const double y_amp = amp;  // psi_1(L/2) sqrt(m0 L)/2 = 1
  for (double t : {0.0005, 0.001, 0.0023, 0.004, 0.005}) {
    g.advance_to(t);
    const SeriesSnapshot s = closed.at(t);
    EXPECT_NEAR(g.elongation(), s.elongation(), 1e-8 * e_s) << t;
    for (double x : {-50.0, -21.0, 0.0, 33.0, 50.0}) {
      EXPECT_NEAR(g.u(x), s.u(x), 1e-8 * e_s) << t << " " << x;
      EXPECT_NEAR(g.P(x), s.P(x), 1e-8 * d.F_f) << t << " " << x;
      EXPECT_NEAR(g.y(x), s.y(x), 1e-8 * y_amp) << t << " " << x;
    }
  }
}

// M_ij(t) = int m(x, t) phi_i phi_j dx of the taper (rigid translation first) against an
// independent composite rule, to 1e-12 of the largest entry; it is full (the taper couples
// modes of both parities), symmetric, and M_00 L m_ref = M(t).
TEST(SeriesGalerkin, ModalMassMatrixOfATaper) {
  GalerkinSeries g(taper_problem(8, 3));
  const AxialModes& am = g.axial_modes();
  const double m_ref = am.m0();
  EXPECT_NEAR(m_ref, kCase + kA, 1e-15);
  for (double t : {0.0, 0.02}) {
    const Eigen::MatrixXd M = g.axial_mass(t);
    ASSERT_EQ(M.rows(), 9);
    const double c0 = 1.0 / std::sqrt(m_ref * am.L());
    auto phi = [&](int i, double x) { return i == 0 ? c0 : am.phi(i, x); };
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j <= 8; ++j) {
        const double ref = reference_integral([&](double x) { return taper_mass(x, t) * phi(i, x) * phi(j, x); }, am.L());
        EXPECT_NEAR(M(i, j), ref, 1e-12 * M(0, 0)) << i << " " << j;
      }
    }
    EXPECT_GT(std::abs(M(1, 2)), 1e-3 * M(0, 0));  // the taper couples phi_1 and phi_2
    const Eigen::MatrixXd My = g.lateral_mass(t);
    ASSERT_EQ(My.rows(), 5);
    EXPECT_NEAR(M(0, 0) * m_ref * am.L(), reference_integral([&](double x) { return taper_mass(x, t); }, am.L()), 1e-12);
    EXPECT_GT(std::abs(My(0, 1)), 1e-3 * My(0, 0));  // translation and rotation couple: S != 0
  }
}

// The output fields are elastic: int m u dx = 0 (1e-10 of M times the static elongation) and
// int m y = int m x y = 0 (1e-10 of M, M L, times the amplitude), by an independent rule on
// the evaluated fields; P is F_a and F_f at the ends to 1e-10 of F_f with any number of modes
// (the quasi-static part carries the end forces, phi_i' = 0 at the ends).
TEST(SeriesGalerkin, FieldsAreElasticAndCarryTheEndForces) {
  for (int n : {4, 16}) {
    GalerkinProblem p = taper_problem(n, 3);
    GalerkinSeries modes(p);
    GalerkinInitial ic;
    ic.eta = modes.lateral_mode_shape(1, 0.01);
    GalerkinSeries g(p, ic);
    g.advance_to(0.0013);
    const double t = g.time();
    const double M = reference_integral([&](double x) { return taper_mass(x, t); }, p.L);
    const double e_s = g.static_elongation(t);
    EXPECT_NEAR(reference_integral([&](double x) { return taper_mass(x, t) * g.u(x); }, p.L), 0.0, 1e-10 * M * e_s);
    EXPECT_NEAR(reference_integral([&](double x) { return taper_mass(x, t) * g.y(x); }, p.L), 0.0, 1e-10 * M * 0.01);
    EXPECT_NEAR(reference_integral([&](double x) { return taper_mass(x, t) * x * g.y(x); }, p.L), 0.0,
                1e-10 * M * p.L * 0.01);
    const numerics::EndForces e = p.ends(t);
    EXPECT_NEAR(g.P(-0.5 * p.L), e.nozzle, 1e-10 * e.forward) << n;
    EXPECT_NEAR(g.P(0.5 * p.L), e.forward, 1e-10 * e.forward) << n;
    EXPECT_NEAR(g.mass(), M, 1e-12 * M);
    EXPECT_NEAR(g.elongation(), g.u(0.5 * p.L) - g.u(-0.5 * p.L), 1e-12 * e_s);
  }
}

// The lateral mode shape of the initial condition is an eigenvector of (K_EI, M_y(0)): its
// Rayleigh quotient is its eigenvalue, it is M_y-orthogonal to the rigid modes, and its
// largest deflection is the amplitude with y(+L/2) > 0.
TEST(SeriesGalerkin, LateralModeShapeOfTheTaper) {
  GalerkinSeries g(taper_problem(4, 4));
  const Eigen::VectorXd v = g.lateral_mode_shape(2, 0.02);
  const Eigen::MatrixXd My = g.lateral_mass(0.0);
  const Eigen::VectorXd Mv = My * v;
  EXPECT_NEAR(Mv[0], 0.0, 1e-12 * Mv.norm());
  EXPECT_NEAR(Mv[1], 0.0, 1e-12 * Mv.norm());
  double peak = 0.0;
  const double c0 = 1.0 / std::sqrt(g.axial_modes().m0() * 100.0);
  const double cr = std::sqrt(12.0 / (g.axial_modes().m0() * 1e6));
  auto y = [&](double x) {
    double s = v[0] * c0 + v[1] * cr * x;
    for (int j = 1; j <= 4; ++j) s += v[1 + j] * g.lateral_modes().psi(j, x);
    return s;
  };
  for (int i = 0; i <= 4000; ++i) peak = std::max(peak, std::abs(y(-50.0 + 100.0 * i / 4000.0)));
  EXPECT_NEAR(peak, 0.02, 1e-6);
  EXPECT_GT(y(50.0), 0.0);
}

}  // namespace vmbeam::series
