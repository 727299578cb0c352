// Verification of the frozen-time frequencies of the paper's body at fine meshes, against
// independent exact values: the discrete bar in closed form and the continuous prestressed beam
// by power series (the Hermite discretization error is below 1e-11 from 1000 elements on).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "beam_reference.h"
#include "dynamics/frozen_modes.h"
#include "fem/modal_analysis.h"
#include "fem/structural_matrices.h"

using namespace vmbeam;
using namespace vmbeam::fem;

namespace {

// The paper's body and loads (Sec. 5.3; meshes/paper.toml): uniform, L = 100 in, E = 30e6 psi,
// A_C = 7.53 in^2, I = 92.79 in^4, m0 = 0.011 lb s^2/in^2; p = 2000 psi on A_F = 36.4 in^2,
// F_a = k_N p A_F (1 - A_T/A_F) with k_N = 0.236, A_T = 18.2 in^2.
constexpr double L = 100.0, E = 30.0e6, A = 7.53, I = 92.79, m0 = 0.011;
constexpr double p = 2000.0, A_F = 36.4;
constexpr double F_f = p * A_F, F_a = 0.236 * p * A_F * 0.5, T = F_f - F_a;

// A frequency within this relative distance of the exact one (ModalOptions::accuracy is 1e-6;
// measured: 5e-10 at 1e5 elements). A rigid translation's |w| below this many rad/s.
constexpr double tolerance = 1e-8;
constexpr double zero_frequency = 1e-3;

Body paper_body(int elements) {
  Section s;
  s.E = E;
  s.area = A;
  s.I = I;
  return Body(make_mesh({{L, elements, 1.0}}), {s}, {std::make_shared<UniformGrain>(m0, 0.004)}, {});
}

EndForces paper_ends() {
  EndForces e;
  e.p = p;
  e.forward = F_f;
  e.nozzle = F_a;
  return e;
}

// The continuous problem's frequencies sign(w^2) sqrt|w^2|: the quasi-static wall force of the
// uniform body is P = F_a + T (x + L/2) / L; the effective tension subtracts p A_F = F_f.
std::vector<double> reference(bool effective) {
  const long double a = F_a + 0.5 * T - (effective ? F_f : 0.0);
  const test_support::LinearlyPrestressedBeam beam{E * I, m0, a, T / L, L / 2};
  std::vector<double> w;
  // The translation's root lambda = 0 is left out.
  for (double lambda : test_support::beam_eigenvalues(beam, -200.013, 7000.0, 1440))
    if (std::abs(lambda) > 1.0) w.push_back(std::copysign(std::sqrt(std::abs(lambda)), lambda));
  return w;
}

ModalResult lateral_modes(int n, const dyn::PrestressModel* prestress) {
  const Body body = paper_body(n);
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 5);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  std::vector<double> P_q;
  if (prestress != nullptr) dyn::lateral_prestress(sm, 0.0, paper_ends(), *prestress, P_q);
  ModalOptions opt;
  opt.count = 3;
  return solve_modes(sm, M, 0.0, P_q, opt);
}

// |w - w_exact| / |w_exact| within the tolerance and, where the discretization error is
// negligible (n >= 1e4), within the mode's own error estimate.
void expect_frequency(const Mode& m, double exact, int n, const char* what) {
  const double err = std::abs(m.omega - exact) / std::abs(exact);
  EXPECT_LT(err, tolerance) << what << " at " << n << " elements: " << m.omega << " against " << exact;
  if (n >= 10000) {
    EXPECT_LE(err, 0.5 * m.eigenvalue_error / std::abs(m.eigenvalue)) << what << ": the estimate is exceeded";
  }
}

class PaperBodyModes : public ::testing::TestWithParam<int> {};

}  // namespace

// The reference itself: with P = 0 the series gives the free-free beam's cos(bL) cosh(bL) = 1
// roots (b L = 4.730040744862704, 7.853204624095838, 10.995607838001671) to 1e-13.
TEST(BeamReference, ReproducesTheFreeFreeBeamWithoutPrestress) {
  const test_support::LinearlyPrestressedBeam beam{E * I, m0, 0.0, 0.0, L / 2};
  const auto lambda = test_support::beam_eigenvalues(beam, 1.0, 7000.0, 1400);
  const double bl[3] = {4.730040744862704, 7.853204624095838, 10.995607838001671};
  ASSERT_EQ(lambda.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const double exact = bl[k] * bl[k] / (L * L) * std::sqrt(E * I / m0);
    EXPECT_NEAR(std::sqrt(lambda[k]), exact, 1e-13 * exact);
  }
}

