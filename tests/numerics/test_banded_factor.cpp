// The band factorizations: this file's small-bandwidth kernels against LAPACK's routines and
// a dense factorization, and failed pivots reported with their index.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "numerics/banded_factor.h"
#include "numerics/klu_factor.h"

namespace vmbeam::numerics {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// A symmetric positive definite band, half-bandwidth kd, with a pattern that leaves some band
// places empty (as the beam's theta rows do): A = B B^T + n I restricted to the band. holes:
// the odd columns stop one row short of the band (every column still one run of rows);
// gaps: the odd columns skip their first sub-diagonal (a gap inside the column, where
// L D L^T fills).
SparseMatrix spd_band(int n, int kd, bool holes, bool gaps = false) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j) {
    t.emplace_back(j, j, 2.0 * kd + 2.0 + std::cos(j));
    for (int i = j + 1; i <= std::min(n - 1, j + kd); ++i) {
      if (holes && (j % 2 == 1) && i - j == kd) continue;
      if (gaps && (j % 2 == 1) && i - j == 1) continue;
      const double v = std::sin(0.3 + i + 2.0 * j);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, v);
    }
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// For half-bandwidths 0 to 5 (the kernels' 0 to 4 and LAPACK beyond), both kernels and the
// dense LL^T give the same solution to 1e-14 relative, over three refactorizations of
// changed values (the band keeps no stale fill).
TEST(NumericsBandedFactor, KernelsAgreeWithLapackAndDense) {
  for (int kd = 0; kd <= 5; ++kd) {
    for (bool holes : {false, true}) {
      SparseMatrix A = spd_band(57, kd, holes);
      BandedFactor mine, lapack;
      const auto kind = kd <= 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky;
      mine.analyze(A, kind);
      lapack.analyze(A, kind, BandedFactor::Kernel::lapack);
      EXPECT_EQ(mine.uses_lapack(), kd > 4);
      EXPECT_TRUE(lapack.uses_lapack());
      for (int round = 0; round < 3; ++round) {
        for (int p = 0; p < A.nonZeros(); ++p) A.valuePtr()[p] *= 1.0 + 0.01 * round;
        ASSERT_EQ(mine.factorize(A), 0);
        ASSERT_EQ(lapack.factorize(A), 0);
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(57, -2.0, 3.0);
        Eigen::VectorXd x(57), y(57);
        mine.solve(b, x);
        lapack.solve(b, y);
        const Eigen::VectorXd z = Eigen::MatrixXd(A).llt().solve(b);
        EXPECT_LT((x - z).norm() / z.norm(), 1e-14) << "kd " << kd;
        EXPECT_LT((y - z).norm() / z.norm(), 1e-14) << "kd " << kd;
      }
    }
  }
}

// Every size from 1 to 90 rows, so that the kernels' twisted order (above a few dozen rows)
// meets the natural one at its threshold and splits with equal and unequal halves: the
// solution against the dense L L^T to 1e-14 relative, for half-bandwidths 1 to 4.
TEST(NumericsBandedFactor, TwistedOrderAgreesWithDenseAtEverySize) {
  for (int kd = 1; kd <= 4; ++kd) {
    for (int n = 1; n <= 90; ++n) {
      const SparseMatrix A = spd_band(n, kd, kd == 3);
      BandedFactor f;
      f.analyze(A, kd == 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky);
      ASSERT_FALSE(f.uses_lapack());
      ASSERT_EQ(f.factorize(A), 0) << "kd " << kd << " n " << n;
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
      Eigen::VectorXd x(n);
      f.solve(b, x);
      const Eigen::VectorXd z = Eigen::MatrixXd(A).llt().solve(b);
      EXPECT_LT((x - z).norm() / z.norm(), 1e-14) << "kd " << kd << " n " << n;
    }
  }
}

// An indefinite band: the first non-positive pivot is reported (1-based), by both kernels.
TEST(NumericsBandedFactor, IndefiniteBandReportsItsPivot) {
  for (int kd : {1, 3, 6}) {
    SparseMatrix A = spd_band(30, kd, false);
    A.coeffRef(17, 17) = -50.0;  // the leading minors up to 17 stay positive definite
    A.coeffRef(25, 25) = -50.0;  // a second one in the half that a twisted order takes first
    for (auto kernel : {BandedFactor::Kernel::automatic, BandedFactor::Kernel::lapack}) {
      BandedFactor f;
      f.analyze(A, kd == 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky, kernel);
      EXPECT_EQ(f.factorize(A), 18) << "kd " << kd;
      Eigen::VectorXd x(30);
      EXPECT_THROW(f.solve(Eigen::VectorXd::Ones(30), x), std::logic_error);
    }
  }
}

