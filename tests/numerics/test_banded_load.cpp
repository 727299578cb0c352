// The band factor's load in blocks of columns: the same factor as a whole load, and the
// exact comparison of the two triangles that it makes for a chain's pattern.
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
// hole_inside: the odd columns skip their first sub-diagonal (a gap inside the run).
SparseMatrix spd_band(int n, int kd, bool hole_end, bool hole_inside = false) {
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

BandedFactor::Kind kind_of(int kd) { return kd <= 1 ? BandedFactor::Kind::tridiagonal : BandedFactor::Kind::cholesky; }

// Loaded in uneven blocks of columns (three rounds of changed values, so that each load
// rewrites a band that holds a factor, fill included), the band factors to the very same
// solution as a whole factorize(), and both to the dense one, for half-bandwidths 0 to 5 and
// both kinds of holes (a gap inside a column fills: its place must be cleared before each
// refactorization); the triangles are compared for the chain patterns up to the kernels'
// width (LD <= 5) and not otherwise.
TEST(NumericsBandedLoad, BlocksGiveTheFactorOfAWholeLoad) {
  const int n = 61;
  for (int kd = 0; kd <= 5; ++kd) {
    for (int holes = 0; holes < 3; ++holes) {
      if (holes == 2 && kd < 2) continue;  // a gap needs two sub-diagonals
      SparseMatrix A = spd_band(n, kd, holes == 1, holes == 2);
      BandedFactor whole, blocks;
      whole.analyze(A, kind_of(kd));
      blocks.analyze(A, kind_of(kd));
      EXPECT_EQ(blocks.checks_mirrors(), holes != 2 && kd <= 4) << "kd " << kd << " holes " << holes;
      for (int round = 0; round < 3; ++round) {
        for (int p = 0; p < A.nonZeros(); ++p) A.valuePtr()[p] *= 1.0 + 0.01 * round;
        ASSERT_EQ(whole.factorize(A), 0);
        blocks.begin_load();
        const int cuts[] = {0, 1, 7, 30, 31, n};
        for (int c = 0; c + 1 < 6; ++c) EXPECT_TRUE(blocks.load(A.valuePtr(), cuts[c], cuts[c + 1]));
        ASSERT_EQ(blocks.factorize_loaded(A), 0);
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -2.0, 3.0);
        Eigen::VectorXd x(n), y(n);
        whole.solve(b, x);
        blocks.solve(b, y);
        EXPECT_EQ((x - y).cwiseAbs().maxCoeff(), 0.0) << "kd " << kd << " holes " << holes;
        const Eigen::VectorXd z = Eigen::MatrixXd(A).llt().solve(b);
        EXPECT_LT((x - z).norm() / z.norm(), 1e-14) << "kd " << kd << " holes " << holes;
        EXPECT_LT((y - z).norm() / z.norm(), 1e-14) << "kd " << kd << " holes " << holes;
      }
    }
  }
}

// One entry above the diagonal one unit in the last place away from its mirror: the load of
// the block holding it reports it, the other blocks do not (the comparison is exact).
TEST(NumericsBandedLoad, AMirrorOneUlpOffIsReportedByItsBlock) {
  const int n = 40;
  for (int kd : {1, 3}) {
    SparseMatrix A = spd_band(n, kd, kd == 3);
    A.coeffRef(20, 22 - (kd == 1 ? 1 : 0)) = std::nextafter(A.coeff(20, 22 - (kd == 1 ? 1 : 0)), 10.0);
    const int col = 22 - (kd == 1 ? 1 : 0);
    BandedFactor f;
    f.analyze(A, kind_of(kd));
    ASSERT_TRUE(f.checks_mirrors());
    f.begin_load();
    EXPECT_TRUE(f.load(A.valuePtr(), 0, col));
    EXPECT_FALSE(f.load(A.valuePtr(), col, col + 1)) << "kd " << kd;
    EXPECT_TRUE(f.load(A.valuePtr(), col + 1, n));
  }
}

}  // namespace
}  // namespace vmbeam::numerics
