// The band factor's refill: a band that holds a factor, fill included, refilled with new
// values factors them, for patterns whose columns are runs of rows and for one with gaps.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "numerics/banded_factor.h"

namespace vmbeam::numerics {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// A symmetric positive definite band of half-bandwidth kd. hole_end: the odd columns stop one
// row short of the band (the beam's theta rows: every column still one run of rows);
// hole_inside: the odd columns skip their first sub-diagonal (a gap inside the column, where
// L D L^T fills).
SparseMatrix spd_band(int n, int kd, bool hole_end, bool hole_inside) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j) {
    t.emplace_back(j, j, 2.0 * kd + 2.0 + std::cos(j));
    for (int i = j + 1; i <= std::min(n - 1, j + kd); ++i) {
      if (hole_end && (j % 2 == 1) && i - j == kd) continue;
      if (hole_inside && (j % 2 == 1) && i - j == 1) continue;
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

// Three rounds of changed values on one analysed pattern, each factored into the band that
// holds the last factor: the solution against the dense L L^T to 1e-14 relative, for
// half-bandwidths 0 to 5, both kernels, and the three kinds of pattern. With a gap inside a
// column the second round read the first factor's fill as an entry of A (0.1 to 0.2 %
// error) until such a band was cleared before each refill.
TEST(NumericsBandedRefill, ARefilledBandFactorsTheNewValues) {
  const int n = 61;
  for (int kd = 0; kd <= 5; ++kd) {
    for (int holes = 0; holes < 3; ++holes) {
      if (holes == 2 && kd < 2) continue;  // a gap needs two sub-diagonals
      for (auto kernel : {BandedFactor::Kernel::automatic, BandedFactor::Kernel::lapack}) {
        SparseMatrix A = spd_band(n, kd, holes == 1, holes == 2);
        BandedFactor f;
        f.analyze(A, kd <= 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky, kernel);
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