// An exactly zero pivot where the twisted order starts its bottom chain (the last row): the
// reciprocal is infinite there, and the natural-order retry must not read what that chain
// left in the band's empty places (0 * inf) but report LAPACK's pivot, the last one.
TEST(NumericsBandedFactor, ZeroPivotInTheBottomChainReportsLapacksPivot) {
  for (int kd : {1, 3}) {
    SparseMatrix A = spd_band(30, kd, true);
    A.coeffRef(29, 29) = 0.0;
    BandedFactor f, lapack;
    const auto kind = kd == 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky;
    f.analyze(A, kind);
    lapack.analyze(A, kind, BandedFactor::Kernel::lapack);
    EXPECT_EQ(lapack.factorize(A), 30) << "kd " << kd;
    EXPECT_EQ(f.factorize(A), 30) << "kd " << kd;
  }
}

// A general band through dgbtrf and KLU against Eigen's dense LU.
TEST(NumericsBandedFactor, GeneralBandLuAndKlu) {
  const int n = 40;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - 3); i <= std::min(n - 1, j + 2); ++i)
      D(i, j) = i == j ? 0.5 : std::cos(1.0 + 2.0 * i - j);  // pivoting needed
  const SparseMatrix A = D.sparseView();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  const Eigen::VectorXd z = D.partialPivLu().solve(b);
  BandedFactor lu;
  lu.analyze(A, BandedFactor::Kind::lu);
  EXPECT_EQ(lu.band().lower, 2);
  EXPECT_EQ(lu.band().upper, 3);
  ASSERT_EQ(lu.factorize(A), 0);
  Eigen::VectorXd x(n);
  lu.solve(b, x);
  EXPECT_LT((x - z).norm() / z.norm(), 1e-12);
  KluFactor klu;
  klu.analyze(A);
  ASSERT_EQ(klu.factorize(A), 0);
  ASSERT_EQ(klu.factorize(A), 0);  // the refactorization with the first pivot sequence
  EXPECT_EQ(klu.pivoting_factorizations(), 1);
  klu.solve(b, x);
  EXPECT_LT((x - z).norm() / z.norm(), 1e-12);
}

// Three rounds of changed values on one analysed pattern, each factored into the band that
// holds the last factor: the solution against the dense L L^T to 1e-14 relative, for
// half-bandwidths 0 to 5, both kernels and the three kinds of pattern (the first two loaded
// column by column, the gaps entry by entry). With a gap inside a
// column the second round read the first factor's fill as an entry of A (0.1 to 0.2 %
// error) until such a band was cleared before each refill.
TEST(NumericsBandedFactor, ARefilledBandFactorsTheNewValues) {
  const int n = 61;
  for (int kd = 0; kd <= 5; ++kd) {
    for (int holes = 0; holes < 3; ++holes) {
      if (holes == 2 && kd < 2) continue;  // a gap needs two sub-diagonals
      for (auto kernel : {BandedFactor::Kernel::automatic, BandedFactor::Kernel::lapack}) {
        SparseMatrix A = spd_band(n, kd, holes == 1, holes == 2);
        BandedFactor f;
        f.analyze(A, kd <= 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky, kernel);
        // Columns that are runs from the diagonal down are loaded as blocks; a gap is not a run.
        EXPECT_EQ(f.loads_by_columns(), holes != 2) << "kd " << kd << " holes " << holes;
        for (int round = 0; round < 3; ++round) {
          for (int p = 0; p < A.nonZeros(); ++p) A.valuePtr()[p] *= 1.0 + 0.01 * round;
          ASSERT_EQ(f.factorize(A), 0);
          const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -2.0, 3.0);
          Eigen::VectorXd x(n);
          f.solve(b, x);
          const Eigen::VectorXd z = Eigen::MatrixXd(A).llt().solve(b);
          EXPECT_LT((x - z).norm() / z.norm(), 1e-14) << "kd " << kd << " holes " << holes << " round " << round;
        }
      }
    }
  }
}

}  // namespace
}  // namespace vmbeam::numerics
