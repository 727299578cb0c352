// Verification of the element frequencies against exact solutions, with observed orders.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "fem/modal_analysis.h"
#include "fem/quasi_static_force.h"
#include "fem/structural_matrices.h"
#include "fem_test_support.h"

using namespace vmbeam::fem;
using std::numbers::pi;

namespace {

constexpr double L = 2.0, EA = 3.0, EI = 0.7, m = 1.5;

std::vector<double> free_free(Field field, int n, int count) {
  const Body body = test_support::uniform_body(L, n, EA, EI, m);
  StructuralMatrices sm(body, field, MassScheme::consistent, 4);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  ModalOptions opt;
  opt.count = count;
  const ModalResult r = solve_modes(sm, M, 0.0, {}, opt);
  std::vector<double> w;
  for (const Mode& mode : r.flexible) {
    EXPECT_LT(mode.residual, 1e-9);
    w.push_back(mode.omega);
  }
  return w;
}

double observed_order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

}  // namespace

// Free-free bar: w_n = n pi sqrt(EA/m) / L. Linear elements with consistent mass
// converge at order 2 (the frequency error is O(h^2)); checked over three halvings.
TEST(FreeFreeBar, FrequenciesConvergeAtOrderTwo) {
  const double c = std::sqrt(EA / m);
  std::vector<double> err_prev(3, 0.0);
  for (int n : {10, 20, 40, 80}) {
    const auto w = free_free(Field::axial, n, 3);
    ASSERT_EQ(w.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const double exact = (k + 1) * pi * c / L;
      const double err = (w[k] - exact) / exact;
      EXPECT_GT(err, 0.0);  // consistent mass is an upper bound
      if (n > 10) {
        EXPECT_NEAR(observed_order(err_prev[k], err), 2.0, 0.05) << "n=" << n;
      }
      err_prev[k] = err;
    }
  }
  // And 80 elements give the first frequency to 1e-4.
  const auto w = free_free(Field::axial, 80, 1);
  EXPECT_NEAR(w[0], pi * c / L, 1e-4 * pi * c / L);
}

// Free-free beam: b_n L from cos(bL) cosh(bL) = 1; Hermite cubics converge at order 4.
TEST(FreeFreeBeam, FrequenciesConvergeAtOrderFour) {
  const double bl[3] = {4.730040744862704, 7.853204624095838, 10.995607838001671};
  std::vector<double> err_prev(3, 0.0);
  for (int n : {8, 16, 32, 64}) {
    const auto w = free_free(Field::lateral, n, 3);
    for (int k = 0; k < 3; ++k) {
      const double exact = bl[k] * bl[k] / (L * L) * std::sqrt(EI / m);
      const double err = (w[k] - exact) / exact;
      EXPECT_GT(err, 0.0);
      if (n > 8) {
        EXPECT_NEAR(observed_order(err_prev[k], err), 4.0, 0.25) << "k=" << k << " n=" << n;
      }
      err_prev[k] = err;
    }
  }
  // 32 elements: within 2e-5 (the third mode's error is 1e-5 there).
  const auto w = free_free(Field::lateral, 32, 3);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(w[k], bl[k] * bl[k] / (L * L) * std::sqrt(EI / m), 2e-5 * w[k]);
}

// The frame field holds the axial and the lateral spectra side by side (uncoupled).
TEST(Frame, SpectrumIsUnionOfAxialAndLateral) {
  const auto wa = free_free(Field::axial, 12, 4);
  const auto wl = free_free(Field::lateral, 12, 4);
  const auto wf = free_free(Field::frame, 12, 8);
  std::vector<double> u(wa);
  u.insert(u.end(), wl.begin(), wl.end());
  std::sort(u.begin(), u.end());
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(wf[k], u[k], 1e-9 * u[k]);
}

