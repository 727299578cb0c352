// The blended and centroid bar masses: dispersion against the exact frequencies, and the mass rate.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "fem/structural_matrices.h"
#include "fem_test_support.h"

using namespace vmbeam::fem;
using std::numbers::pi;

namespace {

constexpr double L = 2.0, EA = 3.0, m = 1.5;
const double c = std::sqrt(EA / m);

// All axial frequencies of the free-free uniform bar with n elements (the rigid mode first),
// from the assembled matrices. The centroid mass is nearly singular, so the dense solver is
// given the pencil M phi = mu (K + sigma M) phi, whose B = K + sigma M is well conditioned:
// w^2 = 1/mu - sigma, accurate to round-off relative to w^2 + sigma.
std::vector<double> bar_frequencies(MassScheme scheme, int n) {
  const Body body = test_support::uniform_body(L, n, EA, 1.0, m);
  StructuralMatrices sm(body, Field::axial, scheme, 4);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  const double sigma = (c / L) * (c / L);
  const Eigen::MatrixXd Md(M), B = Eigen::MatrixXd(sm.stiffness()) + sigma * Md;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Md, B, Eigen::EigenvaluesOnly);
  std::vector<double> w;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    w.push_back(std::sqrt(std::max(0.0, 1.0 / es.eigenvalues()[i] - sigma)));
  std::sort(w.begin(), w.end());
  return w;
}

// The trapezoidal rule's frequency for a semi-discrete one: tan(W dt / 2) = w dt / 2
// (Hughes 2000, Sec. 9.3).
double trapezoidal(double w, double dt) { return 2.0 / dt * std::atan(0.5 * w * dt); }

}  // namespace

// (M_c + M_l)/2: w_h^2 = (c/h)^2 2(1 - cos kh) / (1 - (1 - cos kh)/6), whose relative error is
// -(kh)^4 / 480 + O(kh^6) (docs/accuracy.md Sec. 1). Observed over three halvings for the
// first three modes: order 4 within 0.1, the leading coefficient within 3 %, and every
// frequency on the closed form to 1e-10.
TEST(BlendedBarMass, DispersionIsFourthOrderAgainstExactFrequencies) {
  std::vector<double> prev(3, 0.0);
  for (int n : {10, 20, 40, 80}) {
    const double h = L / n;
    const auto w = bar_frequencies(MassScheme::blended, n);
    ASSERT_EQ(static_cast<int>(w.size()), n + 1);
    EXPECT_LT(w[0], 1e-6 * c / h);  // the rigid translation
    for (int i = 1; i <= n; ++i) {
      const double x = 1.0 - std::cos(i * pi / n);
      const double closed = c / h * std::sqrt(2.0 * x / (1.0 - x / 6.0));
      EXPECT_NEAR(w[i], closed, 1e-10 * closed) << "n=" << n << " mode " << i;
    }
    for (int i = 1; i <= 3; ++i) {
      const double exact = i * pi * c / L, kh = i * pi / n;
      const double err = (w[i] - exact) / exact;
      EXPECT_LT(err, 0.0);
      if (n >= 40) {
        EXPECT_NEAR(err / std::pow(kh, 4), -1.0 / 480.0, 0.03 / 480.0) << "n=" << n;
      }
      if (n > 10) {
        EXPECT_NEAR(std::log2(prev[i - 1] / err), 4.0, 0.1) << "n=" << n << " mode " << i;
      }
      prev[i - 1] = err;
    }
  }
}