// Axial: the exact discrete spectrum of the consistent-mass bar; the rigid translation a zero.
// (Before the square-root form: rigid w = 0.0023 rad/s at 1e3 elements, -2.0 at 1e5.)
TEST_P(PaperBodyModes, AxialAgreesWithTheExactDiscreteBar) {
  const int n = GetParam();
  const Body body = paper_body(n);
  StructuralMatrices sm(body, Field::axial, MassScheme::consistent, 5);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  ModalOptions opt;
  opt.count = 3;
  const ModalResult r = solve_modes(sm, M, 0.0, {}, opt);
  ASSERT_EQ(r.rigid.size(), 1u);
  EXPECT_LE(std::abs(r.rigid[0].omega), zero_frequency);
  ASSERT_EQ(r.flexible.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const double exact = std::sqrt(test_support::bar_eigenvalue(E * A, m0, L, n, k + 1));
    EXPECT_NEAR(r.flexible[k].omega, exact, 1e-9 * exact) << "mode " << k + 1 << " at " << n;
  }
}

// Lateral without prestress: the free-free beam; both rigid modes zeros.
// (Before: the first bending mode 1124.398 rad/s at 1e4 elements, 1125.4977 exact.)
TEST_P(PaperBodyModes, LateralUnstressedAgreesWithTheContinuousBeam) {
  const int n = GetParam();
  const ModalResult r = lateral_modes(n, nullptr);
  const double bl[3] = {4.730040744862704, 7.853204624095838, 10.995607838001671};
  ASSERT_EQ(r.rigid.size(), 2u);
  for (const Mode& m : r.rigid) EXPECT_LE(std::abs(m.omega), zero_frequency);
  ASSERT_EQ(r.flexible.size(), 3u);
  for (int k = 0; k < 3; ++k)
    expect_frequency(r.flexible[k], bl[k] * bl[k] / (L * L) * std::sqrt(E * I / m0), n, "bending");
}

// Lateral under the wall tension (the paper's model): the rotation pseudo-mode (66.507 rad/s)
// and the bending modes of the continuous prestressed beam; the translation a zero.
// (Before: 1133.597 and 66.551 at 1e3 elements, 1153.37 and 224.6 at 1e4.)
TEST_P(PaperBodyModes, LateralUnderWallTensionAgreesWithTheSeries) {
  const int n = GetParam();
  static const std::vector<double> w = reference(false);
  ASSERT_EQ(w.size(), 4u);
  const dyn::PrestressModel wall{p, A_F, false};
  const ModalResult r = lateral_modes(n, &wall);
  ASSERT_EQ(r.rigid.size(), 2u);
  EXPECT_LE(std::abs(r.rigid[0].omega), zero_frequency);
  expect_frequency(r.rigid[1], w[0], n, "rotation");
  ASSERT_EQ(r.flexible.size(), 3u);
  for (int k = 0; k < 3; ++k) expect_frequency(r.flexible[k], w[k + 1], n, "bending");
}

// Lateral under the effective tension P - p A_F <= 0: the rotation has w^2 < 0 (-59.31 rad/s)
// and K_G is negative semi-definite, so the solve runs through preconditioned CG.
TEST_P(PaperBodyModes, LateralUnderEffectiveTensionAgreesWithTheSeries) {
  const int n = GetParam();
  static const std::vector<double> w = reference(true);
  ASSERT_EQ(w.size(), 4u);
  const dyn::PrestressModel effective{p, A_F, true};
  const ModalResult r = lateral_modes(n, &effective);
  ASSERT_EQ(r.rigid.size(), 2u);
  expect_frequency(r.rigid[0], w[0], n, "rotation");
  EXPECT_LT(r.rigid[0].omega, 0.0);
  EXPECT_LE(std::abs(r.rigid[1].omega), zero_frequency);
  ASSERT_EQ(r.flexible.size(), 3u);
  for (int k = 0; k < 3; ++k) expect_frequency(r.flexible[k], w[k + 1], n, "bending");
}

INSTANTIATE_TEST_SUITE_P(Elements, PaperBodyModes, ::testing::Values(1000, 10000, 30000, 100000));

// frozen_modes, the path of `vmbeam modes`, gives the same on the paper deck at 1e4 elements.
TEST(FrozenModes, PaperDeckAtTenThousandElements) {
  const Body body = paper_body(10000);
  const auto modes = dyn::frozen_modes(body, MassScheme::consistent, 5, 0.0, paper_ends(), {p, A_F, false}, 3);
  static const std::vector<double> w = reference(false);
  EXPECT_NEAR(modes.lateral.flexible[0].omega, w[1], tolerance * w[1]);
  EXPECT_NEAR(modes.lateral.rigid[1].omega, w[0], tolerance * w[0]);
  EXPECT_NEAR(modes.axial.flexible[0].omega, std::sqrt(test_support::bar_eigenvalue(E * A, m0, L, 10000, 1)),
              tolerance * 4502.1);
  EXPECT_GT(modes.lateral.accuracy_estimate, 0.0);
  EXPECT_LT(modes.lateral.accuracy_estimate, 1e-12);
}
