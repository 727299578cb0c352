// The value-array products of the integrators: the row form for symmetric matrices against the
// column form and a dense product.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn {
namespace {

// A band of half-bandwidth kd with some places left out (as the beam's theta rows), symmetric
// values if `symmetric`, and one column with a gap between its rows (not contiguous).
SparseMatrix band(int n, int kd, bool symmetric) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j) {
    t.emplace_back(j, j, 3.0 + std::cos(j));
    for (int i = j + 1; i <= std::min(n - 1, j + kd); ++i) {
      if (j % 2 == 1 && i - j == kd) continue;
      const double v = std::sin(0.7 * i + j);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, symmetric ? v : v + 0.25);
    }
  }
  t.emplace_back(n - 1, 0, 0.5);  // a far entry: column 0 is not contiguous
  t.emplace_back(0, n - 1, symmetric ? 0.5 : -0.5);
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// Symmetric A and B: the row form equals the column form and the dense product to 1e-15 of
// the terms' size (the sums are only ordered differently).
TEST(IntegratorsPatternOps, SymmetricRowFormAgreesWithColumnForm) {
  const int n = 40;
  const SparseMatrix A = band(n, 3, true);
  SparseMatrix B = A;
  for (int p = 0; p < B.nonZeros(); ++p) B.valuePtr()[p] = std::exp(0.01 * p) * A.valuePtr()[p];
  B = SparseMatrix(0.5 * (B + SparseMatrix(B.transpose())));
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(n, 3.0, -0.5).array().sin();
  const Eigen::VectorXd y0 = Eigen::VectorXd::Constant(n, 0.3);
  Eigen::VectorXd rows = y0, cols = y0, rows2 = y0, cols2 = y0;
  subtract_symmetric_product(A, x, rows);
  subtract_product(A, x, cols);
  subtract_symmetric_products(A, x, B, z, rows2);
  subtract_products(A, x, B, z, cols2);
  const Eigen::VectorXd dense = y0 - Eigen::MatrixXd(A) * x;
  const Eigen::VectorXd dense2 = dense - Eigen::MatrixXd(B) * z;
  const double scale = (Eigen::MatrixXd(A).cwiseAbs() * x.cwiseAbs()).maxCoeff() +
                       (Eigen::MatrixXd(B).cwiseAbs() * z.cwiseAbs()).maxCoeff();
  EXPECT_LT((rows - cols).cwiseAbs().maxCoeff(), 1e-15 * scale);
  EXPECT_LT((rows - dense).cwiseAbs().maxCoeff(), 1e-15 * scale);
  EXPECT_LT((rows2 - cols2).cwiseAbs().maxCoeff(), 1e-15 * scale);
  EXPECT_LT((rows2 - dense2).cwiseAbs().maxCoeff(), 1e-15 * scale);
}

// The residual f - A x by rows from recorded column runs: on a band whose columns are runs of
// rows, the same doubles as f less the row form that reads every row index; with a far entry (column 0 not a run)
// or a gap inside a column, the runs are not recorded and the product falls back to the row
// form, still right.
TEST(IntegratorsPatternOps, ResidualFromColumnRunsIsTheRowForm) {
  const int n = 40;
  const SparseMatrix with_far = band(n, 3, true);
  SparseMatrix runs = with_far;
  runs.prune([](Eigen::Index i, Eigen::Index j, double) { return std::abs(i - j) <= 3; });
  runs.makeCompressed();
  SparseMatrix gap = runs;  // a stored place inside column 5's run removed
  gap.prune([](Eigen::Index i, Eigen::Index j, double) { return !((i == 6 && j == 5) || (i == 5 && j == 6)); });
  gap.makeCompressed();
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin();
  const Eigen::VectorXd y0 = Eigen::VectorXd::Constant(n, 0.3);
  struct Case {
    const SparseMatrix* A;
    bool contiguous;
  };
  for (const Case& c : {Case{&runs, true}, Case{&with_far, false}, Case{&gap, false}}) {
    const ContiguousColumns columns(*c.A);
    EXPECT_EQ(columns.contiguous(), c.contiguous);
    Eigen::VectorXd planned(n), rows = y0;
    symmetric_residual(columns, y0, *c.A, x, planned);
    subtract_symmetric_product(*c.A, x, rows);
    for (int i = 0; i < n; ++i) ASSERT_EQ(planned[i], rows[i]) << i;
    const Eigen::VectorXd dense = y0 - Eigen::MatrixXd(*c.A) * x;
    const double scale = (Eigen::MatrixXd(*c.A).cwiseAbs() * x.cwiseAbs()).maxCoeff();
    EXPECT_LT((planned - dense).cwiseAbs().maxCoeff(), 1e-15 * scale);
  }
}

// A non-symmetric A: the row form is A^T x, as documented (which is why only a system that
// declares itself symmetric may use it).
TEST(IntegratorsPatternOps, RowFormOfANonSymmetricMatrixIsTheTransposeProduct) {
  const int n = 25;
  const SparseMatrix A = band(n, 2, false);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 0.5, 1.5);
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(n);
  subtract_symmetric_product(A, x, rows);
  const Eigen::VectorXd transpose = -Eigen::MatrixXd(A).transpose() * x;
  const Eigen::VectorXd product = -Eigen::MatrixXd(A) * x;
  EXPECT_LT((rows - transpose).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_GT((rows - product).cwiseAbs().maxCoeff(), 0.1);
}

// x' A x by columns against the dense product, for a symmetric and a non-symmetric A (the
// identity x' A' x = x' A x holds for any A): 1e-15 of sum |x_i a_ij x_j|.
TEST(IntegratorsPatternOps, QuadraticFormAgreesWithDense) {
  for (bool symmetric : {true, false}) {
    const int n = 33;
    const SparseMatrix A = band(n, 3, symmetric);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -2.0, 1.0).array().cos();
    const Eigen::MatrixXd D(A);
    const double exact = x.dot(D * x);
    const double scale = x.cwiseAbs().dot(D.cwiseAbs() * x.cwiseAbs());
    EXPECT_NEAR(quadratic_form(A, x), exact, 1e-15 * scale) << symmetric;
  }
}

}  // namespace
}  // namespace vmbeam::dyn