// Centroid: the semi-discrete bar has w_h = (2c/h) tan(kh/2) (second order, +(kh)^2/12), and the
// trapezoidal rule at Courant number c dt/h = 1 maps it to exactly k c, for every mode: the
// fully discrete dispersion error vanishes (docs/accuracy.md Sec. 2). The consistent share
// 1e-8 perturbs w_h by about 1e-8 / (2 cos^2(kh/2)), which is what the tolerances allow.
// At Courant number 1/2 the error is second order again, with the coefficient 1/12 - 1/48.
TEST(CentroidBarMass, TrapezoidalAtCourantOneGivesTheExactFrequencies) {
  std::vector<double> prev_semi(2, 0.0), prev_half(2, 0.0);
  for (int n : {10, 20, 40, 80}) {
    const double h = L / n;
    const auto w = bar_frequencies(MassScheme::centroid, n);
    ASSERT_EQ(static_cast<int>(w.size()), n + 1);
    for (int i = 1; i < n; ++i) {  // mode n is the sawtooth, held by the 1e-8 share alone
      const double kh = i * pi / n, exact = i * pi * c / L;
      const double tol = 1e-8 / (std::cos(kh / 2) * std::cos(kh / 2)) + 1e-11;
      EXPECT_NEAR(w[i] / (2.0 * c / h * std::tan(kh / 2)), 1.0, tol) << "n=" << n << " mode " << i;
      EXPECT_NEAR(trapezoidal(w[i], h / c) / exact, 1.0, tol) << "n=" << n << " mode " << i;
    }
    for (int i = 1; i <= 2; ++i) {
      const double exact = i * pi * c / L, kh = i * pi / n;
      const double semi = (w[i] - exact) / exact;
      const double half = (trapezoidal(w[i], 0.5 * h / c) - exact) / exact;
      if (n >= 40) {  // the next terms are (kh)^2/10 and less of these coefficients
        EXPECT_NEAR(semi / (kh * kh), 1.0 / 12.0, 0.01 / 12.0);
        EXPECT_NEAR(half / (kh * kh), 1.0 / 12.0 - 1.0 / 48.0, 0.01 / 16.0);
      }
      if (n > 10) {
        EXPECT_NEAR(std::log2(prev_semi[i - 1] / semi), 2.0, 0.05);
        EXPECT_NEAR(std::log2(prev_half[i - 1] / half), 2.0, 0.05);
      }
      prev_semi[i - 1] = semi;
      prev_half[i - 1] = half;
    }
  }
}

namespace {

// A burning grain that is not uniform in x and whose shape changes in time:
// m(x, t) = 1.5 + x - 0.3 t (2 + x)^2 / 4 on x in [-1, 1] (positive up to t = 2.2).
class GradedBurn final : public Grain {
 public:
  double mass(double x, double t) const override { return 1.5 + x - 0.3 * t * (2.0 + x) * (2.0 + x) / 4.0; }
  double rate(double x, double) const override { return -0.3 * (2.0 + x) * (2.0 + x) / 4.0; }
  double burnout_time() const override { return 1.0 / 0.3; }
};

}  // namespace

// Both schemes keep the element row sums, so M 1 is the consistent one (the nodal loads of a
// rigid acceleration) and 1' M 1 the body's mass; the centroid's element mass is rank one up
// to its consistent share; dM/dt matches a central difference of M(t) to 1e-7 on a grain
// whose mass is not uniform in an element nor separable in x and t (the product rule of scheme_bar_mass_rate).
TEST(MassSchemes, RowSumsRankAndRateOnANonUniformBurn) {
  Section s;
  s.E = 1.0;
  s.area = EA;
  s.I = 1.0;
  const Body body(make_mesh({{L, 8, 1.0}}), {s}, {std::make_shared<GradedBurn>()}, {});
  StructuralMatrices ref(body, Field::axial, MassScheme::consistent, 4);
  SparseMatrix Mc = ref.assembler().zero_matrix();
  ref.fill_mass(0.7, Mc);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(Mc.rows());
  for (MassScheme scheme : {MassScheme::blended, MassScheme::centroid}) {
    StructuralMatrices sm(body, Field::axial, scheme, 4);
    SparseMatrix M = sm.assembler().zero_matrix(), Mp = M, Mm = M, Md = M;
    sm.fill_mass(0.7, M);
    EXPECT_LT((M * ones - Mc * ones).norm(), 1e-13 * (Mc * ones).norm());
    const double dt = 1e-5;
    sm.fill_mass(0.7 + dt, Mp);
    sm.fill_mass(0.7 - dt, Mm);
    sm.fill_mass_rate(0.7, Md);
    const Eigen::MatrixXd fd = (Eigen::MatrixXd(Mp) - Eigen::MatrixXd(Mm)) / (2.0 * dt);
    EXPECT_LT((Eigen::MatrixXd(Md) - fd).norm(), 1e-7 * fd.norm());
    if (scheme == MassScheme::centroid) {
      // One graded element's mass, m from 0.5 to 0.75 across it: rank one up to the share.
      Mat2 e;
      e << 0.5 / 3 + 0.75 / 6, 0.5 / 6 + 0.75 / 6, 0.5 / 6 + 0.75 / 6, 0.5 / 6 + 0.75 / 3;
      e *= 0.25;
      const Mat2 r = scheme_bar_mass(MassScheme::centroid, e);
      EXPECT_NEAR(r.rowwise().sum()(0), e.rowwise().sum()(0), 1e-15);
      EXPECT_GT(r.determinant(), 0.0);
      EXPECT_LT(r.determinant(), 1e-7 * r.trace() * r.trace());
    }
  }
}
