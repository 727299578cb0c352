// The effective solver's blocked pass on a pattern of many blocks: S with the residual in one
// pass, a change in the last block only, and a refused matrix that has overwritten the factor.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "dynamics/integrators/effective_solver.h"
#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn::test {
namespace {

// A lateral chain's pattern (2 unknowns a node, half-bandwidth 3, the theta columns one row
// short), n = 2 * 1500 unknowns: about 19,000 entries, several of the solver's blocks. K is
// stiff and indefinite-free; M diagonal-dominant; both exactly symmetric.
struct Chain {
  int n = 3000;
  SparseMatrix M, C, K;
  Chain() {
    std::vector<Eigen::Triplet<double>> m, k, c;
    for (int j = 0; j < n; ++j) {
      m.emplace_back(j, j, 4.0 + std::cos(j));
      k.emplace_back(j, j, 40.0 + std::sin(j));
      c.emplace_back(j, j, 0.0);
      for (int i = j + 1; i <= std::min(n - 1, j + 3); ++i) {
        if ((j % 2 == 1) && i - j == 3) continue;
        const double vm = 0.3 * std::sin(0.1 + i + 2.0 * j), vk = std::cos(0.7 + 3.0 * i - j);
        m.emplace_back(i, j, vm);
        m.emplace_back(j, i, vm);
        k.emplace_back(i, j, vk);
        k.emplace_back(j, i, vk);
        c.emplace_back(i, j, 0.0);
        c.emplace_back(j, i, 0.0);
      }
    }
    auto build = [&](SparseMatrix& A, std::vector<Eigen::Triplet<double>>& t) {
      A.resize(n, n);
      A.setFromTriplets(t.begin(), t.end());
      A.makeCompressed();
    };
    build(M, m);
    build(K, k);
    build(C, c);
    for (int p = 0; p < C.nonZeros(); ++p) C.valuePtr()[p] = 0.01 * K.valuePtr()[p];
  }
  Eigen::VectorXd vec(double phase) const {
    return Eigen::VectorXd::LinSpaced(n, phase, phase + 5.0).array().sin();
  }
};

Eigen::VectorXd solve_fresh(const SparseMatrix& M, double c_c, const SparseMatrix& C, double c_k,
                            const SparseMatrix& K, const Eigen::VectorXd& b) {
  EffectiveSolver s;
  s.analyze(M);
  s.set_matrix(1.0, M, c_c, C, c_k, K);
  Eigen::VectorXd x(b.size());
  s.solve(b, x);
  return x;
}

// y -= C v + K u formed in the solver's pass gives the doubles of the separate product, and
// the solve the doubles of set_matrix + solve; with and without the C v term.
TEST(IntegratorsBlockedFormation, ResidualInThePassEqualsTheSeparateProduct) {
  const Chain ch;
  ASSERT_GT(ch.M.nonZeros(), 3 * 4096);
  const Eigen::VectorXd u = ch.vec(0.2), v = ch.vec(1.1), f = ch.vec(-0.4);
  for (bool damped : {false, true}) {
    Eigen::VectorXd y_ref = f;
    if (damped) subtract_symmetric_products(ch.C, v, ch.K, u, y_ref);
    else subtract_symmetric_product(ch.K, u, y_ref);
    EffectiveSolver fused, plain;
    fused.analyze(ch.M);
    plain.analyze(ch.M);
    EXPECT_EQ(fused.backend(), SolverBackend::banded_cholesky);
    const double c_c = damped ? 0.5 : 0.0;
    Eigen::VectorXd y = f;
    fused.set_matrix_and_residual(1.0, ch.M, c_c, ch.C, 0.25, ch.K, damped ? &v : nullptr, u, y);
    EXPECT_EQ((y - y_ref).cwiseAbs().maxCoeff(), 0.0) << "damped " << damped;
    plain.set_matrix(1.0, ch.M, c_c, ch.C, 0.25, ch.K);
    Eigen::VectorXd x(ch.n), x_ref(ch.n);
    fused.solve(y, x);
    plain.solve(y_ref, x_ref);
    EXPECT_EQ((x - x_ref).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::MatrixXd S = Eigen::MatrixXd(ch.M) + c_c * Eigen::MatrixXd(ch.C) + 0.25 * Eigen::MatrixXd(ch.K);
    EXPECT_LT((S * x - y).norm() / y.norm(), 1e-13);
  }
}

// A matrix equal to the factored one in every block but the last: the blocks before are
// loaded after the fact, and the solve is that of a fresh factorization (same doubles).
TEST(IntegratorsBlockedFormation, AChangeInTheLastBlockOnlyRefactorsCorrectly) {
  Chain ch;
  EffectiveSolver s;
  s.analyze(ch.M);
  const Eigen::VectorXd b = ch.vec(0.9);
  Eigen::VectorXd x(ch.n);
  s.set_matrix(1.0, ch.M, 0.0, ch.C, 0.25, ch.K);
  s.solve(b, x);
  const long factors = s.stats().factorizations;
  ch.K.coeffRef(ch.n - 1, ch.n - 1) *= 1.5;
  s.set_matrix(1.0, ch.M, 0.0, ch.C, 0.25, ch.K);
  s.solve(b, x);
  EXPECT_EQ(s.stats().factorizations, factors + 1);
  const Eigen::VectorXd x_fresh = solve_fresh(ch.M, 0.0, ch.C, 0.25, ch.K, b);
  EXPECT_EQ((x - x_fresh).cwiseAbs().maxCoeff(), 0.0);
}

// A non-symmetric K is refused after its blocks went into the factor's storage: the old
// matrix set again solves as before (not with the overwritten band).
TEST(IntegratorsBlockedFormation, ARefusedMatrixLeavesNoStaleFactor) {
  Chain ch;
  EffectiveSolver s;
  s.analyze(ch.M);
  const Eigen::VectorXd b = ch.vec(-1.3);
  Eigen::VectorXd x(ch.n);
  s.set_matrix(1.0, ch.M, 0.0, ch.C, 0.25, ch.K);
  s.solve(b, x);
  const Eigen::VectorXd x_first = x;
  SparseMatrix bad = ch.K;
  for (int p = 0; p < bad.nonZeros(); ++p) bad.valuePtr()[p] *= 2.0;
  bad.coeffRef(ch.n / 2, ch.n / 2 + 1) *= 1.0 + 1e-6;
  EXPECT_THROW(s.set_matrix(1.0, ch.M, 0.0, ch.C, 0.25, bad), NonSymmetricMatrixError);
  s.set_matrix(1.0, ch.M, 0.0, ch.C, 0.25, ch.K);
  s.solve(b, x);
  EXPECT_EQ((x - x_first).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace vmbeam::dyn::test