// Pinned-pinned beam under constant tension P: w_n^2 = ((n pi/L)^4 EI + (n pi/L)^2 P) / m.
// Dense solve after removing the end deflections; observed order 4.
TEST(PinnedBeamUnderTension, GeometricStiffnessConvergesAtOrderFour) {
  const double P = 5.0;
  std::vector<double> err_prev(3, 0.0);
  for (int n : {4, 8, 16}) {
    const Body body = test_support::uniform_body(L, n, EA, EI, m);
    StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 4);
    SparseMatrix M = sm.assembler().zero_matrix(), KG = sm.assembler().zero_matrix();
    sm.fill_mass(0.0, M);
    std::vector<double> Pq(sm.quadrature_x().size(), P);
    sm.fill_geometric(Pq, KG);
    const Eigen::MatrixXd Kd(sm.stiffness() + KG), Md(M);
    std::vector<int> keep;
    for (int i = 0; i < sm.size(); ++i)
      if (i != 0 && i != sm.size() - 2) keep.push_back(i);  // y = 0 at both ends
    const int nk = static_cast<int>(keep.size());
    Eigen::MatrixXd Kr(nk, nk), Mr(nk, nk);
    for (int a = 0; a < nk; ++a)
      for (int b = 0; b < nk; ++b) {
        Kr(a, b) = Kd(keep[a], keep[b]);
        Mr(a, b) = Md(keep[a], keep[b]);
      }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
    for (int k = 0; k < 3; ++k) {
      const double kn = (k + 1) * pi / L;
      const double exact = std::sqrt((std::pow(kn, 4) * EI + kn * kn * P) / m);
      const double err = (std::sqrt(es.eigenvalues()(k)) - exact) / exact;
      if (n > 4) {
        EXPECT_NEAR(observed_order(err_prev[k], err), 4.0, 0.3) << "k=" << k << " n=" << n;
      }
      err_prev[k] = err;
    }
  }
}

// Under the axis-fixed tension field of a free-free body the rigid rotation gains
// w^2 = int P dx / int m x^2 dx (the strain energy of K_G for y = x is 1/2 int P).
// It must be reported as rigid, not as the first flexible mode.
TEST(Prestress, RigidRotationPseudoModeIsReportedAsRigid) {
  const Body body = test_support::uniform_body(L, 20, EA, 50.0, m);
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 4);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  std::vector<double> Pq(sm.quadrature_x().size());
  const EndForces ends{8.0, 2.0};
  quasi_static_axial_force(body, 0.0, ends, sm.quadrature_x(), Pq);
  ModalOptions opt;
  opt.count = 3;
  const ModalResult r = solve_modes(sm, M, 0.0, Pq, opt);
  ASSERT_EQ(r.rigid.size(), 2u);
  const double int_P = 0.5 * (ends.nozzle + ends.forward) * L;
  const double w_rot = std::sqrt(int_P / (m * L * L * L / 12.0));
  // Coupling to bending lowers it slightly: within 1 %.
  EXPECT_NEAR(r.rigid[1].omega, w_rot, 0.01 * w_rot);
  // The translation stays a zero mode (its w^2 is round-off: below 1e-9 w_rot^2).
  EXPECT_LT(std::abs(r.rigid[0].eigenvalue), 1e-9 * w_rot * w_rot);
  const double w1 = 4.730040744862704 * 4.730040744862704 / (L * L) * std::sqrt(50.0 / m);
  EXPECT_GT(r.flexible[0].omega, w1);  // tension stiffens the first bending mode
}

// The quasi-static force runs from F_a at the aft end to F_f at the forward end, linearly
// for a uniform body (1e-12).
TEST(Prestress, QuasiStaticForceOfUniformBody) {
  const Body body = test_support::uniform_body(L, 7, EA, EI, m);
  const EndForces ends{8.0, 2.0};
  std::vector<double> x = {-1.0, -0.3, 0.0, 0.55, 1.0}, P(5);
  quasi_static_axial_force(body, 0.0, ends, x, P);
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(P[k], ends.nozzle + ends.thrust() * (x[k] + L / 2) / L, 1e-12);
}
